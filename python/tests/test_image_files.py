"""Image files: PNG and EXR read and written in Python (bccspline/_image_files.py, what the
package uses when its extension is built without OpenImageIO, as its wheel is) against files
OpenImageIO wrote (data/oiio-*, made by data/make_oiio_images.cpp with the settings of the
library's writer) and what OpenImageIO read from them (data/oiio-*.png.npy)."""

import pathlib

import numpy as np
import pytest

import bccspline
from bccspline import _core, _image_files

DATA = pathlib.Path(__file__).resolve().parent / "data"


def golden(channels):
    """The samples of data/oiio-{channels}.*: 19 × 7 values in [-0.1, 1.15], one NaN, one alpha 0."""
    n = 19 * 7 * channels
    v = (np.arange(n) * 37 % 101).astype(np.float32) / np.float32(80) - np.float32(0.1)
    v = v.reshape(19, 7, channels)
    v[0, 0, 0] = np.nan
    if channels in (2, 4):
        v[1, 1, -1] = 0
    return v


def squeezed(image):
    return image[:, :, 0] if image.shape[2] == 1 else image


def test_the_package_reads_and_writes_images_in_python_without_openimageio():
    # pyproject.toml builds the extension with BCCSPLINE_WITH_IMAGE_IO=OFF.
    assert _core.image_files is False
    assert not hasattr(_core, "read_image")


@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_exr_files_of_openimageio_are_read_and_written_alike(tmp_path, channels):
    expected = squeezed(golden(channels))
    np.testing.assert_array_equal(_image_files.read_image(str(DATA / f"oiio-{channels}.exr")), expected)
    bccspline.write_image(tmp_path / "i.exr", expected)
    np.testing.assert_array_equal(bccspline.read_image(tmp_path / "i.exr"), expected)  # NaN kept


@pytest.mark.parametrize("channels", [1, 2, 3, 4])
def test_png_files_are_what_openimageio_reads_and_writes(tmp_path, channels):
    oiio_read = squeezed(np.load(DATA / f"oiio-{channels}.png.npy"))
    np.testing.assert_array_equal(_image_files.read_image(str(DATA / f"oiio-{channels}.png")), oiio_read)
    # Written here, the same array gives the same stored bytes as OpenImageIO's (grey+alpha and
    # RGBA divided by alpha as it does), so it reads back as OpenImageIO's file does.
    bccspline.write_image(tmp_path / "i.png", squeezed(golden(channels)))
    np.testing.assert_array_equal(bccspline.read_image(tmp_path / "i.png"), oiio_read)


def test_other_pngs_palettes_and_sixteen_bits(tmp_path):
    Image = pytest.importorskip("PIL.Image")  # Pillow comes with matplotlib
    rng = np.random.default_rng(2)
    rgb = (rng.uniform(size=(9, 11, 3)) * 255).astype(np.uint8)
    Image.fromarray(rgb).save(tmp_path / "adaptive.png", optimize=True)  # every filter type
    np.testing.assert_array_equal(bccspline.read_image(tmp_path / "adaptive.png"), rgb * np.float32(1 / 255))
    Image.fromarray(rgb).quantize(16).save(tmp_path / "palette.png")
    palette = np.asarray(Image.open(tmp_path / "palette.png").convert("RGB"))
    np.testing.assert_array_equal(bccspline.read_image(tmp_path / "palette.png"), palette * np.float32(1 / 255))
    grey16 = (rng.uniform(size=(9, 11)) * 65535).astype(np.uint16)
    Image.fromarray(grey16).save(tmp_path / "grey16.png")
    np.testing.assert_allclose(bccspline.read_image(tmp_path / "grey16.png"), grey16 / 65535, rtol=0, atol=1e-7)


def test_bad_image_files_raise_file_errors(tmp_path):
    (tmp_path / "x.png").write_bytes(b"not an image")
    with pytest.raises(bccspline.FileError, match="not a PNG or EXR file"):
        bccspline.read_image(tmp_path / "x.png")
    (tmp_path / "cut.png").write_bytes((DATA / "oiio-3.png").read_bytes()[:100])
    with pytest.raises(bccspline.FileError, match="cut.png"):
        bccspline.read_image(tmp_path / "cut.png")
    with pytest.raises(bccspline.FileError, match="missing.exr"):
        bccspline.read_image(tmp_path / "missing.exr")
    with pytest.raises(bccspline.FileError, match="cannot write image"):
        bccspline.write_image(tmp_path / "no-such-folder" / "i.png", np.zeros((2, 2), np.float32))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cut.png", "x.png"]
