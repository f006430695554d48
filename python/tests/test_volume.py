"""Volumes: arrays in and out, axis order, files, the analytic signals' samples."""

import os

import numpy as np
import pytest

import bccspline

BRAIN = "/usr/share/mricron/templates/ch2.nii.gz"


def bcc_array(dims=(5, 4, 3)):
    x, y, z = dims
    return np.arange(2 * x * y * z, dtype=np.float32).reshape(2, z, y, x) * 0.25 - 3.0


def test_from_array_round_trip_and_layout():
    a = bcc_array()
    v = bccspline.Volume.from_array(a, "bcc", spacing=0.5, origin=(1.0, -2.0, 0.25))
    assert v.lattice == "bcc" and v.dims == (5, 4, 3) and v.shape == (2, 3, 4, 5) and v.size == a.size
    assert v.spacing == 0.5 and v.origin == (1.0, -2.0, 0.25) and v.signal is None
    np.testing.assert_array_equal(v.array, a)
    assert v.array.dtype == np.float32 and v.array.flags.c_contiguous
    c = np.arange(24, dtype=np.float32).reshape(2, 3, 4)
    w = bccspline.Volume.from_array(c, "cc")
    assert w.dims == (4, 3, 2) and w.shape == (2, 3, 4)
    np.testing.assert_array_equal(w.array, c)


def test_axis_order_matches_the_librarys_positions():
    v = bccspline.Volume.from_array(bcc_array(), "bcc", spacing=0.5, origin=(1.0, -2.0, 0.25))
    xyz = v.coordinates()
    assert xyz.shape == v.shape + (3,)
    for s, k, j, i in [(0, 0, 0, 0), (1, 2, 3, 4), (0, 1, 2, 3), (1, 0, 1, 0)]:
        assert tuple(xyz[s, k, j, i].tolist()) == tuple(v._handle.position(s, i, j, k))
    assert tuple(xyz[1, 0, 0, 0].tolist()) == (1.25, -1.75, 0.5)  # o + h(½, ½, ½)
    w = bccspline.Volume.from_array(np.zeros((2, 3, 4), np.float32), "cc", spacing=2.0)
    assert tuple(w.coordinates()[1, 2, 3].tolist()) == (6.0, 4.0, 2.0)  # array[k, j, i] at h(i, j, k)


def test_array_is_a_view_of_the_volume():
    v = bccspline.Volume.from_array(bcc_array(), "bcc")
    view = v.array
    assert np.shares_memory(view, v.array)
    view[1, 2, 3, 4] = 42.0
    assert v.array[1, 2, 3, 4] == 42.0
    del v  # the view keeps the volume alive
    assert view[1, 2, 3, 4] == 42.0 and view.sum() != 0


def test_other_dtypes_and_layouts_are_converted_once():
    a = bcc_array()
    for other in (a.astype(np.float64), np.asfortranarray(a), a[:, :, :, ::-1].copy()[:, :, :, ::-1], a.tolist()):
        np.testing.assert_array_equal(bccspline.Volume.from_array(other, "bcc").array, a)
    counts = np.arange(24, dtype=np.uint16).reshape(2, 3, 4)
    np.testing.assert_array_equal(bccspline.Volume.from_array(counts, "cc").array, counts.astype(np.float32))


def test_bad_arrays_raise_clear_errors():
    with pytest.raises(ValueError, match=r"BCC volume's array has the shape \(2, Z, Y, X\)"):
        bccspline.Volume.from_array(np.zeros((3, 4, 5), np.float32), "bcc")
    with pytest.raises(ValueError, match=r"BCC volume's array has the shape"):
        bccspline.Volume.from_array(np.zeros((3, 2, 4, 5), np.float32), "bcc")
    with pytest.raises(ValueError, match=r"CC volume's array has the shape \(Z, Y, X\)"):
        bccspline.Volume.from_array(np.zeros((2, 3, 4, 5), np.float32), "cc")
    with pytest.raises(TypeError, match="real numbers.*complex"):
        bccspline.Volume.from_array(np.zeros((2, 3, 4, 5), np.complex64), "bcc")
    with pytest.raises(TypeError, match="real numbers"):
        bccspline.Volume.from_array([["a", "b"]], "cc")
    with pytest.raises(ValueError, match="unknown lattice 'fcc'"):
        bccspline.Volume.from_array(np.zeros((2, 3, 4), np.float32), "fcc")
    with pytest.raises(ValueError, match="spacing must be a positive"):
        bccspline.Volume.from_array(np.zeros((2, 3, 4), np.float32), "cc", spacing=0.0)
    with pytest.raises(ValueError, match="origin must be three numbers"):
        bccspline.Volume.from_array(np.zeros((2, 3, 4), np.float32), "cc", origin=(0, 0))
    with pytest.raises(ValueError, match="must be finite"):
        bccspline.Volume.from_array(np.full((2, 3, 4), np.nan, np.float32), "cc")
    with pytest.raises(ValueError, match="1 … 4096 samples per axis, got 0 along x"):
        bccspline.Volume.from_array(np.zeros((2, 3, 0), np.float32), "cc")
    with pytest.raises(TypeError, match="Volume.from_array"):
        bccspline.Volume()


