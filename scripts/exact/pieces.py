"""Piecewise-polynomial forms of the kernels on the fundamental wedge x ≥ y ≥ z ≥ 0.

The wedge ∩ support is cut by every knot plane of the kernel (an arrangement of planes, so
every cell lies on one side of every plane); on each cell the kernel is one polynomial:
 - bcc1: found by exact interpolation of the exact overlap volume at the principal lattice
   of a tetrahedron inside the cell, then verified at further random rational points;
 - box splines: computed symbolically by the box-spline recurrence at the cell's centroid
   (every branch of the recurrence is constant on the cell), then verified against the
   numeric recurrence at random rational points;
 - bcc3: bcc2's committed pieces convolved with χ_V symbolically at a generic point of the
   cell (conv.py, python-flint), then verified against the numeric convolution.
"""
from fractions import Fraction
from itertools import permutations, product
import random

import kernels as K
import poly as P
from polytope import Polytope, det3, dot

F = Fraction


def _wedge(support):
    return [((0, 0, -1), 0), ((0, -1, 1), 0), ((-1, 1, 0), 0)] + support


class Spec:
    def __init__(self, name, degree, support, planes, signature, fit, value, ident):
        self.name = name
        self.ident = ident            # C identifier part
        self.degree = degree
        self.support = support        # half-spaces bounding the support inside the wedge
        self.planes = planes          # candidate knot planes (normal, offset)
        self.signature = signature    # full-space cell signature of a generic point
        self.fit = fit                # cell -> polynomial
        self.value = value            # the independent exact evaluator
        self.verify = 4               # random points per cell checked against it
        self.header = True            # whether an OpenCL C header is generated
        self.fit_all = None           # cells, verify points, log -> verified polynomials (optional)


def _box_planes(B):
    planes = []
    for n in ((1, 1, 0), (1, -1, 0), (1, 0, 1), (1, 0, -1), (0, 1, 1), (0, 1, -1)):
        for k in range(-2 * B, 2 * B + 1):
            planes.append((n, F(k)))
    return planes


def _box_signature(p):
    x, y, z = p
    return tuple(int((a + 8).__floor__()) for a in (x + y, x - y, x + z, x - z, y + z, y - z))


def _bcc1_planes():
    planes = []
    for i in range(3):
        n = tuple(int(i == j) for j in range(3))
        for k in range(1, 4):
            planes.append((n, F(k, 4)))
    for n in ((1, 1, 1), (1, 1, -1), (1, -1, 1), (-1, 1, 1)):
        for m in range(-6, 7):
            planes.append((n, F(m, 2)))
    return planes


def _bcc1_signature(p):
    x, y, z = p
    return tuple(int(v.__floor__()) for v in (4 * x, 4 * y, 4 * z, 2 * (x + y + z), 2 * (x + y - z),
                                              2 * (x - y + z), 2 * (-x + y + z)))


def _bcc2_planes():
    # Knot planes of χ^{*3}: spanned by two edge directions of V (normals e_i and the diagonals)
    # through sums of three vertices of V: x_i ∈ ¼Z and s·x ∈ ¼ + ½Z.
    planes = []
    for i in range(3):
        n = tuple(int(i == j) for j in range(3))
        for k in range(1, 6):
            planes.append((n, F(k, 4)))
    for n in ((1, 1, 1), (1, 1, -1), (1, -1, 1), (-1, 1, 1)):
        for m in range(-12, 13, 2):
            planes.append((n, F(m + 1, 4)))
    return planes


def _bcc2_signature(p):
    x, y, z = p
    return tuple(int(v.__floor__()) for v in (4 * x, 4 * y, 4 * z) + tuple(
        (4 * t + 1) / 2 for t in (x + y + z, x + y - z, x - y + z, -x + y + z)))


