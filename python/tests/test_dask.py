"""bccspline.dask: chunked volumes in Zarr, reconstructed task by task, against one machine."""

import os

import numpy as np
import pytest

import bccspline

dask = pytest.importorskip("dask")
pytest.importorskip("zarr")
from bccspline import dask as bd  # noqa: E402

FILTERS = [f.name for f in bccspline.filters()]


def random_volume(lattice, dims=(11, 9, 10), seed=3, spacing=0.25, origin=(-1.0, -0.75, -1.1)):
    rng = np.random.default_rng(seed)
    shape = ((2,) if lattice == "bcc" else ()) + tuple(reversed(dims))
    return bccspline.Volume.from_array(rng.random(shape, dtype=np.float32), lattice, spacing, origin)


def grid_beyond(volume):
    """A grid of another spacing that starts before the volume and ends past it."""
    h = volume.spacing * 0.7
    origin = np.asarray(volume.origin) - 1.3 * volume.spacing
    return dict(shape=(17, 15, 16), spacing=h, origin=tuple(origin))


@pytest.mark.parametrize("name", FILTERS)
def test_resample_equals_one_machine_for_every_filter(name):
    f = bccspline.Filter(name)
    volume = random_volume(f.lattice)
    grid = grid_beyond(volume)
    expected = bccspline.resample(volume, name, table_size=64, **grid)
    chunked = bd.from_volume(volume, chunks=(4, 5, 3))  # odd chunks, smaller than the halo
    got = bd.resample(chunked, name, chunks=(5, 7, 6), table_size=64, **grid)
    assert got.chunksize == (5, 7, 6)
    np.testing.assert_allclose(got.compute(scheduler="threads"), expected, rtol=0, atol=1e-6)


@pytest.mark.parametrize("name, prefilter, method", [
    ("bcc3", "quasi", None), ("bcc3", "interp", None), ("cc3", "interp", "exact"), ("box-linear", "quasi", "table"),
    ("bcc1", "none", "exact"), ("bcc2", "none", "table")])
def test_resample_with_prefilters_and_methods(name, prefilter, method):
    f = bccspline.Filter(name)
    volume = random_volume(f.lattice, dims=(13, 12, 11))
    grid = grid_beyond(volume)
    expected = bccspline.resample(volume, name, method=method, prefilter=prefilter, table_size=64, **grid)
    got = bd.resample(bd.from_volume(volume, chunks=5), name, chunks=(6, 5, 7), method=method, prefilter=prefilter,
                      table_size=64, **grid).compute()
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)


@pytest.mark.parametrize("mode", ["mirror", "nearest", "constant"])
@pytest.mark.parametrize("name", ["bcc3", "cc3", "box-cubic"])
def test_reconstruct_values_and_gradients_equal_one_machine(name, mode):
    f = bccspline.Filter(name)
    volume = random_volume(f.lattice)
    lo, hi = volume.box
    rng = np.random.default_rng(11)
    span = np.asarray(hi) - np.asarray(lo)
    points = np.asarray(lo) - 0.4 * span + 1.8 * span * rng.random((3000, 3))  # a third outside
    r = bccspline.Reconstructor(None, name, volume, "exact", table_size=64)
    expected = r.values(points, mode=mode, cval=np.nan)
    values, gradients = bd.reconstruct(bd.from_volume(volume, chunks=(3, 4, 5)), name, points, gradients=True,
                                       method="exact", table_size=64, mode=mode, cval=np.nan, chunks=(4, 3, 5))
    np.testing.assert_allclose(values, expected, rtol=0, atol=1e-6)
    planes = [np.asarray(volume.origin), np.asarray(volume.origin) + volume.spacing *
              (np.asarray(volume.dims) - 1 + (0.5 if f.lattice == "bcc" else 0))]
    inside = ((points >= planes[0]) & (points <= planes[1])).all(axis=1)
    if mode == "mirror":
        # ∇ of the mirrored volume: the library's own gradients of its extension, everywhere.
        np.testing.assert_allclose(gradients, r.gradients(points), rtol=0, atol=2e-5)
    elif mode == "nearest":
        np.testing.assert_allclose(gradients, r.gradients(np.clip(points, *planes)), rtol=0, atol=2e-5)
    else:
        np.testing.assert_allclose(gradients[inside], r.gradients(points[inside]), rtol=0, atol=2e-5)
        assert np.isnan(gradients[~inside]).all() and np.isnan(values[~inside]).all()


