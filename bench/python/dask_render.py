"""How bccspline.dask.render scales on this machine: wall time of a sort-last frame with 1 and 2
worker processes (one thread each, PoCL held to one core per worker) against one process's
bccspline.render of the whole volume in memory; the composite's share of the frame and the
bytes the parts send to it. Prints a Markdown table for docs/scaling.md.

    python bench/python/dask_render.py [--size 128] [--image 256] [--filters bcc1,bcc3] [--chunks 32,64]
        [--repeats 2]

The volume is the Marschner–Lobb signal sampled on BCC size³×2 (as data, its box framed by the
default camera), read by the workers from a Zarr store on disk; isosurfaces at 0.5 and DVR
through a ramp, termination 1 (the exact composite), step ½.
"""

import argparse
import functools
import os
import tempfile
import time

os.environ.setdefault("POCL_MAX_PTHREAD_COUNT", "1")  # before any OpenCL use: one core per process
os.environ.setdefault("POCL_CPU_MAX_CU_COUNT", "1")

import dask  # noqa: E402
import distributed  # noqa: E402
from dask.delayed import Delayed  # noqa: E402

import bccspline  # noqa: E402
from bccspline import dask as bd  # noqa: E402

TRANSFER = [(0.25, 0.2, 0.3, 1.0, 0.0), (0.5, 1.0, 0.6, 0.2, 0.12), (0.8, 1.0, 1.0, 1.0, 0.6)]


def timed(function, repeats):
    best, result = float("inf"), None
    for _ in range(repeats):
        began = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - began)
    return best, result


def _knows(key, dask_scheduler=None):
    return key in dask_scheduler.tasks


def frame_seconds(client, lazy, repeats):
    """The best wall time of a frame on the cluster; after each run the scheduler is let forget
    it, so that the next run computes it again rather than finding its result."""
    best = float("inf")
    for _ in range(repeats):
        began = time.perf_counter()
        future = client.compute(lazy)
        future.result()
        best = min(best, time.perf_counter() - began)
        key = future.key
        del future
        while client.run_on_scheduler(_knows, key):
            time.sleep(0.01)
    return best


def composite_figures(lazy, mode, repeats):
    """The number of parts, the seconds of the composite's merges alone (its parts computed first,
    here: P − 1 merges of two images, the work of the render's tree of merges, timed as one chain)
    and the MiB of images the parts send (premultiplied RGBA and depth, float32, per part)."""
    graph = lazy.__dask_graph__()
    keys = [k for k in graph if str(k).startswith("_render_part")]
    parts = list(dask.compute(*[Delayed(k, graph) for k in keys], scheduler="threads"))
    seconds, _ = timed(lambda: functools.reduce(lambda a, b: bd._merge(a, b, mode), parts), repeats)
    return len(parts), seconds, sum(rgba.nbytes + depth.nbytes for rgba, depth in parts) / 2 ** 20


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=128, help="samples per axis of the signal's grid (resolution)")
    parser.add_argument("--image", type=int, default=256, help="the image's side in pixels")
    parser.add_argument("--filters", default="bcc1,bcc3")
    parser.add_argument("--chunks", default="32,64")
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    signal = bccspline.sample_signal("ml", "bcc", args.size)
    volume = bccspline.Volume.from_array(signal.array, "bcc", signal.spacing, signal.origin)
    print("| filter | mode | chunk | parts | one process, bccspline.render (s) | 1 worker (s) | 2 workers (s) | "
          "2 workers' speed-up | composite (s) | MiB into the composite |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="bccspline-render-") as folder:
        for name in args.filters.split(","):
            for mode in ("iso", "dvr"):
                keywords = dict(size=args.image, mode=mode, iso=0.5, termination=1,
                                transfer=TRANSFER if mode == "dvr" else None)
                bccspline.render(None, volume, name, **keywords)  # programs built
                one, _ = timed(lambda: bccspline.render(None, volume, name, **keywords), args.repeats)
                for c in (int(c) for c in args.chunks.split(",")):
                    path = os.path.join(folder, f"ml-{c}.zarr")
                    if not os.path.exists(path):
                        bd.to_zarr(volume, path, chunks=c)
                    lazy = bd.render(bd.open_volume(path), name, compute=False, **keywords)
                    parts, composite, mib = composite_figures(lazy, mode, args.repeats)
                    seconds = {}
                    for workers in (1, 2):
                        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                      dashboard_address=None, host="127.0.0.1") as cluster, \
                                distributed.Client(cluster) as client:
                            frame_seconds(client, lazy, 1)  # programs built, tables made
                            seconds[workers] = frame_seconds(client, lazy, args.repeats)
                    print(f"| {name} | {mode} | {c}³ | {parts} | {one:.2f} | {seconds[1]:.2f} | "
                          f"{seconds[2]:.2f} | {seconds[1] / seconds[2]:.2f} | {composite:.3f} | {mib:.0f} |",
                          flush=True)


if __name__ == "__main__":
    main()