def _bcc3_planes():
    # Knot planes of χ^{*4}: spanned by two edge directions of V through sums of four vertices
    # of V: x_i ∈ ¼Z and s·x ∈ ½Z.
    planes = []
    for i in range(3):
        n = tuple(int(i == j) for j in range(3))
        for k in range(1, 8):
            planes.append((n, F(k, 4)))
    for n in ((1, 1, 1), (1, 1, -1), (1, -1, 1), (-1, 1, 1)):
        for m in range(-12, 13):
            planes.append((n, F(m, 2)))
    return planes


def _bcc3_signature(p):
    x, y, z = p
    return tuple(int(v.__floor__()) for v in (4 * x, 4 * y, 4 * z, 2 * (x + y + z), 2 * (x + y - z),
                                              2 * (x - y + z), 2 * (-x + y + z)))


_BCC3_CELLS = []


def bcc2_space_cells():
    """bcc2's committed pieces unfolded into the cells of all of space (for bcc3 = bcc2 * χ_V / Ω)."""
    if not _BCC3_CELLS:
        import os
        import conv
        here = os.path.dirname(os.path.abspath(__file__))
        _BCC3_CELLS.append(conv.unfold(load("bcc2", os.path.join(here, "pieces_bcc2.json"))))
    return _BCC3_CELLS[0]


def _fit_bcc3(cell):
    import conv
    return conv.cell_polynomial(bcc2_space_cells(), cell)[0]


def _value_bcc3(x):
    import conv
    return conv.value(bcc2_space_cells(), x)


_BCC2_TERMS = []


def _fit_bcc2(cell):
    """Σ over the 610 box-spline terms of χ^{*3}/Ω² (zonotope tiles), each symbolic at one
    generic point of the cell (the centroid, else random interior points)."""
    if not _BCC2_TERMS:
        _BCC2_TERMS.append(K.bcc_spline_terms(2))
    terms = _BCC2_TERMS[0]
    rng = random.Random(5)
    x0 = cell.centroid()
    for _ in range(20):
        try:
            memo, acc = {}, {}
            for (dirs, c), w in terms.items():
                acc = P.add(acc, P.scale(K.centred_box_poly(dirs, x0, memo, shift=c), w))
            return acc
        except K.NonGeneric:
            x0 = random_interior(cell, rng)
    raise AssertionError("no generic point found")


def interior_tetrahedron(cell):
    """Four points spanning a tetrahedron strictly inside the cell: the midpoints between the
    centroid and four affinely independent vertices."""
    vs = cell.vertices
    chosen = [vs[0]]
    for v in vs[1:]:
        trial = chosen + [v]
        d = [tuple(w[i] - trial[0][i] for i in range(3)) for w in trial[1:]]
        if len(trial) == 2:
            ok = any(d[0])
        elif len(trial) == 3:
            c = (d[0][1] * d[1][2] - d[0][2] * d[1][1], d[0][2] * d[1][0] - d[0][0] * d[1][2],
                 d[0][0] * d[1][1] - d[0][1] * d[1][0])
            ok = any(c)
        else:
            ok = det3(*d) != 0
        if ok:
            chosen = trial
            if len(chosen) == 4:
                break
    c = cell.centroid()
    return [tuple((c[i] + v[i]) / 2 for i in range(3)) for v in chosen]


def interpolate(cell, f, d):
    """The polynomial of degree ≤ d through f at the principal lattice of order d of an inner
    tetrahedron (unisolvent for degree d, so the system is never singular)."""
    w = interior_tetrahedron(cell)
    pts = []
    for a in range(d + 1):
        for b in range(d + 1 - a):
            for c in range(d + 1 - a - b):
                pts.append(tuple(w[0][i] + F(a, d) * (w[1][i] - w[0][i]) + F(b, d) * (w[2][i] - w[0][i])
                                 + F(c, d) * (w[3][i] - w[0][i]) for i in range(3)))
    mons = P.monomials(d)
    A = [[p[0] ** e[0] * p[1] ** e[1] * p[2] ** e[2] for e in mons] for p in pts]
    coef = P.solve(A, [f(p) for p in pts])
    return {e: c for e, c in zip(mons, coef) if c}


