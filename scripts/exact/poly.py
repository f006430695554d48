"""Exact polynomials in three variables (x, y, z) with rational coefficients.

A polynomial is a dict {(i, j, k): Fraction} holding the coefficient of x^i y^j z^k; zero
coefficients are never stored, so equal polynomials are equal dicts.
"""
from fractions import Fraction
from math import factorial

ZERO = {}


def const(c):
    c = Fraction(c)
    return {(0, 0, 0): c} if c else {}


def var(i):
    e = [0, 0, 0]
    e[i] = 1
    return {tuple(e): Fraction(1)}


def linear(a, b=0):
    """a[0] x + a[1] y + a[2] z + b."""
    p = const(b)
    for i in range(3):
        if a[i]:
            e = [0, 0, 0]
            e[i] = 1
            p[tuple(e)] = Fraction(a[i])
    return p


def add(p, q):
    r = dict(p)
    for e, c in q.items():
        v = r.get(e, 0) + c
        if v:
            r[e] = v
        else:
            r.pop(e, None)
    return r


def scale(p, c):
    c = Fraction(c)
    if not c:
        return {}
    return {e: v * c for e, v in p.items()}


def sub(p, q):
    return add(p, scale(q, -1))


def mul(p, q):
    r = {}
    for e1, c1 in p.items():
        for e2, c2 in q.items():
            e = (e1[0] + e2[0], e1[1] + e2[1], e1[2] + e2[2])
            r[e] = r.get(e, 0) + c1 * c2
    return {e: c for e, c in r.items() if c}


def power(p, n):
    r = const(1)
    for _ in range(n):
        r = mul(r, p)
    return r


def degree(p):
    return max((sum(e) for e in p), default=-1)


def evaluate(p, x):
    """Exact value at a point of Fractions / ints (Horner in x, then y, then z would be faster;
    the direct sum with cached powers is plenty here)."""
    pw = [[1], [1], [1]]
    d = degree(p)
    for i in range(3):
        for _ in range(d):
            pw[i].append(pw[i][-1] * x[i])
    s = Fraction(0)
    for (i, j, k), c in p.items():
        s += c * pw[0][i] * pw[1][j] * pw[2][k]
    return s


def deriv(p, i):
    r = {}
    for e, c in p.items():
        if e[i]:
            f = list(e)
            f[i] -= 1
            r[tuple(f)] = c * e[i]
    return r


def directional(p, n):
    r = {}
    for i in range(3):
        if n[i]:
            r = add(r, scale(deriv(p, i), n[i]))
    return r


try:  # python-flint, when installed, composes the high-degree polynomials (bcc3's) much faster
    import flint as _flint
    _CTX = _flint.fmpq_mpoly_ctx.get(("x", "y", "z"), "lex")
except ImportError:
    _flint = None

FAST_DEGREE = 7  # compositions of degree ≥ this go through python-flint when it is there


def _to_flint(p):
    return _CTX.from_dict({e: _flint.fmpq(c.numerator, c.denominator) for e, c in p.items()})


def _from_flint(q):
    return {tuple(int(v) for v in e): Fraction(int(c.p), int(c.q)) for e, c in q.to_dict().items() if c != 0}


def compose(p, lin):
    """p(L0, L1, L2) for polynomials L0, L1, L2 (usually affine)."""
    d = degree(p)
    if d < 0:
        return {}
    if _flint is not None and d >= FAST_DEGREE:
        return _from_flint(_to_flint(p).compose(*[_to_flint({e: Fraction(c) for e, c in L.items()}) for L in lin]))
    pw = [[const(1)] for _ in range(3)]
    for i in range(3):
        for _ in range(d):
            pw[i].append(mul(pw[i][-1], lin[i]))
    r = {}
    for (i, j, k), c in p.items():
        r = add(r, scale(mul(mul(pw[0][i], pw[1][j]), pw[2][k]), c))
    return r


def affine_map(M, o):
    """The three affine polynomials (M y + o)_i."""
    return [linear(M[i], o[i]) for i in range(3)]


def shift(p, o):
    """q(u) = p(u + o): the same polynomial in coordinates relative to o."""
    return compose(p, [linear([1 if j == i else 0 for j in range(3)], o[i]) for i in range(3)])


def permute(p, perm):
    """q(x) = p(x[perm[0]], x[perm[1]], x[perm[2]])."""
    r = {}
    for e, c in p.items():
        f = [0, 0, 0]
        for i in range(3):
            f[perm[i]] += e[i]
        r[tuple(f)] = c
    return r


def signed_permute(p, perm, signs):
    """q(y) = p(z) with z_i = signs[i] · y[perm[i]] (a signed permutation of the variables)."""
    r = {}
    for e, c in p.items():
        f = [0, 0, 0]
        s = 1
        for i in range(3):
            f[perm[i]] += e[i]
            if signs[i] < 0 and e[i] % 2:
                s = -s
        r[tuple(f)] = c * s
    return r


def monomials(d):
    """Exponents of total degree ≤ d, in a fixed order."""
    return [(i, j, k) for t in range(d + 1) for i in range(t, -1, -1) for j in range(t - i, -1, -1)
            for k in [t - i - j]]


def key(p):
    """A hashable canonical form."""
    return tuple(sorted(p.items()))


def integrate_simplex(p, verts):
    """Exact integral of p over the tetrahedron with the given four vertices."""
    v0 = verts[0]
    M = [[verts[j + 1][i] - v0[i] for j in range(3)] for i in range(3)]
    det = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
           + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]))
    q = compose(p, affine_map(M, v0))
    s = Fraction(0)
    for (a, b, c), v in q.items():
        s += v * Fraction(factorial(a) * factorial(b) * factorial(c), factorial(a + b + c + 3))
    return s * abs(det)


def solve(A, b):
    """Exact Gaussian elimination; A is square and non-singular (raises otherwise)."""
    n = len(A)
    M = [list(map(Fraction, A[i])) + [Fraction(b[i])] for i in range(n)]
    for c in range(n):
        piv = next((r for r in range(c, n) if M[r][c]), None)
        if piv is None:
            raise ValueError("singular system")
        M[c], M[piv] = M[piv], M[c]
        inv = 1 / M[c][c]
        row = [v * inv for v in M[c]]
        M[c] = row
        for r in range(n):
            if r != c and M[r][c]:
                f = M[r][c]
                Mr = M[r]
                for k in range(c, n + 1):
                    if row[k]:
                        Mr[k] -= f * row[k]
    return [M[i][n] for i in range(n)]


def frac_str(c):
    c = Fraction(c)
    return str(c.numerator) if c.denominator == 1 else "%d/%d" % (c.numerator, c.denominator)


def to_json(p, d):
    """Coefficients of all monomials of degree ≤ d, as "p/q" strings, keyed "ijk"."""
    return {"%d%d%d" % e: frac_str(p.get(e, 0)) for e in monomials(d) if p.get(e, 0)}


def from_json(obj):
    return {tuple(int(ch) for ch in k): Fraction(v) for k, v in obj.items()}
