"""Marschner–Lobb on BCC and CC at equal sample count: RMS error against resolution.

For each BCC resolution N the signal is sampled on BCC N³×2 and on CC M³ with M = round(2^(1/3) N)
(as many samples), reconstructed by bcc1, bcc3 (BCC) and cc1, cc3 (CC), and the RMS error of f̃
measured at 200000 random points in [−1, 1]³ (bccspline.error_figures, the numbers of
`bccspline error --json`). Plotted against the number of samples per unit cube.

    python examples/convergence.py [-o convergence.png] [--points P] [--resolutions 16,24,32,48,64]
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import bccspline


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="convergence.png")
    parser.add_argument("--points", type=int, default=200000)
    parser.add_argument("--resolutions", default="16,24,32,48,64")
    args = parser.parse_args()
    resolutions = [int(n) for n in args.resolutions.split(",")]

    context = bccspline.Context()
    series = {"bcc1": "bcc", "bcc3": "bcc", "cc1": "cc", "cc3": "cc"}
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=100)
    for name, lattice in series.items():
        samples, rms = [], []
        for n in resolutions:
            m = n if lattice == "bcc" else bccspline.equal_sample_count_resolution(n)
            figures = bccspline.error_figures("ml", name, m, lattice, points=args.points, context=context)
            samples.append(figures["samples"])
            rms.append(figures["rms"])
            print(f"{name:5s} {lattice} resolution {m:4d}: {figures['samples']:8d} samples, rms {figures['rms']:.3e}")
        style = "-o" if lattice == "bcc" else "--s"
        ax.loglog(samples, rms, style, label=f"{name} ({lattice.upper()})")
    ax.set_xlabel("samples in [−1, 1]³")
    ax.set_ylabel("RMS error of f̃")
    ax.set_title("Marschner–Lobb, BCC against CC at equal sample count")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
