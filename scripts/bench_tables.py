#!/usr/bin/env python3
"""The measured tables of docs/benchmarks.md, written from the bench's committed JSON.

Every measured figure of docs/benchmarks.md sits between a pair of marker comments

    <!-- bench-tables:begin NAME -->
    ...
    <!-- bench-tables:end NAME -->

and is made here from the JSON that `bccspline-bench --json` wrote for that run
(docs/bench-render.json, docs/bench-exact.json, docs/bench-pointfold-bcc3.json), or, for the ray caster's levers,
docs/bench-raycast.json: {"passes": [{build: rows, …}, …]}, each pass one such run per build in
turn. Other pages link to these sections instead of repeating the figures.

    python3 scripts/bench_tables.py            # rewrite the blocks of docs/benchmarks.md
    python3 scripts/bench_tables.py --check    # exit 1 and print a diff where the page differs

--page FILE and --json-dir DIR name another page and another folder of JSON (default: the
page's folder). ctest's docs.bench_tables runs --check. Python 3 standard library only.
"""

import argparse
import difflib
import json
import math
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BEGIN = re.compile(r"^<!-- bench-tables:begin ([a-z0-9-]+) -->$")
END = "<!-- bench-tables:end {} -->"


class Rows:
    """One bench run: its JSON array of rows, by name."""

    def __init__(self, path):
        self.path = path
        with open(path, encoding="utf-8") as file:
            rows = json.load(file)
        self.rows = {row["name"]: row for row in rows}

    @classmethod
    def of(cls, path, rows):
        """Rows already read (one build of a Passes file)."""
        run = cls.__new__(cls)
        run.path, run.rows = path, {row["name"]: row for row in rows}
        return run

    def __getitem__(self, name):
        try:
            return self.rows[name]
        except KeyError:
            raise SystemExit(f"bench_tables: {self.path} has no row {name!r}") from None

    def value(self, name, key="value"):
        row = self[name]
        if key not in row:
            raise SystemExit(f"bench_tables: row {name!r} of {self.path} has no {key!r}")
        return row[key]

    def names(self, prefix):
        return [name for name in self.rows if name.startswith(prefix)]


# Numbers as the page prints them: three significant digits, trailing zeros kept.
def sig(value, digits=3):
    if value == 0:
        return "0"
    if abs(value) >= 10 ** digits:
        return f"{value:.0f}"
    exponent = math.floor(math.log10(abs(value)))
    decimals = max(digits - 1 - exponent, 0)
    text = f"{value:.{decimals}f}"
    # rounding up may add a digit (9.996 -> 10.00): keep three significant digits
    if len(text.replace("-", "").replace(".", "").lstrip("0")) > digits and decimals > 0:
        text = f"{value:.{decimals - 1}f}"
    return text


def rate(value):
    """Samples or lookups per second: 10.7 M, 259 k."""
    for scale, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if abs(value) >= scale:
            return f"{sig(value / scale)} {suffix}"
    return sig(value)


def size(value):
    """Bytes: 1.46 MiB."""
    for scale, suffix in ((2**30, "GiB"), (2**20, "MiB"), (2**10, "KiB")):
        if value >= scale:
            return f"{sig(value / scale)} {suffix}"
    return f"{value:.0f} B"


def with_unit(row):
    unit, value = row["unit"], row["value"]
    if unit == "samples/s" or unit == "lookups/s":
        return f"{rate(value)} {unit}"
    if unit == "bytes":
        return size(value)
    if unit == "x":
        return sig(value)
    return f"{sig(value)} {unit}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return lines


def span(values):
    low, high = min(values), max(values)
    return sig(low) if sig(low) == sig(high) else f"{sig(low)}–{sig(high)}"


def short(measured, target):
    """How far a ratio is from a target above it: '3.5× short'."""
    return f"{sig(target / measured)}×" if measured > 0 else "∞×"


def verdict(measured, target):
    return "met" if measured >= target else f"missed, {short(measured, target)} short"


def method_of(note):
    found = re.search(r"\b(table|exact) method\b", note) or re.search(r"automatic: (table|exact)", note)
    if not found:
        raise SystemExit(f"bench_tables: no method in the note {note!r}")
    return found.group(1)


