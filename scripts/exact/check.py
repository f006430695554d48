#!/usr/bin/env python3
"""Checks the exact piecewise forms and the generated code.

usage: python3 scripts/exact/check.py [--quick] [--no-c] [--opencl] [--fft BCCSPLINE] [--full] [--jobs N] [filter ...]

(default filters: box-linear bcc1 box-cubic, and bcc2 and bcc3 when their pieces_*.json are there;
 bcc3 needs python-flint and has a data form, no header: its own checks are listed in check_bcc3)

 1. regenerates everything into a temporary folder and compares it byte for byte with the
    committed pieces_<filter>.json and cl/exact/generated/exact_<ident>.clh (bcc2, whose derivation takes
    ~40 min, is loaded from its committed JSON and only written out again, unless --full);
 2. the known exact values (and bcc3's two, as 2·(bcc1 * bcc1) from bcc1's pieces); the pieces against the independent exact evaluators (the overlap
    volume for bcc1, also the zonotope-tile sum of box splines; the box-spline recurrence, and
    the library's closed form for box-linear) at random rational points of all of space;
 3. the 48 symmetries of the independent evaluators;
 4. the partition of unity Σ_p φ(x − p) = 1 and Σ_p ∇φ(x − p) = 0 over the BCC lattice, exactly;
 5. ∫ φ = ½ exactly (cell by cell);
 6. smoothness across every face of every cell (interior faces, the wedge's mirror planes and the
    support's boundary): the largest k with the two sides' difference divisible by ℓ^(k+1);
 7. the gradient's unfolding against exact central differences of the values;
 8. the generated header compiled as C (gcc) and run at a few thousand random points, float and
    double, against the exact pieces and the independent evaluators (and value_gradient against
    value and gradient, bit for bit); the header also compiled
    as OpenCL C by clang (syntax) when clang is there;
 9. optional (--opencl): the headers built and run by the OpenCL implementation (PoCL), float;
10. optional (--fft): the library's FFT table lookups (bccspline kernel --table-method fft);
11. the data forms (lib/src/exact/generated/exact_data_<ident>.cpp, emit_data.py: bcc2's, and the
    data-only filters' such as bcc3, which get no header) regenerated and compared byte for byte,
    and the device evaluator's walk (grid cube, pruned tree, local Horner) redone in Python on the
    rounded data, against the committed pieces' exact values and gradients at random points.
Exits non-zero on any failure.
"""
import sys

sys.dont_write_bytecode = True
import argparse
import filecmp
import os
import random
import shutil
import subprocess
import tempfile
import time
from fractions import Fraction as F

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import emit  # noqa: E402
import emit_data  # noqa: E402
import emit_pointfold_data  # noqa: E402
import generate  # noqa: E402
import kernels as K  # noqa: E402
import pieces as Q  # noqa: E402
import pointfold as PF  # noqa: E402
import poly as P  # noqa: E402
from polytope import dot  # noqa: E402

FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("  FAIL: " + what)
    return cond


KNOWN = {
    "bcc1": [((F(3, 10), F(2, 10), F(1, 10)), F(23, 50)), ((F(1, 4),) * 3, F(49, 128)), ((0, 0, 0), F(1))],
    "box-cubic": [((0, 0, 0), F(2, 5)), ((F(3, 10), F(2, 10), F(1, 10)), F(415951, 1500000))],
    "box-linear": [((0, 0, 0), F(1)), ((F(3, 10), F(2, 10), F(1, 10)), F(1, 2))],
}

# bcc3 = χ^{*4}/Ω³ = (bcc1 * bcc1)/Ω, so bcc1's pieces give bcc3's known values exactly.
KNOWN_BCC3 = [((F(0), F(0), F(0)), F(34949, 110592)), ((F(1, 2), F(0), F(0)), F(815287, 4423680))]

BOUND = {"bcc1": F(1), "box-linear": F(1), "box-cubic": F(2), "bcc2": F(3, 2)}  # max |x_i| on the support

# Random points per check; bcc2's independent evaluator (610 box splines of 9 directions) takes
# about 5 s a point, so it gets few, and its 48 symmetries only as the group's 3 generators.
BUDGET = {
    None: dict(indep=60, sym_points=3, pou=6, diff=150, c_points=3000, c_indep=None),
    "box-cubic": dict(indep=60, sym_points=1, pou=6, diff=150, c_points=3000, c_indep=150),
    "bcc2": dict(indep=2, sym_points=1, pou=4, diff=60, c_points=1500, c_indep=2, generators_only=True),
}
SLOW = {"bcc2", "bcc3"}  # checked from the committed pieces unless --full (derivations: minutes)


def have_flint():
    try:
        import flint  # noqa: F401
        return True
    except ImportError:
        return False


