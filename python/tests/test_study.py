"""Error figures: the CLI's JSON, and the rms recomputed from the package's own pieces."""

import json

import numpy as np
import pytest

import bccspline


@pytest.mark.parametrize("args,options", [
    (("ml", "bcc1", 16), ["--signal", "ml", "--filter", "bcc1", "--resolution", 16]),
    (("ml", "cc3", 20, "cc"), ["--signal", "ml", "--filter", "cc3", "--resolution", 20, "--lattice", "cc"]),
    (("gauss", "box-cubic", 12), ["--signal", "gauss", "--filter", "box-cubic", "--resolution", 12]),
])
def test_error_figures_are_the_clis(context, cli, args, options):
    figures = bccspline.error_figures(*args, points=5000, context=context)
    assert figures == json.loads(cli("error", *options, "--points", 5000, "--json"))
    # The default method is automatic: exact where it is the faster on this device (by the figures
    # it has, measured or the registry's reference), and the row then names it.
    t = context.method_timings(args[1])
    exact = t["exact_over_table_random"] >= 1 and t["exact_over_table_ray"] >= 1
    assert figures.get("method") == ("exact" if exact else None)
    assert [k for k in figures if k != "method"] == ["signal", "lattice", "filter", "resolution", "samples", "rms",
                                                     "max", "grad_mean_deg", "grad_p95_deg"]


def test_error_figures_options_are_the_clis(context, cli):
    figures = bccspline.error_figures("ml", "bcc2", 12, points=3000, seed=5, prefilter="quasi", method="exact",
                                      gradient="analytic", context=context)
    expected = json.loads(cli("error", "--signal", "ml", "--filter", "bcc2", "--resolution", 12, "--points", 3000,
                              "--seed", 5, "--prefilter", "quasi", "--method", "exact", "--gradient", "analytic",
                              "--json"))
    assert figures == expected and figures["method"] == "exact" and figures["prefilter"] == "quasi"
    precise = bccspline.error_figures("ml", "bcc1", 8, points=500, precise=True, context=context)
    assert precise == json.loads(cli("error", "--filter", "bcc1", "--resolution", 8, "--points", 500,
                                     "--precise", "--json"))


def test_rms_from_the_packages_pieces(context):
    points = bccspline.error_points(20000, 20081)
    assert points.shape == (20000, 3) and points.dtype == np.float32
    assert points.min() >= -1 and points.max() <= 1
    np.testing.assert_array_equal(points, bccspline.error_points(20000, 20081))
    volume = bccspline.sample_signal("ml", "bcc", 24, filter="bcc3", context=context)
    values = bccspline.Reconstructor(context, "bcc3", volume, method="table").values(points)
    difference = values - bccspline.signal_values("ml", points)
    figures = bccspline.error_figures("ml", "bcc3", 24, points=20000, method="table", context=context)
    assert figures["rms"] == pytest.approx(np.sqrt(np.mean(difference ** 2)), rel=1e-9)
    assert figures["max"] == pytest.approx(np.abs(difference).max(), rel=1e-9)
    assert figures["samples"] == 2 * 24 ** 3


def test_signal_gradients_are_the_derivative_of_the_values():
    points = bccspline.error_points(50, 3).astype(np.float64)
    d = 1e-4
    for axis in range(3):
        step = np.zeros(3)
        step[axis] = d
        # The points of signal_values are float32; these steps are exact there around [−1, 1].
        numeric = (bccspline.signal_values("ml", points + step) - bccspline.signal_values("ml", points - step)) / (2 * d)
        np.testing.assert_allclose(bccspline.signal_gradients("ml", points)[:, axis], numeric, atol=0.05)


def test_bad_error_figures_input(context):
    with pytest.raises(ValueError, match="filter cc1 reconstructs cc data; lattice='bcc' needs a bcc filter"):
        bccspline.error_figures("ml", "cc1", 16, points=10, context=context)
    with pytest.raises(ValueError, match="unknown filter"):
        bccspline.error_figures("ml", "bcc7x", 16, points=10, context=context)
    with pytest.raises(ValueError, match="points must be between"):
        bccspline.error_figures("ml", "bcc1", 16, points=0, context=context)
    with pytest.raises(ValueError, match="unknown gradient"):
        bccspline.error_figures("ml", "bcc1", 16, gradient="sobel", context=context)
    with pytest.raises(ValueError, match="precise=True"):
        bccspline.error_figures("ml", "bcc1", 16, precise=True, method="exact", context=context)
    with pytest.raises(ValueError, match="neighbours applies"):
        bccspline.error_figures("ml", "bcc1", 16, method="exact", neighbours="filter", context=context)
    with pytest.raises(ValueError, match="resolution"):
        bccspline.error_figures("ml", "bcc1", 1, points=10, context=context)
    assert bccspline.equal_sample_count_resolution(32) == 40