@pytest.mark.parametrize("zarr_format", [2, 3])
@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_zarr_round_trip_keeps_samples_and_attributes(tmp_path, lattice, zarr_format):
    import zarr
    volume = random_volume(lattice)
    path = tmp_path / "v.zarr"
    bd.to_zarr(volume, path, chunks=(4, 3, 5), zarr_format=zarr_format)
    store = zarr.open_array(str(path), mode="r")
    assert store.metadata.zarr_format == zarr_format
    assert store.chunks == (((2,) if lattice == "bcc" else ()) + (4, 3, 5))
    assert store.attrs["bccspline"] == {"version": 1, "lattice": lattice, "spacing": volume.spacing,
                                        "origin": list(volume.origin)}
    back = bd.open_volume(path)
    assert (back.lattice, back.spacing, back.origin, back.dims) == (lattice, volume.spacing, volume.origin,
                                                                   volume.dims)
    np.testing.assert_array_equal(back.compute().array, volume.array)
    assert not os.path.exists(str(path) + ".partial")
    # Tasks over a store read their cuts from it, one read each, and compute the same bytes as
    # from the Dask array; a volume whose array was replaced reads through the array.
    name = "bcc3" if lattice == "bcc" else "cc3"
    lazy = bd.resample(back, name, chunks=(5, 6, 7), table_size=64)
    reads = [k for k in dict(lazy.__dask_graph__()) if str(k[0] if isinstance(k, tuple) else k).startswith("_read_region")]
    assert len(reads) == lazy.npartitions
    expected = bd.resample(bd.from_volume(volume, chunks=4), name, chunks=(5, 6, 7), table_size=64).compute()
    assert lazy.compute().tobytes() == expected.tobytes()
    back.array = back.array.rechunk(((2,) if lattice == "bcc" else ()) + (3, 3, 3))
    assert bd.resample(back, name, chunks=(5, 6, 7), table_size=64).compute().tobytes() == expected.tobytes()


def test_bad_stores_and_writes_are_refused_clearly(tmp_path):
    import zarr
    with pytest.raises(FileNotFoundError, match="no Zarr store"):
        bd.open_volume(tmp_path / "missing.zarr")
    plain = zarr.open_array(str(tmp_path / "plain.zarr"), mode="w", shape=(2, 4, 4, 4), dtype="float32")
    with pytest.raises(ValueError, match="no 'bccspline' attributes"):
        bd.open_volume(tmp_path / "plain.zarr")
    plain.attrs["bccspline"] = {"version": 7, "lattice": "bcc", "spacing": 1.0, "origin": [0, 0, 0]}
    with pytest.raises(ValueError, match="version 7"):
        bd.open_volume(tmp_path / "plain.zarr")
    plain.attrs["bccspline"] = {"version": 1, "lattice": "bcc", "spacing": 1.0}
    with pytest.raises(ValueError, match="lack origin"):
        bd.open_volume(tmp_path / "plain.zarr")
    plain.attrs["bccspline"] = {"version": 1, "lattice": "cc", "spacing": 1.0, "origin": [0, 0, 0]}
    with pytest.raises(ValueError, match=r"CC volume's array has shape \(Z, Y, X\)"):
        bd.open_volume(tmp_path / "plain.zarr")
    plain.attrs["bccspline"] = {"version": 1, "lattice": "bcc", "spacing": -2.0, "origin": [0, 0, 0]}
    with pytest.raises(ValueError, match="spacing must be a positive number"):
        bd.open_volume(tmp_path / "plain.zarr")
    # An existing store is not overwritten unless asked; a write that fails leaves nothing.
    volume = random_volume("bcc")
    bd.to_zarr(volume, tmp_path / "v.zarr")
    with pytest.raises(FileExistsError):
        bd.to_zarr(volume, tmp_path / "v.zarr")
    (tmp_path / "file").write_text("not a folder")
    with pytest.raises(Exception):
        bd.to_zarr(volume, tmp_path / "file" / "v.zarr")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "plain.zarr", "v.zarr"]
    with pytest.raises(ValueError, match="reconstructs cc data"):
        bd.resample(bd.from_volume(volume), "cc3")
    with pytest.raises(ValueError, match="chunks must be"):
        bd.from_volume(volume, chunks=0)


