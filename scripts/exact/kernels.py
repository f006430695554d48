"""Exact evaluators of the kernels at rational points, independent of the piecewise forms.

Normalisation (as in lib/src/filter.cpp, Filter::spectrum / exact_value, and cl/spectrum.cl):
with Ω = ½ the volume of the BCC Voronoi cell V (h = 1),
  bcc<n>     = Ω (χ̂_V/Ω)^{n+1} in frequency, i.e. χ_V^{*(n+1)} / Ω^n in space,
               so bcc1(x) = vol(V ∩ (V + x)) / Ω = 2 vol(V ∩ (V + x));
  box-linear = Ω Π_k sinc(d_k·ω/2), box-cubic = Ω Π_k sinc²(d_k·ω/2), with the directions
               d = ½(1,1,1), ½(1,−1,−1), ½(−1,1,−1), ½(−1,−1,1): Ω times the centred box
               spline M_Ξ (∫ M_Ξ = 1) of Ξ = {d_k} (resp. each d_k twice).
All of them integrate to Ω = ½, so that their sum over the BCC lattice (2 points per unit
volume) is 1.
"""
from fractions import Fraction
from itertools import combinations
from math import lcm

from polytope import cross, dot, det3
import poly as P

HALF = Fraction(1, 2)
OMEGA = HALF
DIRECTIONS = tuple(tuple(Fraction(c, 2) for c in d)
                   for d in ((1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)))


# --------------------------------------------------------------------------------------------
# bcc1 as an overlap volume, in integer arithmetic.

_TO_NORMALS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
_DIAGONALS = [(1, 1, 1), (1, 1, -1), (1, -1, 1), (-1, 1, 1)]
for _s in _DIAGONALS:
    _TO_NORMALS += [_s, tuple(-v for v in _s)]


def _triples():
    out = []
    N = _TO_NORMALS
    for i, j, k in combinations(range(len(N)), 3):
        d = det3(N[i], N[j], N[k])
        if d == 0:
            continue
        adj = (cross(N[j], N[k]), cross(N[k], N[i]), cross(N[i], N[j]))
        out.append((i, j, k, d, adj))
    return out


_TRIPLES = _triples()


def _polygon_twice_area(pts, drop):
    """|shoelace| (twice the area) of a convex polygon given by unordered integer points,
    projected by dropping coordinate `drop`."""
    a, b = [i for i in range(3) if i != drop]
    q = [(p[a], p[b]) for p in pts]
    n = len(q)
    if n < 3:
        return 0
    cx, cy = sum(p[0] for p in q), sum(p[1] for p in q)
    r = [(p[0] * n - cx, p[1] * n - cy) for p in q]  # relative to the centroid, scaled by n

    def half(p):
        return 0 if (p[1] > 0 or (p[1] == 0 and p[0] > 0)) else 1

    from functools import cmp_to_key

    def cmp(p, s):
        hp, hs = half(p), half(s)
        if hp != hs:
            return hp - hs
        c = p[0] * s[1] - p[1] * s[0]
        return -1 if c > 0 else (1 if c < 0 else 0)

    order = sorted(range(n), key=cmp_to_key(lambda i, j: cmp(r[i], r[j])))
    s = 0
    for t in range(n):
        p, u = q[order[t]], q[order[(t + 1) % n]]
        s += p[0] * u[1] - p[1] * u[0]
    return abs(s)


