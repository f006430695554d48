"""bccspline: reconstruction and rendering of volume data on the body-centred cubic (BCC) lattice.

numpy in, numpy out, over libbccspline (OpenCL). The page docs/python.md has the API, the axis
conventions of Volume.array and the examples.

Errors are the library's, as Python exceptions: InvalidArgument (a ValueError), FileError (an
OSError), OutOfMemory (a MemoryError) and DeviceError, all bccspline.Error, with the library's
message.
"""

try:
    from . import _core
except ImportError as e:
    if "libOpenCL" not in str(e):
        raise
    # The wheel bundles every library it links except the OpenCL ICD loader, which has to be the
    # system's: it is what finds the system's OpenCL drivers.
    raise ImportError(
        f"{e}: bccspline needs the system's OpenCL ICD loader, libOpenCL.so.1, and an OpenCL driver; on Debian or "
        "Ubuntu `apt install ocl-icd-libopencl1 pocl-opencl-icd` (PoCL, for the CPU), on Fedora "
        "`dnf install ocl-icd pocl`") from e
from ._camera import Camera
from ._context import Context, DeviceInfo, default_context, devices
from ._reconstruct import Reconstructor, resample
from ._render import error_statistics, read_image, render, write_image
from ._study import (equal_sample_count_resolution, error_figures, error_points, filters, signal_gradients,
                     signal_values, signals)
from ._volume import Volume, downsample_to_bcc, downsample_to_cc, read_volume, sample_signal, write_volume

Error = _core.Error
InvalidArgument = _core.InvalidArgument
FileError = _core.FileError
DeviceError = _core.DeviceError
OutOfMemory = _core.OutOfMemory
Filter = _core.Filter

__version__ = _core.__version__

__all__ = [
    "__version__", "Error", "InvalidArgument", "FileError", "DeviceError", "OutOfMemory",
    "DeviceInfo", "devices", "Context", "default_context",
    "Filter", "filters", "signals",
    "Volume", "sample_signal", "read_volume", "write_volume", "downsample_to_bcc", "downsample_to_cc",
    "Reconstructor", "resample",
    "Camera", "render", "error_statistics", "read_image", "write_image",
    "error_figures", "error_points", "signal_values", "signal_gradients", "equal_sample_count_resolution",
]
