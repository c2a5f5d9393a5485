#!/usr/bin/env python3
"""Model/Plain ratios of fabric_frame_bench that hold on a shared machine.

Each row runs in a process of its own (rows sharing a process bias each other, see README.md),
Model and Plain alternately, so that the two rows of a pair ran seconds apart, under the same load.
The ratio of each pair is taken, and the median of those ratios is the figure to quote; the range
shows how much the machine moved. Every process's JSON is kept in --out for fabric_table.py.

  python3 tests/bench/fabric_pairs.py build/bin/fabric_frame_bench --sizes 100 316 --pairs 7
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys


def run_row(binary, row, side, repetitions, out):
    subprocess.run([binary, f"--benchmark_filter=FabricFrame_{row}/{side}/",
                    f"--benchmark_repetitions={repetitions}", f"--benchmark_out={out}",
                    "--benchmark_out_format=json"], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    runs = [b for b in json.loads(out.read_text())["benchmarks"]
            if b.get("run_type", "iteration") == "iteration"]
    if not runs or any(b.get("error_occurred") for b in runs):
        sys.exit(f"{out}: FabricFrame_{row}/{side} reported no frames or an error")
    return statistics.median(b["ms_per_frame"] for b in runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 316, 1000])
    parser.add_argument("--pairs", type=int, default=5, help="Model/Plain pairs per size")
    parser.add_argument("--repetitions", type=int, default=3, help="per process; medians")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("fabric_pairs"))
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    print("| size | pairs | Model ms (median) | Plain ms (median) | Model/Plain median | range |")
    print("|---|---|---|---|---|---|")
    for side in args.sizes:
        model, plain, ratios = [], [], []
        for p in range(args.pairs):
            # alternate which row goes first, so neither always runs on the warmer machine
            order = ("Model", "Plain") if p % 2 == 0 else ("Plain", "Model")
            ms = {row: run_row(args.binary, row, side, args.repetitions,
                               args.out / f"{row}_{side}_{p}.json") for row in order}
            model.append(ms["Model"])
            plain.append(ms["Plain"])
            ratios.append(ms["Model"] / ms["Plain"])
        print(f"| {side} | {args.pairs} | {statistics.median(model):.3g} | "
              f"{statistics.median(plain):.3g} | {statistics.median(ratios):.3f} | "
              f"{min(ratios):.2f}-{max(ratios):.2f} |", flush=True)


if __name__ == "__main__":
    main()