def overlap_volume(x):
    """vol(V ∩ (V + x)) exactly, for x a triple of Fractions.

    V ∩ (V + x) − x/2 = {|z_i| ≤ ½ − |x_i|/2, |s·z| ≤ ¾ − |s·x|/2} (as in
    truncated_octahedron.cpp). Scaled by 4D (D the common denominator of x) every bound is an
    integer B_m; the vertices (by triples of planes) are integer after a further factor 4 (the
    plane triples have determinants ±1, ±2, ±4). The volume is the sum of the cones from the
    origin (inside, by central symmetry) over the faces: (1/3) Σ_f B_f · area_f / |n_f|, with
    area_f / |n_f| the projected area along a coordinate where |n_k| = 1.
    """
    x = [Fraction(v) for v in x]
    D = lcm(*[v.denominator for v in x])
    X = [int(v * D) for v in x]
    B = []
    for n in _TO_NORMALS:
        if sum(abs(c) for c in n) == 1:
            i = next(i for i in range(3) if n[i])
            B.append(2 * D - 2 * abs(X[i]))
        else:
            B.append(3 * D - 2 * abs(dot(n, X)))
    if min(B) <= 0:
        return Fraction(0)
    N = _TO_NORMALS
    verts = set()
    for i, j, k, d, adj in _TRIPLES:
        num = tuple(B[i] * adj[0][c] + B[j] * adj[1][c] + B[k] * adj[2][c] for c in range(3))
        sd = 1 if d > 0 else -1
        ad = d * sd
        if all(sd * dot(N[m], num) <= B[m] * ad for m in range(len(N))):
            f = 4 // ad
            verts.add(tuple(sd * f * v for v in num))
    total = 0
    for m, n in enumerate(N):
        face = [v for v in verts if dot(n, v) == 4 * B[m]]
        if len(face) < 3:
            continue
        drop = next(i for i in range(3) if n[i])
        total += B[m] * _polygon_twice_area(face, drop)
    # vol(4D·Q) = Σ B_f |shoelace_f| / (3·2·16)
    return Fraction(total, 96 * (4 * D) ** 3)


def bcc1(x):
    return overlap_volume(x) / OMEGA


def box_linear_library(x):
    """The library's closed form (filter.cpp exact_value): max(0, 1 − the gauge of the RD)."""
    a = sorted(abs(Fraction(v)) for v in x)
    return max(Fraction(0), 1 - a[1] - a[2])


def in_to(x):
    """Indicator of the closed truncated octahedron V."""
    return all(abs(v) <= HALF for v in x) and all(abs(dot(s, x)) <= Fraction(3, 4) for s in _DIAGONALS)


# --------------------------------------------------------------------------------------------
# Box splines: the de Boor–Höllig recurrence, with a reduction in dimension for coloops.

class NonGeneric(Exception):
    """A symbolic evaluation met a knot of a lower box spline at its generic point."""


def _rank(vectors, s):
    M = [list(v) for v in vectors]
    r = 0
    for c in range(s):
        piv = next((i for i in range(r, len(M)) if M[i][c]), None)
        if piv is None:
            continue
        M[r], M[piv] = M[piv], M[r]
        for i in range(len(M)):
            if i != r and M[i][c]:
                f = M[i][c] / M[r][c]
                M[i] = [M[i][k] - f * M[r][k] for k in range(s)]
        r += 1
    return r


def _basis(vectors, s):
    """Indices of a maximal independent subset, greedily."""
    chosen = []
    for i, v in enumerate(vectors):
        if _rank([vectors[j] for j in chosen] + [v], s) > len(chosen):
            chosen.append(i)
    return chosen


def _inverse(M):
    """Inverse of a square matrix (list of rows) of Fractions."""
    n = len(M)
    A = [list(map(Fraction, M[i])) + [Fraction(int(i == j)) for j in range(n)] for i in range(n)]
    for c in range(n):
        piv = next(r for r in range(c, n) if A[r][c])
        A[c], A[piv] = A[piv], A[c]
        inv = 1 / A[c][c]
        A[c] = [v * inv for v in A[c]]
        for r in range(n):
            if r != c and A[r][c]:
                f = A[r][c]
                A[r] = [A[r][k] - f * A[c][k] for k in range(2 * n)]
    return [row[n:] for row in A]


