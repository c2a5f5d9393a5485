#!/usr/bin/env python3
"""Turns gmap_bench JSON output (--benchmark_format=json) into the Markdown table of README.md.

    python3 tests/bench/summarize.py results/warm/*.json
    python3 tests/bench/summarize.py --median results/builders/gmap_bench_warm.json

For every row it keeps the fastest repetition (the minimum of the CPU times: interference from
other processes only ever adds time), pairs <Row>_MorphoMap with <Row>_CGAL at the same size and
prints MorphoMap, CGAL and the ratio MorphoMap / CGAL (below 1: MorphoMap is faster or smaller).
With --median it takes Google Benchmark's median aggregate of the repetitions instead (the
numbers to quote from a shared, noisy machine, where the fastest repetition is luck).
"""
import json
import re
import sys

GOALS = {  # row -> (goal on the ratio MorphoMap / CGAL, what is compared)
    "BuildGrid2": (0.1, "time"),
    "BuildHex3": (0.1, "time"),
    "CountVertices2": (0.5, "time"),
    "CountVertices3": (0.5, "time"),
    "Tear2": (0.5, "time"),
    "IsValid2": (0.5, "time"),
    "UnsewPlane3": (0.5, "time"),
    "Memory2": (0.5, "bytes_per_dart"),
    "Memory3": (0.5, "bytes_per_dart"),
}
NAME = re.compile(r"^(?P<row>[A-Za-z0-9]+)_(?P<lib>[A-Za-z]+)/(?P<size>\d+)")
COUNTERS = ("unsew_ms", "sew_ms")
TO_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def load(paths, median=False):
    best = {}
    context = {}
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = data.get("context", context)
        for b in data["benchmarks"]:
            aggregate = b.get("run_type") == "aggregate"
            if aggregate and not (median and b.get("aggregate_name") == "median"):
                continue
            if median and not aggregate and not b.get("error_occurred"):
                continue
            m = NAME.match(b["run_name"] if "run_name" in b else b["name"])
            if not m:
                continue
            key = (m["row"], m["lib"], int(m["size"]))
            if b.get("error_occurred"):
                best[key] = {"error": b.get("error_message", "error")}
                continue
            b["cpu_ms"] = b["cpu_time"] * TO_MS[b["time_unit"]]
            b["real_ms"] = b["real_time"] * TO_MS[b["time_unit"]]
            if key in best and "error" in best[key]:
                continue
            if key in best:
                # the timed-by-hand parts (unsew_ms, sew_ms) also keep their fastest repetition
                for counter in COUNTERS:
                    if counter in b and counter in best[key]:
                        b[counter] = min(b[counter], best[key][counter])
                if b["cpu_ms"] >= best[key]["cpu_ms"]:
                    for counter in COUNTERS:
                        if counter in b:
                            best[key][counter] = b[counter]
                    continue
            best[key] = b
    return best, context


def fmt_ms(v):
    digits = 3 if v < 1 else 2 if v < 10 else 1 if v < 100 else 0
    return f"{v:.{digits}f} ms"


def main(paths):
    median = "--median" in paths
    best, context = load([p for p in paths if p != "--median"], median)
    print(f"heap mode: {context.get('heap', '?')}, host: {context.get('host_name', '?')}, "
          f"{context.get('num_cpus', '?')} CPUs, date: {context.get('date', '?')}\n")
    print("| Row | size | MorphoMap | CGAL | MorphoMap / CGAL | goal |")
    print("|---|---|---|---|---|---|")
    def order(rs):
        base = re.sub(r"(Serial|Points|Incremental|CountCells)", "", rs[0])
        return (base[-1], base, rs[0] != base, rs[0], rs[1])

    rows = sorted({(r, s) for (r, lib, s) in best}, key=order)
    for row, size in rows:
        base = re.sub(r"(Serial|Points|Incremental|CountCells)", "", row)
        goal, what = GOALS.get(base, (None, "time"))
        # a variant present on one side only is compared with the other side's main row
        ours = best.get((row, "MorphoMap", size)) or best.get((base, "MorphoMap", size))
        theirs = best.get((row, "CGAL", size)) or best.get((base, "CGAL", size))
        label = row if row == base else f"{base} ({row[len(base):].lower()} variant)"
        if row != base:
            goal = None  # variants are listed for information

        def cell(b, counter=None):
            if b is None:
                return "-"
            if "error" in b:
                return "error: " + b["error"]
            if counter:
                return fmt_ms(b[counter])
            if what == "bytes_per_dart":
                return f"{b['bytes_per_dart']:.1f} B/dart"
            text = fmt_ms(b["cpu_ms"])
            if b["real_ms"] < 0.8 * b["cpu_ms"]:  # several threads: show the wall time too
                text += f" CPU, {fmt_ms(b['real_ms'])} wall"
            return text

        def ratio_of(a, b, key):
            if not a or not b or "error" in a or "error" in b or key not in a or key not in b:
                return None
            return a[key] / b[key]

        key = "bytes_per_dart" if what == "bytes_per_dart" else "cpu_ms"
        r = ratio_of(ours, theirs, key)
        ratio = "-" if r is None else (f"{r:.3f} ({1 / r:.1f}x)" if what == "time" else f"{r:.2f}")
        ok = ""
        if goal is not None and r is not None:
            ok = f"<= {goal} " + ("met" if r <= goal else "**missed**")
        print(f"| {label} | {size} | {cell(ours)} | {cell(theirs)} | {ratio} | {ok} |")
        if row == base:
            for counter, what_part in (("unsew_ms", "the unsews alone"),
                                       ("sew_ms", "sewing back (untimed)")):
                r = ratio_of(ours, theirs, counter)
                if r is not None:
                    print(f"| {row}: {what_part} | {size} | {cell(ours, counter)} | "
                          f"{cell(theirs, counter)} | {r:.3f} ({1 / r:.1f}x) | |")

if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
