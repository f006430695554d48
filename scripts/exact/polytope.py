"""Exact convex polytopes in R^3 given by half-spaces a·x ≤ b (Fractions throughout)."""
from fractions import Fraction
from functools import cmp_to_key
from itertools import combinations


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def det3(a, b, c):
    return dot(a, cross(b, c))


def solve3(rows, rhs):
    """x with rows[i]·x = rhs[i], or None when the rows are dependent (Cramer's rule)."""
    a, b, c = rows
    d = det3(a, b, c)
    if d == 0:
        return None
    bc, ca, ab = cross(b, c), cross(c, a), cross(a, b)
    return tuple(Fraction(rhs[0] * bc[i] + rhs[1] * ca[i] + rhs[2] * ab[i]) / d for i in range(3))


class Polytope:
    """A bounded convex polytope. halfspaces: list of (a, b) with a a tuple of 3 Fractions and
    b a Fraction, meaning a·x ≤ b; only facet-defining ones are kept. vertices: tuples."""

    def __init__(self, halfspaces):
        hs = []
        for a, b in halfspaces:
            item = (tuple(Fraction(v) for v in a), Fraction(b))
            if item not in hs:
                hs.append(item)
        verts = []
        for i, j, k in combinations(range(len(hs)), 3):
            v = solve3([hs[i][0], hs[j][0], hs[k][0]], [hs[i][1], hs[j][1], hs[k][1]])
            if v is None or v in verts:
                continue
            if all(dot(a, v) <= b for a, b in hs):
                verts.append(v)
        verts.sort()
        self.vertices = verts
        # Keep the facets: half-spaces tight at three or more vertices (a supporting plane
        # through fewer touches only an edge or a vertex).
        self.halfspaces = [(a, b) for a, b in hs if sum(1 for v in verts if dot(a, v) == b) >= 3]

    def full_dimensional(self):
        if len(self.vertices) < 4:
            return False
        v0 = self.vertices[0]
        d = [tuple(v[i] - v0[i] for i in range(3)) for v in self.vertices[1:]]
        for a, b, c in combinations(d, 3):
            if det3(a, b, c) != 0:
                return True
        return False

    def centroid(self):
        """Mean of the vertices: strictly inside a full-dimensional polytope."""
        n = len(self.vertices)
        return tuple(sum(v[i] for v in self.vertices) / n for i in range(3))

    def contains(self, x, strict=False):
        if strict:
            return all(dot(a, x) < b for a, b in self.halfspaces)
        return all(dot(a, x) <= b for a, b in self.halfspaces)

    def side(self, n, c):
        """-1 / +1 when the polytope lies in n·x ≤ c / n·x ≥ c, 0 when the plane cuts it."""
        s = [dot(n, v) - c for v in self.vertices]
        if all(t <= 0 for t in s):
            return -1
        if all(t >= 0 for t in s):
            return 1
        return 0

    def split(self, n, c):
        """(lower, upper) pieces by the plane n·x = c, or None when it does not cut."""
        if self.side(n, c) != 0:
            return None
        n = tuple(Fraction(v) for v in n)
        lo = Polytope(self.halfspaces + [(n, Fraction(c))])
        hi = Polytope(self.halfspaces + [(tuple(-v for v in n), -Fraction(c))])
        return lo, hi

    def facets(self):
        """[(a, b, ordered vertices)], each facet's vertices counter-clockwise seen from
        outside (along +a)."""
        out = []
        for a, b in self.halfspaces:
            vs = [v for v in self.vertices if dot(a, v) == b]
            out.append((a, b, order_polygon(vs, a)))
        return out

    def tetrahedra(self):
        """A triangulation: cones from the first vertex over the facets not containing it."""
        v0 = self.vertices[0]
        tets = []
        for a, b, vs in self.facets():
            if dot(a, v0) == b:
                continue
            for i in range(1, len(vs) - 1):
                tets.append((v0, vs[0], vs[i], vs[i + 1]))
        return tets

    def volume(self):
        s = Fraction(0)
        for t in self.tetrahedra():
            s += abs(det3(*[tuple(t[j][i] - t[0][i] for i in range(3)) for j in (1, 2, 3)])) / 6
        return s


def order_polygon(vs, normal):
    """Orders the vertices of a convex polygon (in a plane with the given normal)
    counter-clockwise about the normal; exact (quadrant, then cross product)."""
    n = len(vs)
    if n < 3:
        return list(vs)
    c = tuple(sum(v[i] for v in vs) / n for i in range(3))
    # A frame (u, w) in the plane with u × w along +normal.
    k = min(range(3), key=lambda i: abs(normal[i]))
    e = [0, 0, 0]
    e[k] = 1
    u = cross(normal, e)
    w = cross(normal, u)
    pts = []
    for v in vs:
        r = tuple(v[i] - c[i] for i in range(3))
        pts.append((dot(r, u), dot(r, w), v))

    def half(p):
        return 0 if (p[1] > 0 or (p[1] == 0 and p[0] > 0)) else 1

    def cmp(p, q):
        hp, hq = half(p), half(q)
        if hp != hq:
            return hp - hq
        cr = p[0] * q[1] - p[1] * q[0]
        return -1 if cr > 0 else (1 if cr < 0 else 0)

    pts.sort(key=cmp_to_key(cmp))
    return [p[2] for p in pts]
