"""Downsampling: the CLI's volumes bit for bit, and bad input."""

import numpy as np
import pytest

import bccspline


def cc_volume(context):
    return bccspline.sample_signal("gauss", "cc", 18, filter="cc1", context=context)  # 23³


def test_downsample_to_bcc_is_the_clis(context, cli, tmp_path):
    cc = cc_volume(context)
    bccspline.write_volume(cc, tmp_path / "cc.nrrd")
    bcc = bccspline.downsample_to_bcc(cc, context=context)
    assert bcc.lattice == "bcc" and bcc.dims == (11, 11, 11) and bcc.spacing == 2 * cc.spacing and bcc.origin == cc.origin
    cli("downsample", tmp_path / "cc.nrrd", "--to", "bcc", "-o", tmp_path / "bcc.nrrd")
    np.testing.assert_array_equal(bcc.array, bccspline.read_volume(tmp_path / "bcc.nrrd").array)
    # Sub-lattice 0 keeps the even samples of a band-limited signal: close to them.
    np.testing.assert_allclose(bcc.array[0], cc.array[0:22:2, 0:22:2, 0:22:2], atol=0.02)
    four = bccspline.downsample_to_bcc(cc, 4, context=context)
    assert four.dims == (5, 5, 5) and four.spacing == 4 * cc.spacing


def test_downsample_to_cc_is_the_clis(context, cli, tmp_path):
    cc = cc_volume(context)
    bccspline.write_volume(cc, tmp_path / "cc.nrrd")
    small = bccspline.downsample_to_cc(cc, (12, 12, 12), context=context)
    assert small.lattice == "cc" and small.dims == (12, 12, 12)
    cli("downsample", tmp_path / "cc.nrrd", "--to", "cc", "--size", "12,12,12", "-o", tmp_path / "small.nrrd")
    np.testing.assert_array_equal(small.array, bccspline.read_volume(tmp_path / "small.nrrd").array)
    assert bccspline.downsample_to_cc(cc, 12, context=context).dims == (12, 12, 12)


def test_bad_downsampling_input(context):
    cc = cc_volume(context)
    bcc = bccspline.downsample_to_bcc(cc, context=context)
    with pytest.raises(ValueError, match="BCC"):
        bccspline.downsample_to_bcc(bcc, context=context)
    with pytest.raises(ValueError, match="even"):
        bccspline.downsample_to_bcc(cc, 3, context=context)
    with pytest.raises(ValueError):
        bccspline.downsample_to_cc(bcc, 8, context=context)
    with pytest.raises(ValueError):
        bccspline.downsample_to_cc(cc, (12, 12, 5), context=context)
    with pytest.raises(ValueError, match="three numbers"):
        bccspline.downsample_to_cc(cc, (12, 12), context=context)
