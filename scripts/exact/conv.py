"""bcc3 = (bcc2 * χ_V) / Ω, exactly, from bcc2's committed pieces.

bcc3(x) = 2 ∫_{x+V} bcc2(y) dy (V is centrally symmetric, Ω = ½). On a cell K of bcc3's mesh the
result is one polynomial of degree 9. It is found at one generic rational point x0 inside K:

 * bcc2's wedge cells are unfolded by the 48 signed permutations into cells C of all of space,
   each with its sextic p_C (the wedge piece composed with the inverse symmetry);
 * a cell C inside x0 + V contributes the constant ∫_C p_C;
 * for every other C meeting x0 + V, Q0 = (x0 + V) ∩ C is clipped exactly. Every vertex of Q0
   that lies on a moving plane n·(y − x) = c of x + V must lie on exactly three of the planes
   (C's facets and the moving ones), else x0 is re-picked; so each vertex is an affine function
   of x near x0 (a 3×3 solve with a right-hand side affine in x), and the fan triangulation of Q0
   stays a triangulation of (x + V) ∩ C for x near x0. Over each tetrahedron p_C is integrated
   symbolically: |det|(x)/6 (a cubic in x, its sign taken at x0) times the Grundmann–Möller rule
   of degree 7 (35 rational nodes, exact for the sextic in the barycentric coordinates), at nodes
   affine in x.
The sum of the contributions, times 2, is the polynomial of bcc3 near x0, hence on all of K.

The independent numeric evaluation (`value`) clips (x + V) ∩ C at one point and integrates p_C
over the tetrahedra by the exact monomial formula (no quadrature rule, nothing symbolic in x).
The symbolic polynomials use python-flint (fmpq_mpoly); the geometry uses Fractions.
"""
from fractions import Fraction
from math import factorial
import os
import random

import flint

import poly as P
from polytope import Polytope, det3, dot, solve3

F = Fraction
CTX = flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "lex")
GX = CTX.gens()
HALF = F(1, 2)

# V = {|x_i| ≤ ½, |x| + |y| + |z| ≤ ¾}: 14 half-spaces n·y ≤ c.
V_HALFSPACES = [(tuple(s if j == i else 0 for j in range(3)), HALF) for i in range(3) for s in (1, -1)] + [
    ((a, b, c), F(3, 4)) for a in (1, -1) for b in (1, -1) for c in (1, -1)]
V_VERTICES = Polytope(V_HALFSPACES).vertices


def to_flint(p):
    return CTX.from_dict({e: flint.fmpq(c.numerator, c.denominator) for e, c in p.items()}) if p else CTX.from_dict({})


def from_flint(q):
    return {tuple(int(v) for v in e): F(int(c.p), int(c.q)) for e, c in q.to_dict().items() if c != 0}


# --------------------------------------------------------------------------------------------
# Grundmann–Möller, degree 2s + 1 = 7 on the tetrahedron: barycentric nodes and weights
# normalised to sum 1 (the mean over the simplex).

def _compositions(total, parts):
    if parts == 1:
        yield (total,)
        return
    for a in range(total, -1, -1):
        for rest in _compositions(total - a, parts - 1):
            yield (a,) + rest


def grundmann_moller(s=3, n=3):
    d = 2 * s + 1
    rule = []
    for i in range(s + 1):
        w = F((-1) ** i * (d + n - 2 * i) ** d, 2 ** (2 * s) * factorial(i) * factorial(d + n - i))
        for beta in _compositions(s - i, n + 1):
            rule.append((tuple(F(2 * b + 1, d + n - 2 * i) for b in beta), w))
    tot = sum(w for _, w in rule)
    return [(lam, w / tot) for lam, w in rule]


GM7 = grundmann_moller()


def _check_rule():
    # exact for every monomial of degree ≤ 7 in the barycentric coordinates:
    # mean of λ^a over the simplex = 3! a! / (|a| + 3)!
    for deg in range(8):
        for a in _compositions(deg, 4):
            got = sum(w * lam[0] ** a[0] * lam[1] ** a[1] * lam[2] ** a[2] * lam[3] ** a[3] for lam, w in GM7)
            want = F(6 * factorial(a[0]) * factorial(a[1]) * factorial(a[2]) * factorial(a[3]), factorial(deg + 3))
            assert got == want, "Grundmann–Möller rule not exact for %s" % (a,)


