"""Volumes: numpy arrays in and out, files, the analytic signals' samples, downsampling."""

import os

import numpy as np

from . import _core
from ._arrays import as_float32, as_triple
from ._context import handle_of


class Volume:
    """Samples on a BCC or CC lattice with spacing h and origin o.

    Axis order of ``array`` (a view of the samples, no copy):

    - CC, shape ``(Z, Y, X)``: ``array[k, j, i]`` is the sample at ``o + h·(i, j, k)``.
    - BCC, shape ``(2, Z, Y, X)``: ``array[s, k, j, i]`` is the sample of sub-lattice s at
      ``o + h·(i + s/2, j + s/2, k + s/2)``; sub-lattice 0 is the cubic lattice through o,
      sub-lattice 1 the cell centres.

    x varies fastest in memory, as in the library and its NRRD files. ``dims`` is ``(X, Y, Z)``,
    the points per axis of each sub-lattice.
    """

    __slots__ = ("_handle",)

    def __init__(self, *args, **kwargs):
        raise TypeError("make a Volume with Volume.from_array, sample_signal, read_volume or a downsample function")

    @classmethod
    def _wrap(cls, handle):
        volume = object.__new__(cls)
        volume._handle = handle
        return volume

    @classmethod
    def from_array(cls, array, lattice, spacing=1.0, origin=(0.0, 0.0, 0.0)):
        """A volume of the samples in ``array``, laid out as the class describes: ``(2, Z, Y, X)``
        for lattice ``"bcc"``, ``(Z, Y, X)`` for ``"cc"``. The samples are copied once into the
        library's storage (converted to float32 first if they are not float32 in C order); they
        must be finite. Raises ValueError for a wrong shape, an unknown lattice, a spacing that
        is not positive, and TypeError for a non-real dtype."""
        samples = as_float32(array, "the volume's array")
        origin = as_triple(origin, "origin")
        return cls._wrap(_core.Volume._from_samples(lattice, samples, float(spacing), origin))

    @property
    def lattice(self):
        """``"bcc"`` or ``"cc"``."""
        return self._handle.lattice

    @property
    def dims(self):
        """Points per axis of each sub-lattice, ``(X, Y, Z)``."""
        return tuple(self._handle.dims)

    @property
    def shape(self):
        """The shape of ``array``: ``(2, Z, Y, X)`` (BCC) or ``(Z, Y, X)`` (CC)."""
        return tuple(self._handle.shape)

    @property
    def size(self):
        """The number of samples (2·X·Y·Z for BCC)."""
        return self._handle.size

    @property
    def spacing(self):
        """The lattice spacing h."""
        return self._handle.spacing

    @property
    def origin(self):
        """The position of sample (0, 0, 0) of sub-lattice 0."""
        return tuple(self._handle.origin)

    @property
    def signal(self):
        """The analytic signal the samples were taken from (sample_signal), None for data."""
        return self._handle.signal

    @property
    def array(self):
        """A numpy view of the samples (float32, C order, writable; no copy): it shares the
        volume's memory and keeps the volume alive."""
        return self._handle.array

    @property
    def box(self):
        """The box of the samples, ``(lo, hi)``: where render() casts rays by default."""
        lo, hi = self._handle.box
        return tuple(lo), tuple(hi)

    def coordinates(self):
        """The position of every sample, an array of ``shape + (3,)`` (float64, x, y, z last)."""
        x, y, z = (np.arange(n, dtype=np.float64) for n in self.dims)
        k, j, i = np.meshgrid(z, y, x, indexing="ij")
        cell = np.stack([i, j, k], axis=-1)
        if self.lattice == "bcc":
            cell = np.stack([cell, cell + 0.5])
        return np.asarray(self.origin) + self.spacing * cell

    def __reduce__(self):
        # By value: the samples (copied), lattice, spacing, origin and signal. pickle, copy and
        # copy.deepcopy go through it, so a copy never shares the original's samples.
        return (_restore_volume, (self.lattice, np.array(self.array), self.spacing, self.origin, self.signal))

    def __repr__(self):
        x, y, z = self.dims
        size = f"{x}x{y}x{z}" + ("x2" if self.lattice == "bcc" else "")
        what = f", signal='{self.signal}'" if self.signal else ""
        return f"Volume({self.lattice} {size}, spacing={self.spacing:g}, origin={self.origin}{what})"


