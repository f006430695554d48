"""Writes the point-fold form (pointfold.py) as JSON and as an OpenCL C header.

The header (cl/exact/generated/exact_pointfold_<ident>.clh) holds only what depends on the
filter: the stencil in half spacings, the decision tree that picks a folded point's case, and per
case the polynomial of f̃ in the folded coordinates with its coefficients written as the exact
combinations of the stencil samples, rounded to float, in Horner form; the gradient from the same
coefficients. The fold, the gathers and the unfolding are the hand-written
cl/exact/exact_pointfold.clh. Each function is written twice, for one point (float) and for eight
points in the lanes of a float8 (every case evaluated, each lane's own selected).
"""
from fractions import Fraction as F

import emit
import poly as P

NAMES = ("x", "y", "z")


def _tree_json(t):
    if "piece" in t:
        return {"case": t["piece"]}
    return {"test": emit._plane_json(*t["plane"]), "below": _tree_json(t["below"]), "above": _tree_json(t["above"])}


def pointfold_json(pf):
    """The committed form: stencil, counts, the arrangement, the cases' exact matrices, the tree."""
    cases = []
    for k, m in enumerate(pf.cases):
        rows = {}
        for e in sorted(m, key=lambda e: (sum(e), tuple(-v for v in e))):
            rows["%d%d%d" % e] = {str(j): P.frac_str(v) for j, v in enumerate(m[e]) if v}
        cases.append({"id": k, "cells": [i for i, lab in enumerate(pf.labels) if lab == k],
                      "samples": pf.used_stencil(k), "nonzeros": pf.nonzeros(k), "coefficients": rows})
    obj = {
        "filter": pf.pc.spec.name,
        "degree": pf.degree,
        "generated_by": "scripts/exact/generate.py (check: scripts/exact/check.py)",
        "conventions": {
            "region": "R: x ≥ y ≥ z ≥ 0, x ≤ 1/2, x + y + z ≤ 3/4: the wedge of the Voronoi cell of the "
                      "nearest lattice site s; the point u = s + d is folded to d' = (|d| sorted decreasingly)",
            "stencil": "offsets r in the folded frame (units of h); sample j is f(s + g⁻¹ r_j), g the fold",
            "coefficients": "f̃ = Σ_e x^e0 y^e1 z^e2 Σ_j M[e][j] f_j in the folded coordinates (x, y, z) = d'",
        },
        "counts": pf.counts(),
        "stencil": [[P.frac_str(v) for v in r] for r in pf.stencil],
        "planes": [emit._plane_json(n, c) for n, c in pf.planes],
        "cells": [{"id": i, "case": lab, "halfspaces": [emit._plane_json(a, b) for a, b in cell.halfspaces]}
                  for i, (cell, lab) in enumerate(zip(pf.cells, pf.labels))],
        "cases": cases,
        "tree": _tree_json(pf.tree),
    }
    return emit.dumps(obj) + "\n"


def _coefficient(row, sample):
    """Σ_j M_j f_j as C, exact rationals rounded to float."""
    parts = []
    for j, v in enumerate(row):
        if not v:
            continue
        mag = abs(v)
        term = "%s[%d]" % (sample, j) if mag == 1 else "%s * %s[%d]" % (emit.literal(mag, "f"), sample, j)
        parts.append(("-" if v < 0 else "+", term))
    s = ("-" if parts[0][0] == "-" else "") + parts[0][1]
    for sgn, t in parts[1:]:
        s += " %s %s" % (sgn, t)
    return s


def _horner(terms, names):
    """Horner form of Σ_e (coefficient expression) x^e… in names (outermost first)."""
    if not names:
        return terms.get((0, 0, 0))
    axis = 3 - len(names)
    by = {}
    for e, c in terms.items():
        f = list(e)
        f[axis] = 0
        by.setdefault(e[axis], {})[tuple(f)] = c
    out = None
    for i in range(max(by), -1, -1):
        inner = _horner(by[i], names[1:]) if i in by else None
        if out is None:
            out = inner
        else:
            out = "%s * (%s)" % (names[0], out) if inner is None else "%s + %s * (%s)" % (inner, names[0], out)
    return out