FILTERS_BRAIN = ["cc1", "cc3", "bcc1", "box-linear", "bcc3", "box-cubic"]
FILTERS_RENDER = ["bcc1", "box-linear", "bcc3", "box-cubic", "cc1", "cc3"]
FILTERS_RECONSTRUCT = ["bcc1", "box-linear", "bcc3", "box-cubic", "cc1", "cc3"]
FILTERS_EXACT = ["cc1", "cc2", "cc3", "box-linear", "bcc1", "box-cubic", "bcc2"]
PATTERNS = ["random", "ray"]


# --- bench-render.json -------------------------------------------------------------------------

def render_vtk(run):
    dvr, iso = run["peer/vtk-fixedpoint/dvr"], run["peer/vtk-flyingedges/iso"]
    return table(["row", "s", "of which"], [
        ["`peer/vtk-fixedpoint/dvr`", sig(dvr["value"]),
         f"warm-up frame {sig(dvr['first_frame_seconds'])} s (quantised normals), not counted"],
        ["`peer/vtk-flyingedges/iso`", sig(iso["value"]),
         f"extraction of {sig(iso['triangles'] / 1e6)} M triangles {sig(iso['extract_seconds'])} s, "
         f"first frame through Mesa {sig(iso['frame_seconds'])} s (a second frame: "
         f"{sig(iso['second_frame_seconds'])} s)"],
    ])


def brain_lattice(note):
    lattice = re.search(r"brain (CC|BCC) ([0-9x]+)", note)
    step = re.search(r"step 1/2 h = ([0-9.]+ mm)", note)
    if not lattice or not step:
        raise SystemExit(f"bench_tables: no lattice or step in the note {note!r}")
    return f"{lattice.group(1)} {lattice.group(2).replace('x', '×')}, {step.group(1)}"


def render_brain(run):
    rows = []
    for name in FILTERS_BRAIN:
        dvr, iso = run[f"render-brain/{name}/dvr"], run[f"render-brain/{name}/iso"]
        central = run[f"render-brain/{name}/dvr-central"]
        gradient = run.value(f"render-brain/{name}/dvr-precomputed", "gradient_volume_seconds")
        rows.append([f"`{name}`", brain_lattice(dvr["note"]), sig(dvr["value"]), sig(dvr["ratio"]),
                     sig(central["value"]), sig(central["value"] / dvr["value"]), sig(gradient),
                     sig(iso["value"]), sig(iso["ratio"]),
                     f"{method_of(dvr['note'])}, {method_of(iso['note'])}"])
    return table(["filter", "lattice, step", "DVR s", "ratio", "central s", "central / DVR",
                  "gradient volume s", "iso s", "ratio", "method (DVR, iso)"], rows)


# The ray caster's targets: VTK's time over ours on the brain, each filter by its default method.
RAYCAST_TARGETS = [("cc1", "dvr", 1.0), ("cc3", "dvr", 0.5), ("bcc1", "dvr", 0.7), ("box-linear", "dvr", 0.7),
                   ("box-cubic", "dvr", 0.35), ("bcc3", "dvr", 0.15)] + \
                  [(name, "iso", 1.0) for name in FILTERS_BRAIN]


def render_targets(run):
    rows = []
    for name, mode, target in RAYCAST_TARGETS:
        row = f"render-brain/{name}/{mode}"
        measured = run.value(row, "ratio")
        rows.append([f"`{row}`, VTK's time / ours", f"≥ {target}", sig(measured), verdict(measured, target)])
    speedup = run.value("render-brain/bcc3/dvr-central") / run.value("render-brain/bcc3/dvr")
    rows.append(["`render-brain/bcc3/dvr-central` / `…/dvr`", "≥ 3", sig(speedup), verdict(speedup, 3.0)])
    for name, limit in (("render/bcc1/iso", 0.5), ("render/bcc3/iso", 2.0)):
        seconds = run.value(name)
        rows.append([f"`{name}`, s", f"≤ {limit}", sig(seconds),
                     "met" if seconds <= limit else f"missed, {seconds / limit:.1f}× over"])
    return table(["row", "target", "measured", ""], rows)