def test_distributed_processes_give_the_threaded_bytes():
    distributed = pytest.importorskip("distributed")
    volume = random_volume("bcc", dims=(12, 10, 9))
    lazy = bd.resample(bd.from_volume(volume, chunks=5), "bcc3", chunks=8, table_size=64)
    by_table = bd.resample(bd.from_volume(volume, chunks=5), "bcc3", chunks=5, method="table", table_size=64)
    threaded = lazy.compute(scheduler="threads")
    threaded_table = by_table.compute(scheduler="threads")
    frame = bd.render(bd.from_volume(signal_data("bcc"), chunks=13), "bcc3", size=64, mode="dvr", transfer=TRANSFER,
                      table_size=64, jitter=3, compute=False)
    threaded_frame = frame.compute(scheduler="threads")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        on_cluster = client.compute(lazy).result()
        client.run(bd.clear_table_cache)
        table_on_cluster = client.compute(by_table).result()
        caches = client.run(bd.table_cache_info)
        frame_on_cluster = client.compute(frame).result()  # the parts' tables made as they go
    assert on_cluster.tobytes() == threaded.tobytes()
    assert table_on_cluster.tobytes() == threaded_table.tobytes()
    assert frame_on_cluster.tobytes() == threaded_frame.tobytes()
    # Each worker process tabulated bcc3 at most once and lent it to its other tasks.
    assert len(caches) == 2
    assert all(c["made"] <= 1 and c["tables"] in ([], [("bcc3", 64, False)]) for c in caches.values())
    assert sum(c["made"] + c["reused"] for c in caches.values()) == by_table.npartitions


def test_tasks_reuse_the_kernel_table_of_their_process():
    volume = random_volume("bcc", dims=(12, 10, 9))
    bd.clear_table_cache()
    lazy = bd.resample(bd.from_volume(volume, chunks=5), "bcc3", chunks=(6, 5, 7), method="table", table_size=64)
    got = lazy.compute(scheduler="threads")
    info = bd.table_cache_info()
    assert lazy.npartitions > 1
    assert (info["made"], info["reused"]) == (1, lazy.npartitions - 1)
    assert info["tables"] == [("bcc3", 64, False)] and info["bytes"] > 0
    expected = bccspline.resample(volume, "bcc3", method="table", table_size=64)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    # A prefilter reuses the same table (its coefficients are the chunk's), and gradients add the
    # derivative table once; both still equal one machine's table method.
    got = bd.resample(bd.from_volume(volume, chunks=5), "bcc3", chunks=6, method="table", prefilter="quasi",
                      table_size=64).compute(scheduler="sync")
    expected = bccspline.resample(volume, "bcc3", method="table", prefilter="quasi", table_size=64)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-6)
    assert bd.table_cache_info()["made"] == 1
    lo, hi = (np.asarray(b) for b in volume.box)
    points = lo + (hi - lo) * np.random.default_rng(2).random((500, 3))
    values, gradients = bd.reconstruct(volume, "bcc3", points, gradients=True, method="table", table_size=64,
                                       chunks=4, scheduler="sync")
    r = bccspline.Reconstructor(None, "bcc3", volume, "table", table_size=64)
    np.testing.assert_allclose(values, r.values(points), rtol=0, atol=1e-6)
    np.testing.assert_allclose(gradients, r.gradients(points), rtol=0, atol=2e-5)
    info = bd.table_cache_info()
    assert info["made"] == 2 and info["tables"] == [("bcc3", 64, True)]
    bd.clear_table_cache()
    assert bd.table_cache_info() == {"tables": [], "made": 0, "reused": 0, "bytes": 0}
    with pytest.raises(ValueError, match="no derivative table"):
        bd.reconstruct(volume, "bcc0", points, gradients=True, method="table", table_size=64)


# Rendering sort-last ---------------------------------------------------------------------------

# Colour and opacity ramp up through the signal's range, white at the top: shaded colours reach
# past 1 there (the specular term), where a part's clamp would show.
TRANSFER = [(0.25, 0.2, 0.3, 1.0, 0.0), (0.5, 1.0, 0.6, 0.2, 0.12), (0.8, 1.0, 1.0, 1.0, 0.6)]


def signal_data(lattice, resolution=24, origin=(-1.3, -0.9, -1.1)):
    """The Marschner–Lobb signal's samples as a volume of data (no signal attached, so both
    renders frame its box), moved to an awkward origin."""
    signal = bccspline.sample_signal("ml", lattice, resolution)
    return bccspline.Volume.from_array(signal.array, lattice, signal.spacing, origin)


@pytest.mark.parametrize("mode", ["iso", "dvr"])
@pytest.mark.parametrize("name, chunks, jitter", [
    ("cc1", (7, 9, 8), 0), ("bcc1", (13, 12, 14), 5), ("bcc3", (12, 14, 13), 0), ("box-cubic", (13, 15, 12), 9)])