def random_interior(cell, rng, spread=12):
    """A random rational point strictly inside the cell (positive weights on all vertices)."""
    vs = cell.vertices
    w = [rng.randint(1, spread) for _ in vs]
    s = sum(w)
    return tuple(sum(F(wi) * v[i] for wi, v in zip(w, vs)) / s for i in range(3))


def _fit_box(Xi):
    def fit(cell):
        return P.scale(K.centred_box_poly(Xi, cell.centroid()), K.OMEGA)
    return fit


def _fit_interp(f, d):
    return lambda cell: interpolate(cell, f, d)


SPECS = {}
SPECS.update({
    "box-linear": Spec("box-linear", 1, [((1, 1, 0), 1)], _box_planes(1), _box_signature,
                       _fit_box(K.BOX_LINEAR_XI), K.box_linear, "box_linear"),
    "box-cubic": Spec("box-cubic", 5, [((1, 1, 0), 2)], _box_planes(2), _box_signature,
                      _fit_box(K.BOX_CUBIC_XI), K.box_cubic, "box_cubic"),
    "bcc1": Spec("bcc1", 3, [((1, 0, 0), 1), ((1, 1, 1), F(3, 2))], _bcc1_planes(), _bcc1_signature,
                 _fit_interp(K.bcc1, 3), K.bcc1, "bcc1"),
    "bcc2": Spec("bcc2", 6, [((1, 0, 0), F(3, 2)), ((1, 1, 1), F(9, 4))], _bcc2_planes(), _bcc2_signature,
                 _fit_bcc2, lambda x: K.bcc_spline_via_tiles(2, x, K.bcc_spline_terms_cached(2)), "bcc2"),
})
SPECS["bcc2"].verify = 1
SPECS["bcc3"] = Spec("bcc3", 9, [((1, 0, 0), F(2)), ((1, 1, 1), F(3))], _bcc3_planes(), _bcc3_signature,
                     _fit_bcc3, _value_bcc3, "bcc3")
SPECS["bcc3"].verify = 1
SPECS["bcc3"].header = False  # pieces only: its generated header would be many MB
BCC3_RUN = {"jobs": 1, "checkpoint": None}


def _fit_all_bcc3(cells, verify, log):
    import conv
    return conv.fit_cells(cells, verify, BCC3_RUN["jobs"], BCC3_RUN["checkpoint"], log)


SPECS["bcc3"].fit_all = _fit_all_bcc3


def split_by_planes(region, planes):
    """(cells, used): the region cut by every plane (n, c) that cuts it, in a canonical order,
    and the planes that cut something."""
    cells = [region]
    used = []
    for n, c in planes:
        nxt, cut = [], False
        for cell in cells:
            pieces = cell.split(n, c)
            if pieces is None:
                nxt.append(cell)
            else:
                nxt.extend(pieces)
                cut = True
        cells = nxt
        if cut:
            used.append((n, c))
    cells.sort(key=lambda cl: cl.centroid())
    return cells, used


def arrangement(spec):
    """Cells of the wedge ∩ support cut by all candidate planes, in a canonical order."""
    return split_by_planes(Polytope(_wedge(spec.support)), spec.planes)


