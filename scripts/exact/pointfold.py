"""The point-fold form of a kernel: f̃ evaluated by the region the point lies in.

Reconstruction f̃(u) = Σ_p f(p) φ(u − p) over the BCC lattice L = Z³ ∪ (Z³ + ½) (units of h). The
per-neighbour form evaluates φ once per lattice point. The point-fold form instead moves the
evaluation point:

1. **Nearest site.** u = s + d with s the lattice site nearest to u, so d lies in the Voronoi cell
   V = {|d_i| ≤ ½, |d_x| + |d_y| + |d_z| ≤ ¾} of the origin.
2. **Fold.** L and φ are invariant under the 48 signed permutations g, so with g taking d into the
   fundamental region R = V ∩ {x ≥ y ≥ z ≥ 0} (absolute values, sorted decreasingly) and r = g q:
   f̃(u) = Σ_{r ∈ L} f(s + g⁻¹ r) φ(g d − r).
3. **Stencil.** Only the offsets r whose translated support r + supp φ meets R's interior can
   contribute: a fixed list, the same for every point.
4. **Cases.** R is split by the knot planes of every φ(· − r), r in the stencil (the facets of
   every cell of φ's pieces in all of space, translated by r). On each cell of that arrangement
   every φ(· − r) is one polynomial, so f̃ is one polynomial in the local coordinates d' = g d
   whose coefficients are fixed rational combinations of the stencil samples f_r = f(s + g⁻¹ r).
   Cells with the same combinations are one case; a decision tree of plane tests picks it.

Everything is exact (Fractions): the per-case matrices M[case][monomial][r] come from the
committed pieces (pieces.load), nothing is fitted.
"""
from fractions import Fraction as F
from itertools import product

import pieces as Q
import poly as P
from polytope import Polytope, dot

HALF = F(1, 2)
# R: x ≥ y ≥ z ≥ 0, x ≤ ½, x + y + z ≤ ¾ (the wedge of the origin's truncated octahedron).
REGION = [((0, 0, -1), F(0)), ((0, -1, 1), F(0)), ((-1, 1, 0), F(0)), ((1, 0, 0), HALF), ((1, 1, 1), F(3, 4))]


def _canon(a, b):
    """A plane a·x = b with a fixed orientation: first non-zero normal component positive."""
    for v in a:
        if v:
            return (tuple(a), b) if v > 0 else (tuple(-t for t in a), -b)
    raise ValueError("zero normal")


def full_space_support(pc):
    """The half-spaces of φ's support in all of space: the wedge's support half-spaces' images."""
    hs = set()
    for a, b in pc.spec.support:
        for g in Q.symmetries():
            hs.add((tuple(F(v) for v in Q.apply(g, a)), F(b)))  # g is orthogonal: the normal maps by g
    return sorted(hs)


def full_space_planes(pc):
    """Every plane holding a facet of a cell of φ in all of space (the 48 images of the wedge
    cells' facets), oriented canonically."""
    planes = set()
    for cell in pc.cells:
        for a, b in cell.halfspaces:
            for g in Q.symmetries():
                planes.add(_canon(tuple(F(v) for v in Q.apply(g, a)), F(b)))
    return sorted(planes)


def support_reach(pc):
    """The largest coordinate of a point of supp φ."""
    return max(max(abs(v) for v in vert) for vert in Polytope(full_space_support(pc)).vertices)


def lattice_near(reach):
    """Lattice points r of L with every |r_i| ≤ reach (reach a multiple of ½)."""
    n = int(2 * reach)
    pts = []
    for q in product(range(-n, n + 1), repeat=3):
        if len({v % 2 for v in q}) == 1:  # all even (Z³) or all odd (Z³ + ½)
            pts.append(tuple(F(v, 2) for v in q))
    return pts


def stencil(pc):
    """The offsets r (sorted by distance, then lexicographically) whose r + supp φ meets R's
    interior."""
    support = full_space_support(pc)
    region = Polytope(REGION)
    body = Polytope(support)  # supp φ in all of space
    out = []
    for r in lattice_near(support_reach(pc) + HALF):
        moved = [tuple(v[i] + r[i] for i in range(3)) for v in body.vertices]
        # Separated by a facet of either polytope: no common interior (the quick test); else exactly.
        if any(all(dot(a, v) >= b + dot(a, r) for v in region.vertices) for a, b in support):
            continue
        if any(all(dot(a, v) >= b for v in moved) for a, b in region.halfspaces):
            continue
        hs = REGION + [(a, b + dot(a, r)) for a, b in support]
        if Polytope(hs).full_dimensional():
            out.append(r)
    out.sort(key=lambda r: (sum(v * v for v in r), r))
    return out