def test_render_equals_one_machine(name, chunks, jitter, mode):
    f = bccspline.Filter(name)
    volume = signal_data(f.lattice)
    # Termination 1: each part's rays then run to their box's end, and the composite is the
    # whole ray's to float rounding (with termination below 1 it may exceed it, by the bound the
    # next test checks).
    keywords = dict(size=64, mode=mode, iso=0.5, transfer=TRANSFER if mode == "dvr" else None, termination=1,
                    jitter=jitter, table_size=64)
    expected = bccspline.render(None, volume, name, **keywords)
    if name == "cc1" and mode == "dvr":
        chunks = (11, 12, 13)  # the precomputed gradient volume's halo
    chunked = bd.from_volume(volume, chunks=chunks)
    got = bd.render(chunked, name, **keywords, scheduler="threads")
    assert got.shape == (64, 64, 4) and got.dtype == np.float32
    assert expected[..., 3].mean() > 0.1  # something is seen
    np.testing.assert_allclose(got, expected, rtol=0, atol=1 / 255)
    if mode == "iso":
        assert ((got[..., 3] > 0) == (expected[..., 3] > 0)).all()  # the same hits


def test_render_with_termination_within_its_bound_and_by_the_given_chunks():
    volume = signal_data("bcc")
    keywords = dict(size=64, mode="dvr", transfer=TRANSFER, table_size=64, background=(0.2, 0.3, 0.4))
    expected = bccspline.render(None, volume, "bcc1", **keywords)  # termination 0.99
    got, depth = bd.render(bd.from_volume(volume, chunks=32), "bcc1", chunks=(11, 13, 12), depth=True, **keywords)
    _, expected_depth = bccspline.render(None, volume, "bcc1", **keywords, depth=True)
    # Each part stops at 0.99 of its own opacity, at or after the point where the whole ray
    # stops: the composite exceeds the whole by at most (1 − 0.99) × the brightest shaded colour
    # (white: ambient 0.12 + diffuse 0.75 + specular 0.35) in colour, 0.01 in opacity; with the
    # background behind, by 0.01 times the larger of that colour and the background's.
    bound = 0.01 * 1.22
    difference = got.astype(np.float64) - expected
    assert np.abs(difference).max() <= bound + 1e-5
    assert difference[..., 3].min() >= -1e-5 and difference[..., 3].max() <= 0.01 + 1e-5
    np.testing.assert_allclose(depth, expected_depth, rtol=0, atol=1e-4)  # the first composited sample
    # Misses show the background.
    missed = expected[..., 3] == 0
    assert missed.any()
    np.testing.assert_allclose(got[missed], np.tile([0.2, 0.3, 0.4, 0.0], (int(missed.sum()), 1)), atol=1e-7)


def test_render_with_a_prefilter_and_bounds_equals_one_machine():
    volume = signal_data("bcc")
    lo, hi = (np.asarray(b) for b in volume.box)
    bounds = (tuple(lo + 0.21 * (hi - lo)), tuple(hi - 0.13 * (hi - lo)))
    keywords = dict(size=64, iso=0.5, prefilter="quasi", bounds=bounds, table_size=64)
    expected = bccspline.render(None, volume, "bcc3", **keywords)
    got = bd.render(bd.from_volume(volume, chunks=(12, 13, 11)), "bcc3", **keywords)
    np.testing.assert_allclose(got, expected, rtol=0, atol=1 / 255)
    lazy = bd.render(bd.from_volume(volume, chunks=12), "bcc3", compute=False, **keywords)
    assert lazy.compute(scheduler="sync").tobytes() == bd.render(bd.from_volume(volume, chunks=12), "bcc3",
                                                                  **keywords).tobytes()


def test_render_dvr_takes_the_one_machine_default_transfer_function():
    # The default is TransferFunction::from_histogram of the whole volume: its histogram is
    # counted chunk by chunk (here over chunks other than the parts'), then the same function.
    volume = signal_data("bcc")
    keywords = dict(size=64, mode="dvr", termination=1, table_size=64)
    expected = bccspline.render(None, volume, "box-cubic", **keywords)
    got = bd.render(bd.from_volume(volume, chunks=(9, 10, 11)), "box-cubic", chunks=(12, 13, 14), **keywords)
    assert expected[..., 3].mean() > 0.05
    np.testing.assert_allclose(got, expected, rtol=0, atol=1 / 255)
    constant = bccspline.Volume.from_array(np.ones((2, 20, 20, 20), np.float32), "bcc")
    with pytest.raises(ValueError, match="the volume is constant"):
        bd.render(constant, "bcc1", size=8, mode="dvr")