class Pieces:
    """The result for one filter: cells, their polynomials (labels into polys), the planes."""

    def __init__(self, spec, cells, planes, polys, labels):
        self.spec, self.cells, self.planes, self.polys, self.labels = spec, cells, planes, polys, labels

    def locate(self, x):
        """Index of a (closed) cell containing the wedge point x, or None outside the support."""
        for i, cell in enumerate(self.cells):
            if cell.contains(x):
                return i
        return None

    def value(self, p):
        """Exact value at any rational point, by folding into the wedge."""
        x = tuple(sorted((abs(F(v)) for v in p), reverse=True))
        i = self.locate(x)
        return F(0) if i is None else P.evaluate(self.polys[self.labels[i]], x)

    def gradient(self, p):
        """Exact gradient (of the piece the folded point falls in), unfolded."""
        a = [abs(F(v)) for v in p]
        order = sorted(range(3), key=lambda i: -a[i])  # sorted coordinate r is a[order[r]]
        x = tuple(a[i] for i in order)
        i = self.locate(x)
        if i is None:
            return (F(0),) * 3
        q = self.polys[self.labels[i]]
        gs = [P.evaluate(P.deriv(q, r), x) for r in range(3)]
        g = [F(0)] * 3
        for r in range(3):
            g[order[r]] = gs[r]
        return tuple(g[i] * (1 if p[i] > 0 else (-1 if p[i] < 0 else 0)) for i in range(3))


def build(spec, verify_points=None, seed=1, log=None):
    if verify_points is None:
        verify_points = spec.verify
    cells, planes = arrangement(spec)
    rng = random.Random(seed)
    polys, labels, index = [], [], {}
    fitted = spec.fit_all(cells, verify_points, log) if getattr(spec, "fit_all", None) else None
    for ci, cell in enumerate(cells):
        if fitted is not None:
            q, done = fitted[ci], verify_points  # verified by fit_all
        else:
            q, done = spec.fit(cell), 0
        tries = 0
        while done < verify_points:
            tries += 1
            if tries > 10 * verify_points + 10:
                raise AssertionError("%s: no generic verification point in cell %s" % (spec.name, cell.vertices))
            x = random_interior(cell, rng)
            try:
                v = spec.value(x)
            except K.NonGeneric:
                continue
            if P.evaluate(q, x) != v:
                raise AssertionError("%s: piece mismatch at %s (wrong cell structure?)" % (spec.name, x))
            done += 1
        k = P.key(q)
        if k not in index:
            index[k] = len(polys)
            polys.append(q)
        labels.append(index[k])
        if log:
            log("cell %d/%d: %d pieces so far" % (len(labels), len(cells), len(polys)))
    return Pieces(spec, cells, planes, polys, labels)


def load(name, path):
    """The Pieces of a committed pieces_<name>.json (no derivation)."""
    import json
    with open(path, encoding="utf-8") as f:
        d = json.load(f)
    spec = SPECS[name]
    cells = [Polytope([(tuple(F(v) for v in h["normal"]), F(h["offset"])) for h in c["halfspaces"]])
             for c in d["cells"]]
    labels = [c["piece"] for c in d["cells"]]
    polys = [P.from_json(pc["coefficients"]) for pc in d["pieces"]]
    planes = [(tuple(F(v) for v in h["normal"]), F(h["offset"])) for h in d["knot_planes"]]
    return Pieces(spec, cells, planes, polys, labels)


# --------------------------------------------------------------------------------------------
# Symmetry and counts.

def symmetries():
    """The 48 signed permutations, as (perm, signs): x ↦ (s_0 x[perm 0], s_1 x[perm 1], …)."""
    return [(perm, signs) for perm in permutations(range(3)) for signs in product((1, -1), repeat=3)]


def apply(g, x):
    perm, signs = g
    return tuple(signs[i] * x[perm[i]] for i in range(3))


def full_space_counts(pieces):
    """Cells of the kernel's mesh in all of space (distinct signatures among the 48 images of
    every wedge cell's centroid), and the distinct polynomials among them."""
    sigs, polys = set(), set()
    for cell, lab in zip(pieces.cells, pieces.labels):
        c = cell.centroid()
        q = pieces.polys[lab]
        for g in symmetries():
            y = apply(g, c)
            sigs.add(pieces.spec.signature(y))
            # the polynomial on the image cell is q ∘ g⁻¹: c_j = s_{inv j} y_{inv j}
            perm, signs = g
            inv = [0] * 3
            for i in range(3):
                inv[perm[i]] = i
            polys.add(P.key(P.signed_permute(q, inv, [signs[inv[j]] for j in range(3)])))
    return len(sigs), len(polys)


