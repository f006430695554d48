"""Reconstruction at arbitrary points."""

import time

import numpy as np

from . import _core
from ._arrays import as_points
from ._context import check_process, handle_of
from ._volume import check_volume, mirror_planes

_MODES = ("mirror", "nearest", "constant")


def in_pieces(evaluate, points, first=32768, seconds=0.25):
    """evaluate(points) in pieces of about ``seconds`` each, so that Ctrl-C (SIGINT) raises
    KeyboardInterrupt between two pieces, within a second, instead of at the end of a long
    call: the interpreter runs signal handlers only between the compiled calls. The piece
    size starts at ``first`` points and follows the measured rate."""
    n = len(points)
    if n <= first:
        return evaluate(points)
    pieces = []
    start, size = 0, first
    while start < n:
        began = time.perf_counter()
        pieces.append(evaluate(points[start:start + size]))
        start += size
        took = time.perf_counter() - began
        size = int(min(max(size * seconds / max(took, 1e-6), 1024), 4 * size, 1 << 22))
    return np.concatenate(pieces)


def reflect_points(points, lo, hi):
    """Points reflected into [lo, hi] about its ends, in float64: f̃ is symmetric about the
    volume's outermost lattice planes, so the value is the same, and a point given far outside
    keeps its place within a cell where float32 would lose it."""
    p = np.array(points, dtype=np.float64)
    period = 2.0 * (hi - lo)
    flat = period <= 0.0  # a CC axis of one sample: the extension is constant along it
    safe = np.where(flat, 1.0, period)
    r = np.mod(np.fmod(p, safe) - np.fmod(lo, safe), safe)
    r = np.where(r > 0.5 * safe, safe - r, r)
    inside = (p >= lo) & (p <= hi)
    return np.where(inside, p, np.where(flat, lo, np.minimum(lo + r, hi)))


class Reconstructor:
    """f̃(x) = Σ_p c(p) φ((x − p)/h) and ∇f̃ at arbitrary points, on the context's device.

    ``filter``: a name (``"bcc0"`` … ``"bcc5"``, ``"box-linear"``, ``"box-cubic"``, ``"cc0"`` …
    ``"cc3"``) or a Filter of the volume's lattice. ``method``: ``"table"`` (trilinear lookups in a
    kernel table of ``table_size``³, gradients from a derivative table), ``"exact"`` (the exact
    piecewise-polynomial kernel and its gradient; bcc0 … bcc3, box-linear, box-cubic, cc0 … cc3) or
    ``"automatic"`` (exact where it is faster); None is ``"automatic"``, as in the C++ API (the
    CLI's default is ``"table"``). ``prefilter``: ``"none"`` (c = f, the paper's), ``"interp"`` or
    ``"quasi"`` (docs/prefilters.md). ``boundary``: what the coefficients see beyond the faces:
    ``"mirror"`` (the default), the volume mirrored about its outermost lattice planes, or
    ``"extrapolate"``, the samples extended by polynomial extrapolation before the prefilter, so
    that the prefilter keeps its order up to the faces (docs/mathematics.md, "Beyond the faces").
    Either way ``values`` answers points outside the volume by ``mode``.

    The volume is uploaded when the Reconstructor is made; changing the volume's array later does
    not change it.
    """

    __slots__ = ("_handle", "_lo", "_hi")

    def __init__(self, context, filter, volume, method=None, prefilter="none", *, table_size=256, boundary="mirror"):
        self._handle = _core.Reconstructor(handle_of(context), filter, check_volume(volume),
                                           "automatic" if method is None else method, prefilter, int(table_size),
                                           boundary)
        self._lo, self._hi = mirror_planes(volume)

    @classmethod
    def _from_tables(cls, context, tables, volume, prefilter="none", boundary="mirror"):
        """The table method with kernel tables made beforehand (``_core.KernelTables``), which
        many reconstructors may share: the chunks of a volume reconstructed task by task."""
        r = object.__new__(cls)
        r._handle = _core.Reconstructor(handle_of(context), tables, check_volume(volume), prefilter, boundary)
        r._lo, r._hi = mirror_planes(volume)
        return r

    def __reduce__(self):
        raise TypeError("a Reconstructor holds its volume and kernel in an OpenCL context, which cannot travel to "
                        "another process: pickle the Volume (and the filter's name) and make a Reconstructor there")

    @property
    def method(self):
        """The method in use: ``"exact"`` or ``"table"``."""
        return self._handle.method

    @property
    def filter(self):
        return self._handle.filter

    @property
    def prefilter(self):
        return self._handle.prefilter

    @property
    def boundary(self):
        """``"mirror"`` or ``"extrapolate"``."""
        return self._handle.boundary

    def values(self, points, *, mode="mirror", cval=0.0):
        """f̃ at ``points`` (an ``(n, 3)`` array of x, y, z in world coordinates), as an ``(n,)``
        float32 array.

        ``mode`` says what points outside the volume (beyond its outermost lattice planes) get,
        as in ``scipy.ndimage.map_coordinates``: ``"mirror"`` (the default) f̃ of the mirrored
        volume, which the reconstruction reads beyond the faces anyway; ``"nearest"`` f̃ at the
        nearest point of the volume's box; ``"constant"`` ``cval`` (NaN marks them, say).
        Long calls run in pieces, so Ctrl-C stops them within a second."""
        check_mode(mode)
        check_process()
        given = as_points(points)  # the checks every point list gets
        source = np.asarray(points, dtype=np.float64) if np.asarray(points).dtype == np.float64 else given
        if mode == "nearest":
            inside = np.clip(source, self._lo, self._hi)
        else:
            inside = reflect_points(source, self._lo, self._hi)
        values = in_pieces(self._handle.values, as_points(inside))
        if mode == "constant":
            outside = ((source < self._lo) | (source > self._hi)).any(axis=1)
            values[outside] = cval
        return values

    def gradients(self, points):
        """∇f̃ at ``points``, an ``(n, 3)`` float32 array, by either method (the table method's from
        a derivative table at ``table_size``, made on the first call); not for the
        piecewise-constant bcc0 and cc0, whose gradient is zero wherever it exists. Long calls run
        in pieces, so Ctrl-C stops them within a second."""
        check_process()
        return in_pieces(self._handle.gradients, as_points(points))

    def central_differences(self, points, offset):
        """Central differences of f̃ with ``offset`` s (world units) along each axis,
        (f̃(x + s·e_d) − f̃(x − s·e_d)) / 2s, an ``(n, 3)`` float32 array; every filter. The error
        figures' gradients are these at s = h/2 (``volume.spacing / 2``)."""
        check_process()
        s = float(offset)
        return in_pieces(lambda piece: self._handle.central_differences(piece, s), as_points(points))

    def neighbour_counts(self, points):
        """How many lattice points were weighted at each point, an ``(n,)`` int32 array."""
        check_process()
        return in_pieces(self._handle.neighbour_counts, as_points(points))

    def __repr__(self):
        return (f"Reconstructor(filter='{self.filter.name}', method='{self.method}', prefilter='{self.prefilter}', "
                f"boundary='{self.boundary}')")


