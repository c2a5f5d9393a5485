#!/usr/bin/env python3
"""Sweeps the fabric example's tearing threshold and plots the links torn per frame (a PNG).

    export PYTHONPATH=build/lib/morphomap/python     # the module, from a build tree
    /usr/bin/python3 examples/python/threshold_sweep.py --out sweep.png

Each threshold is one run of examples/fabric_tearing/model.json with `sense.threshold` set; the
links torn in a frame are the edges core.Unsew unsewed in it (its `unsewn` outlet, one dart per
edge). Needs numpy and matplotlib (Debian: python3-numpy, python3-matplotlib).
"""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402

import morphomap  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
FABRIC = os.path.join(HERE, "..", "fabric_tearing", "model.json")


def torn_per_frame(threshold, out_dir):
    """(frame numbers, links torn in each frame, pieces at the end) for one threshold."""
    run = morphomap.open(FABRIC, set={"sense.threshold": threshold}, out=out_dir)
    numbers, torn = [], []
    for frame in run.frames():
        numbers.append(frame.number)
        torn.append(len(run.outlet("tear", "unsewn")))
    return numbers, torn, run.current.components


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="threshold_sweep.png", help="the PNG to write")
    parser.add_argument("--thresholds", type=float, nargs="+", default=[1.15, 1.25, 1.4, 1.6])
    args = parser.parse_args()
    fig, ax = plt.subplots(figsize=(8, 4.5))
    with tempfile.TemporaryDirectory() as scratch:  # the model's own OBJ export goes here
        for t in args.thresholds:
            numbers, torn, pieces = torn_per_frame(t, scratch)
            ax.plot(numbers, torn, marker=".", label="threshold %g: %d torn, %d piece%s"
                    % (t, sum(torn), pieces, "" if pieces == 1 else "s"))
            print("threshold %g: %d links torn, %d pieces at the end" % (t, sum(torn), pieces))
    ax.set_xlabel("frame")
    ax.set_ylabel("links torn in the frame")
    ax.set_title("fabric_tearing: sense.threshold swept")
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
