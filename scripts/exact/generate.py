#!/usr/bin/env python3
"""Generates scripts/exact/pieces_<filter>.json, cl/exact/generated/exact_<ident>.clh and, for the filters
with a data form, lib/src/exact/generated/exact_data_<ident>.cpp, and for the filters with a point-fold form
scripts/exact/pointfold_<filter>.json and cl/exact/generated/exact_pointfold_<ident>.clh.

usage: python3 scripts/exact/generate.py [--out DIR] [--headers DIR] [--data DIR] [--from-pieces]
                                        [--jobs N] [--checkpoint FILE] [filter ...]
(default DIR: scripts/exact; headers: cl/exact/generated, where the library embeds them; data:
 lib/src/exact/generated; default filters: box-linear bcc1 box-cubic, about 4 s; bcc2 only when named,
 about 7 min; bcc3 only when named, from bcc2's committed pieces, needs python-flint: --jobs 2 and
 --checkpoint FILE recommended. --from-pieces writes the files again from the committed
 pieces_<filter>.json without re-deriving them: seconds. The data-only filters (DATA_ONLY: bcc3)
 get a data form and no header, and their point-fold form as data (POINTFOLD_DATA: bcc3) beside it)
"""
import sys

sys.dont_write_bytecode = True
import argparse
import json
import os
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
# The library's kernel folder: cl/CMakeLists.txt embeds the headers from here.
HEADERS = os.path.normpath(os.path.join(HERE, "..", "..", "cl", "exact", "generated"))
# The library's sources: lib/CMakeLists.txt compiles the data forms from here.
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "lib", "src", "exact", "generated"))

import emit  # noqa: E402
import emit_data  # noqa: E402
import emit_pointfold  # noqa: E402
import emit_pointfold_data  # noqa: E402
import pieces as Q  # noqa: E402
import pointfold as PF  # noqa: E402

DEFAULT = ["box-linear", "bcc1", "box-cubic"]
# The filters with a data form (emit_data.py, evaluated by cl/exact/exact_data.clh): bcc2 beside
# its generated header (the library's default for bcc2; the data form for the tests and the
# bench), and the data-only filters, which have no generated header.
DATA_FORMS = ["bcc2"]
DATA_ONLY = ["bcc3"]
# The filters with a point-fold form (pointfold.py: f̃ as one polynomial per point, derived from
# the pieces in seconds): pointfold_<filter>.json and cl/exact/generated/exact_pointfold_<ident>.clh.
POINTFOLD = ["box-linear", "bcc1", "box-cubic", "bcc2"]
# The point-fold forms as data (emit_pointfold_data.py, evaluated by cl/exact/exact_pointfold_data.clh):
# pointfold_<filter>.json and lib/src/exact/generated/exact_pointfold_data_<ident>.cpp, no header
# (bcc3: 10 cases of up to 13 879 coefficient terms; derived from its committed pieces in about 20 s).
POINTFOLD_DATA = ["bcc3"]


def data_name(name):
    return "exact_data_%s.cpp" % emit_data.ident(name)


