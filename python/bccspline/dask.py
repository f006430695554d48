"""Volumes larger than memory: BCC (or CC) volumes chunked in Zarr and reconstructed with Dask.

``pip install .[dask]`` brings in Dask and Zarr. A :class:`ChunkedVolume` is a Dask array laid
out as :attr:`bccspline.Volume.array` (``(2, Z, Y, X)`` for BCC, ``(Z, Y, X)`` for CC) with the
lattice, spacing and origin beside it. Each task of :func:`resample` and :func:`reconstruct`
cuts from it the samples its points need (their filter's support, plus the prefilter's reach:
``Filter.prefilter_margin``, plus two spacings), so that it computes what one machine computes
from the whole volume: the same values to float32 rounding (the cut volume's origin is another
number), and for the interpolating prefilter to its truncation at 1e-7 of its response. The
mirror extension beyond the faces is applied to the points against the whole volume before they
are cut. Tasks take their samples as arguments, so they run on any Dask scheduler (threads,
processes, ``dask.distributed``); each worker process uses its own default OpenCL context and
keeps the kernel tables its tasks made (:func:`table_cache_info`). :func:`downsample_to_bcc`
puts a CC volume on BCC by the FCC low-pass chunk by chunk, each output chunk from its input
region and a margin: there the result differs from the global FFT's by the ideal kernel's tail
beyond the margin (measured in docs/scaling.md). :func:`render` casts a frame sort-last: each
chunk renders the rays through its own box, with the whole frame's samples, from its samples
and a halo, into premultiplied RGBA and depth, and the parts are composited per pixel in depth
order, two adjacent ones a task in a tree; the image is the one machine's ``bccspline.render``
to float rounding (DVR within the documented bound of its early ray termination, exactly with
``termination=1``).

Storage: :func:`to_zarr` writes a volume as one Zarr array, chunked along Z, Y and X with both
BCC sub-lattices in each chunk, and its attributes ``{"bccspline": {"version": 1, "lattice":
..., "spacing": ..., "origin": [x, y, z]}}``; :func:`open_volume` reads it back. Zarr formats 2
and 3 are read, and either is written (3 by default).
"""

import itertools
import math
import os
import shutil
import threading

import numpy as np

try:
    import dask
    import dask.array as da
    import zarr
except ImportError as missing:  # pragma: no cover - the message is the point
    raise ImportError(
        f"bccspline.dask needs Dask and Zarr ({missing.name} is missing): pip install 'bccspline[dask]' "
        "(or dask[array] and zarr)") from missing

from . import _core
from ._camera import camera_from
from ._context import handle_of
from ._reconstruct import Reconstructor, check_mode, reflect_points, resample_grid
from ._render import _cast, _frame_arguments
from ._volume import Volume, check_volume, mirror_planes

FORMAT_KEY = "bccspline"
FORMAT_VERSION = 1


class ChunkedVolume:
    """Samples on a BCC or CC lattice held as a Dask array (``array``), laid out as
    ``bccspline.Volume.array``: ``(2, Z, Y, X)`` for ``"bcc"``, ``(Z, Y, X)`` for ``"cc"``."""

    __slots__ = ("array", "lattice", "spacing", "origin", "_store")

    def __init__(self, array, lattice, spacing=1.0, origin=(0.0, 0.0, 0.0)):
        if lattice not in ("bcc", "cc"):
            raise ValueError(f"lattice must be 'bcc' or 'cc', got {lattice!r}")
        array = da.asarray(array)
        if lattice == "bcc" and (array.ndim != 4 or array.shape[0] != 2):
            raise ValueError(f"a BCC volume's array has shape (2, Z, Y, X), got {array.shape}")
        if lattice == "cc" and array.ndim != 3:
            raise ValueError(f"a CC volume's array has shape (Z, Y, X), got {array.shape}")
        if min(array.shape) < 1:
            raise ValueError(f"the volume's array is empty: shape {array.shape}")
        if not np.issubdtype(array.dtype, np.number) or np.issubdtype(array.dtype, np.complexfloating):
            raise TypeError(f"a volume's samples are real numbers, got dtype {array.dtype}")
        spacing = float(spacing)
        if not (spacing > 0.0 and math.isfinite(spacing)):
            raise ValueError(f"spacing must be a positive number, got {spacing!r}")
        origin = tuple(float(o) for o in origin)
        if len(origin) != 3 or not all(math.isfinite(o) for o in origin):
            raise ValueError(f"origin must be three finite numbers (x, y, z), got {origin!r}")
        if lattice == "bcc" and array.chunks[0] != (2,):
            array = array.rechunk({0: 2})  # both sub-lattices of a region in one chunk
        self.array = array.astype(np.float32) if array.dtype != np.float32 else array
        self.lattice, self.spacing, self.origin = lattice, spacing, origin
        self._store = None  # (the Zarr array, the Dask array read from it): open_volume's

    @property
    def dims(self):
        """Points per axis of each sub-lattice, ``(X, Y, Z)``."""
        return tuple(reversed(self.array.shape[-3:]))

    @property
    def shape(self):
        return tuple(self.array.shape)

    @property
    def box(self):
        """The box of the samples, ``(lo, hi)``, as ``bccspline.Volume.box``."""
        lo = np.asarray(self.origin)
        return tuple(lo), tuple(lo + self.spacing * (np.asarray(self.dims) - 1.0))

    def compute(self, **kwargs):
        """The whole volume in memory, a ``bccspline.Volume`` (kwargs go to ``dask.compute``)."""
        (samples,) = dask.compute(self.array, **kwargs)
        return Volume.from_array(samples, self.lattice, self.spacing, self.origin)

    def __repr__(self):
        return (f"ChunkedVolume(lattice='{self.lattice}', shape={self.shape}, chunks={self.array.chunksize}, "
                f"spacing={self.spacing}, origin={self.origin})")