def _case_body(pf, k, T, indent, gradient=True):
    """Statements for case k: the coefficients c_e, then *value and, with_gradient, the folded
    gradient into gx, gy, gz (without `gradient`, the value only)."""
    m = pf.cases[k]
    exps = sorted(m, key=lambda e: (sum(e), tuple(-v for v in e)))
    lines = []
    for e in exps:
        lines.append("const %s c%d%d%d = %s;" % (T, e[0], e[1], e[2], _coefficient(m[e], "f")))
    value = {e: "c%d%d%d" % e for e in exps}
    lines.append("*value = %s;" % _horner(value, NAMES))
    if not gradient:
        return [indent + ln for ln in lines]
    lines.append("if (with_gradient) {")
    for a, g in enumerate(("gx", "gy", "gz")):
        d = {}
        for e in exps:
            if e[a]:
                f = list(e)
                f[a] -= 1
                d[tuple(f)] = value[e] if e[a] == 1 else "%d.0f * %s" % (e[a], value[e])
        lines.append("  *%s = %s;" % (g, _horner(d, NAMES) if d else "0.0f"))
    lines.append("}")
    return [indent + ln for ln in lines]


def _tree_expr(t, lane):
    if "piece" in t:
        return "(int8)(%d)" % t["piece"] if lane else str(t["piece"])
    n, c = t["plane"]
    test = "%s < %s" % (emit._linear_expr(n, NAMES), emit.literal(F(c), "f"))
    below, above = _tree_expr(t["below"], lane), _tree_expr(t["above"], lane)
    if lane:
        return "select(%s, %s, %s)" % (above, below, test)
    return "(%s ? %s : %s)" % (test, below, above)


# A lane form evaluates every case in every lane: written only while that costs at most this many
# coefficient terms (bcc1: 541; bcc2's 7 cases, 12950, would double a 600 kB header).
LANE_NONZEROS = 16000


# Above this many terms over all cases, the lane form evaluates a case only where some lane lies
# in it (one test of eight lanes a case). That pays for bcc2 (12950 terms over 7 cases); for bcc1
# (541 terms) the tests cost more than the cases they save (docs/benchmarks.md, "The exact kernel
# method").
LANE_SKIP_NONZEROS = 4000


def has_lanes(pf):
    return sum(pf.nonzeros(k) for k in range(len(pf.cases))) <= LANE_NONZEROS


def skips_absent_cases(pf):
    return sum(pf.nonzeros(k) for k in range(len(pf.cases))) > LANE_SKIP_NONZEROS


def has_channels(pf):
    """Whether the channels form is written: the filters whose lanes evaluate every case (not
    bcc2, whose header it would grow by a third)."""
    return has_lanes(pf) and not skips_absent_cases(pf)


def _channels_form(pf, w, out):
    """pointfold_case_channels: f̃ of four channels at once, the samples float4 (the ray caster's
    interleaved gradient volume: the value and ∂f̃/∂u at each sample), the coefficients' fixed
    combinations the same in each channel."""
    w("// f̃ of case k at the folded point (x, y, z) from four channels of samples at once.")
    w("HOT_INLINE void pointfold_case_channels(int k, float x, float y, float z, const float4* f, float4* value) {")
    if len(pf.cases) == 1:
        out.extend(_case_body(pf, 0, "float4", "  ", gradient=False))
    else:
        w("  switch (k) {")
        for k in range(len(pf.cases)):
            w("    %s {" % ("default:" if k == len(pf.cases) - 1 else "case %d:" % k))
            out.extend(_case_body(pf, k, "float4", "      ", gradient=False))
            w("      break;")
            w("    }")
        w("  }")
    w("}")
    w("")


