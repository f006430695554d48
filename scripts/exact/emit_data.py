"""The data form of an exact kernel: pieces_<filter>.json as flat arrays of numbers that the
library uploads to the device (lib/src/exact/generated/exact_data_<ident>.cpp), evaluated there by
one evaluator for every such filter (cl/exact/exact_data.clh) instead of generated code.

Pure Python (Fractions), reading the JSON only: nothing is re-derived. The numbers (the same
layout for the float and the double array):

    [0, 4 S)            the support inside the wedge, S planes: nx, ny, nz, c (inside: n·x < c)
    [T, T + 4 N)        the planes of the N tree nodes: nx, ny, nz, c
    [P, P + K stride)   K pieces: ox, oy, oz, 0, then the (d+1)(d+2)(d+3)/6 coefficients of the
                        piece in local coordinates (u, v, w) = (x, y, z) − o, of u^i v^j w^k in
                        the order i = d … 0, j = d − i … 0, k = d − i − j … 0 (the order of the
                        nested Horner scheme), zero-padded to stride (a multiple of 4)

with T = 4 S and P = T + 4 N; then the codes (32-bit integers):

    [0, G³)             the grid: for the cube [i, i+1) × [j, j+1) × [k, k+1) / s (s = 4) of the
                        wedge, at (i G + j) G + k, the code of the tree that finds the piece of a
                        point in that cube
    [G³, G³ + 2 N)      the children of node n at G³ + 2n: below (n·x < c), above

A code ≥ 0 is a node, a code < 0 the leaf of piece −(code + 1). The tree of a cube is the
committed decision tree pruned to the cube: a test whose plane does not cut the cube's interior
is decided once for the whole cube, here; identical subtrees are shared. Every knot plane
x_i ∈ ¼Z is a face of the grid, so within a cube only the diagonal planes are left to test
(bcc2: at most 4 tests, against 9 from the root of the whole tree). On the boundary of a cube
(or of a cell) either side may be taken: the kernels are continuous.

The reference point o of a piece is the mean of its cells' vertex means rounded to a multiple
of 1/64 (exact in binary); the local coefficients are the exact rational re-expansion about o,
each correctly rounded to float (and to double). The planes are small dyadic rationals, exact in
float (checked).
"""
from fractions import Fraction as F
from math import comb
import json

import emit


def _frac(v):
    return F(v) if not isinstance(v, str) else F(v)


def _poly(obj):
    return {tuple(int(ch) for ch in k): F(v) for k, v in obj.items()}


def shift(p, o):
    """q(u) = p(u + o), exactly, one axis at a time by the binomial theorem."""
    for axis in range(3):
        if o[axis] == 0:
            continue
        out = {}
        for e, c in p.items():
            n = e[axis]
            for a in range(n + 1):
                f = list(e)
                f[axis] = a
                f = tuple(f)
                out[f] = out.get(f, 0) + c * comb(n, a) * o[axis] ** (n - a)
        p = {e: c for e, c in out.items() if c}
    return p


def horner_value_gradient(c, d, u, v, w):
    """The device's nested Horner scheme in float arithmetic: the polynomial of degree d whose
    coefficients come from the iterator c in horner_order(d) (u^i v^j w^k, i, j, k descending),
    at (u, v, w), with its three derivatives: (value, [d/du, d/dv, d/dw])."""
    P = Pu = Pv = Pw = 0.0
    for i in range(d, -1, -1):
        R = Rv = Rw = 0.0
        for j in range(d - i, -1, -1):
            Q = Qw = 0.0
            for k in range(d - i - j, -1, -1):
                Qw = Qw * w + Q
                Q = Q * w + next(c)
            Rv = Rv * v + R
            R = R * v + Q
            Rw = Rw * v + Qw
        Pu = Pu * u + P
        P = P * u + R
        Pv = Pv * u + Rv
        Pw = Pw * u + Rw
    return P, [Pu, Pv, Pw]


def horner_order(d):
    """The monomials (i, j, k), i + j + k ≤ d, in the order the device evaluator reads them."""
    return [(i, j, k) for i in range(d, -1, -1) for j in range(d - i, -1, -1) for k in range(d - i - j, -1, -1)]