def render_methods(run):
    rows = []
    for name in FILTERS_RENDER:
        row = [f"`{name}`"]
        defaults = []
        for mode in ("iso", "dvr"):
            exact = run[f"render-exact/{name}/{mode}"]
            row += [sig(run.value(f"render-table/{name}/{mode}")), sig(exact["value"]), sig(exact["ratio"])]
            defaults.append(method_of(run[f"render/{name}/{mode}"]["note"]))
        rows.append(row + [", ".join(defaults)])
    return table(["filter", "iso: table s", "exact s", "table / exact", "DVR: table s", "exact s",
                  "table / exact", "default (iso, DVR)"], rows)


# --- bench-raycast.json ------------------------------------------------------------------------
# The ray caster's levers: passes of whole `--only render-brain/,peer/` runs, one per build of
# the ray caster in turn, each lever added to the build before it (BUILDS, in order).

BUILDS = [("before", "before"), ("opacity", "step opacity in the table"),
          ("specular", "specular by squaring"), ("blocks", "block test per block")]
MODES_LEVERS = ["dvr", "iso"]


class Passes:
    """Passes of runs of several builds: {"passes": [{build: [rows]}, ...]}."""

    def __init__(self, path, data):
        self.path = path
        self.passes = [{build: Rows.of(f"{path} pass {i + 1} {build}", rows) for build, rows in one.items()}
                       for i, one in enumerate(data["passes"])]

    def over(self, build, name, key="value"):
        """The row's figure in every pass."""
        return [one[build].value(name, key) for one in self.passes]


def render_levers(passes):
    rows = []
    for name in FILTERS_BRAIN:
        for mode in MODES_LEVERS:
            row = f"render-brain/{name}/{mode}"
            seconds = {build: passes.over(build, row) for build, _ in BUILDS}
            # A lever's gain as its build's VTK ratio over the previous build's: each ratio is
            # taken within one run, so the load of the shared machine, which moves whole runs,
            # cancels as far as it slows VTK and the library alike.
            ratios = {build: passes.over(build, row, "ratio") for build, _ in BUILDS}
            cells = [f"`{name}` {'DVR' if mode == 'dvr' else 'iso'}", span(seconds["before"]),
                     span(seconds["blocks"]), span(ratios["before"]), span(ratios["blocks"])]
            for (previous, _), (build, _) in zip(BUILDS, BUILDS[1:]):
                cells.append(span([b / a for a, b in zip(ratios[previous], ratios[build])]))
            cells.append(span([b / a for a, b in zip(ratios["before"], ratios["blocks"])]))
            rows.append(cells)
    return table(["row", "before s", "after s", "VTK / ours before", "VTK / ours after"] +
                 [f"{label} ×" for _, label in BUILDS[1:]] + ["all ×"], rows)


# The levers' run: the same targets, the best of the passes.
def render_raycast_targets(passes):
    rows = []
    for name, mode, target in RAYCAST_TARGETS:
        measured = max(passes.over("blocks", f"render-brain/{name}/{mode}", "ratio"))
        rows.append([f"`render-brain/{name}/{mode}`", f"≥ {target}", sig(measured), verdict(measured, target)])
    return table(["row, VTK's time / ours", "target", "measured", ""], rows)


def profile_table(row_of, seconds_of, vtk_seconds):
    """The counts per ray and the time per sample of each brain row (row_of(name) its counts,
    seconds_of(name) its frame), and VTK's frame over cc1's marched samples: VTK samples the CC
    brain's rays at the same 0.5 mm as cc1."""
    rows = []
    for name in FILTERS_BRAIN:
        for mode in MODES_LEVERS:
            row = row_of(f"render-brain/{name}/{mode}")
            seconds = seconds_of(f"render-brain/{name}/{mode}")
            rays, marched = row["rays"], row["samples_marched"]
            reconstructed = row["samples_reconstructed"]
            rows.append([f"`{name}` {'DVR' if mode == 'dvr' else 'iso'}", rate(rays), sig(marched / rays),
                         f"{sig(100 * row['samples_skipped'] / marched)} %", sig(reconstructed / rays),
                         sig(row["samples_composited"] / rays),
                         sig(1e9 * seconds / marched), sig(1e9 * seconds / reconstructed)])
    cc1 = row_of("render-brain/cc1/dvr")
    rows.append(["VTK FixedPoint DVR, at cc1's samples", rate(cc1["rays"]), sig(cc1["samples_marched"] / cc1["rays"]),
                 "", "", "", sig(1e9 * vtk_seconds / cc1["samples_marched"]), ""])
    return table(["row", "rays", "marched / ray", "skipped", "reconstructed / ray", "composited / ray",
                  "ns / marched", "ns / reconstructed"], rows)


