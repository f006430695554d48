"""What Python users expect of a numerical package: objects that pickle and copy, process pools,
Ctrl-C, scipy's conventions for points outside the volume, a grid resampler, Python's words."""

import copy
import inspect
import multiprocessing
import os
import pickle
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import bccspline

from _workers import values_in_worker, values_with_parent_context

scipy_ndimage = pytest.importorskip("scipy.ndimage")


def random_volume(lattice, dims=(8, 9, 10), seed=3, spacing=0.25, origin=(-1.0, -0.5, 0.25)):
    rng = np.random.default_rng(seed)
    x, y, z = dims
    shape = (2, z, y, x) if lattice == "bcc" else (z, y, x)
    return bccspline.Volume.from_array(rng.random(shape, dtype=np.float32), lattice, spacing, origin)


def test_volumes_pickle_and_copy_by_value(context):
    volume = bccspline.sample_signal("ml", "bcc", 8, filter="bcc1", context=context)
    for twin in (pickle.loads(pickle.dumps(volume)), copy.deepcopy(volume), copy.copy(volume)):
        assert twin.lattice == volume.lattice and twin.dims == volume.dims
        assert twin.spacing == volume.spacing and twin.origin == volume.origin and twin.signal == "ml"
        np.testing.assert_array_equal(twin.array, volume.array)
        assert not np.shares_memory(twin.array, volume.array)
    points = np.random.default_rng(1).uniform(-1, 1, (500, 3)).astype(np.float32)
    again = pickle.loads(pickle.dumps(volume))
    np.testing.assert_array_equal(bccspline.Reconstructor(context, "bcc3", again).values(points),
                                  bccspline.Reconstructor(context, "bcc3", volume).values(points))
    data = random_volume("cc")
    assert pickle.loads(pickle.dumps(data)).signal is None


def test_filters_cameras_and_contexts_pickle(context):
    f = bccspline.Filter("box-cubic")
    assert pickle.loads(pickle.dumps(f)) == f and copy.deepcopy(f).name == "box-cubic"
    cam = bccspline.Camera("orthographic", (1.0, 2.0, 3.0), (0.0, 0.5, 0.0), (0.0, 0.0, 1.0), 40.0, 2.5)
    twin = pickle.loads(pickle.dumps(cam))
    assert (twin.projection, tuple(twin.position), tuple(twin.look_at), tuple(twin.up), twin.fov,
            twin.view_height) == ("orthographic", (1.0, 2.0, 3.0), (0.0, 0.5, 0.0), (0.0, 0.0, 1.0), 40.0, 2.5)
    other = pickle.loads(pickle.dumps(context))
    assert other.device.selector == context.device.selector and other.device.name == context.device.name


def test_a_reconstructor_says_why_it_does_not_pickle(context):
    r = bccspline.Reconstructor(context, "bcc1", random_volume("bcc"))
    with pytest.raises(TypeError, match="pickle the Volume"):
        pickle.dumps(r)


def test_a_spawn_pool_gives_the_one_process_results(context):
    volume = random_volume("bcc")
    points = np.random.default_rng(2).uniform(-1.5, 2.5, (300, 3)).astype(np.float32)
    expected = bccspline.Reconstructor(context, "bcc3", volume, method="table").values(points)
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        results = pool.map_async(values_in_worker, [(volume, "bcc3", points)] * 2).get(timeout=300)
    for r in results:
        np.testing.assert_array_equal(r, expected)


def test_a_fork_pool_raises_a_clear_error_instead_of_hanging(context):
    volume = random_volume("cc")
    bccspline.Reconstructor(None, "cc1", volume).values(np.zeros((1, 3)))  # OpenCL in use here
    with multiprocessing.get_context("fork").Pool(1) as pool:
        outcome = pool.map_async(values_with_parent_context, [(volume, "cc1", np.zeros((4, 3)))])
        with pytest.raises(bccspline.DeviceError, match="forked from process .* 'spawn'"):
            outcome.get(timeout=120)