def from_array(array, lattice, spacing=1.0, origin=(0.0, 0.0, 0.0), chunks=None):
    """A ChunkedVolume of a Dask (or numpy) array laid out as ``Volume.array``; ``chunks``
    (for Z, Y, X, or one number for all three) rechunks it."""
    volume = ChunkedVolume(array, lattice, spacing, origin)
    if chunks is not None:
        volume.array = volume.array.rechunk(_chunk_spec(volume.lattice, chunks))
    return volume


def from_volume(volume, chunks=64):
    """A ChunkedVolume of an in-memory ``bccspline.Volume`` (its samples are copied once)."""
    if not isinstance(volume, Volume):
        raise TypeError(f"volume must be a bccspline.Volume, got {type(volume).__name__}")
    array = da.from_array(np.array(volume.array), chunks=_chunk_spec(volume.lattice, chunks))
    return ChunkedVolume(array, volume.lattice, volume.spacing, volume.origin)


def _as_chunked(volume):
    if isinstance(volume, ChunkedVolume):
        return volume
    if isinstance(volume, Volume):
        return from_volume(volume)
    raise TypeError(f"volume must be a ChunkedVolume or a bccspline.Volume, got {type(volume).__name__}")


def _chunk_spec(lattice, chunks):
    if np.isscalar(chunks):
        chunks = (int(chunks),) * 3
    chunks = tuple(int(c) for c in chunks)
    if len(chunks) != 3 or min(chunks) < 1:
        raise ValueError(f"chunks must be one whole number or three (Z, Y, X), each ≥ 1, got {chunks!r}")
    return ((2,) + chunks) if lattice == "bcc" else chunks


# Storage --------------------------------------------------------------------------------------

def to_zarr(volume, path, chunks=64, *, zarr_format=3, overwrite=False):
    """Writes a volume (a ChunkedVolume or a ``bccspline.Volume``) to a Zarr array at ``path``,
    chunked ``chunks`` along Z, Y, X (both BCC sub-lattices in each chunk), with the lattice,
    spacing and origin in its attributes. An existing ``path`` is refused unless ``overwrite``;
    a write that fails leaves no store behind."""
    volume = _as_chunked(volume)
    path = os.fspath(path)
    if zarr_format not in (2, 3):
        raise ValueError(f"zarr_format must be 2 or 3, got {zarr_format!r}")
    if os.path.exists(path) and not overwrite:
        raise FileExistsError(f"{path!r} exists: pass overwrite=True to replace it")
    spec = _chunk_spec(volume.lattice, chunks)
    partial = path + ".partial"
    shutil.rmtree(partial, ignore_errors=True)
    try:
        store = zarr.open_array(partial, mode="w", shape=volume.shape, chunks=spec, dtype="float32",
                                zarr_format=zarr_format)
        store.attrs[FORMAT_KEY] = {"version": FORMAT_VERSION, "lattice": volume.lattice,
                                   "spacing": volume.spacing, "origin": list(volume.origin)}
        da.store(volume.array.rechunk(spec), store, lock=False)
    except BaseException:
        shutil.rmtree(partial, ignore_errors=True)
        raise
    if os.path.exists(path):
        shutil.rmtree(path)
    os.replace(partial, path)


def open_volume(path):
    """The ChunkedVolume of a Zarr array written by :func:`to_zarr` (read lazily, chunk by chunk).
    Raises FileNotFoundError for a missing store and ValueError naming what is wrong with one
    that is not such a volume (no or bad attributes, a shape the lattice cannot have)."""
    path = os.fspath(path)
    if not os.path.exists(path):
        raise FileNotFoundError(f"no Zarr store at {path!r}")
    try:
        store = zarr.open_array(path, mode="r")
    except Exception as error:
        raise ValueError(f"{path!r} is not a Zarr array: {error}") from None
    meta = store.attrs.get(FORMAT_KEY)
    if not isinstance(meta, dict):
        raise ValueError(f"{path!r} has no '{FORMAT_KEY}' attributes: not a volume written by bccspline.dask.to_zarr")
    if meta.get("version") != FORMAT_VERSION:
        raise ValueError(f"{path!r}: '{FORMAT_KEY}' attributes of version {meta.get('version')!r}, "
                         f"this package reads version {FORMAT_VERSION}")
    missing = [k for k in ("lattice", "spacing", "origin") if k not in meta]
    if missing:
        raise ValueError(f"{path!r}: the '{FORMAT_KEY}' attributes lack {', '.join(missing)}")
    try:
        volume = ChunkedVolume(da.from_zarr(store), meta["lattice"], meta["spacing"], meta["origin"])
    except (ValueError, TypeError) as error:
        raise ValueError(f"{path!r}: {error}") from None
    if store.dtype == np.float32:
        volume._store = (store, volume.array)
    return volume