_check_rule()
assert len(GM7) == 35
GM7F = [(tuple(flint.fmpq(v.numerator, v.denominator) for v in lam), flint.fmpq(w.numerator, w.denominator))
        for lam, w in GM7]


# --------------------------------------------------------------------------------------------
# bcc2 unfolded.

class SpaceCell:
    __slots__ = ("halfspaces", "vertices", "poly", "fpoly", "lo", "hi", "_integral")

    def __init__(self, halfspaces, vertices, poly):
        self.halfspaces = halfspaces
        self.vertices = vertices
        self.poly = poly
        self.fpoly = to_flint(poly)
        self.lo = tuple(min(v[i] for v in vertices) for i in range(3))
        self.hi = tuple(max(v[i] for v in vertices) for i in range(3))
        self._integral = None

    def integral(self):
        if self._integral is None:
            s = F(0)
            for t in Polytope(self.halfspaces).tetrahedra():
                s += integrate_tet_numeric(self.fpoly, t)
            self._integral = s
        return self._integral


def unfold(pc):
    """bcc2's wedge cells carried by the 48 signed permutations g: the cell g(C) with the
    polynomial p ∘ g⁻¹ (interiors disjoint; cells split by a mirror plane stay split)."""
    import pieces as Q
    out = []
    for cell, lab in zip(pc.cells, pc.labels):
        q = pc.polys[lab]
        for perm, signs in Q.symmetries():
            g = (perm, signs)
            # y = g(y'): y_i = s_i y'_{perm i}, so y'_{perm i} = s_i y_i.
            hs = [(tuple(signs[i] * a[perm[i]] for i in range(3)), b) for a, b in cell.halfspaces]
            vs = [Q.apply(g, v) for v in cell.vertices]
            inv = [0] * 3
            for i in range(3):
                inv[perm[i]] = i
            p = P.signed_permute(q, inv, [signs[inv[j]] for j in range(3)])
            out.append(SpaceCell(hs, vs, p))
    # a spot check of the composition: the image of the centroid has the same value
    rng = random.Random(3)
    for k in rng.sample(range(len(out)), 20):
        c = out[k]
        m = tuple(sum(v[i] for v in c.vertices) / len(c.vertices) for i in range(3))
        assert all(dot(a, m) < b for a, b in c.halfspaces)
        assert P.evaluate(c.poly, m) == pc.value(m)
    return out


# --------------------------------------------------------------------------------------------
# Exact integration.

def integrate_tet_numeric(fp, tet):
    """∫ of the flint polynomial fp over a tetrahedron with rational vertices, by composing with
    the affine map of the standard simplex and the monomial formula a!b!c!/(a+b+c+3)!."""
    v0 = tet[0]
    M = [[tet[j + 1][i] - v0[i] for j in range(3)] for i in range(3)]
    det = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
           + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    if det == 0:
        return F(0)
    lin = [to_flint(P.linear(M[i], v0[i])) for i in range(3)]
    q = fp.compose(*lin)
    s = F(0)
    for e, c in q.to_dict().items():
        a, b, cc = (int(v) for v in e)
        s += F(int(c.p), int(c.q)) * F(factorial(a) * factorial(b) * factorial(cc), factorial(a + b + cc + 3))
    return s * abs(det)


class Degenerate(Exception):
    pass


def _moving(x):
    return [(n, c + dot(n, x)) for n, c in V_HALFSPACES]


def _clip(cell, x, strict):
    """(fixed planes, moving planes, Polytope) of (x + V) ∩ cell, after dropping the planes that
    cannot be tight anywhere on it; None when the intersection is not full-dimensional. With
    strict, a contact that could become an overlap for x near this point (touching faces, a
    lower-dimensional intersection) raises Degenerate."""
    mov = _moving(x)
    vx = [tuple(v[i] + x[i] for i in range(3)) for v in V_VERTICES]
    fixed = [(a, b) for a, b in cell.halfspaces if any(dot(a, v) >= b for v in vx)]
    moving = [(n, c) for n, c in mov if any(dot(n, v) >= c for v in cell.vertices)]
    for hs, pts in ((moving, cell.vertices), (fixed, vx)):
        for a, b in hs:
            s = [dot(a, v) - b for v in pts]
            if all(t >= 0 for t in s):
                if strict and any(t == 0 for t in s):
                    raise Degenerate()
                return None
    poly = Polytope(fixed + moving)
    if not poly.full_dimensional():
        if strict and poly.vertices:
            raise Degenerate()
        return None
    return fixed, moving, poly