def translation_classes(pieces):
    """Groups of the distinct wedge polynomials equal up to a signed permutation and a
    translation: q(x) = p(g x + t). Returns the number of classes."""
    d = pieces.spec.degree
    reps = []

    def homog(p, k):
        return {e: c for e, c in p.items() if sum(e) == k}

    def top_key(p):
        dp = P.degree(p)
        return min(P.key(P.signed_permute(homog(p, dp), perm, signs)) for perm, signs in symmetries())

    def match(p, q):
        for perm, signs in symmetries():
            r = P.signed_permute(p, perm, signs)  # r(x) = p(g x)
            dr = P.degree(r)
            if dr != P.degree(q) or homog(r, dr) != homog(q, dr):
                continue
            if dr <= 0:
                return r == q
            # Σ t_i ∂_i r_top = q_{d-1} − r_{d-1}: linear equations in t over the monomials.
            top = homog(r, dr)
            rhs = P.sub(homog(q, dr - 1), homog(r, dr - 1))
            cols = [P.deriv(top, i) for i in range(3)]
            mons = sorted(set().union(*cols, rhs))
            rows = [[cols[i].get(m, F(0)) for i in range(3)] + [rhs.get(m, F(0))] for m in mons]
            t = _least_solution(rows)
            if t is None:
                continue
            if P.shift(r, t) == q:
                return True
        return False

    buckets = {}
    for p in pieces.polys:
        b = buckets.setdefault(top_key(p), [])
        if not any(match(r, p) for r in b):
            b.append(p)
    return sum(len(b) for b in buckets.values())


def _least_solution(rows):
    """A solution of the (possibly over-determined, consistent) system, free variables 0."""
    M = [list(r) for r in rows]
    n = 3
    piv_cols, r = [], 0
    for c in range(n):
        piv = next((i for i in range(r, len(M)) if M[i][c]), None)
        if piv is None:
            continue
        M[r], M[piv] = M[piv], M[r]
        inv = 1 / M[r][c]
        M[r] = [v * inv for v in M[r]]
        for i in range(len(M)):
            if i != r and M[i][c]:
                f = M[i][c]
                M[i] = [M[i][k] - f * M[r][k] for k in range(n + 1)]
        piv_cols.append(c)
        r += 1
    if any(M[i][n] for i in range(r, len(M))):
        return None
    t = [F(0)] * 3
    for i, c in enumerate(piv_cols):
        t[c] = M[i][n]
    return tuple(t)


# --------------------------------------------------------------------------------------------
# Smoothness across the faces.

def restrict(p, a, b):
    """p on the plane a·x = b, as a polynomial in the other coordinates."""
    i = next(i for i in range(3) if a[i])
    lin = [P.var(j) for j in range(3)]
    lin[i] = P.linear([-F(a[j]) / a[i] if j != i else 0 for j in range(3)], F(b) / a[i])
    return P.compose(p, lin)


def smoothness(diff, a, deg, b):
    """Largest k ≤ deg with D_a^j diff = 0 on the plane for j ≤ k (C^k), −1 if not even
    continuous; 'same' when diff is zero."""
    if not diff:
        return "same"
    k, D = -1, diff
    for j in range(deg + 1):
        if restrict(D, a, b):
            break
        k = j
        D = P.directional(D, a)
    return k


def canon_plane(a, b):
    a = tuple(F(v) for v in a)
    first = next(v for v in a if v)
    s = 1 if first > 0 else -1
    return tuple(s * v for v in a), s * F(b)