def _read_region(store, region):
    """One task: a region of a Zarr array, read in one call (Zarr reads and decodes the chunks it
    spans together)."""
    return np.asarray(store[region], dtype=np.float32)


# Reconstruction -------------------------------------------------------------------------------

def _checked(volume, filter, prefilter, mode):
    """The checks resample and reconstruct share: the mode, the filter's lattice. Returns the
    Filter and the halo: the spacings of samples a point needs beyond its own cell (the support,
    the prefilter's reach, and two spacings for the table's band and the sub-lattices' half
    offset)."""
    check_mode(mode)
    return _filter_and_halo(volume, filter, prefilter)


def _filter_and_halo(volume, filter, prefilter):
    """_checked's filter and halo, for a task of any kind."""
    from . import Filter
    f = Filter(filter) if isinstance(filter, str) else filter
    if f.lattice != volume.lattice:
        raise ValueError(f"filter {f.name} reconstructs {f.lattice} data, the volume is {volume.lattice}")
    return f, int(math.ceil(f.support)) + f.prefilter_margin(prefilter) + 2


def _cut(volume, lo_index, hi_index):
    """The samples with index lo_index … hi_index (inclusive, per axis x, y, z, clamped to the
    volume) as a Dask array (or a Delayed read of the volume's store), and the origin of the
    cut."""
    dims = np.asarray(volume.dims)
    lo = np.clip(lo_index, 0, dims - 1)
    hi = np.clip(hi_index, 0, dims - 1)
    region = (slice(lo[2], hi[2] + 1), slice(lo[1], hi[1] + 1), slice(lo[0], hi[0] + 1))
    if volume.lattice == "bcc":
        region = (slice(None),) + region
    origin = tuple(np.asarray(volume.origin) + volume.spacing * lo)
    if volume._store is not None and volume._store[1] is volume.array:
        # Straight from the store: one read per task instead of one per input chunk its halo
        # reaches (up to 27), each of which costs Zarr a round trip through its I/O thread.
        # A Delayed, which the task that takes it receives as its array (a Dask array would be
        # assembled by tasks of its own first).
        return dask.delayed(_read_region, pure=True)(volume._store[0], region), origin
    return volume.array[region], origin


def _points_inside(points, lo, hi, mode):
    """The points reconstruction evaluates for ``mode`` (against the whole volume), and the mask
    of those outside it."""
    outside = ((points < lo) | (points > hi)).any(axis=1)
    if mode == "nearest":
        return np.clip(points, lo, hi), outside
    return reflect_points(points, lo, hi), outside


def _mirror_signs(points, lo, hi):
    """Per point and axis, −1 where the mirror extension reflected the point an odd number of
    times (the gradient of the mirrored volume there is the reflected gradient), else 1."""
    length = hi - lo
    safe = np.where(length > 0.0, length, 1.0)
    odd = np.mod(np.floor((points - lo) / safe), 2.0) == 1.0
    beyond = (points < lo) | (points > hi)
    return np.where(beyond & odd & (length > 0.0), -1.0, 1.0).astype(np.float32)


# The kernel tables of this process, made by the first task that needs them and lent to every
# later one: a task then costs its own samples' upload and reconstruction, not a tabulation (or a
# read of the on-disk cache) of its filter. Keyed by what a table depends on, the filter and the
# table size; the prefilter is not in the key, as its coefficients come from the chunk's samples
# and the same table. One lock: two threads of a worker that both miss make the table once.
_tables = {}
_tables_lock = threading.Lock()
_table_counts = {"made": 0, "reused": 0}


def _kernel_tables(filter, table_size, derivative):
    """The process's tables of ``filter`` at ``table_size`` (with the derivative table when
    ``derivative``), made on the first call."""
    key = (filter, int(table_size))
    with _tables_lock:
        tables = _tables.get(key)
        if tables is None or (derivative and not tables.has_derivative):
            tables = _core.KernelTables(handle_of(None), filter, int(table_size), bool(derivative))
            _tables[key] = tables
            _table_counts["made"] += 1
        else:
            _table_counts["reused"] += 1
        return tables


def table_cache_info():
    """This process's kernel-table cache: ``{"tables": [(filter, table_size, with_derivative), …],
    "made": n, "reused": n, "bytes": n}``, how many tasks made a table and how many reused one.
    On a cluster, ``client.run(bccspline.dask.table_cache_info)`` asks every worker."""
    with _tables_lock:
        return {"tables": sorted((k[0], k[1], t.has_derivative) for k, t in _tables.items()),
                "made": _table_counts["made"], "reused": _table_counts["reused"],
                "bytes": sum(t.bytes for t in _tables.values())}


def clear_table_cache():
    """Drops this process's kernel tables (and zeroes the counts of table_cache_info)."""
    with _tables_lock:
        _tables.clear()
        _table_counts.update(made=0, reused=0)


def _evaluate(samples, lattice, spacing, origin, filter, method, prefilter, table_size, points, what):
    """One task: the cut volume's f̃ (or ∇f̃) at points inside it, with this process's kernel
    table where the table method is the one in use."""
    cut = Volume.from_array(np.asarray(samples), lattice, spacing, origin)
    if _core.resolve_kernel_method(handle_of(None), filter, "automatic" if method is None else method) == "table":
        tables = _kernel_tables(filter, table_size, what == "gradients")
        r = Reconstructor._from_tables(None, tables, cut, prefilter)
    else:
        r = Reconstructor(None, filter, cut, method, prefilter, table_size=table_size)
    if what == "gradients":
        return r.gradients(points)
    return r.values(points)


