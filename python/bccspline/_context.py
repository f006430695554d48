"""OpenCL devices and contexts."""

import threading

from . import _core

DeviceInfo = _core.DeviceInfo


def devices():
    """Every OpenCL device of every platform present, as a list of DeviceInfo (name, platform,
    device_index, opencl_version, compute_units, global_memory, max_allocation,
    double_precision, selector). Raises DeviceError when there is no OpenCL platform."""
    return _core.list_devices()


class Context:
    """One OpenCL device with its queue and the programs built for it.

    ``device`` selects it: None (the environment variable BCCSPLINE_DEVICE, else PoCL's CPU
    device, else the first device found), a selector ``"<platform substring>[:<device index or
    name substring>]"`` as the CLI's ``--device`` takes, or a DeviceInfo from devices().

    Programs are built once per context, so keep a context for the work of a session. The GIL is
    released during device work; calls on one context from several threads take turns, threads
    with a context each run side by side.
    """

    __slots__ = ("_handle",)

    def __init__(self, device=None):
        if device is None:
            selector = ""
        elif isinstance(device, DeviceInfo):
            selector = device.selector
        elif isinstance(device, str):
            selector = device
        else:
            raise TypeError(f"device must be None, a selector string or a DeviceInfo, got {type(device).__name__}")
        self._handle = _core.Context(selector)

    @property
    def device(self):
        """The DeviceInfo of the context's device."""
        return self._handle.device

    @property
    def build_seconds(self):
        """Seconds spent building programs and FFT plans so far."""
        return self._handle.build_seconds

    def method_timings(self, filter, measure=False):
        """What method="automatic" chooses by for ``filter`` (a name or a Filter with an exact
        method) on this device, as a dict: ``exact_over_table_random`` and
        ``exact_over_table_ray`` (the exact method's samples/s over the table's; automatic takes
        exact where both are >= 1), ``source`` ("reference": built into the library, measured on
        PoCL's CPU device; "recorded": measured on this device before; "measured": just now),
        and for the filters DVR shades analytically ``dvr_table_over_exact`` (DVR frame seconds
        by the table over those by the exact method; None where none is known) with
        ``dvr_source``. ``measure=True`` measures now and records the figures in the cache
        folder, as ``bccspline calibrate`` does, so that later processes choose by them."""
        return _core.method_timings(self._handle, filter, bool(measure))

    def __repr__(self):
        d = self.device
        return f"Context(device='{d.name}', platform='{d.platform}')"


_default = None
_default_lock = threading.Lock()


def default_context():
    """The context the functions without a ``context`` argument use: Context() made on first use."""
    global _default
    with _default_lock:
        if _default is None:
            _default = Context()
        return _default


def handle_of(context):
    """The compiled context of a Context (or of the default one for None)."""
    if context is None:
        context = default_context()
    if not isinstance(context, Context):
        raise TypeError(f"context must be a bccspline.Context, got {type(context).__name__}")
    return context._handle