def test_render_refuses_small_chunks_and_bad_input():
    volume = signal_data("bcc", resolution=12)
    chunked = bd.from_volume(volume, chunks=5)
    with pytest.raises(ValueError, match="a chunk of 5 cells along x is smaller than the halo of 6 samples"):
        bd.render(chunked, "bcc3", size=8, iso=0.5)
    with pytest.raises(ValueError, match="a chunk of 9 cells along y is smaller than the halo of 11 samples"):
        bd.render(chunked, "bcc3", size=8, iso=0.5, chunks=(8, 9, 10), mode="dvr", transfer=TRANSFER)
    with pytest.raises(ValueError, match="needs iso="):
        bd.render(volume, "bcc3", size=8)
    with pytest.raises(ValueError, match="mode must be 'iso' or 'dvr'"):
        bd.render(volume, "bcc3", size=8, mode="mip")
    with pytest.raises(ValueError, match="reconstructs cc data"):
        bd.render(volume, "cc3", size=8, iso=0.5)
    with pytest.raises(ValueError, match="reach beyond the volume's box"):
        bd.render(volume, "bcc3", size=8, iso=0.5, bounds=((-5, -1, -1), (0, 0, 0)))
    with pytest.raises(ValueError, match="step must be a positive number"):
        bd.render(volume, "bcc3", size=8, iso=0.5, step=0)
    with pytest.raises(ValueError, match="image size 0x8"):
        bd.render(volume, "bcc3", size=(0, 8), iso=0.5, chunks=8)


# CC → BCC, chunk by chunk -----------------------------------------------------------------------

def white_noise_cc(shape=(45, 38, 52), seed=5):
    """White noise: a flat spectrum puts the most weight on the pass band's faces, where the
    ideal kernel's slow tail is, so it is the case the margin serves worst."""
    rng = np.random.default_rng(seed)
    return bccspline.Volume.from_array(rng.standard_normal(shape).astype(np.float32), "cc", 0.5, (0.1, -0.2, 0.3))


def test_downsample_with_a_cut_of_the_whole_period_is_the_global_one():
    volume = white_noise_cc()
    expected = bccspline.downsample_to_bcc(volume, 2)
    # A margin that reaches the whole period on every axis: each task transforms the global
    # FFT's padded grid itself.
    got = bd.downsample_to_bcc(bd.from_volume(volume, chunks=(7, 9, 11)), 2, margin=64, chunks=(5, 6, 7))
    assert (got.lattice, got.spacing, got.origin, got.dims) == ("bcc", 1.0, volume.origin, expected.dims)
    assert got.array.chunksize == (2, 5, 6, 7)
    np.testing.assert_array_equal(got.array.compute(scheduler="threads"), expected.array)


def test_downsample_error_falls_with_the_margin_within_the_measured_bound():
    # White noise 96³ in output chunks of 16³: rows of the table in docs/scaling.md (made by
    # bench/python/dask_downsample_error.py, the same volume), whose figures set the bounds.
    rng = np.random.default_rng(5)
    volume = bccspline.Volume.from_array(rng.standard_normal((96,) * 3).astype(np.float32), "cc")
    expected = bccspline.downsample_to_bcc(volume, 2).array.astype(np.float64)
    chunked = bd.from_volume(volume, chunks=32)

    def rms_error(margin):
        got = bd.downsample_to_bcc(chunked, 2, margin=margin, chunks=16).array.compute(scheduler="threads")
        return np.sqrt(np.mean((got - expected) ** 2) / np.mean(expected ** 2))

    at4, at8 = rms_error(4), rms_error(8)
    assert at4 > at8 > 0.0
    # Measured there (taper half the margin): an rms error of 0.227 of the result's rms at margin 4,
    # 0.178 at 8. The same computation, so only the device's rounding could move them: 2% slack.
    assert at4 < 1.02 * 0.227 and at8 < 1.02 * 0.178


def test_downsample_refuses_bad_input():
    cc = bd.from_volume(white_noise_cc((8, 8, 8)))
    with pytest.raises(ValueError, match="takes a CC volume"):
        bd.downsample_to_bcc(bd.from_volume(random_volume("bcc")))
    for factor in (3, 0, 2.5, True):
        with pytest.raises(ValueError, match="factor must be an even whole number"):
            bd.downsample_to_bcc(cc, factor)
    with pytest.raises(ValueError, match="leaves 1 sample"):
        bd.downsample_to_bcc(cc, 6)
    with pytest.raises(ValueError, match="margin must be"):
        bd.downsample_to_bcc(cc, margin=-1)
    with pytest.raises(ValueError, match="taper must be"):
        bd.downsample_to_bcc(cc, margin=4, taper=5)