def _index_range(points, volume, halo):
    """Per axis, the sample indices (inclusive) a set of points needs."""
    t = (points - np.asarray(volume.origin)) / volume.spacing
    return np.floor(t.min(axis=0)).astype(np.int64) - halo, np.ceil(t.max(axis=0)).astype(np.int64) + halo


def _axis_inside(coords, axis, lo, hi, mode):
    """One axis of _points_inside for a tensor grid: the coordinates reconstruction evaluates
    along ``axis`` and the mask of those beyond the volume (both elementwise, so the grid's points
    are the products of these)."""
    points = np.tile(lo, (len(coords), 1))
    points[:, axis] = coords
    inside, _ = _points_inside(points, lo, hi, mode)
    return inside[:, axis], (coords < lo[axis]) | (coords > hi[axis])


def _resample_block(samples, lattice, spacing, origin, filter, method, prefilter, table_size, axes, mode, cval):
    """One task of resample: the block of grid points given per axis (``axes``: for x, y, z the
    coordinates to evaluate and the mask of those beyond the volume), made here so that the
    graph carries three short vectors per block instead of its points."""
    (x, out_x), (y, out_y), (z, out_z) = axes
    zz, yy, xx = np.meshgrid(z, y, x, indexing="ij")
    points = np.stack([xx.ravel(), yy.ravel(), zz.ravel()], axis=1).astype(np.float32)
    values = _evaluate(samples, lattice, spacing, origin, filter, method, prefilter, table_size, points, "values")
    block = values.reshape(len(z), len(y), len(x))
    if mode == "constant":
        outside = out_z[:, None, None] | out_y[None, :, None] | out_x[None, None, :]
        block = np.where(outside, cval, block).astype(np.float32)
    return block


def resample(volume, filter, shape=None, *, spacing=None, origin=None, chunks=64, method=None, prefilter="none",
             table_size=256, mode="mirror", cval=0.0):
    """f̃ of ``volume`` on a cubic grid, as a lazy ``(Z, Y, X)`` float32 Dask array chunked
    ``chunks``: the chunked form of ``bccspline.resample``, with its arguments (``shape``,
    ``spacing``, ``origin`` of the grid; ``method``, ``prefilter``, ``table_size``; ``mode`` and
    ``cval`` for grid points beyond the volume). Each output chunk is one task that reads only
    the input chunks its points reach."""
    volume = _as_chunked(volume)
    f, halo = _checked(volume, filter, prefilter, mode)
    shape, h, o = resample_grid(volume, shape, spacing, origin)
    spec = _chunk_spec("cc", chunks)
    lo, hi = mirror_planes(volume)
    task = dask.delayed(_resample_block, pure=True)
    blocks = []
    for z0 in range(0, shape[0], spec[0]):
        plane = []
        for y0 in range(0, shape[1], spec[1]):
            row = []
            for x0 in range(0, shape[2], spec[2]):
                nz, ny, nx = min(spec[0], shape[0] - z0), min(spec[1], shape[1] - y0), min(spec[2], shape[2] - x0)
                axes = [_axis_inside(o[a] + h * np.arange(s, s + n), a, lo, hi, mode)
                        for a, (s, n) in enumerate(((x0, nx), (y0, ny), (z0, nz)))]
                corners = np.array([[ax[0].min() for ax in axes], [ax[0].max() for ax in axes]])
                samples, cut_origin = _cut(volume, *_index_range(corners, volume, halo))
                block = task(samples, volume.lattice, volume.spacing, cut_origin, f.name, method, prefilter,
                             table_size, axes, mode, np.float32(cval))
                row.append(da.from_delayed(block, shape=(nz, ny, nx), dtype=np.float32))
            plane.append(row)
        blocks.append(plane)
    return da.block(blocks)