def reference_point(doc, piece):
    cells = [doc["cells"][i] for i in piece["cells"]]
    means = [[sum(F(v[a]) for v in c["vertices"]) / len(c["vertices"]) for a in range(3)] for c in cells]
    return tuple(F(round(sum(m[a] for m in means) / len(means) * 64), 64) for a in range(3))


def _exact_in_float(v):
    return emit.round_binary(v, 24) == v


GRID_SCALE = 4  # cubes of side 1/4: the knot planes x_i ∈ ¼Z of the BCC kernels are their faces


def _prune(t, lo, scale, memo, nodes):
    """The code of tree t restricted to the cube [lo, lo + 1/scale]³; new nodes into nodes."""
    if "piece" in t:
        return -(t["piece"] + 1)
    n = [F(a) for a in t["test"]["normal"]]
    c = F(t["test"]["offset"])
    corners = [sum(n[a] * (lo[a] + F((b >> a) & 1, scale)) for a in range(3)) for b in range(8)]
    if max(corners) <= c:
        return _prune(t["below"], lo, scale, memo, nodes)
    if min(corners) >= c:
        return _prune(t["above"], lo, scale, memo, nodes)
    below = _prune(t["below"], lo, scale, memo, nodes)
    above = _prune(t["above"], lo, scale, memo, nodes)
    if below == above:
        return below
    key = (tuple(n), c, below, above)
    if key not in memo:
        memo[key] = len(nodes)
        nodes.append(key)
    return memo[key]


