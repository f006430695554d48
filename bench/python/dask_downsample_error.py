"""The error of the chunked CC → BCC low-pass (bccspline.dask.downsample_to_bcc) against the
global one (bccspline.downsample_to_bcc), by margin and taper, on volumes that fit one machine:
the Colin27 T1 MRI and white noise (a flat spectrum: the most weight at the pass band's faces,
where the ideal kernel's slow tail lives). Prints a Markdown table for docs/scaling.md.

    python bench/python/dask_downsample_error.py [--margins 0,4,8,16,24,32,48]

Each volume is cut into output chunks of a given edge (BCC samples per sub-lattice; the input
chunk is twice that): Colin27 and white noise 160³ at 32, white noise 96³ at 16 (the
configuration of python/tests/test_dask.py, whose tolerance is this table's figure).
"""

import argparse

import numpy as np

import bccspline
from bccspline import dask as bd

COLIN = "/usr/share/mricron/templates/ch2.nii.gz"


def white_noise(size, seed):
    rng = np.random.default_rng(seed)
    return bccspline.Volume.from_array(rng.standard_normal((size,) * 3).astype(np.float32), "cc")


def volumes():
    """(name, volume, output chunk edge)."""
    yield "Colin27 181×217×181", bccspline.read_volume(COLIN), 32
    yield "white noise 160³", white_noise(160, 7), 32
    yield "white noise 96³", white_noise(96, 5), 16


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--margins", default="0,4,8,16,24,32,48")
    args = parser.parse_args()
    margins = [int(m) for m in args.margins.split(",")]
    print("| volume | output chunk | margin | taper | max error / range | rms error / rms |")
    print("|---|---|---|---|---|---|")
    for name, volume, chunks in volumes():
        reference = bccspline.downsample_to_bcc(volume, 2).array
        span = float(reference.max() - reference.min())
        rms = float(np.sqrt(np.mean(reference.astype(np.float64) ** 2)))
        chunked_input = bd.from_volume(volume, chunks=2 * chunks)
        for margin in margins:
            for taper in sorted({0, margin // 2}):  # none, and the default (half the margin)
                got = bd.downsample_to_bcc(chunked_input, 2, margin=margin, chunks=chunks,
                                           taper=taper).array.compute(scheduler="threads")
                error = np.abs(got.astype(np.float64) - reference)
                print(f"| {name} | {chunks}³ | {margin} | {taper} | {error.max() / span:.2e} | "
                      f"{np.sqrt(np.mean(error ** 2)) / rms:.2e} |", flush=True)


if __name__ == "__main__":
    main()