def opencl_header(pf):
    spec = pf.pc.spec
    ident = spec.ident
    c = pf.counts()
    guard = "EXACT_POINTFOLD_%s_CLH" % ident.upper()
    reach = max(abs(v) for r in pf.stencil for v in r)
    out = []
    w = out.append
    w("// exact_pointfold_%s.clh: f̃ for %s by the point-fold form (cl/exact/exact_pointfold.clh)." % (ident, spec.name))
    w("// GENERATED by scripts/exact/generate.py (with scripts/exact/pieces_%s.json); do not edit." % spec.name)
    w("//")
    w("// On the fundamental region R (x ≥ y ≥ z ≥ 0, x ≤ ½, x + y + z ≤ ¾) of the nearest lattice site,")
    w("// f̃ is one polynomial of degree %d per case in the folded coordinates, with coefficients that are" % pf.degree)
    w("// fixed combinations of the %d stencil samples: %d case(s), %d to %d non-zero coefficients," % (
        c["stencil"], c["cases"], c["nonzeros_min"], c["nonzeros_max"]))
    w("// %d samples read by every case, a tree of depth %d." % (c["samples_per_case_max"], c["tree_depth"]))
    w("//")
    w("//   POINTFOLD_STENCIL, POINTFOLD_STENCIL_LIST   the stencil offsets 2r (half spacings, folded frame)")
    w("//   POINTFOLD_REACH2                           the largest |2r_i|")
    w("//   POINTFOLD_SAMPLES                          the samples every case reads")
    w("//   int  pointfold_case(float x, float y, float z)           (int8 pointfold_case8 for float8)")
    w("//   POINTFOLD_HAS_LANES                        whether the lane forms (…8, float8) are written")
    w("//   POINTFOLD_SKIPS_CASES                      whether the lane form skips the cases no lane lies in")
    w("//   POINTFOLD_HAS_CHANNELS                     whether pointfold_case_channels (float4 samples) is written")
    w("//   void pointfold_case_value(int k, x, y, z, const float* f, bool with_gradient,")
    w("//                             float* value, float* gx, float* gy, float* gz)  (pointfold_case_value8)")
    w("#ifndef %s" % guard)
    w("#define %s" % guard)
    w("")
    w("#define POINTFOLD_STENCIL %d" % len(pf.stencil))
    w("#define POINTFOLD_REACH2 %d" % int(2 * reach))
    w("#define POINTFOLD_SAMPLES %d" % c["samples_per_case_max"])
    w("#define POINTFOLD_CASES %d" % len(pf.cases))
    w("#define POINTFOLD_HAS_LANES %d" % int(has_lanes(pf)))
    w("#define POINTFOLD_SKIPS_CASES %d" % int(has_lanes(pf) and skips_absent_cases(pf)))
    w("#define POINTFOLD_HAS_CHANNELS %d" % int(has_channels(pf)))
    flat = ", ".join("%d, %d, %d" % tuple(int(2 * v) for v in r) for r in pf.stencil)
    w("#define POINTFOLD_STENCIL_LIST %s" % flat)
    w("")
    for lane in (False, True) if has_lanes(pf) else (False,):
        T, I = ("float8", "int8") if lane else ("float", "int")
        sfx = "8" if lane else ""
        w("// The case of the folded point (x, y, z) in R.")
        w("HOT_INLINE %s pointfold_case%s(%s x, %s y, %s z) {" % (I, sfx, T, T, T))
        if len(pf.cases) == 1:
            w("  return (%s)(0);" % I)
        else:
            w("  return %s;" % _tree_expr(pf.tree, lane))
        w("}")
        w("")
        ptr = "const %s* f" % T
        args = "%s k, %s x, %s y, %s z, %s, const bool with_gradient, %s* value, %s* gx, %s* gy, %s* gz" % (
            I, T, T, T, ptr, T, T, T, T)
        w("// f̃ of case k at the folded point from the stencil samples f, and with_gradient its folded gradient.")
        w("HOT_INLINE void pointfold_case_value%s(%s) {" % (sfx, args))
        if len(pf.cases) == 1:
            out.extend(_case_body(pf, 0, T, "  "))
        elif not lane:
            w("  switch (k) {")
            for k in range(len(pf.cases)):
                w("    %s {" % ("default:" if k == len(pf.cases) - 1 else "case %d:" % k))
                out.extend(_case_body(pf, k, T, "      "))
                w("      break;")
                w("    }")
            w("  }")
        else:
            w("  %s v = (%s)(0.0f), dx = v, dy = v, dz = v;" % (T, T))
            for k in range(len(pf.cases)):
                if skips_absent_cases(pf):
                    w("  if (any(k == %d)) {  // only the cases some lane lies in" % k)
                else:
                    w("  {")
                w("    %s vk, xk, yk, zk;" % T)
                w("    pointfold_case_value_%d(x, y, z, f, with_gradient, &vk, &xk, &yk, &zk);" % k)
                w("    const %s on = k == %d;" % (I, k))
                w("    v = select(v, vk, on);")
                w("    if (with_gradient) { dx = select(dx, xk, on); dy = select(dy, yk, on); dz = select(dz, zk, on); }")
                w("  }")
            w("  *value = v;")
            w("  if (with_gradient) { *gx = dx; *gy = dy; *gz = dz; }")
        w("}")
        w("")
        if not lane and len(pf.cases) > 1 and has_lanes(pf):
            # The lane form evaluates every case: one function per case, of float8.
            for k in range(len(pf.cases)):
                w("HOT_INLINE void pointfold_case_value_%d(float8 x, float8 y, float8 z, const float8* f, "
                  "const bool with_gradient, float8* value, float8* gx, float8* gy, float8* gz) {" % k)
                out.extend(_case_body(pf, k, "float8", "  "))
                w("}")
                w("")
    if has_channels(pf):
        _channels_form(pf, w, out)
    w("#endif  // %s" % guard)
    return "\n".join(out) + "\n"
