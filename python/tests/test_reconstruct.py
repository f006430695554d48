"""Reconstruction: the CLI's numbers at the same points, independent checks of values and
gradients, conversions, bad input, and the GIL released during device work."""

import threading
import time

import numpy as np
import pytest

import bccspline

from conftest import cli_values, point_arguments

# (filter, lattice, method) as the CLI's reconstruct takes them.
CASES = [("bcc1", "bcc", "table"), ("bcc3", "bcc", "table"), ("box-linear", "bcc", "exact"),
         ("box-cubic", "bcc", "table"), ("bcc2", "bcc", "exact"), ("cc3", "cc", "exact"), ("cc1", "cc", "table")]


@pytest.mark.parametrize("name,lattice,method", CASES)
def test_values_are_the_clis(context, cli, points, name, lattice, method):
    volume = bccspline.sample_signal("ml", lattice, 16, filter=name, context=context)
    values = bccspline.Reconstructor(context, name, volume, method=method).values(points)
    assert values.shape == (len(points),) and values.dtype == np.float32
    printed = cli_values(cli("reconstruct", "--signal", "ml", "--resolution", 16, "--filter", name,
                             "--method", method, *point_arguments(points)))
    # The CLI prints 9 significant digits: exactly the float32 value.
    np.testing.assert_array_equal(values, printed.astype(np.float32))


def test_a_volume_file_reconstructs_as_the_cli_does(context, cli, points, tmp_path):
    rng = np.random.default_rng(3)
    volume = bccspline.Volume.from_array(rng.normal(size=(2, 9, 10, 11)), "bcc", spacing=0.3, origin=(-1.5, -1.4, -1.3))
    bccspline.write_volume(volume, tmp_path / "noise.nrrd")
    inside = points * 1.2
    values = bccspline.Reconstructor(context, "bcc3", volume, method="table").values(inside)
    printed = cli_values(cli("reconstruct", "--volume", tmp_path / "noise.nrrd", "--filter", "bcc3",
                             "--method", "table", *point_arguments(inside)))
    np.testing.assert_array_equal(values, printed.astype(np.float32))


@pytest.mark.parametrize("name", ["bcc1", "bcc3", "box-linear", "box-cubic", "cc1", "cc3"])
def test_linear_signal_is_reproduced(context, points, name):
    lattice = "cc" if name.startswith("cc") else "bcc"
    volume = bccspline.sample_signal("linear", lattice, 8, filter=name, context=context)
    for method in ("table", "exact") if bccspline.Filter(name).has_exact_method else ("table",):
        r = bccspline.Reconstructor(context, name, volume, method=method)
        exact = 0.5 + 0.2 * points[:, 0] - 0.3 * points[:, 1] + 0.4 * points[:, 2]
        np.testing.assert_allclose(r.values(points), exact, atol=5e-6)
        # Generic points only: on a kink of the kernel (points[0] and points[1] are lattice points)
        # the exact method's gradient is that of one piece. The table's ∇f̃ carries its derivative
        # table's error: box-cubic's FFT table at 256 is 1.8e-4 off on a linear signal.
        generic = points[2:]
        np.testing.assert_allclose(r.gradients(generic), np.broadcast_to([0.2, -0.3, 0.4], generic.shape),
                                   atol=5e-5 if method == "exact" else 3e-4)
        # Central differences of a linear f̃ are exact at any offset.
        np.testing.assert_allclose(r.central_differences(generic, volume.spacing / 3),
                                   np.broadcast_to([0.2, -0.3, 0.4], generic.shape), atol=2e-4)


@pytest.mark.parametrize("method", ["table", "exact"])
def test_central_differences_are_quotients_of_the_values(context, points, method):
    volume = bccspline.sample_signal("ml", "bcc", 16, filter="bcc3", context=context)
    r = bccspline.Reconstructor(context, "bcc3", volume, method=method)
    for s in (volume.spacing / 2, volume.spacing / 5):
        differences = r.central_differences(points, s)
        assert differences.shape == (len(points), 3) and differences.dtype == np.float32
        for axis in range(3):
            step = np.zeros(3, np.float32)
            step[axis] = s
            expected = (r.values(points + step).astype(np.float64) - r.values(points - step)) / (2 * s)
            np.testing.assert_allclose(differences[:, axis], expected, atol=1e-6 / s)