def _restore_volume(lattice, array, spacing, origin, signal):
    samples = as_float32(array, "the volume's array")
    return Volume._wrap(_core.Volume._from_samples(lattice, samples, float(spacing), tuple(origin), signal or ""))


def mirror_planes(volume):
    """The volume's outermost lattice planes per axis, ``(lo, hi)`` as float64 arrays: the
    planes reconstruction mirrors the volume about (docs/mathematics.md, "Beyond the faces");
    for BCC hi is sub-lattice 1's last sample, half a spacing past the box."""
    lo = np.asarray(volume.origin, dtype=np.float64)
    last = np.asarray(volume.dims, dtype=np.float64) - 1.0 + (0.5 if volume.lattice == "bcc" else 0.0)
    return lo, lo + volume.spacing * last


def check_volume(volume):
    if not isinstance(volume, Volume):
        raise TypeError(f"volume must be a bccspline.Volume, got {type(volume).__name__}")
    return volume._handle


def read_volume(path):
    """Reads a volume file as the CLI does, by its extension: ``.nii``/``.nii.gz`` (NIfTI-1, a
    CC volume, origin 0, spacing in millimetres) or ``.nrrd``/``.nhdr`` (BCC or CC, as
    write_volume writes). Raises OSError (FileError) naming the file and the problem."""
    return Volume._wrap(_core.read_volume(os.fspath(path)))


def write_volume(volume, path):
    """Writes a volume as NRRD (the path must end in ``.nrrd``), through a temporary file that is
    renamed onto ``path`` once complete: on failure no file is left behind. Raises ValueError for
    another extension and OSError (FileError) when the file cannot be written."""
    handle = check_volume(volume)
    _core.write_volume(handle, os.fspath(path))


def _filters_of(lattice):
    return [f for f in _core.Filter.all() if f.lattice == lattice]


def sample_signal(name, lattice="bcc", resolution=None, *, filter=None, context=None):
    """An analytic test signal (``"ml"`` Marschner–Lobb, ``"gauss"``, ``"sphere"``,
    ``"linear"``) sampled on the device at resolution N: BCC N³×2 or CC N³ over [−1, 1]³,
    spacing h = 2/N, extended by a margin of whole spacings beyond the cube so that
    reconstruction inside it never reaches the faces' extension.

    The margin is that of ``filter`` when given (exactly the grid ``bccspline reconstruct
    --signal NAME --resolution N --filter F`` samples), else the widest any filter of the
    lattice needs. The volume remembers the signal: render() then measures the angular error
    against its exact gradient. Resolution 2 … 1024.
    """
    if resolution is None:
        raise TypeError("sample_signal needs resolution=N (BCC N³×2 or CC N³ samples over [−1, 1]³)")
    if filter is None:
        if lattice not in ("bcc", "cc"):
            raise _core.InvalidArgument(f"unknown lattice '{lattice}' (expected bcc or cc)")
        filter = max(_filters_of(lattice), key=_core.sampling_margin)
    else:
        filter = filter if isinstance(filter, _core.Filter) else _core.Filter(filter)
        if filter.lattice != lattice:
            raise _core.InvalidArgument(
                f"filter {filter.name} reconstructs {filter.lattice} data; lattice='{lattice}' needs a {lattice} filter")
    return Volume._wrap(_core.sample_signal(handle_of(context), name, filter, int(resolution)))


def downsample_to_bcc(volume, factor=2, *, context=None):
    """A CC volume of spacing H put on a BCC lattice of spacing factor·H (factor even, ≥ 2) by the
    ideal FCC low-pass on the device: ⌊X/factor⌋ × ⌊Y/factor⌋ × ⌊Z/factor⌋ × 2 samples, the same
    origin (docs/volume-files.md)."""
    return Volume._wrap(_core.downsample_to_bcc(handle_of(context), check_volume(volume), int(factor)))


def downsample_to_cc(volume, size, *, context=None):
    """A CC volume resampled to ``size`` = (X', Y', Z') samples over the same extent by the ideal
    low-pass (the spectrum cropped to the target's Nyquist cube), on the device. One spacing
    serves all three axes, so the ratios X/X', Y/Y', Z/Z' must agree (docs/volume-files.md)."""
    if isinstance(size, int):
        size = (size, size, size)
    size = as_triple(size, "size", int)
    return Volume._wrap(_core.downsample_to_cc(handle_of(context), check_volume(volume), size))