def test_ctrl_c_stops_a_long_call_within_a_second(context):
    volume = bccspline.sample_signal("ml", "bcc", 16, filter="bcc3", context=context)
    r = bccspline.Reconstructor(context, "bcc3", volume, method="exact")
    r.values(np.zeros((64, 3)))  # the program is built before the clock starts
    points = np.random.default_rng(4).uniform(-1, 1, (6_000_000, 3)).astype(np.float32)
    sent = []
    timer = threading.Timer(1.0, lambda: (sent.append(time.perf_counter()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            r.values(points)
        stopped = time.perf_counter()
    finally:
        timer.cancel()
    assert sent, "the call ended before the signal was sent: it is too short to test"
    assert stopped - sent[0] < 1.0


def test_ctrl_c_stops_a_render_frame_within_a_second(context):
    volume = bccspline.sample_signal("ml", "bcc", 24, filter="bcc3", context=context)
    bccspline.render(context, volume, "bcc3", size=(16, 16), mode="dvr", method="exact")  # programs built first
    began = time.perf_counter()
    bccspline.render(context, volume, "bcc3", size=(160, 160), mode="dvr", method="exact")
    band = (time.perf_counter() - began) / 20  # a frame is cast in about 20 bands
    sent = []
    timer = threading.Timer(0.5, lambda: (sent.append(time.perf_counter()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            bccspline.render(context, volume, "bcc3", size=(1600, 1600), mode="dvr", method="exact")
        stopped = time.perf_counter()
    finally:
        timer.cancel()
    assert sent, "the frame ended before the signal was sent: it is too short to test"
    # A 1600² frame's band is 100 times a 160² frame's.
    assert stopped - sent[0] < 1.0 + 100 * band


@pytest.mark.parametrize("mode", ["mirror", "nearest", "constant"])
def test_points_outside_follow_map_coordinates(context, mode):
    # Trilinear (cc1) on a CC volume is scipy's order=1 spline: the same f̃ inside, and the same
    # rule outside for each mode (scipy's "mirror" is the library's extension of CC volumes).
    volume = random_volume("cc", spacing=0.5, origin=(1.0, -2.0, 0.5))
    rng = np.random.default_rng(5)
    index = rng.uniform(-6.0, 16.0, (2000, 3))  # (i, j, k) in samples, many outside, some a period away
    points = np.asarray(volume.origin) + volume.spacing * index
    ours = bccspline.Reconstructor(context, "cc1", volume).values(points, mode=mode, cval=-7.0)
    theirs = scipy_ndimage.map_coordinates(volume.array.astype(np.float64), index[:, ::-1].T, order=1, mode=mode,
                                           cval=-7.0)
    np.testing.assert_allclose(ours, theirs, atol=2e-5)
    if mode == "constant":
        outside = ((index < 0) | (index > np.array(volume.dims) - 1)).any(axis=1)
        assert outside.sum() > 500 and (ours[outside] == -7.0).all()
    with pytest.raises(ValueError, match="mode must be one of"):
        bccspline.Reconstructor(context, "cc1", volume).values(points, mode="wrap")


def test_far_points_keep_their_place_by_reflection(context):
    volume = random_volume("bcc")
    r = bccspline.Reconstructor(context, "bcc1", volume)
    lo = np.asarray(volume.origin)
    hi = lo + volume.spacing * (np.asarray(volume.dims) - 0.5)
    inside = lo + (hi - lo) * np.array([[0.3, 0.6, 0.2]])
    far = inside + 2 * (hi - lo) * 1e6  # a million periods of the mirror extension away: beyond float32
    np.testing.assert_allclose(r.values(far), r.values(inside), atol=1e-6)


def test_resample_is_values_on_the_grid(context):
    volume = random_volume("bcc")
    grid = bccspline.resample(volume, "bcc3", (5, 6, 7), spacing=0.3, origin=(-0.8, -0.2, 0.5), context=context)
    assert grid.shape == (5, 6, 7) and grid.dtype == np.float32
    k, j, i = np.meshgrid(np.arange(5), np.arange(6), np.arange(7), indexing="ij")
    points = np.array([-0.8, -0.2, 0.5]) + 0.3 * np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1)
    expected = bccspline.Reconstructor(context, "bcc3", volume).values(points).reshape(5, 6, 7)
    np.testing.assert_array_equal(grid, expected)
    # By default the grid of a CC volume is its own, and an interpolating filter returns its samples.
    cc = random_volume("cc")
    np.testing.assert_allclose(bccspline.resample(cc, "cc1", context=context), cc.array, atol=1e-6)
    with pytest.raises(ValueError, match="shape"):
        bccspline.resample(cc, "cc1", (0, 2, 2), context=context)


def test_render_colours_lie_in_the_unit_interval(context):
    volume = bccspline.sample_signal("ml", "bcc", 16, filter="bcc1", context=context)
    rgba = bccspline.render(context, volume, "bcc1", size=64)
    assert rgba.min() >= 0.0 and rgba.max() <= 1.0 and rgba[..., 3].max() == 1.0


def test_filter_value_takes_arrays_and_speaks_python():
    f = bccspline.Filter("bcc1")
    points = np.random.default_rng(6).uniform(-1.2, 1.2, (50, 3))
    np.testing.assert_array_equal(f.value(points), [f.value(tuple(p)) for p in points])
    assert isinstance(f.value((0.0, 0.0, 0.0)), float)
    with pytest.raises(ValueError, match=r"shape \(4, 2\)"):
        f.value(np.zeros((4, 2)))
    with pytest.raises(ValueError) as error:
        bccspline.Filter("bcc3").value((0.0, 0.0, 0.0))
    assert 'method="exact"' in str(error.value) and "--" not in str(error.value) and "FFT" not in str(error.value)


def test_out_of_memory_is_a_memory_error(tmp_path):
    assert issubclass(bccspline.OutOfMemory, MemoryError) and issubclass(bccspline.OutOfMemory, bccspline.Error)
    script = (
        "import resource, bccspline\n"
        "resource.setrlimit(resource.RLIMIT_AS, (2_500_000_000, 2_500_000_000))\n"
        "try:\n"
        "    bccspline.sample_signal('ml', 'bcc', 800, filter='bcc1')\n"
        "except MemoryError as e:\n"
        "    print('MemoryError:', e)\n")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert re.search(r"^MemoryError: .*MiB", out.stdout, re.M), out.stdout + out.stderr


def _expand(names):
    """'bcc0 … bcc3, box-linear' → {'bcc0', 'bcc1', 'bcc2', 'bcc3', 'box-linear'}."""
    out = set()
    for part in (p.strip() for p in names.split(",")):
        m = re.fullmatch(r"([a-z]+)(\d) … \1(\d)", part)
        out |= {f"{m[1]}{n}" for n in range(int(m[2]), int(m[3]) + 1)} if m else {part}
    return out


def test_docstrings_list_the_filters_the_code_has():
    exact = {f.name for f in bccspline.filters() if f.has_exact_method}
    listed = re.search(r"kernel and its gradient; ([^)]*)\)", " ".join(bccspline.Reconstructor.__doc__.split()))
    assert _expand(listed[1]) == exact
    every = re.search(r"knows \(([^)]*)\)", " ".join(inspect.getdoc(bccspline.filters).split()))
    assert _expand(every[1]) == {f.name for f in bccspline.filters()}


def test_advice_is_in_pythons_words(context):
    volume = random_volume("bcc")
    with pytest.raises(ValueError) as error:
        bccspline.Reconstructor(context, "bcc5", volume, method="exact")
    assert 'method="table"' in str(error.value) and "--method" not in str(error.value)
