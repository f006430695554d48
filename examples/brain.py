"""The Colin27 brain on BCC: an isosurface and a volume rendering side by side.

Reads the Colin27 T1 MRI (181×217×181, 1 mm, from Debian's mricron-data), puts it on a BCC
lattice of spacing 2 mm (90×108×90×2) by the ideal FCC low-pass (bccspline.downsample_to_bcc),
and renders the skin at isovalue 70 with bcc3 and a DVR with a transfer function that shows
skin and brain, each as an (h, w, 4) numpy image, shown with matplotlib.

    python examples/brain.py [-o brain.png] [--size 320] [--volume ch2.nii.gz]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import bccspline

COLIN27 = "/usr/share/mricron/templates/ch2.nii.gz"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="brain.png")
    parser.add_argument("--size", type=int, default=320)
    parser.add_argument("--volume", default=COLIN27)
    args = parser.parse_args()

    context = bccspline.Context()
    brain = bccspline.read_volume(args.volume)
    bcc = bccspline.downsample_to_bcc(brain, 2, context=context)
    print(f"{brain} -> {bcc}")

    # From the front left, a little above, as Figure 6 (the NIfTI axes: x right, y anterior,
    # z superior); the camera frames the volume's box.
    view = dict(azimuth=120, elevation=20)
    size = (args.size, int(args.size * 1.1))
    iso = bccspline.render(context, bcc, "bcc3", size=size, iso=70, **view)
    # DVR: control points (value, r, g, b, opacity per lattice spacing): the skin and the darker
    # tissue faint, the bright white matter and fat opaque.
    transfer = [(30, 0.0, 0.0, 0.0, 0.0), (60, 0.85, 0.5, 0.35, 0.015), (90, 0.9, 0.75, 0.6, 0.03),
                (120, 1.0, 0.95, 0.85, 0.25), (255, 1.0, 1.0, 1.0, 0.6)]
    dvr = bccspline.render(context, bcc, "bcc3", size=size, mode="dvr", transfer=transfer, **view)

    fig, axes = plt.subplots(1, 2, figsize=(2 * size[0] / 100, size[1] / 100 + 0.5), dpi=100)
    for ax, image, title in zip(axes, (iso, dvr), ("isosurface 70, bcc3", "DVR, bcc3")):
        ax.imshow(np.clip(image[..., :3], 0, 1))
        ax.set_title(title)
        ax.axis("off")
    fig.suptitle(f"Colin27 on BCC {bcc.dims[0]}×{bcc.dims[1]}×{bcc.dims[2]}×2")
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
