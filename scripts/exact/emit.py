"""Writers: pieces_<filter>.json and cl/exact/generated/exact_<ident>.clh."""
from decimal import Decimal, Context, ROUND_HALF_EVEN, localcontext
from fractions import Fraction
import json
import re

import poly as P
import pieces as Q

F = Fraction


# --------------------------------------------------------------------------------------------
# Literals: the correctly rounded binary32 / binary64 value of each exact coefficient, written
# as the shortest decimal that reads back to it.

def round_binary(fr, mant_bits):
    fr = F(fr)
    if fr == 0:
        return F(0)
    s = -1 if fr < 0 else 1
    a = abs(fr)
    e = a.numerator.bit_length() - a.denominator.bit_length()
    if F(2) ** e > a:
        e -= 1
    if F(2) ** (e + 1) <= a:
        e += 1
    scale = F(2) ** (e - (mant_bits - 1))
    m = a / scale
    M = m.numerator // m.denominator
    rem = m - M
    if rem > F(1, 2) or (rem == F(1, 2) and M % 2 == 1):
        M += 1
    return s * M * scale


def _decimal_of(fr):
    with localcontext() as ctx:
        ctx.prec = 400
        return Decimal(fr.numerator) / Decimal(fr.denominator)


def _format_decimal(d):
    t = d.normalize()
    exp = t.adjusted()
    if -4 <= exp < 9:
        s = format(t, "f")
        if "." not in s:
            s += ".0"
    else:
        s = format(t, "e")
        mant, ex = s.split("e")
        if "." not in mant:
            mant += ".0"
        s = mant + "e" + ex
    return s


def literal(fr, kind):
    """C literal of the exact rational fr rounded to float ('f') or double ('d')."""
    fr = F(fr)
    if kind == "d":
        return repr(float(fr)) if float(fr) != int(float(fr)) or abs(float(fr)) >= 1e16 else "%.1f" % float(fr)
    target = round_binary(fr, 24)
    if target == 0:
        return "0.0f"
    exact = _decimal_of(target)
    for n in range(1, 12):
        d = Context(prec=n, rounding=ROUND_HALF_EVEN).plus(exact)
        if round_binary(F(d), 24) == target:
            return _format_decimal(d) + "f"
    raise AssertionError("no float literal for %s" % fr)


# --------------------------------------------------------------------------------------------
# JSON.

def _num(v):
    v = F(v)
    return int(v) if v.denominator == 1 else P.frac_str(v)


def _plane_json(n, c):
    return {"normal": [_num(a) for a in n], "offset": P.frac_str(c)}


def piece_origin(pieces, label):
    """The expansion point of a piece's local form: the mean of its cells' centroids, rounded
    to a multiple of 1/64 (exact in binary floating point)."""
    cs = [cell.centroid() for cell, lab in zip(pieces.cells, pieces.labels) if lab == label]
    m = [sum(c[i] for c in cs) / len(cs) for i in range(3)]
    return tuple(F(round(v * 64), 64) for v in m)


def _tree_json(t):
    if "piece" in t:
        return {"piece": t["piece"]}
    return {"test": _plane_json(*t["plane"]), "below": _tree_json(t["below"]),
            "above": _tree_json(t["above"])}


def plane_text(n, c):
    return "%s = %s" % (_linear_expr(n, "xyz"), P.frac_str(c))


def summary(pieces):
    cached = getattr(pieces, "_summary", None)
    if cached is not None:
        return cached
    pieces._summary = _summary(pieces)
    return pieces._summary


def _summary(pieces):
    full_cells, full_polys = Q.full_space_counts(pieces)
    tree = Q.decision_tree(pieces)
    return {
        "wedge_cells": len(pieces.cells),
        "wedge_pieces": len(pieces.polys),
        "wedge_pieces_up_to_symmetry_and_translation": Q.translation_classes(pieces),
        "space_cells": full_cells,
        "space_pieces": full_polys,
        "knot_planes_cutting_the_wedge": len(pieces.planes),
        "tree_depth": Q.tree_depth(tree),
        "tree_leaves": Q.tree_leaves(tree),
    }, tree