def render_profile(passes):
    # The counts of the last build (the same in every pass); its time the faster of the passes,
    # the less disturbed by the machine's other work.
    last = passes.passes[0]["blocks"]
    return profile_table(lambda name: last[name], lambda name: min(passes.over("blocks", name)),
                         min(passes.over("blocks", "peer/vtk-fixedpoint/dvr")))


def render_run_profile(run):
    return profile_table(lambda name: run[name], run.value, run.value("peer/vtk-fixedpoint/dvr"))


# --- bench-exact.json --------------------------------------------------------------------------

def reconstruct(run):
    rows = []
    for name in FILTERS_RECONSTRUCT:
        for pattern in PATTERNS:
            main = run[f"reconstruct/{name}/{pattern}"]
            cc1 = 1.0 if name == "cc1" else 1.0 / run.value(f"vs-cc1/{name}/{pattern}", "ratio")
            rows.append([
                f"`{name}`", pattern, rate(main["value"]),
                rate(main["baseline_value"]), sig(main["ratio"]),
                rate(main["tuned_cpp_value"]), sig(main["tuned_cpp_ratio"]),
                rate(main["boxloop_value"]), sig(run.value(f"vs-boxloop/{name}/{pattern}", "ratio")),
                f"{main['lookups_per_sample']:.2f}", rate(main["ceiling_lookups_per_second"]),
                sig(main["ceiling_fraction"]), sig(cc1)])
    return table(["filter", "pattern", "samples/s", "C++ reference path", "ratio", "tuned C++ loop", "ratio",
                  "candidate-box loop", "ratio", "lookups/sample", "ceiling (lookups/s)",
                  "fraction of the ceiling", "time per sample vs cc1"], rows)


def reconstruct_summary(run):
    keys = [(name, pattern) for name in FILTERS_RECONSTRUCT for pattern in PATTERNS]
    main = {key: run[f"reconstruct/{key[0]}/{key[1]}"] for key in keys}
    reference = [main[key]["ratio"] for key in keys]
    tuned = [main[key]["tuned_cpp_ratio"] for key in keys]
    boxloop = [run.value(f"vs-boxloop/{n}/{p}", "ratio") for n, p in keys]
    missed = [f"`{n}`/{p} ({sig(main[(n, p)]['ceiling_fraction'])})" for n, p in keys
              if main[(n, p)]["ceiling_fraction"] < 0.5]
    met = len(keys) - len(missed)
    cost = {pair: [run.value(f"cost-ratio/{pair}/{p}") for p in PATTERNS]
            for pair in ("bcc1-box-linear", "bcc3-box-cubic")}
    sisl = {name: [run.value(f"sisl/{name}/{p}", "ratio") for p in PATTERNS]
            for name in ("box-linear", "box-cubic", "cc1")}
    closed = [run.value(f"vs-closed-cpp/{n}/{p}", "ratio") for n, p in keys]
    met_reference = sum(ratio >= 1 for ratio in reference)
    return [
        f"- Over the plain C++ reference path (target ≥ 1): {span(reference)}×, "
        f"met by {met_reference} of {len(keys)} rows.",
        f"- Over the same candidates hand-tuned in C++ (`vs-tuned-cpp`): {span(tuned)}×.",
        f"- Over the candidate-box loop on the device (`vs-boxloop`): {span(boxloop)}×.",
        f"- At least half of the raw lookup ceiling: met by {met} of {len(keys)} rows"
        + (f"; missed by {', '.join(missed)}." if missed else "."),
        f"- Cost ratio (time per sample): `bcc1` over `box-linear` {span(cost['bcc1-box-linear'])}, "
        f"`bcc3` over `box-cubic` {span(cost['bcc3-box-cubic'])} (the paper: about 2).",
        f"- Per core against sisl's quoted figures: `box-linear` {span(sisl['box-linear'])}× its linear box "
        f"spline, `box-cubic` {span(sisl['box-cubic'])}× its quintic box spline, `cc1` "
        f"{span(sisl['cc1'])}× its CC trilinear.",
        f"- Against the closed-form CC loop of the same order (`vs-closed-cpp`): {span(closed)}×.",
    ]