def test_file_round_trip_is_bit_for_bit(tmp_path, cli):
    v = bccspline.Volume.from_array(bcc_array(), "bcc", spacing=0.5, origin=(1.0, -2.0, 0.25))
    path = tmp_path / "v.nrrd"
    bccspline.write_volume(v, path)
    back = bccspline.read_volume(path)
    assert (back.lattice, back.dims, back.spacing, back.origin) == (v.lattice, v.dims, v.spacing, v.origin)
    np.testing.assert_array_equal(back.array, v.array)
    # The CLI reads what the package writes, and the package reads what the CLI writes.
    info = cli("info", path)
    assert "lattice: bcc" in info and "dims: 5 4 3" in info and "spacing: 0.5" in info
    cli("convert", path, "-o", tmp_path / "copy.nrrd")
    np.testing.assert_array_equal(bccspline.read_volume(str(tmp_path / "copy.nrrd")).array, v.array)


def test_the_brain_reads_as_the_cli_describes_it(cli):
    brain = bccspline.read_volume(BRAIN)
    assert brain.lattice == "cc" and brain.dims == (181, 217, 181) and brain.shape == (181, 217, 181)
    info = dict(line.split(": ", 1) for line in cli("info", BRAIN).splitlines())
    assert float(info["max"]) == brain.array.max() and float(info["min"]) == brain.array.min()
    assert abs(float(info["mean"]) - brain.array.mean(dtype=np.float64)) < 1e-6 * float(info["mean"])


def test_file_errors_leave_no_file(tmp_path):
    v = bccspline.Volume.from_array(np.zeros((2, 3, 4), np.float32), "cc")
    with pytest.raises(OSError, match="missing.nrrd"):
        bccspline.read_volume(tmp_path / "missing.nrrd")
    with pytest.raises(bccspline.FileError):
        bccspline.read_volume(tmp_path / "missing.nii.gz")
    with pytest.raises(ValueError, match=r"\.nrrd"):
        bccspline.write_volume(v, tmp_path / "v.png")
    with pytest.raises(OSError):
        bccspline.write_volume(v, tmp_path / "no-such-folder" / "v.nrrd")
    corrupt = tmp_path / "corrupt.nrrd"
    corrupt.write_bytes(b"NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n\n\0\0")
    with pytest.raises(bccspline.FileError, match="corrupt.nrrd"):
        bccspline.read_volume(corrupt)
    assert sorted(os.listdir(tmp_path)) == ["corrupt.nrrd"]
    with pytest.raises(TypeError, match="bccspline.Volume"):
        bccspline.write_volume(np.zeros((2, 3, 4)), tmp_path / "v.nrrd")


def test_sample_signal_is_the_signal_on_the_grid():
    v = bccspline.sample_signal("gauss", "bcc", 8, filter="bcc1")
    margin = 2  # ⌈B⌉ + 1 for bcc1
    assert v.signal == "gauss" and v.spacing == 0.25 and v.dims == (8 + 1 + 2 * margin,) * 3
    assert v.origin == (-1.0 - margin * 0.25,) * 3
    exact = bccspline.signal_values("gauss", v.coordinates().reshape(-1, 3))
    np.testing.assert_allclose(v.array.reshape(-1), exact, rtol=0, atol=2e-7)
    widest = bccspline.sample_signal("ml", "cc", 10)
    assert widest.lattice == "cc" and widest.dims == (10 + 1 + 2 * 3,) * 3  # cc3: ⌈2⌉ + 1
    with pytest.raises(ValueError, match="resolution 1 is out of range"):
        bccspline.sample_signal("ml", "bcc", 1)
    with pytest.raises(ValueError, match="unknown signal|signal"):
        bccspline.sample_signal("noise", "bcc", 8)
    with pytest.raises(ValueError, match="filter cc1 reconstructs cc data; lattice='bcc'"):
        bccspline.sample_signal("ml", "bcc", 8, filter="cc1")
    with pytest.raises(TypeError, match="resolution"):
        bccspline.sample_signal("ml", "bcc")
