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
    threaded = lazy.compute(scheduler="threads")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        on_cluster = client.compute(lazy).result()
    assert on_cluster.tobytes() == threaded.tobytes()