MIRRORS = {
    canon_plane((0, 0, 1), 0): lambda q: P.signed_permute(q, (0, 1, 2), (1, 1, -1)),
    canon_plane((0, 1, -1), 0): lambda q: P.signed_permute(q, (0, 2, 1), (1, 1, 1)),
    canon_plane((1, -1, 0), 0): lambda q: P.signed_permute(q, (1, 0, 2), (1, 1, 1)),
}


def face_smoothness(pc):
    """[(kind, plane, k)] for every face of every wedge cell: kind 'interior' (two cells),
    'mirror' (on a mirror plane of the wedge: the other side is the reflected cell) or
    'support boundary' (the other side is 0); k as in smoothness()."""
    faces = {}
    for ci, cell in enumerate(pc.cells):
        for a, b, vs in cell.facets():
            k = (canon_plane(a, b), frozenset(vs))
            faces.setdefault(k, []).append(ci)
    out = []
    deg = pc.spec.degree
    for (plane, _), cs in faces.items():
        a, b = plane
        q = pc.polys[pc.labels[cs[0]]]
        if len(cs) == 2:
            kind = "interior"
            other = pc.polys[pc.labels[cs[1]]]
        elif plane in MIRRORS:
            kind = "mirror"
            other = MIRRORS[plane](q)
        else:
            kind = "support boundary"
            if not any(canon_plane(n, c) == plane for n, c in pc.spec.support):
                raise AssertionError("%s: an unmatched face %s is not on the support's boundary"
                                     % (pc.spec.name, plane))
            other = {}
        if len(cs) > 2:
            raise AssertionError("%s: a face shared by more than two cells" % pc.spec.name)
        s = smoothness(P.sub(q, other), a, deg, b)
        out.append((kind, plane, s))
    return out


def smoothness_summary(pc):
    """{kind: {"C<k>" or "same polynomial": count}}, the C^k planes, and the overall order."""
    faces = face_smoothness(pc)
    out = {}
    for kind, plane, s in faces:
        label = "same polynomial" if s == "same" else ("C%d" % s if s >= 0 else "discontinuous")
        out.setdefault(kind, {})
        out[kind][label] = out[kind].get(label, 0) + 1
    ks = [s for _, _, s in faces if s != "same"]
    low = min(ks)
    planes = sorted({plane for _, plane, s in faces if s == low})
    return out, low, planes


# --------------------------------------------------------------------------------------------
# The decision tree that locates a wedge point's piece.

def decision_tree(pieces):
    """Nested dicts: {"plane": (n, c), "below": …, "above": …} or {"piece": label}. A point
    with n·x < c goes below. Greedy: the plane whose worse side has the fewest distinct pieces
    (then the fewest cells), ties broken by the plane order."""
    sides = {}
    for pi, (n, c) in enumerate(pieces.planes):
        sides[pi] = [cell.side(n, c) for cell in pieces.cells]

    def grow(idx):
        labs = {pieces.labels[i] for i in idx}
        if len(labs) == 1:
            return {"piece": labs.pop()}
        best = None
        for pi in range(len(pieces.planes)):
            lo = [i for i in idx if sides[pi][i] < 0]
            hi = [i for i in idx if sides[pi][i] > 0]
            if not lo or not hi:
                continue
            assert len(lo) + len(hi) == len(idx)
            score = (max(len({pieces.labels[i] for i in lo}), len({pieces.labels[i] for i in hi})),
                     max(len(lo), len(hi)), pi)
            if best is None or score < best[0]:
                best = (score, pi, lo, hi)
        _, pi, lo, hi = best
        return {"plane": pieces.planes[pi], "below": grow(lo), "above": grow(hi)}

    return grow(list(range(len(pieces.cells))))


def tree_depth(t):
    return 0 if "piece" in t else 1 + max(tree_depth(t["below"]), tree_depth(t["above"]))


def tree_leaves(t):
    return 1 if "piece" in t else tree_leaves(t["below"]) + tree_leaves(t["above"])