def reconstruct(volume, filter, points, *, gradients=False, method=None, prefilter="none", table_size=256,
                mode="mirror", cval=0.0, chunks=64, scheduler=None):
    """f̃ of ``volume`` at ``points`` (an ``(n, 3)`` array, world coordinates), and with
    ``gradients`` also ∇f̃ (an ``(n, 3)`` array; beyond the volume, by ``mode``, the gradient of
    the mirrored volume, of the nearest point, or ``cval``), computed now: the points are sorted into the
    blocks of ``chunks`` samples (Z, Y, X) they fall in, and each block's points are one task on
    the samples they need. ``mode`` and ``cval`` as ``Reconstructor.values``; ``scheduler`` goes
    to ``dask.compute``."""
    volume = _as_chunked(volume)
    f, halo = _checked(volume, filter, prefilter, mode)
    given = np.asarray(points, dtype=np.float64)
    if given.ndim != 2 or given.shape[1] != 3:
        raise ValueError(f"points must be an (n, 3) array of x, y, z, got shape {given.shape}")
    if not np.isfinite(given).all():
        raise ValueError("points must be finite")
    lo, hi = mirror_planes(volume)
    inside, outside = _points_inside(given, lo, hi, mode)
    spec = np.asarray(_chunk_spec("cc", chunks)[::-1])  # x, y, z
    cell = np.floor((inside - np.asarray(volume.origin)) / volume.spacing).astype(np.int64)
    block_of = np.clip(cell, 0, np.asarray(volume.dims) - 1) // spec
    keys, which = np.unique(block_of, axis=0, return_inverse=True)
    which = which.reshape(-1)
    evaluate = dask.delayed(_evaluate, pure=True)
    tasks, members = [], []
    for b in range(len(keys)):
        idx = np.nonzero(which == b)[0]
        mine = inside[idx]
        samples, cut_origin = _cut(volume, *_index_range(mine, volume, halo))
        args = (samples, volume.lattice, volume.spacing, cut_origin, f.name, method, prefilter, table_size,
                mine.astype(np.float32))
        tasks.append((evaluate(*args, "values"), evaluate(*args, "gradients") if gradients else None))
        members.append(idx)
    results = dask.compute(*[t for pair in tasks for t in pair if t is not None], scheduler=scheduler)
    values = np.empty(len(given), dtype=np.float32)
    grads = np.empty((len(given), 3), dtype=np.float32) if gradients else None
    k = 0
    for idx in members:
        values[idx] = results[k]
        k += 1
        if gradients:
            grads[idx] = results[k]
            k += 1
    if gradients and mode == "mirror":
        grads *= _mirror_signs(given, lo, hi)
    if mode == "constant":
        values[outside] = cval
        if gradients:
            grads[outside] = cval
    return (values, grads) if gradients else values


# CC → BCC by the FCC low-pass, chunk by chunk -------------------------------------------------

def _runs(indices):
    """Consecutive runs of an index array (step +1 or −1) as slices, in order."""
    runs, start, n = [], 0, len(indices)
    while start < n:
        step = int(indices[start + 1] - indices[start]) if start + 1 < n else 1
        step = step if abs(step) == 1 else 1
        end = start + 1
        while end < n and indices[end] - indices[end - 1] == step:
            end += 1
        a, b = int(indices[start]), int(indices[end - 1])
        runs.append(slice(a, b + 1) if step == 1 else slice(a, b - 1 if b > 0 else None, -1))
        start = end
    return runs


def _take(array, axis, indices):
    """array[..., indices, ...] along ``axis`` as a concatenation of slices (a Dask graph that
    reads only the input chunks those slices touch)."""
    parts = []
    for s in _runs(indices):
        key = [slice(None)] * array.ndim
        key[axis] = s
        parts.append(array[tuple(key)])
    return parts[0] if len(parts) == 1 else da.concatenate(parts, axis=axis)


def _lowpass_cut(samples, spacing, origin, factor, taper, keep):
    """One task: the library's FCC low-pass of a cut (periodic over the cut: its lengths are ones
    the FFT transforms unpadded), optionally tapered towards the cut's faces, and the BCC samples
    of the output chunk, ``keep`` a slice per axis (Z, Y, X) of the cut's BCC output."""
    from ._volume import downsample_to_bcc as whole
    cut = np.asarray(samples, dtype=np.float32)
    if taper is not None:
        cut = cut * taper[0][:, None, None] * taper[1][None, :, None] * taper[2][None, None, :]
    out = whole(Volume.from_array(cut, "cc", spacing, origin), factor).array
    return np.ascontiguousarray(out[(slice(None),) + tuple(keep)])


def _taper(length, left, right, width):
    """1 over the middle of a cut, a raised-cosine fall to 0 over the ``width`` samples at each
    face that lie beyond the margin's inner part (left/right: the margin samples on each side)."""
    w = np.ones(length, dtype=np.float32)
    for side, margin in ((0, left), (1, right)):
        n = min(width, margin)
        if n <= 0:
            continue
        ramp = 0.5 - 0.5 * np.cos(np.pi * (np.arange(n) + 0.5) / n)
        if side == 0:
            w[:n] = ramp
        else:
            w[length - n:] = ramp[::-1]
    return w


