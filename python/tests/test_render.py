"""Rendering: the CLI's images pixel for pixel, the angular error, camera keywords, bad input."""

import numpy as np
import pytest

import bccspline


def cli_render(cli, tmp_path, *args):
    out = tmp_path / "cli.exr"
    line = cli("render", *args, "-o", out)
    return bccspline.read_image(out), line


def test_isosurface_and_angular_error_are_the_clis(context, cli, tmp_path):
    volume = bccspline.sample_signal("ml", "bcc", 16, filter="bcc1", context=context)
    rgba, angles = bccspline.render(context, volume, "bcc1", size=(40, 30), error_image=True)
    assert rgba.shape == (30, 40, 4) and rgba.dtype == np.float32 and angles.shape == (30, 40)
    errors = tmp_path / "errors.exr"
    expected, line = cli_render(cli, tmp_path, "--signal", "ml", "--resolution", 16, "--filter", "bcc1",
                                "--size", "40x30", "--error-image", errors)
    np.testing.assert_array_equal(rgba, expected)
    np.testing.assert_array_equal(angles, bccspline.read_image(errors))  # NaN where rays missed, in both
    stats = bccspline.error_statistics(angles)
    assert stats["hits"] == int((rgba[..., 3] > 0).sum()) > 100
    assert f"{stats['hits']} hits, angular error mean {stats['mean_deg']:.3f} deg, p95 {stats['p95_deg']:.3f} deg" in line
    assert np.isnan(angles[rgba[..., 3] == 0]).all() and np.isfinite(angles[rgba[..., 3] > 0]).all()


def test_camera_keywords_are_the_clis_options(context, cli, tmp_path):
    volume = bccspline.sample_signal("gauss", "bcc", 12, filter="bcc3", context=context)
    views = [
        (dict(azimuth=60, elevation=-20, distance=4, fov=40), ["--azimuth", 60, "--elevation", -20, "--distance", 4, "--fov", 40]),
        (dict(projection="orthographic", position=(3, 1, 2), look_at=(0, 0.1, 0), up=(0, 1, 0), view_height=2.5),
         ["--projection", "orthographic", "--position", "3,1,2", "--look-at", "0,0.1,0", "--up", "0,1,0", "--view-height", 2.5]),
    ]
    for keywords, options in views:
        image = bccspline.render(context, volume, "bcc3", size=24, step=0.25, **keywords)
        expected, _ = cli_render(cli, tmp_path, "--signal", "gauss", "--resolution", 12, "--filter", "bcc3",
                                 "--size", 24, "--step", 0.25, *options)
        np.testing.assert_array_equal(image, expected)
    camera = bccspline.Camera(position=(3, 1, 2), up=(0, 0, 1))
    np.testing.assert_array_equal(bccspline.render(context, volume, "bcc3", size=24, camera=camera),
                                  bccspline.render(context, volume, "bcc3", size=24, position=(3, 1, 2)))


def test_dvr_of_data_is_the_clis(context, cli, tmp_path):
    volume = bccspline.downsample_to_bcc(bccspline.sample_signal("gauss", "cc", 20, context=context), context=context)
    path = tmp_path / "gauss.nrrd"
    bccspline.write_volume(volume, path)
    image = bccspline.render(context, volume, "box-cubic", size=(32, 20), mode="dvr", azimuth=10)
    expected, _ = cli_render(cli, tmp_path, "--volume", path, "--filter", "box-cubic", "--size", "32x20",
                             "--mode", "dvr", "--azimuth", 10)
    np.testing.assert_array_equal(image, expected)
    assert image[..., 3].max() > 0.1  # the volume is seen
    transfer = [(0.2, 1, 0.5, 0, 0), (1.0, 1, 1, 1, 0.3)]
    (tmp_path / "tf.txt").write_text("\n".join(" ".join(map(str, row)) for row in transfer))
    np.testing.assert_array_equal(
        bccspline.render(context, volume, "box-cubic", size=16, mode="dvr", transfer=transfer),
        cli_render(cli, tmp_path, "--volume", path, "--filter", "box-cubic", "--size", 16, "--mode", "dvr",
                   "--transfer", tmp_path / "tf.txt")[0])
    iso = bccspline.render(context, volume, "box-cubic", size=16, iso=0.5)
    np.testing.assert_array_equal(iso, cli_render(cli, tmp_path, "--volume", path, "--filter", "box-cubic",
                                                  "--size", 16, "--iso", 0.5)[0])
    # Jittered rays: the CLI's --jitter, reproducible from the seed, another image than without.
    jittered = bccspline.render(context, volume, "box-cubic", size=16, mode="dvr", jitter=7)
    np.testing.assert_array_equal(jittered, cli_render(cli, tmp_path, "--volume", path, "--filter", "box-cubic",
                                                       "--size", 16, "--mode", "dvr", "--jitter", 7)[0])
    np.testing.assert_array_equal(jittered, bccspline.render(context, volume, "box-cubic", size=16, mode="dvr", jitter=7))
    assert not np.array_equal(jittered, bccspline.render(context, volume, "box-cubic", size=16, mode="dvr"))
    with pytest.raises(ValueError, match="jitter must be a whole number"):
        bccspline.render(context, volume, "box-cubic", size=16, mode="dvr", jitter=-1)


