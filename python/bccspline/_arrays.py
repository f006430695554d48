"""How numpy arrays cross into the library.

float32 arrays in C order cross as they are; anything else real (float64, integers, other
strides) is converted once by ``np.ascontiguousarray(a, dtype=np.float32)``, the one conversion
the package makes. Complex, boolean, object and string arrays are refused rather than cast.
"""

import numpy as np


def as_float32(array, what):
    """The array as float32 in C order (no copy when it already is)."""
    a = np.asarray(array)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{what} must hold real numbers (float or integer dtype), got dtype {a.dtype}")
    # Values beyond float32's range become infinite here; the callers refuse non-finite values
    # with a message of their own, so numpy's overflow warning would only repeat it.
    with np.errstate(over="ignore"):
        return np.ascontiguousarray(a, dtype=np.float32)


def as_points(points):
    """Points as an (n, 3) float32 C-order array of finite coordinates."""
    a = as_float32(points, "points")
    if a.ndim != 2 or a.shape[1] != 3:
        raise ValueError(f"points must be an array of shape (n, 3), got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError("points must be finite (NaN, infinite, or beyond float32's range found)")
    return a


def as_triple(value, what, kind=float):
    """Three numbers (x, y, z) as a tuple, or ValueError naming `what`."""
    try:
        items = tuple(kind(v) for v in value)
    except TypeError:
        raise ValueError(f"{what} must be three numbers (x, y, z), got {value!r}") from None
    if len(items) != 3:
        raise ValueError(f"{what} must be three numbers (x, y, z), got {len(items)}")
    return items