def test_gradients_do_not_depend_on_the_method(context, points):
    # Marschner–Lobb at N = 32, where central differences with offset h/2 are far off ∇f̃.
    volume = bccspline.sample_signal("ml", "bcc", 32, filter="bcc3", context=context)
    table = bccspline.Reconstructor(context, "bcc3", volume, method="table")
    exact = bccspline.Reconstructor(context, "bcc3", volume, method="exact")
    scale = np.linalg.norm(exact.gradients(points), axis=1).max()
    np.testing.assert_allclose(table.gradients(points), exact.gradients(points), atol=1e-3 * scale)
    half = table.central_differences(points, volume.spacing / 2)
    assert np.abs(half - exact.gradients(points)).max() > 0.05 * scale


def test_exact_gradients_are_the_derivative_of_the_values(context, points):
    volume = bccspline.sample_signal("gauss", "bcc", 16, filter="box-cubic", context=context)
    r = bccspline.Reconstructor(context, "box-cubic", volume, method="exact")
    assert r.method == "exact"
    d = 1e-2
    for axis in range(3):
        step = np.zeros(3, np.float32)
        step[axis] = d
        difference = (r.values(points + step).astype(np.float64) - r.values(points - step)) / (2 * d)
        np.testing.assert_allclose(r.gradients(points)[:, axis], difference, atol=2e-3)


def test_interpolating_prefilter_meets_the_samples(context):
    volume = bccspline.sample_signal("ml", "bcc", 12, filter="bcc3", context=context)
    r = bccspline.Reconstructor(context, "bcc3", volume, prefilter="interp")
    assert r.prefilter == "interp"
    lattice_points = volume.coordinates()[:, 4:-4, 4:-4, 4:-4].reshape(-1, 3)
    expected = volume.array[:, 4:-4, 4:-4, 4:-4].reshape(-1)
    np.testing.assert_allclose(r.values(lattice_points), expected, atol=2e-5)
    plain = bccspline.Reconstructor(context, "bcc3", volume).values(lattice_points)
    assert np.abs(plain - expected).max() > 1e-2  # the plain reconstruction smooths


