"""How bccspline.dask.resample scales on this machine: wall time with 1 and 2 worker processes
(one thread each, PoCL held to one core per worker) against one process's bccspline.resample;
the halo's overhead at output chunks of 64³, 128³ and 256³ for each filter (samples read per
output point, from the cut resample makes); bytes moved per chunk. Prints Markdown tables for
docs/scaling.md.

    python bench/python/dask_scaling.py [--size 128] [--filters bcc1,bcc3,cc3] [--repeats 2]
"""

import argparse
import os
import tempfile
import time

os.environ.setdefault("POCL_MAX_PTHREAD_COUNT", "1")  # before any OpenCL use: one core per process
os.environ.setdefault("POCL_CPU_MAX_CU_COUNT", "1")

import numpy as np  # noqa: E402

import dask  # noqa: E402
import dask.array as da  # noqa: E402
import distributed  # noqa: E402

import bccspline  # noqa: E402
from bccspline import dask as bd  # noqa: E402


def halo_table():
    """Per filter and output chunk edge (at the volume's spacing): the samples a task reads per
    output point (its cut, both sub-lattices for BCC, over the chunk's points) and the MiB one
    task reads, from the cut resample makes for an interior chunk of a lazy 1024³ volume
    (nothing computed). Its block out is 4·chunk³ bytes whatever the filter."""
    edges = (64, 128, 256)
    print("| filter | halo (spacings) | " + " | ".join(f"read per point at {c}³" for c in edges) + " | " +
          " | ".join(f"MiB in per task at {c}³" for c in edges) + " |")
    print("|---|---|" + "---|" * (2 * len(edges)))
    for f in bccspline.filters():
        shape = ((2,) if f.lattice == "bcc" else ()) + (1024,) * 3
        volume = bd.from_array(da.zeros(shape, dtype=np.float32, chunks=256), f.lattice)
        _, halo = bd._checked(volume, f.name, "none", "mirror")
        read, mib = [], []
        for c in edges:
            corners = np.array([[c, c, c], [2 * c - 1] * 3], dtype=np.float64)  # an interior chunk's points
            cut, _ = bd._cut(volume, *bd._index_range(corners, volume, halo))
            read.append(f"{cut.size / c ** 3:.2f}")
            mib.append(f"{cut.nbytes / 2 ** 20:.1f}")
        print(f"| {f.name} | {halo} | " + " | ".join(read) + " | " + " | ".join(mib) + " |", flush=True)


def timed(function, repeats):
    best = float("inf")
    for _ in range(repeats):
        began = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - began)
    return best


def timing_table(size, filters, repeats, folder):
    """Wall time of resample onto the volume's own grid (size³ points) from a Zarr store on disk,
    as a volume larger than memory would be read: the workers read the chunks themselves."""
    rng = np.random.default_rng(1)
    print("| filter | chunk | tasks | one process, bccspline.resample (s) | 1 worker (s) | 2 workers (s) | "
          "2 workers' speed-up |")
    print("|---|---|---|---|---|---|---|")
    for name in filters:
        f = bccspline.Filter(name)
        shape = ((2,) if f.lattice == "bcc" else ()) + (size,) * 3
        volume = bccspline.Volume.from_array(rng.random(shape, dtype=np.float32), f.lattice)
        one = timed(lambda: bccspline.resample(volume, name, method="table"), repeats)
        for c in (32, 64):
            path = os.path.join(folder, f"{name}-{c}.zarr")
            bd.to_zarr(volume, path, chunks=c, overwrite=True)
            lazy = bd.resample(bd.open_volume(path), name, chunks=c, method="table")
            seconds = {}
            for workers in (1, 2):
                with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                              dashboard_address=None, host="127.0.0.1") as cluster, \
                        distributed.Client(cluster) as client:
                    client.compute(lazy).result()  # programs built, tables made
                    seconds[workers] = timed(lambda: client.compute(lazy).result(), repeats)
            print(f"| {name} | {c}³ | {lazy.npartitions} | {one:.2f} | {seconds[1]:.2f} | {seconds[2]:.2f} | "
                  f"{seconds[1] / seconds[2]:.2f} |", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128, help="samples per axis (each sub-lattice) of the timed volume")
    parser.add_argument("--filters", default="bcc1,bcc3,cc3")
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--skip-halo", action="store_true")
    args = parser.parse_args()
    if not args.skip_halo:
        halo_table()
        print()
    with tempfile.TemporaryDirectory(prefix="bccspline-scaling-") as folder:
        timing_table(args.size, args.filters.split(","), args.repeats, folder)


if __name__ == "__main__":
    main()