def _det(M):
    n = len(M)
    A = [list(map(Fraction, r)) for r in M]
    d = Fraction(1)
    for c in range(n):
        piv = next((r for r in range(c, n) if A[r][c]), None)
        if piv is None:
            return Fraction(0)
        if piv != c:
            A[c], A[piv] = A[piv], A[c]
            d = -d
        d *= A[c][c]
        for r in range(c + 1, n):
            if A[r][c]:
                f = A[r][c] / A[c][c]
                A[r] = [A[r][k] - f * A[c][k] for k in range(n)]
    return d


_INFO = {}


def _info(Xi):
    """Per direction multiset: how the recurrence treats it."""
    got = _INFO.get(Xi)
    if got is not None:
        return got
    n, s = len(Xi), len(Xi[0])
    lo = tuple(sum(min(Fraction(0), v[i]) for v in Xi) for i in range(s))
    hi = tuple(sum(max(Fraction(0), v[i]) for v in Xi) for i in range(s))
    if n == s:
        M = [[Xi[j][i] for j in range(s)] for i in range(s)]  # columns are the directions
        d = _det(M)
        if d == 0:
            raise ValueError("degenerate direction set")
        info = ("base", lo, hi, _inverse(M), 1 / abs(d))
    else:
        coloop = None
        for j in range(n):
            rest = Xi[:j] + Xi[j + 1:]
            if _rank(rest, s) < s:
                coloop = j
                break
        if coloop is None:
            beta = _basis(Xi, s)
            Binv = _inverse([[Xi[j][i] for j in beta] for i in range(s)])
            subs = []
            for j in range(n):
                rest = Xi[:j] + Xi[j + 1:]
                subs.append((tuple(sorted(rest)), Xi[j]))
            info = ("recur", lo, hi, beta, Binv, subs)
        else:
            rest = Xi[:coloop] + Xi[coloop + 1:]
            bidx = _basis(rest, s)
            A = [[rest[j][i] for j in bidx] + [Xi[coloop][i]] for i in range(s)]
            Ainv = _inverse(A)
            reduced = []
            for eta in rest:
                y = [sum(Ainv[r][c] * eta[c] for c in range(s)) for r in range(s)]
                assert y[-1] == 0
                reduced.append(tuple(y[:-1]))
            info = ("coloop", lo, hi, Ainv, 1 / abs(_det(A)), tuple(sorted(reduced)))
    _INFO[Xi] = info
    return info


def box_value(Xi, x, memo=None):
    """M_Ξ(x), the uncentred box spline (support Ξ[0,1]^n, ∫ = 1), at a point x of R^s off
    the knot planes of Ξ and of the lower box splines the recurrence visits; raises NonGeneric
    on one (the recurrence's values there depend on conventions). Xi: sorted tuple of direction
    tuples (Fractions)."""
    if memo is None:
        memo = {}
    s = len(x)
    if s == 0:
        return Fraction(1)
    k = (Xi, x)
    got = memo.get(k)
    if got is not None:
        return got
    info = _info(Xi)
    lo, hi = info[1], info[2]
    if any(x[i] < lo[i] or x[i] > hi[i] for i in range(s)):
        memo[k] = Fraction(0)
        return memo[k]
    kind = info[0]
    if kind == "base":
        Minv, w = info[3], info[4]
        t = [sum(Minv[r][c] * x[c] for c in range(s)) for r in range(s)]
        if any(ti == 0 or ti == 1 for ti in t):
            raise NonGeneric()
        v = w if all(0 < ti < 1 for ti in t) else Fraction(0)
    elif kind == "recur":
        beta, Binv, subs = info[3], info[4], info[5]
        n = len(Xi)
        t = [Fraction(0)] * n
        for r, j in enumerate(beta):
            t[j] = sum(Binv[r][c] * x[c] for c in range(s))
        acc = Fraction(0)
        for j in range(n):
            rest, xi = subs[j]
            xs = tuple(x[i] - xi[i] for i in range(s))
            if t[j]:
                acc += t[j] * box_value(rest, x, memo)
            if t[j] != 1:
                acc += (1 - t[j]) * box_value(rest, xs, memo)
        v = acc / (n - s)
    else:
        Ainv, w, reduced = info[3], info[4], info[5]
        y = [sum(Ainv[r][c] * x[c] for c in range(s)) for r in range(s)]
        if y[-1] == 0 or y[-1] == 1:
            raise NonGeneric()
        v = w * box_value(reduced, tuple(y[:-1]), memo) if 0 < y[-1] < 1 else Fraction(0)
    memo[k] = v
    return v