def check_mode(mode):
    if mode not in _MODES:
        raise ValueError(f"mode must be one of {', '.join(repr(m) for m in _MODES)}, got {mode!r}")


def resample_grid(volume, shape, spacing, origin):
    """The cubic grid of resample(), checked: ``(shape, h, o)`` with shape ``(Z, Y, X)``, spacing
    ``h`` (default the volume's) and origin ``o`` (default the volume's); without a shape, the
    grid that covers the volume's box at that spacing. ``volume`` needs ``spacing``, ``origin``
    and ``box``: a Volume or a bccspline.dask.ChunkedVolume."""
    h = float(volume.spacing if spacing is None else spacing)
    if not h > 0.0 or not np.isfinite(h):
        raise ValueError(f"spacing must be a positive number, got {spacing!r}")
    o = np.asarray(volume.origin if origin is None else origin, dtype=np.float64)
    if o.shape != (3,) or not np.isfinite(o).all():
        raise ValueError(f"origin must be three finite numbers (x, y, z), got {origin!r}")
    if shape is None:
        _, hi = volume.box
        counts = np.floor((np.asarray(hi) - o) / h + 1e-9).astype(np.int64) + 1
        if (counts < 1).any():
            raise ValueError(f"the volume's box lies below origin={tuple(o)}: give shape=(Z, Y, X)")
        shape = (int(counts[2]), int(counts[1]), int(counts[0]))
    try:
        shape = tuple(int(n) for n in shape)
    except TypeError:
        raise ValueError(f"shape must be three whole numbers (Z, Y, X), got {shape!r}") from None
    if len(shape) != 3 or min(shape) < 1:
        raise ValueError(f"shape must be three whole numbers ≥ 1 (Z, Y, X), got {shape!r}")
    return shape, h, o


def resample(volume, filter, shape=None, *, spacing=None, origin=None, method=None, prefilter="none",
             table_size=256, mode="mirror", cval=0.0, context=None, boundary="mirror"):
    """f̃ of ``volume`` reconstructed with ``filter`` on a cubic grid, as a ``(Z, Y, X)`` float32
    array: ``out[k, j, i] = f̃(origin + spacing·(i, j, k))``, the layout of a CC Volume's array
    (``Volume.from_array(out, "cc", spacing, origin)`` makes it one).

    ``spacing`` defaults to the volume's, ``origin`` to its origin, and ``shape`` ``(Z, Y, X)``
    to the grid that covers the volume's box at that spacing (for a CC volume, its own grid).
    ``method``, ``prefilter``, ``table_size`` and ``boundary`` are the Reconstructor's, ``mode`` and ``cval``
    those of Reconstructor.values (for grid points beyond the volume). The grid is reconstructed
    slab by slab, so memory stays bounded and Ctrl-C stops it between slabs."""
    check_volume(volume)
    shape, h, o = resample_grid(volume, shape, spacing, origin)
    nz, ny, nx = shape
    r = Reconstructor(context, filter, volume, method, prefilter, table_size=table_size, boundary=boundary)
    out = np.empty(shape, dtype=np.float32)
    x = o[0] + h * np.arange(nx)
    y = o[1] + h * np.arange(ny)
    slab = max(1, (1 << 20) // (nx * ny))  # about a million points a call
    for k0 in range(0, nz, slab):
        z = o[2] + h * np.arange(k0, min(nz, k0 + slab))
        zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
        points = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1)
        out[k0:k0 + len(z)] = r.values(points, mode=mode, cval=cval).reshape(len(z), ny, nx)
    return out