def reconstruct_rows(run):
    names = (run.names("closed-cpp/") + run.names("cost-ratio/") + run.names("sisl/")
             + ["memory/bcc3/table", "memory/bcc3/volume", "memory/cc3/volume"])
    rows = []
    for name in names:
        row = run[name]
        baseline = row.get("baseline", "")
        if baseline in run.rows:
            baseline = f"`{baseline}`"
        rows.append([f"`{name}`", with_unit(row), baseline, sig(row["ratio"]) if "ratio" in row else ""])
    return table(["row", "value", "baseline", "ratio"], rows)


def closed_form(name):
    return "trilinear" if name in ("cc1", "box-linear", "bcc1") else "tricubic"


def exact(run):
    rows = []
    for name in FILTERS_EXACT:
        for pattern in PATTERNS:
            row = run[f"exact/{name}/{pattern}"]
            loop = run[f"closed-cpp/{closed_form(name)}/{pattern}"]
            table_value = row["table_value"]
            rows.append([f"`{name}`", pattern, f"{row['points_per_sample']:.0f}", rate(row["value"]),
                         rate(table_value), f"**{sig(row['exact_over_table'])}**",
                         f"{closed_form(name)} {rate(loop['value'])}", sig(row["ratio"]),
                         sig(table_value / loop["value"])])
    return table(["filter", "pattern", "lattice points", "exact samples/s", "table samples/s", "exact / table",
                  "closed-form CC loop", "exact / loop", "table / loop"], rows)


def exact_targets(run):
    rows = []
    for label, prefix, target in (("`exact/cc1`", "exact/cc1", 1.0), ("`exact/cc3`", "exact/cc3", 1.0),
                                  ("`exact/box-linear`", "exact/box-linear", 1.0),
                                  ("`exact/bcc1`", "exact/bcc1", 0.5),
                                  ("`exact/box-cubic`", "exact/box-cubic", 0.5),
                                  ("`exact/bcc2`", "exact/bcc2", 0.25),
                                  ("`bcc3` by its default method (the table: `vs-closed-cpp/bcc3`)",
                                   "vs-closed-cpp/bcc3", 0.15)):
        measured = {p: run.value(f"{prefix}/{p}", "ratio") for p in PATTERNS}
        missed = [p for p in PATTERNS if measured[p] < target]
        if not missed:
            result = "met"
        elif len(missed) == 2:
            result = f"missed by {short(measured['random'], target)} random, {short(measured['ray'], target)} ray"
        else:
            result = f"met {PATTERNS[1 - PATTERNS.index(missed[0])]}, missed {missed[0]} by " \
                     f"{short(measured[missed[0]], target)}"
        rows.append([f"{label} ≥ {target} of the closed-form loop",
                     f"{sig(measured['random'])} random, {sig(measured['ray'])} ray", result])
    return table(["target", "measured", ""], rows)


def exact_bcc3(run):
    """bcc3's exact method (its point-fold form as data) against its table, its per-neighbour data
    form and the closed-form tricubic loop (bench-pointfold-bcc3.json)."""
    rows = []
    for pattern in PATTERNS:
        row = run[f"exact/bcc3/{pattern}"]
        versus = run[f"exact-pointfold/bcc3/{pattern}"]
        loop = run[f"closed-cpp/tricubic/{pattern}"]
        rows.append([pattern, rate(row["value"]), rate(row["table_value"]), f"**{sig(row['exact_over_table'])}**",
                     f"{rate(versus['value'])} / {rate(versus['baseline_value'])}", f"**{sig(versus['ratio'])}**",
                     rate(loop["value"]), sig(row["ratio"]), sig(row["table_value"] / loop["value"])])
    return table(["pattern", "point-fold samples/s", "table samples/s", "point-fold / table",
                  "point-fold / per-neighbour samples/s", "point-fold / per-neighbour", "tricubic CC loop",
                  "point-fold / loop", "table / loop"], rows)