def box_poly(Xi, lin, off, x0, memo):
    """The polynomial in X = (x, y, z) equal to M_Ξ(lin·X + off) near the generic point X0,
    where x0 = lin·X0 + off is given. lin: s×3 matrix (tuple of row tuples)."""
    s = len(off)
    if s == 0:
        return P.const(1)
    k = (Xi, lin, off)
    got = memo.get(k)
    if got is not None:
        return got
    info = _info(Xi)
    lo, hi = info[1], info[2]
    if any(x0[i] < lo[i] or x0[i] > hi[i] for i in range(s)):
        memo[k] = {}
        return {}
    kind = info[0]

    def affine(rowsM, vec_lin, vec_off):
        """Rows of (rowsM · (lin X + off)) as (lin part, offset, value at X0)."""
        out = []
        for row in rowsM:
            L = tuple(sum(row[c] * vec_lin[c][q] for c in range(s)) for q in range(3))
            o = sum(row[c] * vec_off[c] for c in range(s))
            v = sum(row[c] * x0[c] for c in range(s))
            out.append((L, o, v))
        return out

    if kind == "base":
        Minv, w = info[3], info[4]
        t = [r[2] for r in affine(Minv, lin, off)]
        if any(ti == 0 or ti == 1 for ti in t):
            raise NonGeneric()
        v = P.const(w) if all(0 < ti < 1 for ti in t) else {}
    elif kind == "recur":
        beta, Binv, subs = info[3], info[4], info[5]
        n = len(Xi)
        tl = [None] * n
        for r, (L, o, _) in zip(beta, affine(Binv, lin, off)):
            tl[r] = P.linear(L, o)
        acc = {}
        for j in range(n):
            rest, xi = subs[j]
            offs = tuple(off[i] - xi[i] for i in range(s))
            x0s = tuple(x0[i] - xi[i] for i in range(s))
            shifted = box_poly(rest, lin, offs, x0s, memo)
            if tl[j] is None:
                acc = P.add(acc, shifted)
            else:
                same = box_poly(rest, lin, off, x0, memo)
                acc = P.add(acc, P.add(shifted, P.mul(tl[j], P.sub(same, shifted))))
        v = P.scale(acc, Fraction(1, n - s))
    else:
        Ainv, w, reduced = info[3], info[4], info[5]
        rows = affine(Ainv, lin, off)
        tau = rows[-1][2]
        if tau == 0 or tau == 1:
            raise NonGeneric()
        if 0 < tau < 1:
            lin2 = tuple(r[0] for r in rows[:-1])
            off2 = tuple(r[1] for r in rows[:-1])
            x02 = tuple(r[2] for r in rows[:-1])
            v = P.scale(box_poly(reduced, lin2, off2, x02, memo), w)
        else:
            v = {}
    memo[k] = v
    return v


def centred_box_value(Xi, x, memo=None):
    Xi = tuple(sorted(Xi))
    c = tuple(sum(v[i] for v in Xi) / 2 for i in range(3))
    return box_value(Xi, tuple(Fraction(x[i]) + c[i] for i in range(3)), memo)