def _fold(y):
    """(sorted |y|, order, signs): folded[k] = signs[k] · y[order[k]]."""
    order = sorted(range(3), key=lambda i: (-abs(y[i]), i))
    signs = [1 if y[i] >= 0 else -1 for i in order]
    return tuple(abs(y[i]) for i in order), order, signs


def _weight_poly(pc, y, r):
    """φ(d' − r) as a polynomial in d', on the cell of φ holding the generic point y = d' − r
    (None outside the support)."""
    x, order, signs = _fold(y)
    i = pc.locate(x)
    if i is None:
        return None
    q = pc.polys[pc.labels[i]]
    # folded_k = signs[k] · (d'_{order[k]} − r_{order[k]}): affine in d'.
    lin = []
    for k in range(3):
        a = [0, 0, 0]
        a[order[k]] = signs[k]
        lin.append(P.linear(a, -signs[k] * r[order[k]]))
    return P.compose(q, lin)


class PointFold:
    """The point-fold form of one filter: stencil, cases (M[case] = {monomial: (coefficient per
    stencil point)}), the arrangement's cells and their case labels, the decision tree."""

    def __init__(self, pc):
        self.pc = pc
        self.degree = pc.spec.degree
        self.stencil = stencil(pc)
        region = Polytope(REGION)
        planes = set()
        for a, b in full_space_planes(pc):
            for r in self.stencil:
                planes.add(_canon(a, b + dot(a, r)))
        planes = sorted(pl for pl in planes if region.side(*pl) == 0)
        # Splitting only where a plane cuts a cell, both parts are full-dimensional.
        self.cells, self.planes = Q.split_by_planes(region, planes)
        self.cases, self.labels, index = [], [], {}
        for cell in self.cells:
            m = self._matrix_at(cell.centroid())
            k = tuple(sorted((e, v) for e, v in m.items()))
            if k not in index:
                index[k] = len(self.cases)
                self.cases.append(m)
            self.labels.append(index[k])
        self.tree = Q.decision_tree(self)

    def _matrix_at(self, c):
        """{monomial: tuple of coefficients per stencil point} of f̃ on the cell holding c."""
        n = len(self.stencil)
        m = {}
        for j, r in enumerate(self.stencil):
            w = _weight_poly(self.pc, tuple(c[i] - r[i] for i in range(3)), r)
            if not w:
                continue
            for e, v in w.items():
                row = m.setdefault(e, [F(0)] * n)
                row[j] += v
        return {e: tuple(row) for e, row in m.items() if any(row)}

    def locate(self, d):
        """The case of a point d of R (closed: the first cell holding it)."""
        for cell, lab in zip(self.cells, self.labels):
            if cell.contains(d):
                return lab
        raise ValueError("point outside R: %s" % (d,))

    def case_at(self, d):
        """The case the decision tree picks for d (n·d < c goes below)."""
        t = self.tree
        while "piece" not in t:
            n, c = t["plane"]
            t = t["below"] if dot(n, d) < c else t["above"]
        return t["piece"]

    def used_stencil(self, case):
        """Stencil indices a case reads."""
        return sorted({j for row in self.cases[case].values() for j, v in enumerate(row) if v})

    def nonzeros(self, case):
        return sum(1 for row in self.cases[case].values() for v in row if v)

    def evaluate(self, case, d, samples):
        """f̃ on the case at local d' with stencil samples (exact)."""
        s = F(0)
        for e, row in self.cases[case].items():
            c = sum(v * f for v, f in zip(row, samples) if v)
            s += c * d[0] ** e[0] * d[1] ** e[1] * d[2] ** e[2]
        return s

    def counts(self):
        nnz = [self.nonzeros(c) for c in range(len(self.cases))]
        used = [len(self.used_stencil(c)) for c in range(len(self.cases))]
        return {"stencil": len(self.stencil), "cells": len(self.cells), "cases": len(self.cases),
                "planes": len(self.planes), "tree_depth": Q.tree_depth(self.tree),
                "tree_leaves": Q.tree_leaves(self.tree), "nonzeros_min": min(nnz), "nonzeros_max": max(nnz),
                "samples_per_case_min": min(used), "samples_per_case_max": max(used)}


