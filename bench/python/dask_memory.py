"""A BCC volume several times larger than a worker's memory limit, resampled onto a CC grid (or
rendered sort-last) by a LocalCluster whose workers are limited to a few hundred MB each: each
resampling task reads the Zarr chunks its halo reaches and writes its output block straight to a
Zarr store, each rendering task casts one chunk's part of the frame and each merge joins two
parts, so no worker holds more than a few chunks or two images. Reports each worker's peak
resident memory (getrusage's ru_maxrss of the worker process) and whether any worker died (the
worker processes' ids before and after).

    python bench/python/dask_memory.py --size 512 --limit 400MB --workers 2 --filter bcc1
    python bench/python/dask_memory.py --size 512 --limit 400MB --workers 2 --filter bcc1 --render 256

The volume (2 × size³ float32 samples: 1 GiB at 512) is made chunk by chunk into DIR/in.zarr
(smooth waves plus noise, reproducible from the chunk's position), so the client never holds it
either. DIR defaults to a temporary folder, removed at the end.
"""

import argparse
import os
import resource
import shutil
import tempfile
import time

import numpy as np

import dask.array as da
import distributed

from bccspline import dask as bd


def synthetic_block(block, block_info=None):
    """Samples of a smooth signal plus noise for one chunk, from its position alone."""
    (s0, _), (z0, z1), (y0, y1), (x0, x1) = block_info[None]["array-location"]
    z, y, x = np.meshgrid(np.arange(z0, z1), np.arange(y0, y1), np.arange(x0, x1), indexing="ij")
    rng = np.random.default_rng([z0, y0, x0])
    out = np.empty(block.shape, np.float32)
    for s in range(block.shape[0]):
        t = 0.5 * (s0 + s)
        out[s] = np.sin(0.05 * (x + t)) * np.cos(0.07 * (y + t)) + 0.3 * np.sin(0.11 * (z + t))
        out[s] += 0.05 * rng.standard_normal(block.shape[1:]).astype(np.float32)
    return out


def peak_rss_bytes():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def on_limited_cluster(args, what, work):
    """Runs work(client) on a LocalCluster of args.workers processes of one thread each, limited
    to args.limit, and prints what it took, whether a worker died and each worker's peak; returns
    work's result."""
    with distributed.LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                                  memory_limit=args.limit, dashboard_address=None,
                                  host="127.0.0.1") as cluster, distributed.Client(cluster) as client:
        before = client.run(os.getpid)
        base = client.run(peak_rss_bytes)
        began = time.perf_counter()
        result = work(client)
        took = time.perf_counter() - began
        after = client.run(os.getpid)
        peaks = client.run(peak_rss_bytes)
    died = sorted(set(before.values()) ^ set(after.values()))
    print(f"{what} in {took:.0f} s on {args.workers} workers limited to {args.limit} each; "
          f"workers died: {len(died) // 2 if died else 0}")
    for address in sorted(peaks):
        print(f"  worker {address}: peak RSS {peaks[address] / 1e6:.0f} MB "
              f"(at start, before any task: {base[address] / 1e6:.0f} MB)")
    return result


def render_within_limit(volume, args):
    """The sort-last isosurface of the whole volume on the limited cluster, and its coverage."""
    lazy = bd.render(volume, args.filter, size=args.render, mode="iso", iso=0.0, method=args.method, compute=False)
    what = (f"rendered by {args.filter} ({args.method}) at {args.render}², "
            f"{len(lazy.__dask_graph__())} tasks,")
    image = on_limited_cluster(args, what, lambda client: client.compute(lazy).result())
    print(f"  the surface covers {np.mean(image[..., 3] > 0):.0%} of the image")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512, help="samples per axis of each sub-lattice")
    parser.add_argument("--chunks", type=int, default=64, help="Zarr and output chunk edge")
    parser.add_argument("--limit", default="400MB", help="memory limit of each worker")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--filter", default="bcc1")
    parser.add_argument("--method", default="table")
    parser.add_argument("--spacing", type=float, default=1.0, help="output spacing in units of the volume's")
    parser.add_argument("--render", type=int, default=0, metavar="SIDE",
                        help="render an isosurface (at 0) of SIDE² pixels sort-last instead of resampling")
    parser.add_argument("--dir", default=None)
    args = parser.parse_args()
    folder = args.dir or tempfile.mkdtemp(prefix="bccspline-memory-")
    os.makedirs(folder, exist_ok=True)
    try:
        n, c = args.size, args.chunks
        source = da.zeros((2, n, n, n), dtype=np.float32, chunks=(2, c, c, c)).map_blocks(synthetic_block,
                                                                                       dtype=np.float32)
        began = time.perf_counter()
        bd.to_zarr(bd.from_array(source, "bcc", spacing=1.0), os.path.join(folder, "in.zarr"), chunks=c,
                   overwrite=True)
        print(f"input: BCC {n}³×2 float32, {source.nbytes / 2**30:.2f} GiB in Zarr chunks of 2×{c}³, "
              f"written in {time.perf_counter() - began:.0f} s")
        volume = bd.open_volume(os.path.join(folder, "in.zarr"))
        if args.render:
            render_within_limit(volume, args)
            return
        lazy = bd.resample(volume, args.filter, spacing=args.spacing, chunks=c, method=args.method)
        print(f"output: CC {'×'.join(map(str, lazy.shape[::-1]))} float32, {lazy.nbytes / 2**30:.2f} GiB, "
              f"{lazy.npartitions} tasks of {c}³ points")
        out = os.path.join(folder, "out.zarr")
        on_limited_cluster(args, f"resampled by {args.filter} ({args.method})",
                           lambda client: lazy.to_zarr(out, overwrite=True, compute=True))
        # The output against one machine's, on a corner block that fits (the whole would not).
        import bccspline
        corner = volume.array[:, :2 * c, :2 * c, :2 * c].compute()
        small = bccspline.Volume.from_array(corner, "bcc", volume.spacing, volume.origin)
        expected = bccspline.resample(small, args.filter, shape=(c, c, c), spacing=args.spacing, method=args.method)
        got = da.from_zarr(out)[:c, :c, :c].compute()
        print(f"  corner {c}³ against bccspline.resample of the corner's samples: max |difference| "
              f"{np.abs(got - expected).max():.1e}")
    finally:
        if args.dir is None:
            shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