def layout(doc):
    """The numbers (exact rationals), the codes and their description, from a parsed
    pieces_<filter>.json."""
    d = doc["degree"]
    terms = (d + 1) * (d + 2) * (d + 3) // 6
    stride = (4 + terms + 3) // 4 * 4
    order = horner_order(d)
    values = []
    for plane in doc["support"]:
        values += [F(a) for a in plane["normal"]] + [F(plane["offset"])]
    s = GRID_SCALE
    reach = max(F(v[0]) for c in doc["cells"] for v in c["vertices"])  # the largest x of the support
    G = -(-reach * s // 1)
    G = int(G)
    memo, nodes = {}, []
    grid = [-1] * G ** 3
    for i in range(G):
        for j in range(i + 1):
            for k in range(j + 1):  # the wedge: x ≥ y ≥ z, so i ≥ j ≥ k; other cubes are never read
                grid[(i * G + j) * G + k] = _prune(doc["tree"], (F(i, s), F(j, s), F(k, s)), s, memo, nodes)
    tree_offset = len(values)
    children = []
    for n, c, below, above in nodes:
        values += list(n) + [c]
        children += [below, above]
    piece_offset = len(values)
    origins = []
    for piece in doc["pieces"]:
        o = reference_point(doc, piece)
        origins.append(o)
        local = shift(_poly(piece["coefficients"]), o)
        assert all(sum(e) <= d for e in local), "piece %d exceeds degree %d" % (piece["id"], d)
        row = list(o) + [F(0)] + [local.get(e, F(0)) for e in order]
        values += row + [F(0)] * (stride - len(row))
    for v in values[:piece_offset]:
        assert _exact_in_float(v), "plane coefficient %s is not exact in float" % v
    for o in origins:
        assert all(_exact_in_float(v) for v in o)
    return {
        "filter": doc["filter"], "degree": d, "terms": terms, "stride": stride,
        "support_planes": len(doc["support"]), "nodes": len(nodes), "pieces": len(doc["pieces"]),
        "grid": G, "scale": s, "tree_offset": tree_offset, "piece_offset": piece_offset, "values": values,
        "codes": grid + children, "origins": origins,
    }


def ident(name):
    return name.replace("-", "_")


def _literals(values, kind, per_line):
    lits = [emit.literal(v, kind) for v in values]
    lines = []
    for i in range(0, len(lits), per_line):
        lines.append("    " + ", ".join(lits[i:i + per_line]) + ",")
    return lines


def cpp_source(doc):
    """lib/src/exact/generated/exact_data_<ident>.cpp for a parsed pieces_<filter>.json."""
    L = layout(doc)
    name = L["filter"]
    idt = ident(name)
    out = []
    w = out.append
    w("// exact_data_%s.cpp: the %s kernel's exact pieces as data for the device's exact evaluator" % (idt, name))
    w("// (cl/exact/exact_data.clh); the layout is described in lib/src/exact/exact_data.hpp.")
    w("// GENERATED by scripts/exact/generate.py --from-pieces %s (scripts/exact/emit_data.py) from" % name)
    w("// scripts/exact/pieces_%s.json; do not edit." % name)
    w("//")
    w("// Degree %d, %d pieces of %d coefficients (stride %d), %d tree nodes under a %d³ grid of cubes of side" %
      (L["degree"], L["pieces"], L["terms"], L["stride"], L["nodes"], L["grid"]))
    w("// 1/%d, %d support planes: %d numbers and %d codes." %
      (L["scale"], L["support_planes"], len(L["values"]), len(L["codes"])))
    w('#include "exact/exact_data.hpp"')
    w("")
    w("namespace bccspline::detail {")
    w("namespace {")
    w("")
    w("const float kFloat[] = {")
    out.extend(_literals(L["values"], "f", 8))
    w("};")
    w("")
    w("const double kDouble[] = {")
    out.extend(_literals(L["values"], "d", 4))
    w("};")
    w("")
    w("const int kCodes[] = {")
    codes = [str(c) for c in L["codes"]]
    for i in range(0, len(codes), 16):
        w("    " + ", ".join(codes[i:i + 16]) + ",")
    w("};")
    w("")
    w("}  // namespace")
    w("")
    w("extern const ExactData exact_data_%s = {" % idt)
    w('    "%s", %d, %d, %d, %d, %d, %d, %d, %d, %d, %d, %d, %d, kFloat, kDouble, kCodes,' %
      (name, L["degree"], L["terms"], L["stride"], L["support_planes"], L["nodes"], L["pieces"], L["grid"],
       L["scale"], L["tree_offset"], L["piece_offset"], len(L["values"]), len(L["codes"])))
    w("};")
    w("")
    w("}  // namespace bccspline::detail")
    return "\n".join(out) + "\n"


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


# --------------------------------------------------------------------------------------------
# The evaluator of cl/exact/exact_data.clh, in Python, on the rounded data: for check.py.

def evaluate(L, p, kind="f"):
    """Value and gradient at p, with the rounded coefficients (floats as Python floats: the
    rounding of the data, not of the device's arithmetic), as the device evaluator computes them."""
    mant = 24 if kind == "f" else 53
    a = [abs(float(c)) for c in p]
    x, y, z = a
    s1 = y > x
    if s1:
        x, y = y, x
    s2 = z > y
    if s2:
        y, z = z, y
    s3 = y > x
    if s3:
        x, y = y, x
    vals = L["values"]
    rnd = lambda v: float(emit.round_binary(v, mant))
    for s in range(L["support_planes"]):
        n = vals[4 * s: 4 * s + 4]
        if not (float(n[0]) * x + float(n[1]) * y + float(n[2]) * z < float(n[3])):
            return 0.0, [0.0, 0.0, 0.0]
    G, codes = L["grid"], L["codes"]
    cube = [min(int(t * L["scale"]), G - 1) for t in (x, y, z)]
    code = codes[(cube[0] * G + cube[1]) * G + cube[2]]
    while code >= 0:
        n = vals[L["tree_offset"] + 4 * code: L["tree_offset"] + 4 * code + 4]
        below = float(n[0]) * x + float(n[1]) * y + float(n[2]) * z < float(n[3])
        code = codes[G ** 3 + 2 * code + (0 if below else 1)]
    base = L["piece_offset"] + (-code - 1) * L["stride"]
    o = [float(v) for v in vals[base: base + 3]]
    u, v, w = x - o[0], y - o[1], z - o[2]
    c = iter(rnd(t) for t in vals[base + 4: base + 4 + L["terms"]])
    d = L["degree"]
    P, g = horner_value_gradient(c, d, u, v, w)
    if s3:
        g[0], g[1] = g[1], g[0]
    if s2:
        g[1], g[2] = g[2], g[1]
    if s1:
        g[0], g[1] = g[1], g[0]
    sign = lambda t: (t > 0) - (t < 0)
    return P, [sign(float(p[i])) * g[i] for i in range(3)]