def exact_bcc3_render(run):
    """bcc3's frames by its table and by its exact method (bench-pointfold-bcc3.json)."""
    rows = []
    for mode, what in (("dvr", "DVR, the brain 90×108×90×2"), ("iso", "isosurface, ML 64³×2")):
        table_s = run.value(f"render-table/bcc3/{mode}")
        exact = run[f"render-exact/bcc3/{mode}"]
        rows.append([what, f"{sig(table_s)} s", f"{sig(exact['value'])} s", f"**{sig(exact['ratio'])}**"])
    return table(["512² frame", "table", "exact (point-fold)", "table / exact time"], rows)


BLOCKS = {
    "render-vtk": ("bench-render.json", render_vtk),
    "render-brain": ("bench-render.json", render_brain),
    "render-targets": ("bench-render.json", render_targets),
    "render-methods": ("bench-render.json", render_methods),
    "render-run-profile": ("bench-render.json", render_run_profile),
    "render-levers": ("bench-raycast.json", render_levers),
    "render-profile": ("bench-raycast.json", render_profile),
    "render-raycast-targets": ("bench-raycast.json", render_raycast_targets),
    "reconstruct": ("bench-exact.json", reconstruct),
    "reconstruct-summary": ("bench-exact.json", reconstruct_summary),
    "reconstruct-rows": ("bench-exact.json", reconstruct_rows),
    "exact": ("bench-exact.json", exact),
    "exact-targets": ("bench-exact.json", exact_targets),
    "exact-bcc3": ("bench-pointfold-bcc3.json", exact_bcc3),
    "exact-bcc3-render": ("bench-pointfold-bcc3.json", exact_bcc3_render),
}


def load(path):
    """A bench run's rows, or the passes of several builds (bench-raycast.json)."""
    with open(path, encoding="utf-8") as file:
        data = json.load(file)
    return Passes(path, data) if isinstance(data, dict) else Rows(path)


def generate(text, json_dir):
    """The page with every block rewritten; fails on a block that is unknown, unclosed or missing."""
    runs = {}
    lines = text.split("\n")
    out, seen, i = [], [], 0
    while i < len(lines):
        out.append(lines[i])
        begin = BEGIN.match(lines[i])
        i += 1
        if not begin:
            continue
        name = begin.group(1)
        if name not in BLOCKS:
            raise SystemExit(f"bench_tables: unknown block {name!r} (known: {', '.join(BLOCKS)})")
        if name in seen:
            raise SystemExit(f"bench_tables: block {name!r} appears twice")
        seen.append(name)
        end = END.format(name)
        try:
            close = lines.index(end, i)
        except ValueError:
            raise SystemExit(f"bench_tables: block {name!r} has no {end!r}") from None
        source, make = BLOCKS[name]
        if source not in runs:
            runs[source] = load(json_dir / source)
        out += make(runs[source])
        out.append(end)
        i = close + 1
    missing = [name for name in BLOCKS if name not in seen]
    if missing:
        raise SystemExit(f"bench_tables: the page has no block {', '.join(missing)}")
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 with a diff if the page differs")
    parser.add_argument("--page", type=Path, default=ROOT / "docs" / "benchmarks.md")
    parser.add_argument("--json-dir", type=Path, help="where the bench JSON files are (default: the page's folder)")
    args = parser.parse_args()
    json_dir = args.json_dir or args.page.parent
    text = args.page.read_text(encoding="utf-8")
    wanted = generate(text, json_dir)
    if wanted == text:
        print(f"{args.page}: every block matches the JSON in {json_dir}")
        return 0
    if args.check:
        sys.stdout.writelines(difflib.unified_diff(
            text.splitlines(keepends=True), wanted.splitlines(keepends=True),
            fromfile=f"{args.page} (as committed)", tofile=f"{args.page} (from the JSON)"))
        print(f"\n{args.page} differs from the JSON in {json_dir}: run python3 scripts/bench_tables.py")
        return 1
    args.page.write_text(wanted, encoding="utf-8")
    print(f"{args.page}: blocks rewritten from the JSON in {json_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