def test_extrapolated_boundary_reproduces_a_quadratic_on_the_faces(context):
    # bcc2 has order 3: quasi-interpolation reproduces quadratics, on the faces only when the
    # samples are continued beyond them (docs/prefilters.md); mirrored, the faces miss.
    def quadratic(p):
        x, y, z = p[..., 0], p[..., 1], p[..., 2]
        return 0.3 * x * x - 0.5 * x * y + 0.2 * z * z - 0.7 * y + 0.1 * z + 1.0

    template = bccspline.Volume.from_array(np.zeros((2, 6, 7, 8), np.float32), "bcc", spacing=0.25,
                                           origin=(-0.5, 0.25, 0.0))
    volume = bccspline.Volume.from_array(quadratic(template.coordinates()), "bcc", spacing=0.25, origin=(-0.5, 0.25, 0.0))
    lo, hi = volume.box
    rng = np.random.default_rng(3)
    inside = lo + rng.random((300, 3)) * (np.asarray(hi) - lo)
    on_faces = inside.copy()
    axis = np.arange(300) % 3
    ends = np.where((np.arange(300) // 3) % 2 == 1, np.asarray(hi)[axis], np.asarray(lo)[axis])
    on_faces[np.arange(300), axis] = ends  # each point on a face, a third of them per axis
    faces = on_faces.astype(np.float32)
    r = bccspline.Reconstructor(context, "bcc2", volume, method="exact", prefilter="quasi", boundary="extrapolate")
    assert r.boundary == "extrapolate" and "boundary='extrapolate'" in repr(r)
    np.testing.assert_allclose(r.values(faces), quadratic(faces.astype(np.float64)), atol=5e-5)
    mirrored = bccspline.Reconstructor(context, "bcc2", volume, method="exact", prefilter="quasi")
    assert mirrored.boundary == "mirror"
    assert np.abs(mirrored.values(faces) - quadratic(faces.astype(np.float64))).max() > 1e-2
    with pytest.raises(ValueError, match="unknown boundary rule 'clamp'"):
        bccspline.Reconstructor(context, "bcc2", volume, prefilter="quasi", boundary="clamp")
    # resample() takes the rule too: its grid over the box, faces included, meets the quadratic.
    grid = bccspline.resample(volume, "bcc2", method="exact", prefilter="quasi", boundary="extrapolate",
                              context=context)
    z, y, x = np.meshgrid(*(volume.origin[a] + volume.spacing * np.arange(n) for a, n in
                            zip((2, 1, 0), grid.shape)), indexing="ij")
    np.testing.assert_allclose(grid, quadratic(np.stack([x, y, z], axis=-1)), atol=5e-5)


def test_points_cross_without_copy_and_other_layouts_convert(context, points):
    volume = bccspline.sample_signal("ml", "bcc", 12, filter="bcc1", context=context)
    r = bccspline.Reconstructor(context, "bcc1", volume, method="table")
    from bccspline._arrays import as_points
    assert as_points(points) is points  # float32 C order: no conversion
    values = r.values(points)
    assert values.base is not None and values.flags.owndata is False  # the library's vector, handed over
    np.testing.assert_array_equal(r.values(points.astype(np.float64)), values)
    np.testing.assert_array_equal(r.values(np.asfortranarray(points)), values)
    np.testing.assert_array_equal(r.values(points.tolist()), values)
    assert r.values(np.zeros((0, 3), np.float32)).shape == (0,)


def test_volume_changes_after_construction_do_not_reach_the_reconstructor(context, points):
    volume = bccspline.sample_signal("ml", "bcc", 12, filter="bcc1", context=context)
    r = bccspline.Reconstructor(context, "bcc1", volume, method="table")
    before = r.values(points)
    volume.array[:] = 0.0
    np.testing.assert_array_equal(r.values(points), before)
    assert (bccspline.Reconstructor(context, "bcc1", volume, method="table").values(points) == 0).all()


def test_bad_input_raises_clear_errors(context):
    bcc = bccspline.sample_signal("ml", "bcc", 8, filter="bcc1", context=context)
    cc = bccspline.sample_signal("ml", "cc", 8, filter="cc1", context=context)
    r = bccspline.Reconstructor(context, "bcc1", bcc)
    with pytest.raises(ValueError, match=r"shape \(n, 3\), got shape \(4, 2\)"):
        r.values(np.zeros((4, 2), np.float32))
    with pytest.raises(ValueError, match=r"shape \(n, 3\), got shape \(3,\)"):
        r.gradients(np.zeros(3, np.float32))
    with pytest.raises(TypeError, match="real numbers.*complex"):
        r.values(np.zeros((4, 3), np.complex128))
    with pytest.raises(ValueError, match="finite"):
        r.values(np.array([[0.0, np.nan, 0.0]]))
    with pytest.raises(ValueError, match="finite"):
        r.values(np.array([[0.0, 1e300, 0.0]]))
    with pytest.raises(ValueError, match=r"filter cc1 reconstructs cc data, but the volume is bcc"):
        bccspline.Reconstructor(context, "cc1", bcc)
    with pytest.raises(ValueError, match=r"filter bcc3 reconstructs bcc data, but the volume is cc \(downsample_to_bcc"):
        bccspline.Reconstructor(context, "bcc3", cc)
    with pytest.raises(ValueError, match="unknown filter 'bcc-cubic'"):
        bccspline.Reconstructor(context, "bcc-cubic", bcc)
    with pytest.raises(ValueError, match="bcc4"):
        bccspline.Reconstructor(context, "bcc4", bcc, method="exact")
    with pytest.raises(ValueError, match="unknown kernel method|method"):
        bccspline.Reconstructor(context, "bcc1", bcc, method="fft")
    with pytest.raises(ValueError, match="prefilter|interp"):
        bccspline.Reconstructor(context, "bcc1", bcc, prefilter="cubic")
    with pytest.raises(ValueError, match="table"):
        bccspline.Reconstructor(context, "bcc1", bcc, method="table", table_size=17)
    for method in ("table", "exact"):
        with pytest.raises(ValueError, match="piecewise constant"):
            bccspline.Reconstructor(context, "bcc0", bcc, method=method).gradients(np.zeros((1, 3)))
    with pytest.raises(ValueError, match="offset must be positive"):
        r.central_differences(np.zeros((1, 3), np.float32), 0.0)
    with pytest.raises(TypeError, match="bccspline.Context"):
        bccspline.Reconstructor("pocl", "bcc1", bcc)
    with pytest.raises(TypeError, match="bccspline.Volume"):
        bccspline.Reconstructor(context, "bcc1", bcc.array)
    with pytest.raises(TypeError, match="filter is a name"):
        bccspline.Reconstructor(context, 3, bcc)


def test_gil_is_released_during_device_work():
    # Each thread its own context: work on one context takes turns (docs/python.md).
    contexts = [bccspline.Context(), bccspline.Context()]
    volume = bccspline.sample_signal("ml", "bcc", 32, filter="bcc3", context=contexts[0])
    many = bccspline.error_points(300000, 7)
    readers = [bccspline.Reconstructor(c, "bcc3", volume, method="table") for c in contexts]
    expected = readers[0].values(many)
    results, spans, ticks = [None, None], [None, None], []

    def work(k):
        t0 = time.perf_counter()
        results[k] = readers[k].values(many)
        spans[k] = (t0, time.perf_counter())

    threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
    start = time.perf_counter()
    for t in threads:
        t.start()
    # Python keeps running while both threads are inside the library: with the GIL held there,
    # this loop would stall until they return.
    while any(t.is_alive() for t in threads):
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    for t in threads:
        t.join()
    elapsed = time.perf_counter() - start
    for r in results:
        np.testing.assert_array_equal(r, expected)
    assert elapsed > 0.05, "the work was too short to show anything"
    gaps = np.diff([start] + ticks)
    assert len(ticks) > 10 and gaps.max() < 0.5 * elapsed, (len(ticks), gaps.max(), elapsed)
    # The two reconstructions ran at the same time: each began before the other ended.
    assert max(s[0] for s in spans) < min(s[1] for s in spans), spans


def test_method_timings_say_what_automatic_chooses_by(context, tmp_path, monkeypatch):
    monkeypatch.setenv("BCCSPLINE_CACHE_DIR", str(tmp_path))
    cc3 = context.method_timings("cc3")
    assert cc3["source"] in ("reference", "recorded", "measured")
    assert cc3["exact_over_table_random"] > 0 and cc3["exact_over_table_ray"] > 0
    chosen = bccspline.Reconstructor(context, "cc3", bccspline.sample_signal("ml", "cc", 8, context=context)).method
    faster = cc3["exact_over_table_random"] >= 1 and cc3["exact_over_table_ray"] >= 1
    assert chosen == ("exact" if faster else "table")
    assert "dvr_table_over_exact" in cc3  # cc3 is shaded analytically in DVR
    assert context.method_timings("bcc1")["dvr_source"] is None  # C0: DVR shades it by values
    # Measured now (cc2: fast by both methods), recorded in the cache folder, then recalled.
    measured = context.method_timings(bccspline.Filter("cc2"), measure=True)
    assert measured["source"] == "measured" and measured["dvr_source"] == "measured"
    assert measured["dvr_table_over_exact"] > 0
    assert [p.name.startswith("measurements-") for p in tmp_path.iterdir()].count(True) == 1
    again = context.method_timings("cc2")
    assert again["source"] == "recorded"
    assert again["exact_over_table_random"] == measured["exact_over_table_random"]
    with pytest.raises(bccspline.InvalidArgument, match="bcc4 has no exact method"):
        context.method_timings("bcc4")