def dumps(obj, indent=0, width=100):
    """JSON with short containers on one line (deterministic)."""
    flat = json.dumps(obj, ensure_ascii=False)
    if len(flat) + indent <= width or not isinstance(obj, (dict, list)) or not obj:
        return flat
    pad = " " * (indent + 1)
    if isinstance(obj, dict):
        items = ["%s%s: %s" % (pad, json.dumps(k, ensure_ascii=False), dumps(v, indent + 1, width).lstrip())
                 for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}"
    items = [pad + dumps(v, indent + 1, width).lstrip() for v in obj]
    return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]"


def pieces_json(pieces):
    spec = pieces.spec
    counts, tree = summary(pieces)
    hist, low, low_planes = Q.smoothness_summary(pieces)
    pieces._smoothness = (hist, low, low_planes)
    d = spec.degree
    out = {
        "filter": spec.name,
        "degree": d,
        "generated_by": "scripts/exact/generate.py (check: scripts/exact/check.py)",
        "normalisation": "the kernel sums to 1 over the BCC lattice Z^3 ∪ (Z^3 + 1/2) (h = 1) and integrates "
                         "to 1/2, as Filter::spectrum in lib/src/filter.cpp (its value at ω = 0 is Ω = 1/2)",
        "conventions": {
            "fold": "p ↦ (x, y, z): the absolute values of p's coordinates sorted decreasingly; the kernel is "
                    "invariant under the 48 signed permutations, so kernel(p) = the piece of the cell holding (x, y, z)",
            "plane": "{normal, offset} is the plane normal·(x, y, z) = offset; offsets and coefficients are exact "
                     "rationals written \"p/q\"",
            "wedge": "x ≥ y ≥ z ≥ 0, i.e. normal·(x, y, z) ≤ offset for the three planes listed",
            "support": "inside the wedge the (open) support is normal·(x, y, z) < offset for all listed; zero outside",
            "cells": "closed convex cells normal·(x, y, z) ≤ offset for all of their half-spaces (their facets)",
            "coefficients": "keyed 'ijk' for x^i y^j z^k",
            "local_coefficients": "the same polynomial in (u, v, w) = (x, y, z) − origin, keyed 'ijk' for "
                                  "u^i v^j w^k (the form the OpenCL header evaluates)",
            "tree": "a node {test, below, above} sends a wedge point with normal·(x, y, z) < offset to below, "
                    "others to above; a leaf names the piece. Both sides agree on a test plane",
        },
        "wedge": [_plane_json(n, c) for n, c in Q._wedge([])],
        "support": [_plane_json(n, c) for n, c in spec.support],
        "counts": counts,
        "smoothness": {
            "faces": hist,
            "overall": "C%d" % low,
            "C%d_planes" % low: [plane_text(a, b) for a, b in low_planes],
        },
        "knot_planes": [_plane_json(n, c) for n, c in pieces.planes],
        "pieces": [],
        "cells": [],
        "tree": _tree_json(tree),
    }
    for lab, q in enumerate(pieces.polys):
        o = piece_origin(pieces, lab)
        out["pieces"].append({
            "id": lab,
            "cells": [i for i, l in enumerate(pieces.labels) if l == lab],
            "coefficients": P.to_json(q, d),
            "origin": [P.frac_str(v) for v in o],
            "local_coefficients": P.to_json(P.shift(q, o), d),
        })
    for i, (cell, lab) in enumerate(zip(pieces.cells, pieces.labels)):
        out["cells"].append({
            "id": i,
            "piece": lab,
            "halfspaces": [_plane_json(a, b) for a, b in cell.halfspaces],
            "vertices": [[P.frac_str(v) for v in vert] for vert in cell.vertices],
            "volume": P.frac_str(cell.volume()),
        })
    return dumps(out) + "\n"


# --------------------------------------------------------------------------------------------
# OpenCL C.

