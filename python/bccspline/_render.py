"""Ray casting into numpy images."""

import os

import numpy as np

from . import _core, _image_files
from ._arrays import as_float32, as_triple
from ._camera import camera_from
from ._context import handle_of
from ._volume import check_volume


def _transfer_rows(transfer):
    """(transfer rows, transfer file) for the compiled render."""
    if transfer is None:
        return None, None
    if isinstance(transfer, (str, os.PathLike)):
        return None, os.fspath(transfer)
    rows = np.asarray(transfer)
    if rows.dtype.kind not in "fiu":
        raise TypeError(f"transfer must hold real numbers, got dtype {rows.dtype}")
    rows = rows.astype(np.float64)
    if rows.ndim != 2 or rows.shape[1] != 5:
        raise ValueError(f"transfer must be control points (value, r, g, b, opacity), shape (n, 5); got shape {rows.shape}")
    return [tuple(r) for r in rows], None


def _size(size):
    if isinstance(size, int):
        return size, size
    try:
        w, h = size
        return int(w), int(h)
    except (TypeError, ValueError):
        raise ValueError(f"size must be W or (W, H), got {size!r}") from None


def _jitter_seed(jitter):
    seed = int(jitter)
    if seed != jitter or not 0 <= seed < 2 ** 32:
        raise ValueError(f"jitter must be a whole number from 0 (off) to 2**32 - 1, got {jitter!r}")
    return seed


def _box(box, what):
    """A box ``(lo, hi)`` of three numbers each as a pair of tuples, or None; ValueError naming
    ``what`` (the library checks that it is finite and not empty)."""
    if box is None:
        return None
    try:
        lo, hi = box
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a box (lo, hi) of three numbers each, got {box!r}") from None
    return as_triple(lo, f"{what}[0] (lo)"), as_triple(hi, f"{what}[1] (hi)")


def _frame_arguments(size, mode, iso, step, transfer, skipping, gradient, method, prefilter, table_size,
                     jitter, bounds, sample_box, termination, background, boundary="mirror"):
    """render()'s arguments after the volume and the camera, checked, as _cast takes them."""
    width, height = _size(size)
    rows, transfer_file = _transfer_rows(transfer)
    return dict(width=width, height=height, mode=mode, iso=None if iso is None else float(iso), step=float(step),
                transfer=rows, transfer_file=transfer_file, skipping=bool(skipping), gradient=gradient,
                method="automatic" if method is None else method, prefilter=prefilter, boundary=boundary,
                table_size=int(table_size),
                jitter=_jitter_seed(jitter), bounds=_box(bounds, "bounds"), sample_box=_box(sample_box, "sample_box"),
                termination=float(termination), background=as_triple(background, "background"))


def _cast(context, handle, filter, camera, arguments, error_image=False, part=False, tables=None):
    """The compiled frame: ``(rgba, angles or None, depth)``. ``arguments`` from _frame_arguments.
    A ``part`` of a frame, for a compositor in a Dask task, leaves DVR's colour unclamped and is
    cast in one launch (Ctrl-C does not reach a task); ``tables`` a ``_core.KernelTables`` of the
    filter and table size, lent instead of tabulating."""
    return _core.render(handle_of(context), handle, filter, camera, error_image=bool(error_image), clamp=not part,
                        tables=tables, interruptible=not part, **arguments)


