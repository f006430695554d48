"""The camera of render(), from the keyword arguments that match bccspline render's options
(host/camera_options.cpp): --projection, --position, --look-at, --up, --azimuth, --elevation,
--distance, --fov, --view-height."""

from . import _core
from ._arrays import as_triple

Camera = _core.Camera

# The figures' view: azimuth 30°, elevation 35°, distance 5 (bccspline::default_camera).
_AZIMUTH, _ELEVATION, _DISTANCE = 30.0, 35.0, 5.0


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
    explicit = position is not None
    if explicit and (azimuth is not None or elevation is not None or distance is not None):
        raise ValueError("position and azimuth/elevation/distance both place the camera: give one or the other")
    if up is not None and not explicit:
        raise ValueError("up needs position (orbit cameras keep z up)")
    c = _core.default_camera()
    default_fov = c.fov
    if fov is not None:
        c.fov = float(fov)
    az = _AZIMUTH if azimuth is None else float(azimuth)
    el = _ELEVATION if elevation is None else float(elevation)
    target = (0.0, 0.0, 0.0) if look_at is None else as_triple(look_at, "look_at")
    if frame is not None and not explicit and distance is None:
        # A volume of any extent and origin: its centre from the distance that fits it. A field
        # of view outside (0°, 180°) frames with the default one and is refused by validate().
        lo, hi = frame
        framed = _core.framing_camera(lo, hi, az, el, c.fov if 0.0 < c.fov < 180.0 else default_fov)
        if look_at is not None:
            framed.position = tuple(p + t - a for p, t, a in zip(framed.position, target, framed.look_at))
            framed.look_at = target
        c.position, c.look_at, c.up, c.view_height = framed.position, framed.look_at, framed.up, framed.view_height
    elif explicit:
        c.position = as_triple(position, "position")
        c.look_at = target
        c.up = (0.0, 0.0, 1.0) if up is None else as_triple(up, "up")
    else:
        o = Camera.orbit(az, el, _DISTANCE if distance is None else float(distance), target)
        c.position, c.look_at, c.up = o.position, o.look_at, o.up
    c.projection = "perspective" if projection is None else projection
    if view_height is not None:
        c.view_height = float(view_height)
    c.validate()
    return c