def _candidates(cells, x):
    lo = tuple(x[i] - HALF for i in range(3))
    hi = tuple(x[i] + HALF for i in range(3))
    for c in cells:
        if all(c.lo[i] <= hi[i] and c.hi[i] >= lo[i] for i in range(3)):
            yield c


def _inside(cell, x):
    """All of cell's vertices in x + V (then the contribution is the whole integral)."""
    return all(dot(n, v) <= c + dot(n, x) for v in cell.vertices for n, c in V_HALFSPACES)


def value(cells, x):
    """2 ∫_{x+V} bcc2 exactly at one rational point (numbers only)."""
    x = tuple(F(v) for v in x)
    s = F(0)
    for c in _candidates(cells, x):
        if _inside(c, x):
            s += c.integral()
            continue
        r = _clip(c, x, False)
        if r is None:
            continue
        for t in r[2].tetrahedra():
            s += integrate_tet_numeric(c.fpoly, t)
    return 2 * s


def _affine_vertex(v, fixed, moving, x0):
    """The vertex v of Q0 as an affine function of x: (L, t) with v(x) = L x + t, or raises
    Degenerate. Moving planes n·y = c + n·x contribute n·x to the right-hand side."""
    tf = [(a, b) for a, b in fixed if dot(a, v) == b]
    tm = [(n, c) for n, c in moving if dot(n, v) == c]
    if not tm:
        return None  # a fixed vertex (C's own)
    if len(tf) + len(tm) != 3:
        raise Degenerate()
    rows = [a for a, _ in tf] + [n for n, _ in tm]
    # y = R⁻¹ (b + N x): solve for the constant part and for each x_j's column
    cst = solve3(rows, [b for _, b in tf] + [c - dot(n, x0) for n, c in tm])
    if cst is None:
        raise Degenerate()
    cols = []
    for j in range(3):
        rhs = [F(0)] * len(tf) + [F(n[j]) for n, _ in tm]
        cols.append(solve3(rows, rhs))
    L = [[cols[j][i] for j in range(3)] for i in range(3)]
    return L, cst


def _lin(L, t):
    return [GX[0] * flint.fmpq(L[i][0].numerator, L[i][0].denominator)
            + GX[1] * flint.fmpq(L[i][1].numerator, L[i][1].denominator)
            + GX[2] * flint.fmpq(L[i][2].numerator, L[i][2].denominator)
            + flint.fmpq(t[i].numerator, t[i].denominator) for i in range(3)]


def _fq(v):
    return flint.fmpq(v.numerator, v.denominator)


def contribution(cell, x0):
    """∫_{(x+V)∩C} p_C as a flint polynomial in x, valid near x0 (raises Degenerate)."""
    r = _clip(cell, x0, True)
    if r is None:
        return None
    fixed, moving, poly = r
    aff = {}
    for v in poly.vertices:
        a = _affine_vertex(v, fixed, moving, x0)
        if a is None:
            aff[v] = ([[F(0)] * 3 for _ in range(3)], v)
        else:
            aff[v] = a
    total = CTX.from_dict({})
    for tet in poly.tetrahedra():
        d0 = det3(*[tuple(tet[j][i] - tet[0][i] for i in range(3)) for j in (1, 2, 3)])
        if d0 == 0:
            raise Degenerate()
        A = [aff[v] for v in tet]
        if all(not any(any(row) for row in L) for L, _ in A):
            total += _fq(integrate_tet_numeric(cell.fpoly, tet))
            continue
        # vertex coordinates as flint linear polynomials
        V4 = [_lin(L, t) for L, t in A]
        e = [[V4[j][i] - V4[0][i] for i in range(3)] for j in (1, 2, 3)]
        det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0])
               + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
        if d0 < 0:
            det = -det
        acc = CTX.from_dict({})
        for lam, w in GM7F:
            node = [V4[0][i] * lam[0] + V4[1][i] * lam[1] + V4[2][i] * lam[2] + V4[3][i] * lam[3] for i in range(3)]
            acc += cell.fpoly.compose(*node) * w
        total += acc * det * flint.fmpq(1, 6)
    return total