def nearest_site(u):
    """(s, d): the lattice site nearest to u and d = u − s (ties: the integer site, then the lower
    half-integer one, as the device rounds)."""
    a = tuple(F(round(v)) if v - v.__floor__() != HALF else F(v.__floor__()) for v in u)
    d = tuple(u[i] - a[i] for i in range(3))
    if sum(abs(v) for v in d) <= F(3, 4):
        return a, d
    sg = tuple(1 if v >= 0 else -1 for v in d)
    s = tuple(a[i] + sg[i] * HALF for i in range(3))
    return s, tuple(u[i] - s[i] for i in range(3))


def reconstruct(pf, f, u):
    """(f̃(u), ∇f̃(u)) by the point-fold form, with f a function of lattice points (exact; the
    gradient is that of the case the folded point falls in, unfolded)."""
    s, d = nearest_site(u)
    dp, order, signs = _fold(d)
    case = pf.case_at(dp)
    samples = []
    for r in pf.stencil:
        q = [F(0)] * 3
        for k in range(3):
            q[order[k]] = signs[k] * r[k]  # (g⁻¹ r)_{order[k]} = signs[k] r_k
        samples.append(f(tuple(s[i] + q[i] for i in range(3))))
    poly = {}
    for e, row in pf.cases[case].items():
        c = sum(v * x for v, x in zip(row, samples) if v)
        if c:
            poly[e] = c
    folded = [P.evaluate(P.deriv(poly, k), dp) for k in range(3)]
    gradient = [F(0)] * 3
    for k in range(3):
        gradient[order[k]] = signs[k] * folded[k]
    return P.evaluate(poly, dp), tuple(gradient)


def reconstruct_by_neighbours(pc, f, u):
    """(f̃(u), ∇f̃(u)) = Σ_p f(p) (φ, ∇φ)(u − p), neighbour by neighbour (exact)."""
    reach = support_reach(pc)
    base = tuple(v.__floor__() for v in u)
    value, gradient = F(0), [F(0)] * 3
    n = int(2 * reach) + 2
    for q in product(range(-n, n + 1), repeat=3):
        if len({v % 2 for v in q}) != 1:
            continue
        p = tuple(base[i] + F(q[i], 2) for i in range(3))
        y = tuple(u[i] - p[i] for i in range(3))
        w = pc.value(y)
        if w:
            value += f(p) * w
            g = pc.gradient(y)
            for i in range(3):
                gradient[i] += f(p) * g[i]
    return value, tuple(gradient)


def case_identities(pf, case):
    """Failures of the exact identities of one case: the partition of unity (f ≡ 1 gives 1) and
    the reproduction of linear functions (f = r_k gives the folded coordinate k)."""
    bad = []
    m = pf.cases[case]
    for e in set(m) | {(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)}:
        row = m.get(e, (F(0),) * len(pf.stencil))
        if sum(row) != (1 if e == (0, 0, 0) else 0):
            bad.append("case %d: Σ_r M[%s] = %s (partition of unity)" % (case, e, sum(row)))
        for k in range(3):
            want = 1 if e == tuple(int(i == k) for i in range(3)) else 0
            got = sum(v * r[k] for v, r in zip(row, pf.stencil))
            if got != want:
                bad.append("case %d: Σ_r M[%s] r_%d = %s (linear reproduction)" % (case, e, k, got))
    return bad


def point_near_case_boundary(pf, rng, eps=F(1, 4096)):
    """A rational point of R within eps of a random case plane (either side), or None."""
    region = Polytope(REGION)
    if not pf.planes:
        return None
    for _ in range(50):
        n, c = pf.planes[rng.randrange(len(pf.planes))]
        w = [rng.randint(1, 12) for _ in region.vertices]
        p = tuple(sum(F(wi) * v[i] for wi, v in zip(w, region.vertices)) / sum(w) for i in range(3))
        t = (dot(n, p) - c) / dot(n, n)
        side = eps * rng.choice((-1, 1)) * F(rng.randint(1, 100), 100)
        q = tuple(p[i] - (t - side) * n[i] for i in range(3))
        if region.contains(q, strict=True):
            return q
    return None
