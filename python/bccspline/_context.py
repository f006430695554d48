"""OpenCL devices and contexts."""

import logging
import os
import threading

from . import _core

DeviceInfo = _core.DeviceInfo

# The package's log. A call that needs an OpenCL program for the first time in its context
# builds it first (a fraction of a second, up to minutes for the largest exact forms on a CPU
# device); each build is logged at INFO as it starts and when it ends, so that
# logging.basicConfig(level=logging.INFO) shows what a slow first call waits for.
log = logging.getLogger("bccspline")


def _log_build(what, finished, seconds):
    """Called by the extension for each build of a context (Context::set_build_listener)."""
    if finished:
        log.info("built %s in %.2f s", what, seconds)
    else:
        log.info("building %s (on its first use in this context; kept for the calls after it)", what)


# The process whose OpenCL state the package holds: set by the first call that reaches OpenCL.
# An OpenCL platform does not survive fork (PoCL's worker threads stay behind in the parent), so
# a forked child's calls would hang; check_process() refuses them with a message instead.
_opencl_pid = None


def _note_opencl_use():
    global _opencl_pid
    if _opencl_pid is None:
        _opencl_pid = os.getpid()


def check_process():
    """Raises DeviceError in a process forked from one that had used OpenCL."""
    if _opencl_pid is not None and _opencl_pid != os.getpid():
        error = _core.DeviceError(
            f"this process was forked from process {_opencl_pid} after that one had used OpenCL, whose state does "
            "not survive fork (its calls would hang): start worker processes with the 'spawn' or 'forkserver' "
            "method (multiprocessing.get_context(\"spawn\"), concurrent.futures.ProcessPoolExecutor(mp_context=...)), "
            "or start them before the first bccspline call that uses a device")
        error.status = 0
        error.build_log = ""
        raise error


# CL_PLATFORM_NOT_FOUND_KHR: the ICD loader found no driver.
_NO_PLATFORM = -1001
NO_PLATFORM_HELP = (
    "bccspline runs on an OpenCL driver (an ICD) that the system's OpenCL ICD loader finds through "
    "/etc/OpenCL/vendors (or $OCL_ICD_VENDORS); none is installed. For the CPU install PoCL: on Debian or "
    "Ubuntu `apt install pocl-opencl-icd`, on Fedora `dnf install pocl`; for a GPU, its vendor's OpenCL driver")


def _opencl(call, *args):
    """call(*args), with the library's "no OpenCL platform found" told as what to install."""
    try:
        return call(*args)
    except _core.DeviceError as e:
        if getattr(e, "status", None) != _NO_PLATFORM:
            raise
        error = _core.DeviceError(f"no OpenCL platform found: {NO_PLATFORM_HELP}")
        error.status = _NO_PLATFORM
        error.build_log = ""
        raise error from None


def devices():
    """Every OpenCL device of every platform present, as a list of DeviceInfo (name, platform,
    device_index, opencl_version, compute_units, global_memory, max_allocation,
    double_precision, selector). Raises DeviceError when there is no OpenCL platform."""
    check_process()
    _note_opencl_use()
    return _opencl(_core.list_devices)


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
        check_process()
        _note_opencl_use()
        self._handle = _opencl(_core.Context, selector)

    def __reduce__(self):
        # Re-created on the other side on the same device, by its selector: programs and tables
        # are built again there (or read from the cache folder).
        return (Context, (self.device.selector,))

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
        check_process()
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
    check_process()
    return context._handle