def render(context, volume, filter, size=(512, 512), mode="iso", iso=None, camera=None, *, projection=None,
           position=None, look_at=None, up=None, azimuth=None, elevation=None, distance=None, fov=None,
           view_height=None, step=0.5, transfer=None, skipping=True, gradient="automatic", method=None, prefilter="none",
           table_size=256, error_image=False, jitter=0, bounds=None, sample_box=None, termination=0.99,
           background=(0.0, 0.0, 0.0), depth=False, boundary="mirror"):
    """Casts one frame of ``volume`` reconstructed with ``filter``, as ``bccspline render`` does.

    Returns the colour image, an ``(h, w, 4)`` float32 RGBA array in [0, 1] (rows top to bottom; alpha 1
    where a ray hit the isosurface, the accumulated opacity in DVR); with ``error_image=True``
    the pair ``(rgba, angles)``, angles an ``(h, w)`` float32 array of the angle in degrees
    between ∇f̃ and the exact gradient at each hit, NaN where the ray missed (volumes from
    sample_signal in mode ``"iso"`` only; error_statistics() summarises it); with
    ``depth=True`` the depth image after them, ``(rgba, depth)`` or ``(rgba, angles, depth)``:
    an ``(h, w)`` float32 array of the ray distance (from the eye, or from the image plane for
    orthographic views) to the hit, in DVR to the first sample composited, NaN where there is none.

    - ``mode``: ``"iso"`` (the first crossing of ``iso``, shaded) or ``"dvr"``
      (emission–absorption through ``transfer``).
    - ``iso``: the isovalue; an analytic signal's is 0.5, a volume of data needs one in mode iso.
    - ``transfer``: DVR control points ``(value, r, g, b, opacity)``, an (n, 5) array, or the
      path of a transfer-function file (text or JSON, as ``--transfer``); for data the default
      comes from the histogram (``TransferFunction::from_histogram``: transparent background,
      a faint veil, a bright structure).
    - The camera: ``camera`` (a Camera), or the keywords of the CLI's options ``projection``
      (``"perspective"``, ``"orthographic"``), ``position``, ``look_at``, ``up``, ``azimuth``,
      ``elevation``, ``distance``, ``fov``, ``view_height``; by default the figures' view of
      [−1, 1]³ for an analytic signal and the view that frames the volume's box (or
      ``bounds``) for data.
    - ``step`` (units of h), ``skipping`` (empty-space skipping; the image is the same),
      ``gradient`` (``"automatic"``: analytic where it comes with the value, the exact method's
      one pass, for filters of order ≥ 2; otherwise in DVR ``"precomputed"``; central
      differences otherwise; ``"central"``; ``"analytic"``: by the table method from the
      derivative table; ``"precomputed"``: the gradients at the samples, made once per render
      and reconstructed by the filter with the value), ``method`` (how the kernel is evaluated: ``None`` or
      ``"automatic"`` the faster for the mode on the context's device, as bccspline render
      chooses (``Context.method_timings`` says by what);
      ``"exact"``, ``"table"``), ``prefilter`` (``"none"``,
      ``"interp"``, ``"quasi"``), ``boundary`` (``"mirror"`` or ``"extrapolate"``, as the
      Reconstructor's; rays then cross the volume's box by default), ``table_size``, ``jitter`` (a seed: each ray starts a hashed
      fraction of a step later, which removes DVR's banding reproducibly; 0, the default, off).
    - ``bounds``: the box ``(lo, hi)`` (world coordinates) rays are cast through; by default
      the volume's box, [−1, 1]³ for an analytic signal.
    - ``sample_box``: the box ``(lo, hi)`` whose entry anchors the samples: a ray is sampled at
      t0 + k·step·h from its entry t0 (plus the jitter) and casts the k that lie in ``bounds``,
      which it must hold; by default ``bounds``. A part of a frame sets it to the frame's
      bounds and ``bounds`` to its own box, so that its samples are the frame's
      (:func:`bccspline.dask.render` composites such parts).
    - ``termination``: in DVR a ray stops once its opacity reaches this, in (0, 1] (0.99: the
      light behind is at most 1 % of what is left).
    - ``background``: the colour ``(r, g, b)`` behind the volume, where alpha is 0; in DVR the
      colour is the composite over it.

    The GIL is released while the frame is cast.
    """
    handle = check_volume(volume)
    arguments = _frame_arguments(size, mode, iso, step, transfer, skipping, gradient, method, prefilter, table_size,
                                 jitter, bounds, sample_box, termination, background, boundary)
    frame = None if handle.signal is not None else (arguments["bounds"] or volume.box)
    cam = camera_from(camera, frame, projection=projection, position=position, look_at=look_at, up=up,
                      azimuth=azimuth, elevation=elevation, distance=distance, fov=fov, view_height=view_height)
    rgba, angles, depths = _cast(context, handle, filter, cam, arguments, error_image)
    images = (rgba,) + ((angles,) if error_image else ()) + ((depths,) if depth else ())
    return images if len(images) > 1 else rgba


def error_statistics(angles):
    """Statistics of an angular-error image over the pixels whose ray hit: a dict with ``hits``,
    ``mean_deg`` and ``p95_deg`` (the value at rank ⌈0.95·n⌉ of the sorted angles), the numbers
    bccspline render prints."""
    return _core.error_statistics(as_float32(angles, "angles"))


def read_image(path):
    """An image file as float32 ``(h, w)`` or ``(h, w, channels)``; 8-bit files are scaled to
    [0, 1]. PNG and EXR files (the package's own extension reads them in Python, as its wheel is
    built without OpenImageIO); any format OpenImageIO reads where the extension was built with
    it (``bccspline._core.image_files``)."""
    if _core.image_files:
        return _core.read_image(os.fspath(path))
    return _image_files.read_image(os.fspath(path))


def write_image(path, image):
    """Writes ``(h, w)`` or ``(h, w, 1…4)`` values: ``.png`` (8 bits, clamped to [0, 1]) or
    ``.exr`` (32-bit float, NaN kept), through a temporary file renamed when complete."""
    pixels = as_float32(image, "image")
    if _core.image_files:
        _core.write_image(os.fspath(path), pixels)
    else:
        _image_files.write_image(os.fspath(path), pixels)
