"""The package as a whole: version, devices, contexts, filters as data, exceptions."""

import os
import pathlib
import re
import subprocess
import sys

import pytest

import bccspline

from conftest import REPOSITORY


def test_version_is_the_librarys(cli):
    cmake = (REPOSITORY / "CMakeLists.txt").read_text()
    expected = re.search(r"project\(bccspline VERSION ([0-9.]+)", cmake).group(1)
    assert bccspline.__version__ == expected
    assert cli("version").split() == ["bccspline", expected]


def test_devices_list_the_clis_devices(cli):
    devices = bccspline.devices()
    assert devices, "at least PoCL's CPU device"
    listing = cli("devices")
    for d in devices:
        assert d.name and d.platform
        assert d.name in listing and d.platform in listing
        assert d.compute_units >= 1 and d.global_memory > 0


def test_context_selects_a_device():
    first = bccspline.devices()[0]
    by_info = bccspline.Context(first)
    assert by_info.device.name == first.name and by_info.device.platform == first.platform
    by_selector = bccspline.Context(first.selector)
    assert by_selector.device.name == first.name
    assert bccspline.Context().device.name  # the default device


def test_unknown_device_is_an_error_naming_it():
    with pytest.raises(bccspline.Error, match="no-such-platform"):
        bccspline.Context("no-such-platform")
    with pytest.raises(TypeError, match="device must be"):
        bccspline.Context(3)


def test_no_opencl_driver_says_what_to_install(tmp_path):
    # The ICD loader looks for drivers in $OCL_ICD_VENDORS: an empty folder is a system without one.
    env = dict(os.environ, OCL_ICD_VENDORS=str(tmp_path))
    script = ("import bccspline\n"
              "for call in (bccspline.devices, bccspline.Context):\n"
              "    try:\n"
              "        call()\n"
              "    except bccspline.DeviceError as e:\n"
              "        print(e.status, e)\n")
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    lines = done.stdout.splitlines()
    assert done.returncode == 0 and len(lines) == 2, done.stderr
    for line in lines:
        assert line.startswith("-1001 no OpenCL platform found: ") and "apt install pocl-opencl-icd" in line


def test_filters_as_data_agree_with_the_filter_report(cli):
    report = cli("filters", "--table", "16")
    rows = {}
    for line in report.splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) > 4 and re.fullmatch(r"(bcc\d|cc\d|box-linear|box-cubic)", cells[0]):
            rows.setdefault(cells[0], cells)
    filters = bccspline.filters()
    assert [f.name for f in filters] == list(rows)
    for f in filters:
        name, lattice, box, neighbours = rows[f.name][:4]
        assert f.lattice == lattice
        assert box == f"[−{f.support:g}, {f.support:g}]³"
        assert f.neighbours == int(neighbours)
    orders = {f.name: (f.order, f.approximation_order) for f in filters}
    assert orders["bcc3"] == (3, 4) and orders["box-cubic"] == (2, 4) and orders["cc1"] == (1, 2)
    assert bccspline.Filter("bcc1") == filters[1] and {f.name for f in filters if f.has_exact_method} == {
        "bcc0", "bcc1", "bcc2", "bcc3", "box-linear", "box-cubic", "cc0", "cc1", "cc2", "cc3"}
    assert bccspline.Filter("bcc1").integral == 0.5 and bccspline.Filter("cc3").integral == 1.0


def test_exceptions_are_typed_and_carry_the_librarys_message():
    assert issubclass(bccspline.InvalidArgument, ValueError)
    assert issubclass(bccspline.FileError, OSError)
    for kind in (bccspline.InvalidArgument, bccspline.FileError, bccspline.DeviceError):
        assert issubclass(kind, bccspline.Error)
    with pytest.raises(bccspline.InvalidArgument) as caught:
        bccspline.Filter("bcc9")
    assert str(caught.value) == "filter order out of range in 'bcc9': bcc takes orders 0…5"
    with pytest.raises(ValueError, match=r"unknown filter 'gaussian' \(expected bcc0…bcc5"):
        bccspline.Filter("gaussian")


def test_signals():
    assert bccspline.signals() == ["ml", "gauss", "sphere", "linear"]


def test_stubs_name_every_public_function():
    stub = (pathlib.Path(bccspline.__file__).parent / "__init__.pyi").read_text()
    for name in bccspline.__all__:
        if name != "__version__":
            assert re.search(rf"^(def|class) {name}\b|^{name} = |^{name}: ", stub, re.M), name


def test_first_use_builds_are_logged(caplog):
    """A fresh context builds what a call needs and says so through logging, at INFO."""
    import numpy as np
    context = bccspline.Context()
    volume = bccspline.sample_signal("gauss", "bcc", 8, context=context)
    points = np.zeros((4, 3), dtype=np.float32)
    with caplog.at_level("INFO", logger="bccspline"):
        bccspline.Reconstructor(context, "bcc1", volume, "exact").values(points)
    messages = [r.getMessage() for r in caplog.records if r.name == "bccspline"]
    starts = [m for m in messages if m.startswith("building OpenCL program ")]
    ends = [m for m in messages if re.match(r"built OpenCL program .* in [0-9.]+ s$", m)]
    assert starts, messages
    assert len(ends) == len(starts), messages
    # Built once per context: the same call again builds nothing.
    caplog.clear()
    with caplog.at_level("INFO", logger="bccspline"):
        bccspline.Reconstructor(context, "bcc1", volume, "exact").values(points)
    assert not [r for r in caplog.records if r.name == "bccspline" and "OpenCL program" in r.getMessage()]


def test_a_failing_log_handler_does_not_fail_the_call():
    import logging
    import numpy as np

    class Broken(logging.Handler):
        def emit(self, record):
            raise RuntimeError("this handler is broken")

        def handleError(self, record):
            raise RuntimeError("and so is its error handling")

    import sys
    handler = Broken(level=logging.INFO)
    logger = logging.getLogger("bccspline")
    old_level = logger.level
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    # The handler's exception is reported as unraisable (it cannot cross the library's build),
    # not raised from the call.
    unraisable = []
    old_hook = sys.unraisablehook
    sys.unraisablehook = unraisable.append
    try:
        context = bccspline.Context()
        volume = bccspline.sample_signal("gauss", "bcc", 8, context=context)
        values = bccspline.Reconstructor(context, "bcc1", volume, "exact").values(
            np.zeros((2, 3), dtype=np.float32))
        assert values.shape == (2,)
        assert unraisable and all(isinstance(u.exc_value, RuntimeError) for u in unraisable)
    finally:
        sys.unraisablehook = old_hook
        logger.removeHandler(handler)
        logger.setLevel(old_level)