def test_extrapolated_boundary_renders_as_the_cli(context, cli, tmp_path):
    volume = bccspline.downsample_to_bcc(bccspline.sample_signal("gauss", "cc", 20, context=context), context=context)
    path = tmp_path / "gauss.nrrd"
    bccspline.write_volume(volume, path)
    image = bccspline.render(context, volume, "bcc2", size=24, mode="dvr", prefilter="quasi", boundary="extrapolate")
    expected, _ = cli_render(cli, tmp_path, "--volume", path, "--filter", "bcc2", "--size", 24, "--mode", "dvr",
                             "--prefilter", "quasi", "--boundary", "extrapolate")
    np.testing.assert_array_equal(image, expected)
    assert image[..., 3].max() > 0.1  # the volume is seen through its own box
    mirrored = bccspline.render(context, volume, "bcc2", size=24, mode="dvr", prefilter="quasi")
    assert not np.array_equal(image, mirrored)  # the faces differ
    with pytest.raises(ValueError, match="unknown boundary rule"):
        bccspline.render(context, volume, "bcc2", size=8, boundary="clamp")


def test_bounds_sample_box_termination_background_and_depth(context):
    volume = bccspline.sample_signal("ml", "bcc", 16, filter="bcc1", context=context)
    rgba = bccspline.render(context, volume, "bcc1", size=32)
    # A signal's bounds are [−1, 1]³, which anchor its samples too: given, the same bytes.
    cube = ((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
    same, depth = bccspline.render(context, volume, "bcc1", size=32, bounds=cube, sample_box=cube, depth=True)
    np.testing.assert_array_equal(same, rgba)
    assert depth.shape == (32, 32) and depth.dtype == np.float32
    assert (np.isnan(depth) == (rgba[..., 3] == 0)).all() and (depth[rgba[..., 3] > 0] > 0).all()
    rgba2, angles, depth2 = bccspline.render(context, volume, "bcc1", size=32, error_image=True, depth=True)
    np.testing.assert_array_equal(depth2, depth)
    assert angles.shape == (32, 32)
    # The background shows where rays miss, with alpha 0.
    red = bccspline.render(context, volume, "bcc1", size=32, background=(1, 0, 0))
    missed = rgba[..., 3] == 0
    assert missed.any()
    np.testing.assert_array_equal(red[missed], np.tile([1, 0, 0, 0], (int(missed.sum()), 1)))
    np.testing.assert_array_equal(red[~missed], rgba[~missed])
    # A part of the frame, the half z ≥ 0, cast on the frame's samples: its DVR is the frame's
    # over the samples it holds, so composited in front of the other half it is the frame.
    halves = [((-1, -1, 0), (1, 1, 1)), ((-1, -1, -1), (1, 1, 0))]
    whole = bccspline.render(context, volume, "bcc1", size=32, mode="dvr", termination=1)
    parts = [bccspline.render(context, volume, "bcc1", size=32, mode="dvr", termination=1, bounds=b,
                              sample_box=cube, depth=True) for b in halves]
    order = np.where(np.nan_to_num(parts[0][1], nan=np.inf) <= np.nan_to_num(parts[1][1], nan=np.inf), 0, 1)
    front = np.where(order[..., None] == 0, parts[0][0], parts[1][0])
    back = np.where(order[..., None] == 0, parts[1][0], parts[0][0])
    composite = front + (1 - front[..., 3:]) * back
    assert whole[..., 3].max() > 0.5
    np.testing.assert_allclose(np.clip(composite, 0, 1), whole, rtol=0, atol=1e-5)
    # Early termination stops a ray sooner: less light behind.
    assert bccspline.render(context, volume, "bcc1", size=32, mode="dvr", termination=0.3)[..., 3].max() < 0.5
    with pytest.raises(ValueError, match="does not hold render bounds"):
        bccspline.render(context, volume, "bcc1", size=8, bounds=cube, sample_box=((0, -1, -1), (1, 1, 1)))
    with pytest.raises(ValueError, match="the sample box is empty or not finite on axis y"):
        bccspline.render(context, volume, "bcc1", size=8, sample_box=((-1, 1, -1), (1, 1, 1)))
    with pytest.raises(ValueError, match=r"bounds must be a box \(lo, hi\)"):
        bccspline.render(context, volume, "bcc1", size=8, bounds=5)
    with pytest.raises(ValueError, match=r"sample_box\[1\] \(hi\) must be three numbers"):
        bccspline.render(context, volume, "bcc1", size=8, sample_box=((0, 0, 0), (1, 1)))
    with pytest.raises(ValueError, match="termination opacity 0 must lie in"):
        bccspline.render(context, volume, "bcc1", size=8, mode="dvr", termination=0)
    with pytest.raises(ValueError, match="background must be three numbers"):
        bccspline.render(context, volume, "bcc1", size=8, background=(1, 0))


def test_bad_render_input(context, tmp_path):
    signal = bccspline.sample_signal("ml", "bcc", 8, filter="bcc1", context=context)
    data = bccspline.Volume.from_array(np.zeros((2, 6, 6, 6), np.float32), "bcc")
    with pytest.raises(ValueError, match="needs iso="):
        bccspline.render(context, data, "bcc1", size=8)
    with pytest.raises(ValueError, match="analytic signal"):
        bccspline.render(context, data, "bcc1", size=8, iso=0.5, error_image=True)
    with pytest.raises(ValueError, match="mode='iso'"):
        bccspline.render(context, signal, "bcc1", size=8, mode="dvr", error_image=True)
    with pytest.raises(ValueError, match="position and azimuth"):
        bccspline.render(context, signal, "bcc1", size=8, position=(3, 0, 0), azimuth=20)
    with pytest.raises(ValueError, match="up needs position"):
        bccspline.render(context, signal, "bcc1", size=8, up=(0, 1, 0))
    with pytest.raises(ValueError, match="both place the camera"):
        bccspline.render(context, signal, "bcc1", size=8, camera=bccspline.Camera(), fov=20)
    with pytest.raises(ValueError, match="projection expects perspective or orthographic, got 'fisheye'"):
        bccspline.render(context, signal, "bcc1", size=8, projection="fisheye")
    with pytest.raises(ValueError, match="image size 0x8 is out of range"):
        bccspline.render(context, signal, "bcc1", size=(0, 8))
    with pytest.raises(ValueError, match="iso|dvr"):
        bccspline.render(context, signal, "bcc1", size=8, mode="mip")
    with pytest.raises(ValueError, match="filter cc3 reconstructs cc data"):
        bccspline.render(context, signal, "cc3", size=8)
    with pytest.raises(ValueError, match=r"shape \(n, 5\)"):
        bccspline.render(context, data, "bcc1", size=8, mode="dvr", transfer=[(0, 1, 1, 1)])
    with pytest.raises(ValueError, match="mode='dvr' only"):
        bccspline.render(context, signal, "bcc1", size=8, transfer=[(0, 1, 1, 1, 0.5)])
    with pytest.raises(OSError, match="missing-tf.txt"):
        bccspline.render(context, data, "bcc1", size=8, mode="dvr", transfer=tmp_path / "missing-tf.txt")


def test_image_files_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    image = rng.uniform(size=(5, 7, 4)).astype(np.float32)
    image[0, 0, 0] = np.nan
    bccspline.write_image(tmp_path / "i.exr", image)
    np.testing.assert_array_equal(bccspline.read_image(tmp_path / "i.exr"), image)
    with pytest.raises(ValueError, match=r"\(height, width\)"):
        bccspline.write_image(tmp_path / "bad.exr", np.zeros(5, np.float32))
    with pytest.raises(bccspline.Error):
        bccspline.write_image(tmp_path / "bad.bmp", image)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["i.exr"]
