#!/usr/bin/env python3
"""Model/Plain ratios of fabric_frame_bench that hold on a shared machine.

Each row runs in a process of its own (rows sharing a process bias each other, see README.md),
Model and Plain alternately, so that the two rows of a pair ran seconds apart, under the same load.
The ratio of each pair is taken, and the median of those ratios is the figure to quote; the range
shows how much the machine moved. Every process's JSON is kept in --out; the script also writes
there pairs.json (each pair's two medians and ratio) and all_rows.json (every repetition of every
process, for fabric_table.py).

Before each process the kernel is asked to compact free memory (/proc/sys/vm/compact_memory, when
writable: root). Without it, on the 2-core VM a process started right after a Model process often
ran its topology lines 50 % slower (selection, modification, cluster update, geometry; streaming
lines unchanged), whichever row it was: the pages a process gets, not the code, decided.

  python3 tests/bench/fabric_pairs.py build/bin/fabric_frame_bench --sizes 100 316 --pairs 9
  python3 tests/bench/fabric_pairs.py --summarize fabric_pairs   # the table again, from the files

--rows A B and --counter C pair other rows on another counter: --rows Model PythonSensor --counter
sensing_ms is how much slower the sensor written in Python senses than core's.
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys

COMPACT = pathlib.Path("/proc/sys/vm/compact_memory")
ROWS = ("Model", "Plain")


def compact_memory():
    try:
        COMPACT.write_text("1")
        return True
    except OSError:
        return False


def repetitions_of(path):
    runs = [b for b in json.loads(path.read_text())["benchmarks"]
            if b.get("run_type", "iteration") == "iteration"]
    if not runs or any(b.get("error_occurred") for b in runs):
        sys.exit(f"{path}: no frames, or the row reported an error")
    return runs


def run_row(binary, row, side, repetitions, out, compact):
    if compact:
        compact_memory()
    subprocess.run([binary, f"--benchmark_filter=FabricFrame_{row}/{side}/",
                    f"--benchmark_repetitions={repetitions}", f"--benchmark_out={out}",
                    "--benchmark_out_format=json"], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    repetitions_of(out)


def summarize(out, rows=ROWS, counter="ms_per_frame"):
    """Pairs from the files <Row>_<side>_<pair>.json in `out`: the table of `counter`, pairs.json
    and all_rows.json."""
    pairs, merged, context = {}, [], None
    for path in sorted(out.glob("*_*_*.json")):
        parts = path.stem.split("_")
        if len(parts) != 3 or parts[0] not in rows:
            continue
        row, side, pair = parts[0], int(parts[1]), int(parts[2])
        runs = repetitions_of(path)
        context = context or json.loads(path.read_text())["context"]
        merged += runs
        pairs.setdefault(side, {}).setdefault(pair, {})[row] = statistics.median(
            b[counter] for b in runs)
    summary = {}
    first, second = rows
    print(f"| size | pairs | {first} {counter} (median) | {second} {counter} (median) | "
          f"{first}/{second} median | range |")
    print("|---|---|---|---|---|---|")
    for side in sorted(pairs):
        done = [dict(pair=p, **ms, ratio=ms[first] / ms[second])
                for p, ms in sorted(pairs[side].items()) if len(ms) == 2]
        summary[side] = done
        ratios = [d["ratio"] for d in done]
        print(f"| {side} | {len(done)} | {statistics.median(d[first] for d in done):.3g} | "
              f"{statistics.median(d[second] for d in done):.3g} | "
              f"{statistics.median(ratios):.3f} | {min(ratios):.2f}-{max(ratios):.2f} |")
    (out / "pairs.json").write_text(json.dumps(summary, indent=1) + "\n")
    (out / "all_rows.json").write_text(
        json.dumps({"context": context, "benchmarks": merged}, indent=1) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary", nargs="?", help="fabric_frame_bench")
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 316, 1000])
    parser.add_argument("--pairs", type=int, default=5, help="Model/Plain pairs per size")
    parser.add_argument("--repetitions", type=int, default=3, help="per process; medians")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("fabric_pairs"))
    parser.add_argument("--no-compact", action="store_true",
                        help="do not compact free memory before each process")
    parser.add_argument("--rows", nargs=2, default=list(ROWS), metavar=("A", "B"),
                        help="the two rows paired (FabricFrame_<row>), A/B reported")
    parser.add_argument("--counter", default="ms_per_frame", help="the counter compared")
    parser.add_argument("--summarize", type=pathlib.Path, metavar="DIR",
                        help="run nothing: the table of the files already in DIR")
    args = parser.parse_args()
    if args.summarize:
        summarize(args.summarize, tuple(args.rows), args.counter)
        return
    if not args.binary:
        parser.error("the fabric_frame_bench binary is needed, unless --summarize is given")
    args.out.mkdir(parents=True, exist_ok=True)
    compact = not args.no_compact and compact_memory()
    print("free memory compacted before each process" if compact else
          "free memory not compacted (needs root, or --no-compact given)", flush=True)
    for side in args.sizes:
        for p in range(args.pairs):
            # alternate which row goes first, so neither always follows the other
            order = tuple(args.rows) if p % 2 == 0 else tuple(reversed(args.rows))
            for row in order:
                run_row(args.binary, row, side, args.repetitions,
                        args.out / f"{row}_{side}_{p}.json", compact)
    summarize(args.out, tuple(args.rows), args.counter)


if __name__ == "__main__":
    main()