def _horner_tree(p, names):
    """Horner form of p in the variables names (outermost first), as a tree: ("lit", c) or
    ("fma", term, var, inner) meaning term + var · inner (term None for 0)."""
    if not p:
        return ("lit", F(0))
    if not names:
        return ("lit", p.get((0, 0, 0), F(0)))
    axis = 3 - len(names)
    by = {}
    for e, c in p.items():
        f = list(e)
        f[axis] = 0
        by.setdefault(e[axis], {})[tuple(f)] = c
    node = None
    for i in range(max(by), -1, -1):
        term = _horner_tree(by[i], names[1:]) if i in by else None
        node = term if node is None else ("fma", term, names[0], node)
    return node


def _show(node, lit):
    if node[0] == "lit":
        return lit(node[1])
    _, term, var, inner = node
    neg = False
    if inner[0] == "lit":
        c = inner[1]
        if abs(c) == 1:
            prod = var
        else:
            prod = "%s * %s" % (var, lit(abs(c)))
        neg = c < 0
    else:
        prod = "%s * (%s)" % (var, _show(inner, lit))
    if term is None:
        return ("-" if neg else "") + prod
    return _show(term, lit) + (" - " if neg else " + ") + prod


def _horner(p, names, lit):
    return _show(_horner_tree(p, names), lit)


def _linear_expr(n, names):
    parts = []
    for a, v in zip(n, names):
        a = F(a)
        if a == 0:
            continue
        sgn = "-" if a < 0 else "+"
        mag = "" if abs(a) == 1 else "%s * " % P.frac_str(abs(a))
        parts.append((sgn, mag + v))
    s = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    for sgn, t in parts[1:]:
        s += " %s %s" % (sgn, t)
    return s


def _used(shifts, exprs):
    """The declarations among shifts ("T u = …;") of the variables the expressions use."""
    out = []
    for decl in shifts:
        name = decl.split()[1]
        if any(re.search(r"\b%s\b" % name, e) for e in exprs):
            out.append(decl)
    return " ".join(out)


# Filters with at most this many pieces also get the lane form (below); bcc2's 99 pieces, each
# evaluated in every lane, would cost far more than its branches.
LANE_PIECES = 16


def _tree_expression(t, lit):
    """The decision tree as one nested conditional expression of piece numbers K(k); with float8
    operands the conditions are lane masks and OpenCL C selects lane by lane."""
    if "piece" in t:
        return "K(%d)" % t["piece"]
    n, c = t["plane"]
    return "(%s < %s ? %s : %s)" % (_linear_expr(n, ("(x)", "(y)", "(z)")), lit(c),
                                    _tree_expression(t["below"], lit), _tree_expression(t["above"], lit))