def generic_point(cell, rng):
    vs = cell.vertices
    w = [rng.randint(1, 10 ** 6) for _ in vs]
    s = sum(w)
    return tuple(sum(F(wi) * v[i] for wi, v in zip(w, vs)) / s for i in range(3))


def cell_polynomial(cells, kcell, seed=0, tries=20):
    """bcc3's polynomial on the cell kcell (a Polytope of its mesh), as a poly dict."""
    rng = random.Random(seed)
    for _ in range(tries):
        x0 = generic_point(kcell, rng)
        try:
            acc = CTX.from_dict({})
            cst = F(0)
            for c in _candidates(cells, x0):
                if _inside(c, x0):
                    # also strictly: a vertex on the boundary would be a degeneracy
                    if not all(dot(n, v) < cc + dot(n, x0) for v in c.vertices for n, cc in V_HALFSPACES):
                        raise Degenerate()
                    cst += c.integral()
                    continue
                q = contribution(c, x0)
                if q is not None:
                    acc += q
            return from_flint((acc + _fq(cst)) * 2), x0
        except Degenerate:
            continue
    raise AssertionError("no generic point found in %s" % (kcell.vertices,))


# --------------------------------------------------------------------------------------------
# All cells, in worker processes, with a checkpoint file (one JSON line per finished cell).

def _cell_key(cell):
    return [[P.frac_str(v) for v in vert] for vert in cell.vertices]


def _work(args):
    i, halfspaces, verify = args
    import pieces as Q
    cell = Polytope(halfspaces)
    cells = Q.bcc2_space_cells()
    q, x0 = cell_polynomial(cells, cell, seed=i)
    rng = random.Random(1000 + i)
    checked = []
    for _ in range(verify):
        x = Q.random_interior(cell, rng)
        v = value(cells, x)
        if P.evaluate(q, x) != v:
            raise AssertionError("bcc3: cell %d: the polynomial %s != 2 ∫ bcc2 = %s at %s (a missing knot plane?)"
                                 % (i, P.evaluate(q, x), v, x))
        checked.append(x)
    return i, q, x0, checked


def fit_cells(cells, verify=1, jobs=1, checkpoint=None, log=None, only=None):
    """The polynomial of every cell (or of the cells numbered in only), each verified at verify
    random points against the numeric convolution; finished cells are read from and appended
    to checkpoint."""
    import json
    done = {}
    if checkpoint and os.path.exists(checkpoint):
        with open(checkpoint, encoding="utf-8") as f:
            for line in f:
                if not line.strip():
                    continue
                r = json.loads(line)
                i = r["cell"]
                if i < len(cells) and r["vertices"] == _cell_key(cells[i]):
                    done[i] = P.from_json(r["coefficients"])
    todo = [i for i in (range(len(cells)) if only is None else only) if i not in done]
    # the slow cells (near the origin) first, so that the workers finish together
    todo.sort(key=lambda i: sum(cells[i].centroid()))
    tasks = [(i, cells[i].halfspaces, verify) for i in todo]
    out = open(checkpoint, "a", encoding="utf-8") if checkpoint else None
    try:
        if jobs > 1 and len(tasks) > 1:
            import multiprocessing
            pool = multiprocessing.get_context("fork").Pool(jobs)
            it = pool.imap_unordered(_work, tasks)
        else:
            pool = None
            it = map(_work, tasks)
        for i, q, x0, checked in it:
            done[i] = q
            if out:
                out.write(json.dumps({"cell": i, "vertices": _cell_key(cells[i]),
                                      "x0": [P.frac_str(v) for v in x0],
                                      "verified_at": [[P.frac_str(v) for v in x] for x in checked],
                                      "coefficients": P.to_json(q, 9)}) + "\n")
                out.flush()
            if log:
                log("cell %d done (%d of %d)" % (i, len(done), len(cells) if only is None else len(only)))
        if pool:
            pool.close()
            pool.join()
    finally:
        if out:
            out.close()
    return done