def centred_box_poly(Xi, x0, memo=None, shift=None):
    """The polynomial in x of the centred M_Ξ(x − shift) on the cell of its mesh that contains
    x0 (generic). A memo may be shared between calls (its keys hold the shift)."""
    Xi = tuple(sorted(Xi))
    if shift is None:
        shift = (Fraction(0),) * 3
    off = tuple(sum(v[i] for v in Xi) / 2 - shift[i] for i in range(3))
    ident = ((Fraction(1), Fraction(0), Fraction(0)), (Fraction(0), Fraction(1), Fraction(0)),
             (Fraction(0), Fraction(0), Fraction(1)))
    return box_poly(Xi, ident, off, tuple(Fraction(x0[i]) + off[i] for i in range(3)),
                    {} if memo is None else memo)


BOX_LINEAR_XI = tuple(sorted(DIRECTIONS))
BOX_CUBIC_XI = tuple(sorted(DIRECTIONS + DIRECTIONS))


def box_linear(x):
    return OMEGA * centred_box_value(BOX_LINEAR_XI, x)


def box_cubic(x):
    return OMEGA * centred_box_value(BOX_CUBIC_XI, x)


# --------------------------------------------------------------------------------------------
# V as a zonotope tiled by parallelepipeds: χ_V = Σ_t |det_t| M^c_{T_t}(· − c_t) (almost
# everywhere), so χ_V^{*(n+1)} is a weighted sum of centred box splines. An independent route
# to bcc1 (and, slowly, to bcc2 …).

GENERATORS = tuple(tuple(Fraction(c, 4) for c in g) for g in
                   ((1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1)))
HEIGHTS = (Fraction(1), Fraction(3), Fraction(7), Fraction(19), Fraction(53), Fraction(131))


def zonotope_tiles():
    """A fine zonotopal tiling of V (the code's lifting construction of
    truncated_octahedron.cpp, with rational generic heights): [(centre, directions, |det|)]."""
    g, h = GENERATORS, HEIGHTS
    half_sum = tuple(sum(v[i] for v in g) / 2 for i in range(3))
    tiles = []
    for i, j, k in combinations(range(6), 3):
        d = det3(g[i], g[j], g[k])
        if d == 0:
            continue
        cjk, cki, cij = cross(g[j], g[k]), cross(g[k], g[i]), cross(g[i], g[j])
        w = tuple((h[i] * cjk[c] + h[j] * cki[c] + h[k] * cij[c]) / d for c in range(3))
        centre = [Fraction(0)] * 3
        for l in range(6):
            if l in (i, j, k):
                weight = HALF
            else:
                diff = dot(w, g[l]) - h[l]
                if diff == 0:
                    raise ValueError("heights not generic")
                weight = 1 if diff > 0 else 0
            for c in range(3):
                centre[c] += weight * g[l][c]
        centre = tuple(centre[c] - half_sum[c] for c in range(3))
        tiles.append((centre, (g[i], g[j], g[k]), abs(d)))
    return tiles


def bcc_spline_terms(order):
    """χ_V^{*(order+1)} / Ω^order as {(directions, shift): weight}: Σ weight · M^c_dirs(x − shift)."""
    tiles = zonotope_tiles()
    terms = {((), (Fraction(0),) * 3): Fraction(1)}
    for _ in range(order + 1):
        nxt = {}
        for (dirs, c), w in terms.items():
            for centre, edges, vol in tiles:
                key = (tuple(sorted(dirs + edges)), tuple(c[i] + centre[i] for i in range(3)))
                nxt[key] = nxt.get(key, 0) + w * vol
        terms = nxt
    scale = 1 / OMEGA ** order
    return {k: v * scale for k, v in terms.items()}


_TERMS = {}


def bcc_spline_terms_cached(order):
    if order not in _TERMS:
        _TERMS[order] = bcc_spline_terms(order)
    return _TERMS[order]


def bcc_spline_via_tiles(order, x, terms=None):
    if terms is None:
        terms = bcc_spline_terms(order)
    total = Fraction(0)
    memo = {}
    for (dirs, c), w in terms.items():
        total += w * centred_box_value(dirs, tuple(Fraction(x[i]) - c[i] for i in range(3)), memo)
    return total