def bcc3_quick_cells(n):
    """The bcc3 cells re-derived by --quick: the cell at the origin and three others, fixed."""
    return sorted({0, n // 3, (2 * n) // 3, n - 1})


def check_integral_and_smoothness(name, pc, least, failure):
    """∫ = ½ exactly over the 48 images of the wedge cells, and smoothness across every face of
    at least C^least (`failure` says what it means when not)."""
    total = sum(P.integrate_simplex(pc.polys[lab], t) for cell, lab in zip(pc.cells, pc.labels)
                for t in cell.tetrahedra())
    check(48 * total == F(1, 2), "%s: integral %s" % (name, 48 * total))
    vol = sum(cell.volume() for cell in pc.cells) * 48
    print("  integral = %s (support volume %s)" % (48 * total, vol))

    hist, low, planes = Q.smoothness_summary(pc)
    check(low >= least, "%s: %s" % (name, failure))
    print("  smoothness across the wedge cells' faces: " + "; ".join(
        "%s: %s" % (kind, ", ".join("%d× %s" % (c, s) for s, c in sorted(h.items()))) for kind, h in hist.items()))
    print("  => C%d; the C%d faces lie on %s" % (low, low, ", ".join(emit.plane_text(a, b) for a, b in planes)))


def check_bcc3(pc, args):
    """bcc3 (pieces only, from bcc2's committed pieces as bcc2 * χ_V / Ω): cells re-derived and
    compared exactly; its known values; the partition of unity as an exact polynomial identity
    on cells; the pieces against the numeric convolution 2 ∫_{x+V} bcc2; ∫ = ½; smoothness."""
    import conv
    t0 = time.time()
    name = "bcc3"
    n = len(pc.cells)
    print("%s: %d wedge cells, %d pieces, degree %d" % (name, n, len(pc.polys), pc.spec.degree))
    sc = Q.bcc2_space_cells()
    rng = random.Random(33)

    # cells re-derived (all of them with --full, in generate)
    if not args.full:
        t1 = time.time()
        for i in bcc3_quick_cells(n):
            q, _ = conv.cell_polynomial(sc, pc.cells[i], seed=i)
            check(q == pc.polys[pc.labels[i]], "bcc3: cell %d re-derived differs from the committed piece" % i)
        print("  cells %s re-derived from bcc2's pieces: the committed polynomials exactly (%.1f s)"
              % (bcc3_quick_cells(n), time.time() - t1))

    # known values (check.py's bcc1 section derives both from bcc1's pieces)
    for x, v in KNOWN_BCC3:
        check(pc.value(x) == v, "bcc3(%s) = %s, expected %s" % (x, pc.value(x), v))
    print("  bcc3(0) = 34949/110592, bcc3(1/2,0,0) = 815287/4423680: ok")

    # the pieces against the numeric convolution at random rational points of all of space
    t1 = time.time()
    m = 2 if args.quick else 8
    for _ in range(m):
        x = rand_point(rng, F(2))
        while not (max(abs(v) for v in x) < 2 and sum(abs(v) for v in x) < 3):  # inside the support
            x = rand_point(rng, F(2))
        check(pc.value(x) == conv.value(sc, x), "bcc3: pieces != 2 ∫_{x+V} bcc2 at %s" % (x,))
    print("  pieces = 2 ∫_{x+V} bcc2 (numeric clipping) at %d random rational points (%.1f s)" % (m, time.time() - t1))

    # partition of unity, as a polynomial identity in x on a cell
    t1 = time.time()
    cells = bcc3_quick_cells(n) if args.quick else range(n)
    one = conv.to_flint(P.const(1))
    for i in cells:
        x0 = Q.random_interior(pc.cells[i], random.Random(i), spread=10 ** 6)
        acc = conv.CTX.from_dict({})
        for p in lattice_points_near(x0, F(2)):
            y = tuple(x0[t] - p[t] for t in range(3))
            a = [abs(v) for v in y]
            order = sorted(range(3), key=lambda k: -a[k])
            c = pc.locate(tuple(a[k] for k in order))
            if c is None:
                continue
            if not pc.cells[c].contains(tuple(a[k] for k in order), strict=True):
                check(False, "bcc3: partition of unity: a point on a cell's face")
            # the folded coordinate r is s_r (x[order r] − p[order r]), with s the signs at y
            lin = [conv.GX[order[r]] * (1 if y[order[r]] > 0 else -1) - conv._fq(F(p[order[r]])) * (1 if y[order[r]] > 0 else -1)
                   for r in range(3)]
            acc += conv.to_flint(pc.polys[pc.labels[c]]).compose(*lin)
        check(acc == one, "bcc3: Σ_p bcc3(x − p) is not 1 on cell %d" % i)
    print("  partition of unity Σ_p bcc3(x − p) ≡ 1 as a polynomial on %d cells (%.1f s)" % (len(cells), time.time() - t1))

    check_integral_and_smoothness(name, pc, 2, "not C2 across some face")
    print("  (%.1f s)" % (time.time() - t0))


def indep(spec, x):
    """The independent evaluator, or None on a knot of a box spline it sums (see box_value)."""
    try:
        return spec.value(x)
    except K.NonGeneric:
        return None


def rand_point(rng, r, den=997):
    m = int(r * den)
    return tuple(F(rng.randint(-m, m), den) for _ in range(3))


def poly_at(pc, y):
    """The polynomial (in the original coordinates) of the piece at a generic point y."""
    a = [abs(v) for v in y]
    order = sorted(range(3), key=lambda i: (-a[i], i))
    i = pc.locate(tuple(a[j] for j in order))
    if i is None:
        return {}
    s = [1 if v > 0 else -1 for v in y]
    return P.signed_permute(pc.polys[pc.labels[i]], order, [s[order[r]] for r in range(3)])


def quarter_cube_tetrahedra(n):
    """The alternating 5-tetrahedra mesh of the ¼-cubes of [−n/4, n/4]³ (bcc1's cells)."""
    q = F(1, 4)
    for i in range(-n, n):
        for j in range(-n, n):
            for k in range(-n, n):
                corners = [(i + a, j + b, k + c) for a in (0, 1) for b in (0, 1) for c in (0, 1)]
                even = [v for v in corners if sum(v) % 2 == 0]
                tets = [even]
                for o in (v for v in corners if sum(v) % 2):
                    tets.append([o] + [v for v in even if sum(abs(v[t] - o[t]) for t in range(3)) == 1])
                for t in tets:
                    yield [tuple(q * c for c in v) for v in t]


def bcc3_from_bcc1(pc, x):
    """bcc3(x) = 2 ∫ bcc1(y) bcc1(x − y) dy, exactly, for x = (a, 0, 0) a translation of the
    5-tetrahedra mesh onto itself (4a an even integer): then y ↦ x − y maps tetrahedra onto
    tetrahedra and the integral is one product of two cubics per tetrahedron. The mesh and the
    integrand are symmetric under y ↔ z and the signs of y and z, so one eighth is enough."""
    assert x[1] == x[2] == 0 and (4 * x[0]).denominator == 1 and int(4 * x[0]) % 2 == 0
    total = F(0)
    for tet in quarter_cube_tetrahedra(4):
        c = tuple(sum(v[i] for v in tet) / 4 for i in range(3))
        if c[1] < 0 or c[2] < 0 or c[1] < c[2]:
            continue
        pa = poly_at(pc, c)
        pb = poly_at(pc, tuple(x[i] - c[i] for i in range(3))) if pa else {}
        if pb:
            pbx = P.compose(pb, [P.linear([-1 if j == i else 0 for j in range(3)], x[i]) for i in range(3)])
            total += (4 if c[1] == c[2] else 8) * P.integrate_simplex(P.mul(pa, pbx), tet)
    return 2 * total


def lattice_points_near(x, r):
    lo = [int((x[i] - r).__floor__()) - 1 for i in range(3)]
    hi = [int((x[i] + r).__ceil__()) + 1 for i in range(3)]
    for off in (F(0), F(1, 2)):
        for i in range(lo[0], hi[0] + 1):
            for j in range(lo[1], hi[1] + 1):
                for k in range(lo[2], hi[2] + 1):
                    p = (i + off, j + off, k + off)
                    if all(abs(x[t] - p[t]) < r for t in range(3)):
                        yield p


def exact_gradient_by_differences(pc, p, h):
    """Central differences of the exact values, exact for the cubic term of a cubic piece up to
    h²; valid when p ± h e_i all fold into the same cell with the same sort and signs."""
    def fold_id(y):
        a = [abs(v) for v in y]
        order = tuple(sorted(range(3), key=lambda i: (-a[i], i)))
        x = tuple(a[i] for i in order)
        return pc.locate(x), order, tuple((v > 0) - (v < 0) for v in y)
    base = fold_id(p)
    g = []
    for i in range(3):
        e = [F(0)] * 3
        e[i] = h
        pp = tuple(p[t] + e[t] for t in range(3))
        pm = tuple(p[t] - e[t] for t in range(3))
        if fold_id(pp) != base or fold_id(pm) != base:
            return None
        g.append((pc.value(pp) - pc.value(pm)) / (2 * h))
    return g


# --------------------------------------------------------------------------------------------
# The generated header as C.

SHIM = r"""
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
typedef struct { float x, y, z; } float3;
typedef struct { double x, y, z; } double3;
#define EXACT_MAKE_FLOAT3(a, b, c) ((float3){(a), (b), (c)})
#define EXACT_MAKE_DOUBLE3(a, b, c) ((double3){(a), (b), (c)})
#define EXACT_WITH_DOUBLE 1
#define inline static inline
#define sign(v) ((v) > 0 ? 1 : ((v) < 0 ? -1 : 0))
#include "HEADER"
int main(void) {
  double a, b, c;
  while (scanf("%lf %lf %lf", &a, &b, &c) == 3) {
    float3 pf = {(float)a, (float)b, (float)c};
    double3 pd = {a, b, c};
    float3 gf = exact_IDENT_gradient(pf), cf;
    double3 gd = exact_IDENT_gradient_double(pd), cd;
    float vf = exact_IDENT(pf), wf = exact_IDENT_value_gradient(pf, &cf);
    double vd = exact_IDENT_double(pd), wd = exact_IDENT_value_gradient_double(pd, &cd);
    /* the one-walk form must give the same bits as the two functions */
    int same = wf == vf && cf.x == gf.x && cf.y == gf.y && cf.z == gf.z && wd == vd && cd.x == gd.x &&
               cd.y == gd.y && cd.z == gd.z;
    printf("%.9g %.9g %.9g %.9g %.17g %.17g %.17g %.17g %d\n", vf, gf.x, gf.y, gf.z, vd, gd.x, gd.y, gd.z, same);
  }
  return 0;
}
"""


def run_c(header, ident, points, tmp):
    src = os.path.join(tmp, "harness_%s.c" % ident)
    exe = os.path.join(tmp, "harness_%s" % ident)
    with open(src, "w") as f:
        f.write(SHIM.replace("HEADER", header).replace("IDENT", ident))
    r = subprocess.run(["gcc", "-std=c99", "-O2", "-ffp-contract=off", "-Wall", "-Wextra", "-Werror",
                        "-Wno-unused-function", "-Wno-unused-parameter", "-o", exe, src, "-lm"], capture_output=True, text=True)
    if not check(r.returncode == 0, "gcc failed on %s:\n%s" % (header, r.stderr[:3000])):
        return None
    inp = "".join("%r %r %r\n" % tuple(float(v) for v in p) for p in points)
    r = subprocess.run([exe], input=inp, capture_output=True, text=True, check=True)
    return [[F(float(t)) for t in line.split()] for line in r.stdout.splitlines()]


OPENCL_HOST = r"""
#define CL_TARGET_OPENCL_VERSION 120
#include <CL/cl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define CHECK(e) do { cl_int err_ = (e); if (err_ != CL_SUCCESS) { fprintf(stderr, "%s: %d\n", #e, err_); return 2; } } while (0)
static const char* source =
    "#include \"HEADER\"\n"
    "__kernel void run(__global const float* p, __global float* out) {\n"
    "  int i = get_global_id(0);\n"
    "  float3 q = (float3)(p[3 * i], p[3 * i + 1], p[3 * i + 2]);\n"
    "  float3 g = exact_IDENT_gradient(q);\n"
    "  out[4 * i] = exact_IDENT(q); out[4 * i + 1] = g.x; out[4 * i + 2] = g.y; out[4 * i + 3] = g.z;\n"
    "}\n";
int main(void) {
  int n = 0, cap = 1024;
  float* p = malloc(sizeof(float) * 3 * cap);
  double a, b, c;
  while (scanf("%lf %lf %lf", &a, &b, &c) == 3) {
    if (n == cap) { cap *= 2; p = realloc(p, sizeof(float) * 3 * cap); }
    p[3 * n] = (float)a; p[3 * n + 1] = (float)b; p[3 * n + 2] = (float)c; ++n;
  }
  cl_platform_id platform; cl_device_id device; cl_int err;
  CHECK(clGetPlatformIDs(1, &platform, NULL));
  CHECK(clGetDeviceIDs(platform, CL_DEVICE_TYPE_ALL, 1, &device, NULL));
  cl_context ctx = clCreateContext(NULL, 1, &device, NULL, NULL, &err); CHECK(err);
  cl_command_queue queue = clCreateCommandQueue(ctx, device, 0, &err); CHECK(err);
  cl_program prog = clCreateProgramWithSource(ctx, 1, &source, NULL, &err); CHECK(err);
  if (clBuildProgram(prog, 1, &device, "-cl-std=CL1.2", NULL, NULL) != CL_SUCCESS) {
    char log[20000]; clGetProgramBuildInfo(prog, device, CL_PROGRAM_BUILD_LOG, sizeof log, log, NULL);
    fprintf(stderr, "build failed:\n%s\n", log); return 3;
  }
  cl_kernel k = clCreateKernel(prog, "run", &err); CHECK(err);
  cl_mem in = clCreateBuffer(ctx, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR, sizeof(float) * 3 * n, p, &err); CHECK(err);
  cl_mem out = clCreateBuffer(ctx, CL_MEM_WRITE_ONLY, sizeof(float) * 4 * n, NULL, &err); CHECK(err);
  CHECK(clSetKernelArg(k, 0, sizeof in, &in)); CHECK(clSetKernelArg(k, 1, sizeof out, &out));
  size_t global = (size_t)n;
  CHECK(clEnqueueNDRangeKernel(queue, k, 1, NULL, &global, NULL, 0, NULL, NULL));
  float* r = malloc(sizeof(float) * 4 * n);
  CHECK(clEnqueueReadBuffer(queue, out, CL_TRUE, 0, sizeof(float) * 4 * n, r, 0, NULL, NULL));
  for (int i = 0; i < n; ++i) printf("%.9g %.9g %.9g %.9g\n", r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]);
  return 0;
}
"""


def run_opencl(header, ident, points, tmp):
    """The header built by the OpenCL implementation (PoCL here) and run on its first device;
    None when no OpenCL C toolchain is there."""
    src = os.path.join(tmp, "opencl_%s.c" % ident)
    exe = os.path.join(tmp, "opencl_%s" % ident)
    with open(src, "w") as f:
        f.write(OPENCL_HOST.replace("HEADER", header).replace("IDENT", ident))
    r = subprocess.run(["gcc", "-std=c99", "-O1", "-o", exe, src, "-lOpenCL"], capture_output=True, text=True)
    if r.returncode != 0:
        return None, "no OpenCL toolchain (%s)" % r.stderr.strip().splitlines()[-1:]
    inp = "".join("%r %r %r\n" % tuple(float(v) for v in p) for p in points)
    try:
        r = subprocess.run([exe], input=inp, capture_output=True, text=True, timeout=300)
    except subprocess.TimeoutExpired:
        return None, "the OpenCL run timed out"
    if r.returncode != 0:
        return None, "the OpenCL run failed (%d): %s" % (r.returncode, r.stderr[-2000:])
    return [[F(float(t)) for t in line.split()] for line in r.stdout.splitlines()], None


def clang_syntax(header, tmp):
    cl = os.path.join(tmp, "syntax.cl")
    with open(cl, "w") as f:
        f.write('#include "%s"\n' % header)
    r = subprocess.run(["clang", "-x", "cl", "-cl-std=CL1.2", "-Xclang", "-finclude-default-header",
                        "-fsyntax-only", "-Wall", "-Werror", cl], capture_output=True, text=True)
    return r.returncode == 0, r.stderr


def float_point(rng, r):
    """A random point with float-representable coordinates (multiples of 2^-20) in [−r, r]³."""
    m = int(r * 2 ** 20)
    return tuple(F(rng.randint(-m, m), 2 ** 20) for _ in range(3))


# --------------------------------------------------------------------------------------------

def check_filter(pc, args, tmp):
    spec = pc.spec
    name = spec.name
    if name == "bcc3":
        return check_bcc3(pc, args)
    rng = random.Random(sum(map(ord, name)))
    budget = BUDGET.get(name, BUDGET[None])
    B = BOUND[name]
    quick = args.quick
    t0 = time.time()
    print("%s: %d wedge cells, %d pieces, degree %d" % (name, len(pc.cells), len(pc.polys), spec.degree))

    # known values
    for x, v in KNOWN.get(name, []):
        check(pc.value(x) == v, "%s(%s) = %s, expected %s" % (name, x, pc.value(x), v))
    print("  known values: %d ok" % len(KNOWN.get(name, [])))
    if name == "bcc1":
        t1 = time.time()
        for x, v in KNOWN_BCC3:
            got = bcc3_from_bcc1(pc, x)
            check(got == v, "bcc3(%s) = 2 (bcc1 * bcc1) = %s from the bcc1 pieces, expected %s" % (x, got, v))
        print("  bcc3(0) = 34949/110592 and bcc3(1/2,0,0) = 815287/4423680 as 2 (bcc1 * bcc1), "
              "exactly (%.1f s)" % (time.time() - t1))

    # pieces against the independent evaluators, in all of space
    n = min(20, budget["indep"]) if quick else budget["indep"]
    skipped = 0
    for _ in range(n):
        x = rand_point(rng, B * F(11, 10))
        v = indep(spec, x)
        if v is None:
            skipped += 1
            continue
        check(pc.value(x) == v, "%s: pieces != evaluator at %s" % (name, x))
    if name == "box-linear":
        for _ in range(200):
            x = rand_point(rng, F(6, 5))
            check(pc.value(x) == K.box_linear_library(x), "box-linear: != the library's closed form at %s" % (x,))
    if name == "bcc1":
        terms = K.bcc_spline_terms(1)
        for _ in range(2 if quick else 4):
            x = rand_point(rng, F(1))
            try:
                check(K.bcc_spline_via_tiles(1, x, terms) == pc.value(x), "bcc1: != the tile sum at %s" % (x,))
            except K.NonGeneric:
                skipped += 1
    print("  pieces = exact evaluator at %d random rational points (%d on knots, skipped)" % (n, skipped))

    # symmetries of the independent evaluator
    m = 1 if quick else budget["sym_points"]
    group = Q.symmetries()
    if budget.get("generators_only"):
        group = [((1, 0, 2), (1, 1, 1)), ((0, 2, 1), (1, 1, 1)), ((0, 1, 2), (-1, 1, 1))]
    for _ in range(m):
        x = rand_point(rng, B)
        v = indep(spec, x)
        for g in group:
            w = indep(spec, Q.apply(g, x))
            if v is not None and w is not None:
                check(w == v, "%s: not symmetric under %s at %s" % (name, g, x))
    print("  %s at %d points" % ("the 3 generators of the 48 symmetries" if len(group) == 3 else
                                  "48 symmetries", m))

    # partition of unity
    m = 3 if quick else budget["pou"]
    for _ in range(m):
        x = tuple(F(rng.randint(0, 996), 997) for _ in range(3))
        pts = list(lattice_points_near(x, B + 1))
        s = sum(pc.value(tuple(x[i] - p[i] for i in range(3))) for p in pts)
        check(s == 1, "%s: partition of unity gives %s at %s" % (name, s, x))
        gs = [sum(pc.gradient(tuple(x[i] - p[i] for i in range(3)))[t] for p in pts) for t in range(3)]
        check(gs == [0, 0, 0], "%s: gradients sum to %s at %s" % (name, gs, x))
    print("  partition of unity (values and gradients) at %d points" % m)

    check_integral_and_smoothness(name, pc, 0, "discontinuous across some face")

    # gradient unfolding vs exact central differences
    h = F(1, 2 ** 30)
    tried = ok = 0
    for _ in range(40 if quick else budget["diff"]):
        p = rand_point(rng, B, den=10007)
        d = exact_gradient_by_differences(pc, p, h)
        if d is None:
            continue
        tried += 1
        g = pc.gradient(p)
        ok += check(all(abs(d[i] - g[i]) < F(1, 10 ** 12) for i in range(3)),
                    "%s: gradient %s vs differences %s at %s" % (name, g, d, p))
    print("  gradient = exact central differences at %d points" % tried)

    # the generated header as C
    header = os.path.join(generate.HEADERS, "exact_%s.clh" % spec.ident)
    if not args.no_c and shutil.which("gcc"):
        npts = 600 if quick else budget["c_points"]
        pts = [float_point(rng, B * F(21, 20)) for _ in range(npts)]
        # half of them in the wedge near the support, where the pieces are
        pts += [tuple(sorted((abs(v) for v in float_point(rng, B)), reverse=True)) for _ in range(npts // 2)]
        out = run_c(header, spec.ident, pts, tmp)
        if out is not None:
            err = {"vf": 0, "gf": 0, "vd": 0, "gd": 0}
            differ = sum(1 for r in out if r[8] != 1)
            check(differ == 0, "%s: value_gradient differs from value and gradient at %d points" % (name, differ))
            for p, r in zip(pts, out):
                v = pc.value(p)
                g = pc.gradient(p)
                err["vf"] = max(err["vf"], abs(r[0] - v))
                err["vd"] = max(err["vd"], abs(r[4] - v))
                err["gf"] = max(err["gf"], max(abs(r[1 + i] - g[i]) for i in range(3)))
                err["gd"] = max(err["gd"], max(abs(r[5 + i] - g[i]) for i in range(3)))
            tol = {"vf": 1e-6, "gf": 1e-5, "vd": 1e-14, "gd": 1e-13}
            for k in err:
                check(err[k] < tol[k], "%s: generated C error %s = %g" % (name, k, float(err[k])))
            print("  generated C at %d points, max abs error vs the exact pieces: value float %.2g, double %.2g; "
                  "gradient float %.2g, double %.2g" % (len(pts), err["vf"], err["vd"], err["gf"], err["gd"]))
            nind = budget["c_indep"] or len(pts)
            nind = min(nind, 40) if quick else nind
            worst = 0
            for p, r in list(zip(pts, out))[:nind]:
                v = indep(spec, p)
                if v is not None:
                    worst = max(worst, abs(r[4] - v))
            check(worst < 1e-14, "%s: generated C (double) vs the independent evaluator: %g" % (name, worst))
            print("  generated C (double) vs the independent exact evaluator at %d points: max %.2g" % (nind, worst))
        if args.opencl:
            t1 = time.time()
            got, why = run_opencl(header, spec.ident, pts, tmp)
            if got is None:
                check(False, "%s: %s" % (name, why))
            else:
                ev = eg = 0
                for p, r in zip(pts, got):
                    ev = max(ev, abs(r[0] - pc.value(p)))
                    g = pc.gradient(p)
                    eg = max(eg, max(abs(r[1 + i] - g[i]) for i in range(3)))
                check(ev < 1e-6 and eg < 1e-5, "%s: OpenCL errors %g, %g" % (name, ev, eg))
                print("  OpenCL (first device) at %d points, max abs error: value %.2g, gradient %.2g (%.1f s)"
                      % (len(pts), ev, eg, time.time() - t1))
        if shutil.which("clang"):
            good, msg = clang_syntax(header, tmp)
            check(good, "%s: clang -x cl rejects the header:\n%s" % (name, msg[:3000]))
            print("  clang -x cl -cl-std=CL1.2 -fsyntax-only: %s" % ("ok" if good else "FAILED"))

    if args.fft:
        fft_compare(pc, args.fft, rng)
    print("  (%.1f s)" % (time.time() - t0))


def fft_compare(pc, binary, rng):
    name = pc.spec.name
    pts = [tuple(F(rng.randint(0, 2 ** 10), 2 ** 10) * BOUND[name] for _ in range(3)) for _ in range(200)]
    r = subprocess.run([binary, "kernel", "--filter", name, "--table-method", "fft"] +
                       ["%r,%r,%r" % tuple(float(v) for v in p) for p in pts], capture_output=True, text=True)
    if not check(r.returncode == 0, "%s: %s failed: %s" % (name, binary, r.stderr[-2000:])):
        return
    worst = 0.0
    for p, line in zip(pts, r.stdout.splitlines()):
        worst = max(worst, abs(float(line.split()[3]) - float(pc.value(p))))
    check(worst < 5e-3, "%s: the library's FFT table is %g away from the exact kernel" % (name, worst))
    print("  library FFT table (default size) vs exact at %d points: max abs difference %.3g" % (len(pts), worst))


def check_data(name, quick):
    """The data form's evaluator (emit_data.evaluate: the device's fold, grid cube, pruned tree
    and local Horner, on the data rounded to double and to float) against the committed pieces
    evaluated exactly: the global polynomial of the cell that holds the folded point (found by
    its half-spaces, not by the tree)."""
    t0 = time.time()
    doc = emit_data.load(os.path.join(HERE, "pieces_%s.json" % name))
    L = emit_data.layout(doc)
    d = doc["degree"]
    polys = [P.from_json(p["coefficients"]) for p in doc["pieces"]]
    cells = [([(tuple(F(a) for a in h["normal"]), F(h["offset"])) for h in c["halfspaces"]], c["piece"])
             for c in doc["cells"]]
    support = [(tuple(F(a) for a in h["normal"]), F(h["offset"])) for h in doc["support"]]
    reach = max(F(v[0]) for c in doc["cells"] for v in c["vertices"])
    rng = random.Random(sum(map(ord, name)) + 1)
    n = 150 if quick else 600
    err = {"vd": 0.0, "gd": 0.0, "vf": 0.0, "gf": 0.0}
    inside = 0
    for t in range(n):
        p = float_point(rng, reach * F(21, 20))
        if t % 2:  # half of them in the wedge, near the support's boundary or anywhere in it
            p = tuple(sorted((abs(v) for v in p), reverse=True))
        a = sorted((abs(v) for v in p), reverse=True)
        order = sorted(range(3), key=lambda i: (-abs(p[i]), i))
        exact, grad = F(0), [F(0)] * 3
        if all(dot(nv, a) < c for nv, c in support):
            home = [lab for hs, lab in cells if all(dot(nv, a) <= c for nv, c in hs)]
            if not check(home, "%s: no cell holds %s" % (name, a)):
                continue
            q = polys[home[0]]
            exact = P.evaluate(q, a)
            g = [P.evaluate(P.deriv(q, i), a) for i in range(3)]
            for r in range(3):  # unfold: component order[r] of p is the r-th largest
                i = order[r]
                grad[i] = (1 if p[i] > 0 else -1 if p[i] < 0 else 0) * g[r]
            inside += 1
        for kind in ("d", "f"):
            v, gv = emit_data.evaluate(L, p, kind)
            err["v" + kind] = max(err["v" + kind], abs(v - float(exact)))
            err["g" + kind] = max(err["g" + kind], max(abs(gv[i] - float(grad[i])) for i in range(3)))
    tol = {"vd": 1e-13, "gd": 1e-12, "vf": 1e-6, "gf": 1e-5}
    for k in err:
        check(err[k] < tol[k], "%s: data form error %s = %g" % (name, k, err[k]))
    print("%s data form: degree %d, %d pieces, %d tree nodes under a %d³ grid, %d numbers + %d codes" %
          (name, d, L["pieces"], L["nodes"], L["grid"], len(L["values"]), len(L["codes"])))
    print("  its evaluator (in Python, double arithmetic) at %d points (%d inside), max abs error vs the exact "
          "pieces: value %.2g (double data), %.2g (float data); gradient %.2g, %.2g (%.1f s)" %
          (n, inside, err["vd"], err["vf"], err["gd"], err["gf"], time.time() - t0))


# Random points of check_pointfold with --quick: bcc3's per-neighbour sum evaluates some 90 pieces
# of degree 9 exactly, about a second a point.
POINTFOLD_POINTS = {"bcc3": 4}


def check_pointfold(pc, quick):
    """The point-fold form (pointfold.py), exactly: every case's partition of unity and linear
    reproduction, and f̃ and ∇f̃ against the per-neighbour sum at random rational points, half of
    them within 1/4096 of a case boundary, with random rational samples."""
    t0 = time.time()
    pf = getattr(pc, "pointfold", None) or PF.PointFold(pc)  # generate.write keeps the one it wrote
    name = pc.spec.name
    for case in range(len(pf.cases)):
        for what in PF.case_identities(pf, case):
            check(False, "%s point-fold: %s" % (name, what))
    rng = random.Random(11)
    samples = {}

    def f(p):
        if p not in samples:
            samples[p] = F(rng.randint(-1000, 1000), 997)
        return samples[p]

    n = POINTFOLD_POINTS.get(name, 12) if quick else 200
    mismatches = 0
    for i in range(n):
        u = rand_point(rng, 3)
        near = PF.point_near_case_boundary(pf, rng) if i % 2 else None
        if near is not None:  # put the near-boundary point of R back at a random site and fold
            site = tuple(F(rng.randint(-3, 3)) + (F(1, 2) if i % 4 == 1 else 0) for _ in range(3))
            perm = list(range(3))
            rng.shuffle(perm)
            d = [F(0)] * 3
            for k in range(3):
                d[perm[k]] = near[k] * rng.choice((1, -1))
            u = tuple(site[j] + d[j] for j in range(3))
        a = PF.reconstruct(pf, f, u)
        b = PF.reconstruct_by_neighbours(pc, f, u)
        mismatches += a != b
        check(a == b, "%s point-fold at %s: %s, per neighbour %s" % (name, u, a, b))
    c = pf.counts()
    print("  %-10s point-fold: %d cases, %d stencil samples, %d-%d non-zeros; identities exact; "
          "%d points (half near a case boundary) equal to the per-neighbour sum, values and gradients "
          "(%d mismatches, %.1f s)" % (name, c["cases"], c["stencil"], c["nonzeros_min"], c["nonzeros_max"], n,
                                       mismatches, time.time() - t0))


def check_pointfold_data(pc, quick):
    """The point-fold form as data (emit_pointfold_data.py), as the device reads it: the tree of
    the data against the form's own tree at random rational points of R, and the device's
    evaluation (weights rounded to float, double arithmetic otherwise) against the exact polynomial
    of the case, value and folded gradient, at random points of R (half of them within 1/4096 of
    a case plane) with random samples in [−1, 1]."""
    t0 = time.time()
    name = pc.spec.name
    pf = getattr(pc, "pointfold", None) or PF.PointFold(pc)
    doc = emit_pointfold_data.load(os.path.join(HERE, generate.pointfold_json_name(name)))
    L = emit_pointfold_data.layout(doc)
    rng = random.Random(sum(map(ord, name)) + 7)
    region = [tuple(F(v) for v in vert) for vert in PF.Polytope(PF.REGION).vertices]
    n = 40 if quick else 400
    worst_v = worst_g = 0.0
    for t in range(n):
        near = PF.point_near_case_boundary(pf, rng) if t % 2 else None
        if near is None:
            w = [rng.randint(1, 50) for _ in region]
            near = tuple(sum(F(wi) * v[i] for wi, v in zip(w, region)) / sum(w) for i in range(3))
        case = pf.case_at(near)
        check(emit_pointfold_data.case_of(L, near) == case,
              "%s point-fold data: the tree of the data picks another case at %s" % (name, near))
        samples = [F(rng.randint(-1000, 1000), 1000) for _ in pf.stencil]
        value, grad = emit_pointfold_data.evaluate(L, case, [float(v) for v in near], [float(v) for v in samples])
        poly = {}
        for e, row in pf.cases[case].items():
            c = sum(v * x for v, x in zip(row, samples) if v)
            if c:
                poly[e] = c
        worst_v = max(worst_v, abs(value - float(P.evaluate(poly, near))))
        worst_g = max(worst_g, max(abs(grad[k] - float(P.evaluate(P.deriv(poly, k), near))) for k in range(3)))
    check(worst_v < 1e-6, "%s point-fold data: value %g from the exact polynomial" % (name, worst_v))
    check(worst_g < 1e-5, "%s point-fold data: gradient %g from the exact polynomial" % (name, worst_g))
    print("  %-10s point-fold data: %d numbers + %d codes, %d cases of %d x %d weights; at %d points of R (half near "
          "a case plane) the data's tree picks the form's case and its evaluation (float weights) is within %.2g "
          "in value, %.2g in gradient of the exact polynomial (%.1f s)" %
          (name, len(L["values"]), len(L["codes"]), L["cases"], L["terms"], L["columns"], n, worst_v, worst_g,
           time.time() - t0))


def main():
    ap = argparse.ArgumentParser(description="checks of scripts/exact")
    ap.add_argument("--quick", action="store_true", help="fewer random points")
    ap.add_argument("--no-c", action="store_true", help="skip compiling the generated headers")
    ap.add_argument("--opencl", action="store_true",
                    help="also build and run the headers with the OpenCL implementation (float)")
    ap.add_argument("--fft", metavar="BCCSPLINE", help="also compare with `BCCSPLINE kernel --table-method fft`")
    ap.add_argument("--full", action="store_true",
                    help="re-derive the slow filters too (bcc2: ~7 min; bcc3: ~19 min with --jobs 2)")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes for bcc3's cells with --full")
    ap.add_argument("filters", nargs="*")
    args = ap.parse_args()
    Q.BCC3_RUN.update(jobs=args.jobs)
    if not args.filters:
        args.filters = list(generate.DEFAULT) + [n for n in sorted(SLOW) + generate.DATA_ONLY
                                                 if os.path.exists(os.path.join(HERE, "pieces_%s.json" % n))]
    if "bcc3" in args.filters and not have_flint():
        check(False, "bcc3 needs python-flint (pip install python-flint; scripts/build.sh installs it into build/exact-venv/)")
        args.filters.remove("bcc3")
    t_all = time.time()
    tmp = tempfile.mkdtemp(prefix="exact_check_")
    try:
        t0 = time.time()
        fresh = [n for n in args.filters if (args.full or n not in SLOW) and n not in generate.DATA_ONLY]
        tmp_headers = os.path.join(tmp, "cl_exact")
        tmp_data = os.path.join(tmp, "data")
        built = generate.generate(tmp, tmp_headers, fresh, log=lambda s: print("  generated " + s),
                                  data_dir=tmp_data) if fresh else {}
        for name in args.filters:
            if name in built:
                continue
            if name in generate.DATA_ONLY:
                path = os.path.join(HERE, "pieces_%s.json" % name)
                if check(os.path.exists(path), "%s is missing" % path):
                    built.update(generate.rewrite(tmp, tmp_headers, [name], log=lambda s: None, data_dir=tmp_data))
                    print("  wrote %s's data form from its committed pieces (a data-only filter)" % name)
                continue
            path = os.path.join(HERE, "pieces_%s.json" % name)
            if not check(os.path.exists(path), "%s is missing" % path):
                continue
            # Not re-derived: the committed pieces, written out again (tree, counts, smoothness and
            # header recomputed from them), must give the same files.
            built.update(generate.rewrite(tmp, tmp_headers, [name], log=lambda s: None, data_dir=tmp_data))
            print("  loaded %s from the committed pieces (not re-derived; --full re-derives it)" % name)
        same = True
        for name in args.filters:
            if name in generate.DATA_FORMS + generate.DATA_ONLY:
                a, b = (os.path.join(tmp_data, generate.data_name(name)),
                        os.path.join(generate.DATA, generate.data_name(name)))
                eq = os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
                same &= check(eq, "%s differs from a fresh generation (run generate.py --from-pieces %s)" %
                              (os.path.relpath(b), name))
            if name in generate.POINTFOLD_DATA:
                # The point-fold form re-derived from the committed pieces, and its data emitted
                # again from that JSON: both byte for byte.
                for a, b in ((os.path.join(tmp, generate.pointfold_json_name(name)),
                              os.path.join(HERE, generate.pointfold_json_name(name))),
                             (os.path.join(tmp_data, generate.pointfold_data_name(name)),
                              os.path.join(generate.DATA, generate.pointfold_data_name(name)))):
                    eq = os.path.exists(a) and os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
                    same &= check(eq, "%s differs from a fresh generation (run generate.py --from-pieces %s)" %
                                  (os.path.relpath(b), name))
            if name not in built:
                continue
            header = "exact_%s.clh" % Q.SPECS[name].ident
            pairs = [(os.path.join(tmp, "pieces_%s.json" % name), os.path.join(HERE, "pieces_%s.json" % name))]
            if Q.SPECS[name].header:
                pairs.append((os.path.join(tmp_headers, header), os.path.join(generate.HEADERS, header)))
            if name in generate.POINTFOLD:
                pfh = generate.pointfold_header_name(built[name])
                pfj = generate.pointfold_json_name(name)
                pairs.append((os.path.join(tmp, pfj), os.path.join(HERE, pfj)))
                pairs.append((os.path.join(tmp_headers, pfh), os.path.join(generate.HEADERS, pfh)))
            for a, b in pairs:
                eq = os.path.exists(b) and filecmp.cmp(a, b, shallow=False)
                same &= check(eq, "%s differs from a fresh generation (run generate.py)" % os.path.relpath(b))
        print("regenerated into %s: %s (%.1f s)" % (tmp, "identical" if same else "DIFFERENT", time.time() - t0))
        for name in args.filters:
            if name in built:
                check_filter(built[name], args, tmp)
            if name in built and name in generate.POINTFOLD + generate.POINTFOLD_DATA:
                check_pointfold(built[name], args.quick)
            if name in built and name in generate.POINTFOLD_DATA:
                check_pointfold_data(built[name], args.quick)
            if name in generate.DATA_FORMS + generate.DATA_ONLY:
                check_data(name, args.quick)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("%s (%.1f s)" % ("FAILED: %d" % len(FAILURES) if FAILURES else "all checks passed", time.time() - t_all))
    sys.exit(1 if FAILURES else 0)


if __name__ == "__main__":
    main()