def emit_lanes(pieces, w, tree, support):
    """Eight points at once in the lanes of float8: every piece evaluated in every lane and each
    lane's own piece selected, without a branch (OpenCL C only)."""
    ident = pieces.spec.ident
    lit = lambda c: literal(c, "f")
    n = len(pieces.polys)
    w("")
    w("#ifdef __OPENCL_VERSION__")
    w("// Lane form: eight points at once in the lanes of float8, for the exact method's reconstruction")
    w("// (cl/exact/exact_reconstruct.clh). Every piece is evaluated in every lane and each lane takes")
    w("// its own (exact_%s_locate, the decision tree as lane masks), so nothing branches; the values" % ident)
    w("// and gradients are those of the functions above, lane by lane.")
    w("#define exact_%s_has_lanes 1" % ident)
    w("// The piece of folded points (x ≥ y ≥ z ≥ 0 inside the support), as K(piece number).")
    w("#define exact_%s_locate(x, y, z, K) %s" % (ident, _tree_expression(tree, lit)))
    for lab, q in enumerate(pieces.polys):
        o = piece_origin(pieces, lab)
        ql = P.shift(q, o)
        shifts = []
        for name, var, oc in (("u", "x", o[0]), ("v", "y", o[1]), ("w", "z", o[2])):
            shifts.append("float8 %s = %s;" % (name, var if oc == 0 else "%s - %s" % (var, lit(oc))))
        value = _horner(ql, ("u", "v", "w"), lit)
        g = [_horner(P.deriv(ql, i), ("u", "v", "w"), lit) for i in range(3)]
        used_v = _used(shifts, [value])
        used_g = _used(shifts, g)
        w("inline float8 exact_%s_piece%d_lanes(float8 x, float8 y, float8 z) {" % (ident, lab))
        if used_v:
            w("  " + used_v)
        w("  return %s;" % value)
        w("}")
        w("inline void exact_%s_piece%d_gradient_lanes(float8 x, float8 y, float8 z, float8* gx, float8* gy, float8* gz) {"
          % (ident, lab))
        if used_g:
            w("  " + used_g)
        for axis, expr in zip(("gx", "gy", "gz"), g):
            w("  *%s = %s;" % (axis, expr))
        w("}")
    lane_support = support  # the same inequalities, on float8 operands a lane mask
    w("")
    w("// %s at eight points (px, py, pz), lane by lane; zero outside the open support." % pieces.spec.name)
    w("inline float8 exact_%s_lanes(float8 px, float8 py, float8 pz) {" % ident)
    w("  float8 a = fabs(px), b = fabs(py), c = fabs(pz);")
    w("  float8 t0 = fmax(a, b), t1 = fmin(a, b);")
    w("  float8 x = fmax(t0, c), m = fmin(t0, c);")
    w("  float8 y = fmax(t1, m), z = fmin(t1, m);")
    w("  int8 piece = exact_%s_locate(x, y, z, (int8));" % ident)
    w("  float8 value = (float8)(0.0f);")
    for lab in range(n):
        w("  value = select(value, exact_%s_piece%d_lanes(x, y, z), piece == %d);" % (ident, lab, lab))
    w("  return select((float8)(0.0f), value, %s);" % lane_support)
    w("}")
    w("")
    w("// %s and its gradient at eight points, lane by lane: returns the values, writes the gradients." %
      pieces.spec.name)
    w("inline float8 exact_%s_value_gradient_lanes(float8 px, float8 py, float8 pz, float8* gx, float8* gy, float8* gz) {"
      % ident)
    w("  float8 x = fabs(px), y = fabs(py), z = fabs(pz), t;")
    w("  // The compare-swaps of the scalar form, as lane masks, so that they can be undone.")
    w("  int8 s1 = y > x;")
    w("  t = x; x = select(x, y, s1); y = select(y, t, s1);")
    w("  int8 s2 = z > y;")
    w("  t = y; y = select(y, z, s2); z = select(z, t, s2);")
    w("  int8 s3 = y > x;")
    w("  t = x; x = select(x, y, s3); y = select(y, t, s3);")
    w("  int8 piece = exact_%s_locate(x, y, z, (int8));" % ident)
    w("  int8 inside = %s;" % lane_support)
    w("  float8 value = (float8)(0.0f), a = value, b = value, c = value, da, db, dc;")
    for lab in range(n):
        w("  {")
        w("    int8 here = piece == %d;" % lab)
        w("    value = select(value, exact_%s_piece%d_lanes(x, y, z), here);" % (ident, lab))
        w("    exact_%s_piece%d_gradient_lanes(x, y, z, &da, &db, &dc);" % (ident, lab))
        w("    a = select(a, da, here); b = select(b, db, here); c = select(c, dc, here);")
        w("  }")
    w("  a = select((float8)(0.0f), a, inside); b = select((float8)(0.0f), b, inside); c = select((float8)(0.0f), c, inside);")
    w("  // Undo the sort (the swaps in reverse order), then the reflections.")
    w("  t = a; a = select(a, b, s3); b = select(b, t, s3);")
    w("  t = b; b = select(b, c, s2); c = select(c, t, s2);")
    w("  t = a; a = select(a, b, s1); b = select(b, t, s1);")
    w("  *gx = sign(px) * a;")
    w("  *gy = sign(py) * b;")
    w("  *gz = sign(pz) * c;")
    w("  return select((float8)(0.0f), value, inside);")
    w("}")
    w("")
    w("// The one-sided gradient at p from the direction n (a small offset in no knot plane): the")
    w("// derivative of the piece that p + n falls in, evaluated at p itself (folded as p + n is), and")
    w("// zero where p + n leaves the open support. Every term of a sum taken this way sees the same")
    w("// side of every kink, so the sum is the one-sided gradient of the sum (exact_reconstruct.clh).")
    w("inline void exact_%s_gradient_towards_lanes(float8 px, float8 py, float8 pz, float8 nx, float8 ny, float8 nz,"
      % ident)
    w("                                      float8* gx, float8* gy, float8* gz) {")
    w("  const float8 qx = px + nx, qy = py + ny, qz = pz + nz;")
    w("  float8 x = fabs(qx), y = fabs(qy), z = fabs(qz), t;")
    w("  // p reflected and sorted as p + n is (not |p|: p_i may lie just across a mirror plane from it).")
    w("  const float8 rx = copysign((float8)(1.0f), qx), ry = copysign((float8)(1.0f), qy), rz = copysign((float8)(1.0f), qz);")
    w("  float8 ex = rx * px, ey = ry * py, ez = rz * pz;")
    w("  int8 s1 = y > x;")
    w("  t = x; x = select(x, y, s1); y = select(y, t, s1);")
    w("  t = ex; ex = select(ex, ey, s1); ey = select(ey, t, s1);")
    w("  int8 s2 = z > y;")
    w("  t = y; y = select(y, z, s2); z = select(z, t, s2);")
    w("  t = ey; ey = select(ey, ez, s2); ez = select(ez, t, s2);")
    w("  int8 s3 = y > x;")
    w("  t = x; x = select(x, y, s3); y = select(y, t, s3);")
    w("  t = ex; ex = select(ex, ey, s3); ey = select(ey, t, s3);")
    w("  int8 piece = exact_%s_locate(x, y, z, (int8));" % ident)
    w("  int8 inside = %s;" % lane_support)
    w("  float8 a = (float8)(0.0f), b = a, c = a, da, db, dc;")
    for lab in range(n):
        w("  {")
        w("    int8 here = piece == %d;" % lab)
        w("    exact_%s_piece%d_gradient_lanes(ex, ey, ez, &da, &db, &dc);" % (ident, lab))
        w("    a = select(a, da, here); b = select(b, db, here); c = select(c, dc, here);")
        w("  }")
    w("  a = select((float8)(0.0f), a, inside); b = select((float8)(0.0f), b, inside); c = select((float8)(0.0f), c, inside);")
    w("  t = a; a = select(a, b, s3); b = select(b, t, s3);")
    w("  t = b; b = select(b, c, s2); c = select(c, t, s2);")
    w("  t = a; a = select(a, b, s1); b = select(b, t, s1);")
    w("  *gx = rx * a;")
    w("  *gy = ry * b;")
    w("  *gz = rz * c;")
    w("}")
    w("#endif  // __OPENCL_VERSION__")


