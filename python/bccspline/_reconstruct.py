"""Reconstruction at arbitrary points."""

from . import _core
from ._arrays import as_points
from ._context import handle_of
from ._volume import check_volume


class Reconstructor:
    """f̃(x) = Σ_p c(p) φ((x − p)/h) and ∇f̃ at arbitrary points, on the context's device.

    ``filter``: a name (``"bcc0"`` … ``"bcc5"``, ``"box-linear"``, ``"box-cubic"``, ``"cc0"`` …
    ``"cc3"``) or a Filter of the volume's lattice. ``method``: ``"table"`` (trilinear lookups in a
    kernel table of ``table_size``³, gradients from a derivative table), ``"exact"`` (the exact
    piecewise-polynomial kernel and its gradient; bcc0 … bcc3, the box splines, cc0 … cc3) or
    ``"automatic"`` (exact where it is faster); None is ``"automatic"``, as in the C++ API (the
    CLI's default is ``"table"``). ``prefilter``: ``"none"`` (c = f, the paper's), ``"interp"`` or
    ``"quasi"`` (docs/prefilters.md). Samples outside the volume are clamped to the edge.

    The volume is uploaded when the Reconstructor is made; changing the volume's array later does
    not change it.
    """

    __slots__ = ("_handle",)

    def __init__(self, context, filter, volume, method=None, prefilter="none", *, table_size=256):
        self._handle = _core.Reconstructor(handle_of(context), filter, check_volume(volume),
                                           "automatic" if method is None else method, prefilter, int(table_size))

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

    def values(self, points):
        """f̃ at ``points`` (an ``(n, 3)`` array of x, y, z in world coordinates), as an ``(n,)``
        float32 array."""
        return self._handle.values(as_points(points))

    def gradients(self, points):
        """∇f̃ at ``points``, an ``(n, 3)`` float32 array, by either method (the table method's from
        a derivative table at ``table_size``, made on the first call); not for the
        piecewise-constant bcc0 and cc0, whose gradient is zero wherever it exists."""
        return self._handle.gradients(as_points(points))

    def central_differences(self, points, offset):
        """Central differences of f̃ with ``offset`` s (world units) along each axis,
        (f̃(x + s·e_d) − f̃(x − s·e_d)) / 2s, an ``(n, 3)`` float32 array; every filter. The error
        figures' gradients are these at s = h/2 (``volume.spacing / 2``)."""
        return self._handle.central_differences(as_points(points), float(offset))

    def neighbour_counts(self, points):
        """How many lattice points were weighted at each point, an ``(n,)`` int32 array."""
        return self._handle.neighbour_counts(as_points(points))

    def __repr__(self):
        return f"Reconstructor(filter='{self.filter.name}', method='{self.method}', prefilter='{self.prefilter}')"
