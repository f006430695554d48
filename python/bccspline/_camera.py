"""The camera of render(), from the keyword arguments that match bccspline render's options:
projection, position, look_at, up, azimuth, elevation, distance, fov, view_height, placed by the
library's rules for both (bccspline::place_camera, study/camera_placement.hpp)."""

from . import _core
from ._arrays import as_triple

Camera = _core.Camera


def camera_from(camera, frame, projection=None, position=None, look_at=None, up=None, azimuth=None,
                elevation=None, distance=None, fov=None, view_height=None):
    """The Camera of render()'s arguments, placed as bccspline render places it.

    Without a placement: the orbit of the figures (azimuth 30°, elevation 35°, distance 5) around
    the origin, or, with ``frame`` (a volume's box), the view that fits the box. ``position``
    (with ``look_at``, ``up``) places it explicitly; ``azimuth``, ``elevation``, ``distance``
    orbit ``look_at``.
    """
    keywords = dict(projection=projection, position=position, look_at=look_at, up=up, azimuth=azimuth,
                    elevation=elevation, distance=distance, fov=fov, view_height=view_height)
    given = [k for k, v in keywords.items() if v is not None]
    if camera is not None:
        if given:
            raise ValueError(f"camera= and the camera keywords ({', '.join(given)}) both place the camera: give one")
        if not isinstance(camera, Camera):
            raise TypeError(f"camera must be a bccspline.Camera, got {type(camera).__name__}")
        camera.validate()
        return camera

    def triple(value, name):
        return None if value is None else as_triple(value, name)

    def number(value):
        return None if value is None else float(value)

    return _core.place_camera(projection, triple(position, "position"), triple(look_at, "look_at"),
                              triple(up, "up"), number(azimuth), number(elevation), number(distance), number(fov),
                              number(view_height), None if frame is None else tuple(frame))