def opencl_header(pieces):
    spec = pieces.spec
    ident = spec.ident
    counts, tree = summary(pieces)
    guard = "EXACT_%s_CLH" % ident.upper()
    L = []
    w = L.append
    w("// exact_%s.clh: the %s kernel evaluated table-free from its exact piecewise-polynomial form." % (ident, spec.name))
    w("// GENERATED by scripts/exact/generate.py (with scripts/exact/pieces_%s.json); do not edit." % spec.name)
    w("//")
    w("// Normalisation as the library's (lib/src/filter/filter.cpp): the kernel sums to 1 over the BCC lattice")
    w("// Z³ ∪ (Z³ + ½) and integrates to ½. Degree %d. Wedge x ≥ y ≥ z ≥ 0 ∩ support: cells %d, distinct" %
      (spec.degree, counts["wedge_cells"]))
    w("// polynomials %d; all of space: cells %d, distinct polynomials %d. A point is folded into the" %
      (counts["wedge_pieces"], counts["space_cells"], counts["space_pieces"]))
    w("// wedge (absolute values, sorted decreasingly), its piece found by at most %d plane tests, and" %
      counts["tree_depth"])
    w("// the piece's polynomial evaluated in Horner form about a point of the piece. Coefficients are the")
    w("// exact rationals correctly rounded to the type. The gradient is the derivative of the piece the")
    w("// point falls in, unfolded (the sort undone, times sign(p_i): 0 where p_i = 0). The value_gradient")
    w("// form gives both from one fold and one walk of the tree (the library's exact reconstruction).")
    w("//")
    w("//   float   exact_%s(float3 p);" % ident)
    w("//   float3  exact_%s_gradient(float3 p);" % ident)
    w("//   float   exact_%s_value_gradient(float3 p, float3* gradient);" % ident)
    w("//   double  exact_%s_double(double3 p);           (with cl_khr_fp64 or EXACT_WITH_DOUBLE)" % ident)
    w("//   double3 exact_%s_gradient_double(double3 p);  (with cl_khr_fp64 or EXACT_WITH_DOUBLE)" % ident)
    w("//   double  exact_%s_value_gradient_double(double3 p, double3* gradient);  (likewise)" % ident)
    w("#ifndef %s" % guard)
    w("#define %s" % guard)
    w("")
    w("#ifndef EXACT_MAKE_FLOAT3")
    w("#define EXACT_MAKE_FLOAT3(a, b, c) ((float3)((a), (b), (c)))")
    w("#endif")
    w("#ifndef EXACT_MAKE_DOUBLE3")
    w("#define EXACT_MAKE_DOUBLE3(a, b, c) ((double3)((a), (b), (c)))")
    w("#endif")
    for kind in ("f", "d"):
        T = "float" if kind == "f" else "double"
        T3 = T + "3"
        MK = "EXACT_MAKE_FLOAT3" if kind == "f" else "EXACT_MAKE_DOUBLE3"
        sfx = "" if kind == "f" else "_double"
        lit = lambda c, kind=kind: literal(c, kind)
        if kind == "d":
            w("")
            w("#if defined(cl_khr_fp64) || defined(EXACT_WITH_DOUBLE)")
            w("#ifdef cl_khr_fp64")
            w("#pragma OPENCL EXTENSION cl_khr_fp64 : enable")
            w("#endif")
        for lab, q in enumerate(pieces.polys):
            o = piece_origin(pieces, lab)
            ql = P.shift(q, o)
            shifts = []
            for name, var, oc in (("u", "x", o[0]), ("v", "y", o[1]), ("w", "z", o[2])):
                shifts.append("%s %s = %s;" % (T, name, var if oc == 0 else "%s - %s" % (var, lit(oc))))
            w("")
            w("// Piece %d, about (%s)." % (lab, ", ".join(P.frac_str(v) for v in o)))
            w("inline %s exact_%s_piece%d%s(%s x, %s y, %s z) {" % (T, ident, lab, sfx, T, T, T))
            value = _horner(ql, ("u", "v", "w"), lit)
            g = [_horner(P.deriv(ql, i), ("u", "v", "w"), lit) for i in range(3)]
            used_v = _used(shifts, [value])
            used_g = _used(shifts, g)
            if used_v:
                w("  " + used_v)
            w("  return %s;" % value)
            w("}")
            w("inline %s exact_%s_piece%d_gradient%s(%s x, %s y, %s z) {" % (T3, ident, lab, sfx, T, T, T))
            if used_g:
                w("  " + used_g)
            w("  return %s(%s," % (MK, g[0]))
            w("      %s," % g[1])
            w("      %s);" % g[2])
            w("}")

        support = " && ".join("%s < %s" % (_linear_expr(n, "xyz"), lit(c)) for n, c in spec.support)

        def emit_tree(t, indent, leaf):
            pad = "  " * indent
            if "piece" in t:
                w(pad + leaf(t["piece"]))
                return
            n, c = t["plane"]
            w(pad + "if (%s < %s) {" % (_linear_expr(n, "xyz"), lit(c)))
            emit_tree(t["below"], indent + 1, leaf)
            w(pad + "} else {")
            emit_tree(t["above"], indent + 1, leaf)
            w(pad + "}")

        w("")
        w("// %s at p; zero outside the open support." % spec.name)
        w("inline %s exact_%s%s(%s p) {" % (T, ident, sfx, T3))
        w("  %s x = fabs(p.x), y = fabs(p.y), z = fabs(p.z), t;" % T)
        w("  if (y > x) { t = x; x = y; y = t; }")
        w("  if (z > y) { t = y; y = z; z = t; }")
        w("  if (y > x) { t = x; x = y; y = t; }")
        w("  if (!(%s)) return %s;" % (support, lit(0)))
        emit_tree(tree, 1, lambda lab: "return exact_%s_piece%d%s(x, y, z);" % (ident, lab, sfx))
        w("}")
        w("")
        w("// The gradient of %s at p." % spec.name)
        w("inline %s exact_%s_gradient%s(%s p) {" % (T3, ident, sfx, T3))
        w("  %s x = fabs(p.x), y = fabs(p.y), z = fabs(p.z), t;" % T)
        w("  int s1 = y > x;")
        w("  if (s1) { t = x; x = y; y = t; }")
        w("  int s2 = z > y;")
        w("  if (s2) { t = y; y = z; z = t; }")
        w("  int s3 = y > x;")
        w("  if (s3) { t = x; x = y; y = t; }")
        w("  %s g = %s(%s, %s, %s);" % (T3, MK, lit(0), lit(0), lit(0)))
        w("  if (%s) {" % support)
        emit_tree(tree, 2, lambda lab: "g = exact_%s_piece%d_gradient%s(x, y, z);" % (ident, lab, sfx))
        w("  }")
        w("  // Undo the sort (the swaps in reverse order), then the reflections.")
        w("  if (s3) { t = g.x; g.x = g.y; g.y = t; }")
        w("  if (s2) { t = g.y; g.y = g.z; g.z = t; }")
        w("  if (s1) { t = g.x; g.x = g.y; g.y = t; }")
        w("  return %s(sign(p.x) * g.x, sign(p.y) * g.y, sign(p.z) * g.z);" % MK)
        w("}")
        w("")
        w("// %s and its gradient at p, from one fold and one walk of the tree: returns the value and" % spec.name)
        w("// writes the gradient, both exactly as the two functions above give them.")
        w("inline %s exact_%s_value_gradient%s(%s p, %s* gradient) {" % (T, ident, sfx, T3, T3))
        w("  %s x = fabs(p.x), y = fabs(p.y), z = fabs(p.z), t;" % T)
        w("  int s1 = y > x;")
        w("  if (s1) { t = x; x = y; y = t; }")
        w("  int s2 = z > y;")
        w("  if (s2) { t = y; y = z; z = t; }")
        w("  int s3 = y > x;")
        w("  if (s3) { t = x; x = y; y = t; }")
        w("  %s value = %s;" % (T, lit(0)))
        w("  %s g = %s(%s, %s, %s);" % (T3, MK, lit(0), lit(0), lit(0)))
        w("  if (%s) {" % support)
        emit_tree(tree, 2, lambda lab: "value = exact_%s_piece%d%s(x, y, z); g = exact_%s_piece%d_gradient%s(x, y, z);"
                  % (ident, lab, sfx, ident, lab, sfx))
        w("  }")
        w("  if (s3) { t = g.x; g.x = g.y; g.y = t; }")
        w("  if (s2) { t = g.y; g.y = g.z; g.z = t; }")
        w("  if (s1) { t = g.x; g.x = g.y; g.y = t; }")
        w("  *gradient = %s(sign(p.x) * g.x, sign(p.y) * g.y, sign(p.z) * g.z);" % MK)
        w("  return value;")
        w("}")
        if kind == "f" and len(pieces.polys) <= LANE_PIECES:
            emit_lanes(pieces, w, tree, support)
        if kind == "d":
            w("#endif  // cl_khr_fp64 || EXACT_WITH_DOUBLE")
    w("")
    w("#endif  // %s" % guard)
    return "\n".join(L) + "\n"