def downsample_to_bcc(volume, factor=2, *, margin=16, chunks=64, taper=None):
    """A CC volume of spacing H put on a BCC lattice of spacing factor·H, chunk by chunk: the
    chunked form of ``bccspline.downsample_to_bcc`` (the ideal FCC low-pass, a global FFT), as a
    lazy ChunkedVolume of ⌊X/factor⌋ × ⌊Y/factor⌋ × ⌊Z/factor⌋ × 2 samples with the input's origin.

    Each output chunk of ``chunks`` samples (per sub-lattice, Z, Y, X) is one task: the low-pass
    of its input region and ``margin`` input samples more on each side (rounded up to whole
    output spacings and to a length the FFT transforms), cut from the same periodic extension the
    global FFT sees, so that the result differs from the global one only by the ideal kernel's
    tail beyond the margin. Along an axis where the cut would reach the whole period the whole
    period is used, and there the result is the global one. ``taper`` (input samples, at most
    the margin; None: half the margin) fades the cut to 0 over that many samples at its faces
    with a raised cosine, which keeps the cut's periodic wrap from folding its far face onto
    its near one. How the error falls with the margin, measured: docs/scaling.md; the input a
    task transforms grows as ((factor·chunk + 2·margin) / (factor·chunk))³."""
    volume = _as_chunked(volume)
    if volume.lattice != "cc":
        raise ValueError("downsample_to_bcc takes a CC volume (the volume is bcc)")
    if isinstance(factor, bool) or int(factor) != factor or factor < 2 or factor % 2:
        raise ValueError(f"factor must be an even whole number ≥ 2, got {factor!r}")
    factor = int(factor)
    if isinstance(margin, bool) or int(margin) != margin or margin < 0:
        raise ValueError(f"margin must be a whole number of input samples ≥ 0, got {margin!r}")
    if taper is None:
        taper = int(margin) // 2
    if isinstance(taper, bool) or int(taper) != taper or not 0 <= taper <= margin:
        raise ValueError(f"taper must be a whole number of input samples from 0 to the margin ({margin}), got {taper!r}")
    margin, taper = int(margin), int(taper)
    dims_zyx = volume.array.shape
    out_zyx = tuple(n // factor for n in dims_zyx)
    for axis, n in zip("zyx", out_zyx):
        if n < 2:
            raise ValueError(f"factor {factor} leaves {n} sample(s) along {axis} (the volume has "
                             f"{dims_zyx['zyx'.index(axis)]}); at least 2 per axis are needed")
    spec = _chunk_spec("cc", chunks)
    period = tuple(_core.fft_length_at_least(n) for n in dims_zyx)
    reach = factor * -(-margin // factor)  # the margin in whole output spacings

    def axis_plan(axis, o0, count):
        """(input indices of the cut, the cut's first index, what of its output to keep)."""
        n, p = dims_zyx[axis], period[axis]
        # One cut length per axis, that of a whole chunk (a last, smaller chunk takes more on its
        # far side), so that the tasks share one FFT plan.
        length = _core.fft_length_at_least(factor * spec[axis] + 2 * reach)
        if length >= p:
            start, length = 0, p
        else:
            start = factor * o0 - reach
        wrapped = np.mod(np.arange(start, start + length), p)
        source = np.where(wrapped < n, wrapped, 2 * (n - 1) - wrapped)  # the global padding's mirror
        first = (factor * o0 - start) // factor
        return source, start, slice(first, first + count), length

    taper_cache = {}
    blocks = []
    task = dask.delayed(_lowpass_cut, pure=True)
    for z0 in range(0, out_zyx[0], spec[0]):
        plane = []
        for y0 in range(0, out_zyx[1], spec[1]):
            row = []
            for x0 in range(0, out_zyx[2], spec[2]):
                counts = [min(spec[a], out_zyx[a] - o) for a, o in enumerate((z0, y0, x0))]
                plans = [axis_plan(a, o, c) for a, (o, c) in enumerate(zip((z0, y0, x0), counts))]
                cut = volume.array
                for a, (source, _, _, _) in enumerate(plans):
                    cut = _take(cut, a, source)
                starts = [p[1] for p in plans]
                origin = tuple(volume.origin[i] + volume.spacing * starts[2 - i] for i in range(3))
                windows = None
                if taper:
                    windows = []
                    for a, (source, start, keep, length) in enumerate(plans):
                        whole_period = length == period[a] and start == 0
                        key = (length, 0 if whole_period else taper, factor * keep.start,
                               length - factor * keep.stop)
                        if key not in taper_cache:
                            taper_cache[key] = (np.ones(length, np.float32) if whole_period else
                                                _taper(length, key[2], key[3], taper))
                        windows.append(taper_cache[key])
                values = task(cut, volume.spacing, origin, factor, windows, [p[2] for p in plans])
                row.append(da.from_delayed(values, shape=(2,) + tuple(counts), dtype=np.float32))
            plane.append(row)
        blocks.append(plane)
    array = da.concatenate([da.concatenate([da.concatenate(row, axis=3) for row in plane], axis=2)
                            for plane in blocks], axis=1)
    return ChunkedVolume(array, "bcc", volume.spacing * factor, volume.origin)


# Rendering sort-last ----------------------------------------------------------------------------

def _render_halo(halo, f, step, mode, gradient):
    """The spacings of samples a part of a frame needs beyond its box: reconstruction's ``halo``
    (_filter_and_halo), one step more (an isosurface part marches from the sample before its
    box, and refines a crossing between the two), and the shading gradient's reach: ½ for
    central differences (rounded up), or for the precomputed gradient volume (DVR's default, and
    gradient="precomputed") its stencil's: the support, two spacings for the table's band and
    the half offset, and the quasi-interpolation taps that sharpen it."""
    precomputed = gradient == "precomputed" or (gradient == "automatic" and mode == "dvr")
    reach = int(math.ceil(f.support)) + 2 + f.prefilter_margin("quasi") if precomputed else 1
    return halo + int(math.ceil(step)) + reach


def _part_faces(chunk_starts, n, halo, axis):
    """Per axis, the sample indices of the faces between parts: each chunk's first sample, the
    last sample closing the last part (a chunk of one sample there spans no cells). A last part
    thinner than ``halo`` cells joins the one before it; any other is refused."""
    faces = [int(i) for i in chunk_starts if i < n - 1] + [n - 1]
    if len(faces) > 2 and faces[-1] - faces[-2] < halo:
        del faces[-2]
    widths = np.diff(faces)
    if len(faces) > 2 and widths.min() < halo:
        raise ValueError(f"a chunk of {int(widths.min())} cells along {axis} is smaller than the halo of {halo} "
                         f"samples a part of the frame reads beyond its box (each part casts a whole image and "
                         f"reads its halo): chunk the volume in at least {halo} samples per axis")
    return faces


def _render_part(samples, lattice, spacing, origin, filter, camera, arguments):
    """One task: the part of the frame inside its box (``arguments["bounds"]``), sampled on the
    whole frame's steps, as premultiplied RGBA over black, unclamped, and its depth; with this
    process's kernel table where the render's method is the table."""
    cut = Volume.from_array(np.asarray(samples), lattice, spacing, origin)
    method = _core.resolve_render_method(handle_of(None), filter, arguments["method"], arguments["mode"],
                                         arguments["gradient"])
    tables = _kernel_tables(filter, arguments["table_size"], False) if method == "table" else None
    rgba, _, depth = _cast(None, check_volume(cut), filter, camera, arguments, part=True, tables=tables)
    return rgba, depth


def _bin_counts(block, lo, hi):
    """One task: the histogram of a chunk's samples in the bins TransferFunction::from_histogram
    counts over [lo, hi], the whole volume's extremes, counted by the library (none where those
    are not a finite range: the library refuses such a volume itself)."""
    return np.asarray(_core.histogram_counts(np.asarray(block, dtype=np.float32), lo, hi))


def _histogram_transfer(array):
    """The one-machine default transfer function of a volume of data, the control points of
    TransferFunction::from_histogram over all its samples, from a histogram counted chunk by
    chunk (a Delayed)."""
    lo, hi = (dask.delayed(float)(extreme) for extreme in (array.min(), array.max()))
    counts = [dask.delayed(_bin_counts, pure=True)(block, lo, hi) for block in array.to_delayed().ravel()]
    return dask.delayed(_core.transfer_from_histogram, pure=True)(dask.delayed(sum)(counts), lo, hi)


def _merge(a, b, mode):
    """One task of the composite: two parts whose boxes are adjacent, as one part of their union
    box (premultiplied RGBA over black, unclamped, and depth). Along a ray their chords do not
    overlap, so per pixel the part of the smaller depth lies in front (NaN, nothing there,
    behind): DVR C = C_front + (1 − A_front)·C_back and A likewise, isosurfaces the nearer hit
    (where neither hit, both are misses); the union's depth is the nearer. The union of two
    adjacent boxes of the grid is a box again, so parts merge pairwise along each axis in a tree,
    and no task holds more than two images."""
    (rgba_a, depth_a), (rgba_b, depth_b) = a, b
    a_in_front = ((depth_a <= depth_b) | np.isnan(depth_b))[..., None]
    front = np.where(a_in_front, rgba_a, rgba_b)
    if mode == "dvr":
        front += (1.0 - front[..., 3:]) * np.where(a_in_front, rgba_b, rgba_a)
    return front, np.fmin(depth_a, depth_b)


def _merge_line(parts, merge):
    """The parts of one line of adjacent boxes merged pairwise, neighbours first, into one."""
    while len(parts) > 1:
        parts = [merge(parts[i], parts[i + 1]) if i + 1 < len(parts) else parts[i] for i in range(0, len(parts), 2)]
    return parts[0]


def _merge_grid(grid, merge):
    """A grid of parts ({(ix, iy, iz): part}, a contiguous block of indices) merged into one, line
    by line along z, then y, then x: every merge joins two adjacent boxes."""
    for axis in (2, 1, 0):
        lines = {}
        for index in sorted(grid):
            lines.setdefault(index[:axis] + index[axis + 1:], []).append(grid[index])
        grid = {key[:axis] + (0,) + key[axis:]: _merge_line(line, merge) for key, line in lines.items()}
    (part,) = grid.values()
    return part


def _finish(part, mode, background, with_depth):
    """The composite of all parts as the image: the background behind (DVR C + (1 − A)·b, the
    colour clamped to [0, 1] once; isosurfaces the background where no part hit), and the nearest
    depth with ``with_depth``."""
    rgba, nearest = part
    out = rgba.astype(np.float64)
    background = np.asarray(background, dtype=np.float64)
    if mode == "iso":
        miss = np.isnan(nearest)
        out[miss, :3] = background
        out[miss, 3] = 0.0
    else:
        out[..., :3] = np.clip(out[..., :3] + (1.0 - out[..., 3:]) * background, 0.0, 1.0)
    image = out.astype(np.float32)
    return (image, nearest) if with_depth else image


def render(volume, filter, size=(512, 512), mode="iso", iso=None, camera=None, *, projection=None, position=None,
           look_at=None, up=None, azimuth=None, elevation=None, distance=None, fov=None, view_height=None, step=0.5,
           transfer=None, skipping=True, gradient="automatic", method=None, prefilter="none", table_size=256,
           jitter=0, bounds=None, termination=0.99, background=(0.0, 0.0, 0.0), depth=False, chunks=None,
           scheduler=None, compute=True):
    """One frame of ``volume`` reconstructed with ``filter``, rendered sort-last: the chunked form
    of ``bccspline.render``, with its arguments (``mode``, ``iso``, the camera and its keywords,
    ``step``, ``transfer``, ``skipping``, ``gradient``, ``method``, ``prefilter``,
    ``table_size``, ``jitter``, ``bounds``, ``termination``, ``background``, ``depth``) and its
    default camera, the view that frames the volume's box (or ``bounds``, which must lie inside
    it). Returns the ``(h, w, 4)`` float32 RGBA image, with ``depth=True`` the pair ``(rgba,
    depth)``; with ``compute=False`` a Dask Delayed of it instead (for ``client.compute`` and
    ``distributed.progress``), otherwise computed now (``scheduler`` goes to ``dask.compute``;
    ``dask.diagnostics.ProgressBar`` shows the tasks).

    Each part is one task: a chunk of the volume's samples (``chunks`` samples per axis, Z, Y, X,
    or by default the volume's own chunks) casts the rays through its box, its cells clipped to
    ``bounds``, with the whole frame's samples (the ``sample_box`` of ``bccspline.render``), from
    the samples of its box and a halo (the filter's support, the prefilter's reach, a step, the
    shading gradient's reach), into premultiplied RGBA over black and depth. Tasks of two
    adjacent parts each composite them per pixel by their depths, pairwise along z, y and x in a
    tree, so that no task holds more than two images (DVR front to back, isosurfaces the nearest
    hit), and a last one puts ``background`` behind. An isosurface is the one machine's frame to float
    rounding; so is DVR with ``termination=1``. Each part stops its rays at ``termination`` of its
    own opacity, so with termination below 1 the composite has the whole ray's light and up to
    (1 − termination) × the brightest shaded colour more per channel (1 − termination in alpha):
    the light behind the point where the one-machine ray stops (about 0.012 at the default
    0.99). A volume of data needs ``iso`` in mode iso; in mode dvr the default transfer function
    is the one machine's, from the histogram of the whole volume, counted chunk by chunk first.
    A chunk (but the last of an axis, which joins the one before it) smaller than the halo is
    refused."""
    volume = _as_chunked(volume)
    if mode not in ("iso", "dvr"):
        raise ValueError(f"mode must be 'iso' or 'dvr', got {mode!r}")
    if mode == "iso" and iso is None:
        raise ValueError("mode='iso' needs iso= (the isovalue) for a chunked volume, as for any volume of data")
    step = float(step)
    if not (step > 0.0 and math.isfinite(step)):
        raise ValueError(f"step must be a positive number of spacings, got {step!r}")
    f, halo = _filter_and_halo(volume, filter, prefilter)
    halo = _render_halo(halo, f, step, mode, gradient)
    arguments = _frame_arguments(size, mode, iso, step, transfer, skipping, gradient, method, prefilter, table_size,
                                 jitter, bounds, None, termination, background)
    if mode == "dvr" and transfer is None:
        arguments["transfer"] = _histogram_transfer(volume.array)
    # The parts over black, the background behind their composite.
    background, arguments["background"] = arguments["background"], (0.0, 0.0, 0.0)
    box_lo, box_hi = (np.asarray(b, dtype=np.float64) for b in volume.box)
    whole = arguments["bounds"] or volume.box
    lo, hi = (np.asarray(b, dtype=np.float64) for b in whole)
    if (lo < box_lo).any() or (hi > box_hi).any():
        raise ValueError(f"bounds {whole} reach beyond the volume's box {volume.box}: a chunked render casts rays "
                         "only where it has samples")
    arguments["sample_box"] = (tuple(lo), tuple(hi))
    cam = camera_from(camera, whole, projection=projection, position=position, look_at=look_at, up=up,
                      azimuth=azimuth, elevation=elevation, distance=distance, fov=fov, view_height=view_height)

    # The parts' faces per axis (x, y, z), in world coordinates: both neighbours of a face take
    # the same number, so that the ray caster splits their samples exactly.
    dims = volume.dims
    if chunks is None:
        starts = [np.cumsum((0,) + c[:-1]) for c in reversed(volume.array.chunks[-3:])]
    else:
        starts = [np.arange(0, n, c) for n, c in zip(dims, reversed(_chunk_spec("cc", chunks)))]
    faces = [_part_faces(starts[a], dims[a], halo, "xyz"[a]) for a in range(3)]
    coordinates = [volume.origin[a] + volume.spacing * np.asarray(faces[a], dtype=np.float64) for a in range(3)]
    task = dask.delayed(_render_part, pure=True)
    parts = {}
    for index in itertools.product(*(range(len(axis) - 1) for axis in faces)):  # x, y, z
        part_lo = np.maximum(lo, [coordinates[a][index[a]] for a in range(3)])
        part_hi = np.minimum(hi, [coordinates[a][index[a] + 1] for a in range(3)])
        if (part_lo >= part_hi).any():
            continue  # outside the bounds (the parts inside are a contiguous block of the grid)
        samples, cut_origin = _cut(volume, *_index_range(np.array([part_lo, part_hi]), volume, halo))
        part = dict(arguments, bounds=(tuple(part_lo), tuple(part_hi)))
        parts[index] = task(samples, volume.lattice, volume.spacing, cut_origin, f.name, cam, part)
    merge = dask.delayed(_merge, pure=True)
    whole_frame = _merge_grid(parts, lambda a, b: merge(a, b, mode))
    image = dask.delayed(_finish, pure=True)(whole_frame, mode, background, bool(depth))
    if not compute:
        return image
    (result,) = dask.compute(image, scheduler=scheduler)
    return result
