#!/usr/bin/env python3
"""The fabric_frame_bench table of tests/bench/README.md from --benchmark_out JSON files:
Model and Plain per size, ms per frame and per line, the Model/Plain ratio, the memory bound.
With --benchmark_repetitions, every counter is the median of the repetitions."""
import json
import statistics
import sys

LINES = ["sensing_ms", "selection_ms", "modification_ms", "cluster_update_ms", "animation_ms",
         "geometry_ms", "engine_ms"]


def ms(value):
    return f"{value:.2f}" if value < 10 else f"{value:.1f}"


def main(paths):
    runs = {}
    for b in (b for path in paths for b in json.load(open(path))["benchmarks"]):
        if b.get("run_type", "iteration") != "iteration":
            continue  # the mean, median and stddev rows of repetitions: medians are taken below
        kind, side = b["name"].split("/")[0].split("_")[1], int(b["name"].split("/")[1])
        runs.setdefault((side, kind), []).append(b)
    rows = {key: {k: statistics.median(r[k] for r in rs) for k in rs[0]
                  if isinstance(rs[0][k], (int, float))}
            for key, rs in runs.items()}
    print("| size | row | ms/frame | " + " | ".join(l[:-3] for l in LINES) +
          " | bound ms | x bound | ns/quad | Model/Plain | max RSS MB |")
    print("|---" * (len(LINES) + 8) + "|")
    for side in sorted({s for s, _ in rows}):
        for kind in ("Model", "Plain"):
            b = rows.get((side, kind))
            if not b:
                continue
            plain = rows.get((side, "Plain"))
            ratio = b["ms_per_frame"] / plain["ms_per_frame"] if plain and kind == "Model" else None
            cells = [ms(b[l]) for l in LINES]
            print(f"| {side} | {kind} | {ms(b['ms_per_frame'])} | " + " | ".join(cells) +
                  f" | {b['bound_ms']:.1f} | {b['bound_ratio']:.1f} | {b['ns_per_quad']:.0f} | " +
                  (f"{ratio:.2f}" if ratio else "") + f" | {b['max_rss_MB']:.0f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
