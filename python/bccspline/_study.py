"""The study library: analytic signals, error figures and their measurement points."""

import json

from . import _core
from ._arrays import as_points
from ._context import handle_of


def filters():
    """Every filter the library knows (bcc0 … bcc5, box-linear, box-cubic, cc0 … cc3) as Filter
    objects with their properties: name, lattice, family, order, support (the half-width of the
    support's box, units of h), neighbours (lattice points weighted at a generic point),
    integral, approximation_order, interpolating, piecewise_constant, has_exact_method."""
    return _core.Filter.all()


def signals():
    """The analytic test signals' names: ml, gauss, sphere, linear."""
    return _core.signals()


def signal_values(signal, points):
    """The analytic signal's exact values at ``points`` ((n, 3), converted to float32 as every
    point list is), in double precision: an ``(n,)`` float64 array."""
    return _core.signal_values(signal, as_points(points))


def signal_gradients(signal, points):
    """The analytic signal's exact gradients at ``points``: an ``(n, 3)`` float64 array."""
    return _core.signal_gradients(signal, as_points(points))


def error_points(count=200000, seed=20081):
    """The measurement points of error_figures(): ``count`` points uniform in [−1, 1]³ from
    std::mt19937_64 seeded with ``seed``, an ``(count, 3)`` float32 array."""
    if count < 1:
        raise ValueError(f"count must be at least 1, got {count}")
    return _core.error_points(int(count), int(seed))


def equal_sample_count_resolution(bcc_resolution):
    """M = round(2^(1/3) N): the CC resolution with as many samples as BCC N³×2."""
    return _core.equal_sample_count_resolution(int(bcc_resolution))


def error_figures(signal, filter, resolution, lattice="bcc", *, points=200000, seed=20081, gradient="central",
                  precise=False, prefilter="none", neighbours=None, method=None, table_size=256, context=None):
    """The error figures of one reconstruction, as ``bccspline error --signal S --filter F
    --resolution N --json`` prints them: a dict with the keys signal, lattice, filter,
    resolution, samples, rms, max, grad_mean_deg, grad_p95_deg (and prefilter, gradient,
    precise, neighbours, method where they are not the defaults).

    ``lattice`` must be the filter's (``"cc"`` for cc0 … cc3), as ``--lattice`` confirms it.
    ``resolution`` is N of BCC N³×2 or M of CC M³. The options are the CLI's: ``points``,
    ``seed``, ``gradient`` (``"central"``, ``"analytic"``), ``precise`` (double on the host),
    ``prefilter`` (``"none"``, ``"interp"``, ``"quasi"``), ``neighbours`` (``"table"`` or
    ``"filter"``; the table method only), ``method`` (``None``, as the CLI without --method:
    ``"automatic"``, or ``"table"`` where ``precise`` or ``neighbours`` ask for the table's paths;
    ``"exact"``, ``"automatic"``, ``"table"``), ``table_size``.
    """
    if method is None:
        method = "table" if precise or neighbours is not None else "automatic"
    f = filter if isinstance(filter, _core.Filter) else _core.Filter(filter)
    if lattice not in ("bcc", "cc"):
        raise _core.InvalidArgument(f"unknown lattice '{lattice}' (expected bcc or cc)")
    if f.lattice != lattice:
        raise _core.InvalidArgument(
            f"filter {f.name} reconstructs {f.lattice} data; lattice='{lattice}' needs a {lattice} filter")
    if not 1 <= points <= 50000000:
        raise ValueError(f"points must be between 1 and 50000000, got {points}")
    if gradient not in ("central", "analytic"):
        raise ValueError(f"unknown gradient '{gradient}' (expected central or analytic)")
    if precise and neighbours not in (None, "table"):
        raise ValueError("neighbours applies to the device path; precise=True always sums every point with a non-zero weight")
    if precise and method == "exact":
        raise ValueError("method='exact' applies to the device path; precise=True evaluates the kernel in double on the host")
    if method == "exact" and neighbours is not None:
        raise ValueError("neighbours applies to the table method; method='exact' visits exactly the support's lattice points")
    text = _core.error_figures(handle_of(context), signal, f, int(resolution), int(points), int(seed),
                               gradient == "analytic", bool(precise), prefilter,
                               "table" if neighbours is None else neighbours, method, int(table_size))
    return json.loads(text)