def write_data(name, pieces_path, data_dir):
    """lib/src/exact/generated/exact_data_<ident>.cpp from pieces_<filter>.json."""
    os.makedirs(data_dir, exist_ok=True)
    text = emit_data.cpp_source(emit_data.load(pieces_path))
    with open(os.path.join(data_dir, data_name(name)), "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def pointfold_data_name(name):
    return "exact_pointfold_data_%s.cpp" % emit_data.ident(name)


def write_pointfold_data(pc, out_dir, data_dir):
    """pointfold_<filter>.json into out_dir and, from it alone, the data form of the point-fold
    form into data_dir; the PointFold kept on pc (pc.pointfold) for the checks."""
    pf = PF.PointFold(pc)
    pc.pointfold = pf
    text = emit_pointfold.pointfold_json(pf)
    os.makedirs(out_dir, exist_ok=True)
    os.makedirs(data_dir, exist_ok=True)
    with open(os.path.join(out_dir, pointfold_json_name(pc.spec.name)), "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    src = emit_pointfold_data.cpp_source(json.loads(text))
    with open(os.path.join(data_dir, pointfold_data_name(pc.spec.name)), "w", encoding="utf-8", newline="\n") as f:
        f.write(src)
    return pf


def header_name(pc):
    return "exact_%s.clh" % pc.spec.ident


def pointfold_header_name(pc):
    return "exact_pointfold_%s.clh" % pc.spec.ident


def pointfold_json_name(name):
    return "pointfold_%s.json" % name


def write(pc, out_dir, header_dir):
    """Writes pieces_<filter>.json into out_dir and the OpenCL C header into header_dir, and for
    the filters with a point-fold form its JSON and header; returns the PointFold or None."""
    os.makedirs(out_dir, exist_ok=True)
    paths = [os.path.join(out_dir, "pieces_%s.json" % pc.spec.name)]
    texts = [emit.pieces_json(pc)]
    if pc.spec.header:
        os.makedirs(header_dir, exist_ok=True)
        paths.append(os.path.join(header_dir, header_name(pc)))
        texts.append(emit.opencl_header(pc))
    pf = None
    if pc.spec.name in POINTFOLD:
        pf = PF.PointFold(pc)
        pc.pointfold = pf
        paths += [os.path.join(out_dir, pointfold_json_name(pc.spec.name)), os.path.join(header_dir, pointfold_header_name(pc))]
        texts += [emit_pointfold.pointfold_json(pf), emit_pointfold.opencl_header(pf)]
    for path, text in zip(paths, texts):
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    return pf


def generate(out_dir, header_dir, names=DEFAULT, log=print, progress=None, data_dir=DATA):
    built = {}
    for name in names:
        t0 = time.time()
        pc = Q.build(Q.SPECS[name], log=progress)
        built[name] = pc
        write(pc, out_dir, header_dir)
        if name in DATA_FORMS + DATA_ONLY:
            write_data(name, os.path.join(out_dir, "pieces_%s.json" % name), data_dir)
        if name in POINTFOLD_DATA:
            write_pointfold_data(pc, out_dir, data_dir)
        log("%-10s %3d wedge cells, %3d pieces, %.1f s" % (name, len(pc.cells), len(pc.polys), time.time() - t0))
    return built


def rewrite(out_dir, header_dir, names, log=print, data_dir=DATA):
    """The files again from the committed pieces (tree, counts, smoothness, header recomputed);
    for the data-only filters their data form alone."""
    built = {}
    for name in names:
        t0 = time.time()
        committed = os.path.join(HERE, "pieces_%s.json" % name)
        if name in DATA_ONLY and name not in Q.SPECS:  # no specification here: the data form alone
            write_data(name, committed, data_dir)
            log("%-10s data form written from its committed pieces, %.1f s" % (name, time.time() - t0))
            continue
        pc = Q.load(name, committed)
        built[name] = pc
        write(pc, out_dir, header_dir)
        if name in DATA_FORMS + DATA_ONLY:
            write_data(name, committed, data_dir)
        if name in POINTFOLD_DATA:
            write_pointfold_data(pc, out_dir, data_dir)
        log("%-10s written from its committed pieces, %.1f s" % (name, time.time() - t0))
    return built


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=HERE, help="folder of pieces_<filter>.json (default: scripts/exact)")
    ap.add_argument("--headers", default=HEADERS, help="folder of exact_<ident>.clh (default: cl/exact/generated)")
    ap.add_argument("--data", default=DATA,
                    help="folder of exact_data_<ident>.cpp (default: lib/src/exact/generated)")
    ap.add_argument("--from-pieces", action="store_true",
                    help="write the files from the committed pieces instead of deriving them")
    ap.add_argument("--progress", action="store_true", help="report every cell")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes for bcc3's cells (default 1)")
    ap.add_argument("--checkpoint", help="bcc3: a file of finished cells (JSON lines), read and appended to")
    ap.add_argument("filters", nargs="*", default=DEFAULT)
    a = ap.parse_args()
    Q.BCC3_RUN.update(jobs=a.jobs, checkpoint=a.checkpoint)
    if a.from_pieces:
        rewrite(a.out, a.headers, a.filters, data_dir=a.data)
    else:
        generate(a.out, a.headers, a.filters, progress=(lambda s: print("  " + s, flush=True)) if a.progress else None,
                 data_dir=a.data)


if __name__ == "__main__":
    main()
