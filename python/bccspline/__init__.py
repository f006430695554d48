"""bccspline: reconstruction and rendering of volume data on the body-centred cubic (BCC) lattice.

numpy in, numpy out, over libbccspline (OpenCL). The page docs/python.md has the API, the axis
conventions of Volume.array and the examples.

Errors are the library's, as Python exceptions: InvalidArgument (a ValueError), FileError (an
OSError), OutOfMemory (a MemoryError) and DeviceError, all bccspline.Error, with the library's
message.
"""

from . import _core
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
