#!/usr/bin/env python3
"""Generates scripts/exact/pieces_<filter>.json and scripts/exact/generated/exact_<ident>.clh.

usage: python3 scripts/exact/generate.py [--out DIR] [filter ...]
(default DIR: scripts/exact; default filters: box-linear bcc1 box-cubic, about 4 s;
 bcc2 only when named, about 7 min)
"""
import sys

sys.dont_write_bytecode = True
import argparse
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import emit  # noqa: E402
import pieces as Q  # noqa: E402

DEFAULT = ["box-linear", "bcc1", "box-cubic"]


def generate(out_dir, names=DEFAULT, log=print, progress=None):
    os.makedirs(os.path.join(out_dir, "generated"), exist_ok=True)
    built = {}
    for name in names:
        t0 = time.time()
        pc = Q.build(Q.SPECS[name], log=progress)
        built[name] = pc
        paths = [os.path.join(out_dir, "pieces_%s.json" % name),
                 os.path.join(out_dir, "generated", "exact_%s.clh" % pc.spec.ident)]
        texts = [emit.pieces_json(pc), emit.opencl_header(pc)]
        for path, text in zip(paths, texts):
            with open(path, "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
        log("%-10s %3d wedge cells, %3d pieces, %.1f s" % (name, len(pc.cells), len(pc.polys), time.time() - t0))
    return built


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--progress", action="store_true", help="report every cell")
    ap.add_argument("filters", nargs="*", default=DEFAULT)
    a = ap.parse_args()
    generate(a.out, a.filters, progress=(lambda s: print("  " + s, flush=True)) if a.progress else None)


if __name__ == "__main__":
    main()
