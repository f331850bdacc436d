#!/usr/bin/env python3
"""RMS of the true horizontal error while the landing descends, per trial bag.

The error at contact (what eval.py grades) is one sample of the tracking error and varies
between two runs of one seed; the RMS over DESCENDING and TOUCHDOWN (ground truth from
the simulator's tf, sampled at each landing_fsm/status) ranks two codes with fewer trials.

    scripts/descent_error.py <folder with trial_*.bag> [--ns uav]
"""
import argparse
import bisect
import glob
import math
import os
import sys

import rosbag

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eval_bag  # noqa: E402


def nearest(track, stamp):
    stamps = [p[0] for p in track]
    i = min(max(bisect.bisect_left(stamps, stamp), 0), len(stamps) - 1)
    return track[i]


def descent_rms(bag_path, ns):
    trial = eval_bag.read_trial(bag_path, ns)
    squares = []
    for _, m, _ in rosbag.Bag(bag_path).read_messages(topics=["landing_fsm/status"]):
        if m.state not in ("DESCENDING", "TOUCHDOWN") or not trial.pad_gt:
            continue
        s = m.header.stamp.to_sec()
        pad, vehicle = nearest(trial.pad_gt, s), nearest(trial.vehicle_gt, s)
        squares.append((vehicle[1] - pad[1]) ** 2 + (vehicle[2] - pad[2]) ** 2)
    rms = math.sqrt(sum(squares) / len(squares)) if squares else float("nan")
    return rms, len(squares), trial.reason


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("folder")
    p.add_argument("--ns", default="uav")
    args = p.parse_args()
    bags = sorted(glob.glob(os.path.join(args.folder, "trial_*.bag")))
    if not bags:
        sys.exit("no trial_*.bag in %s" % args.folder)
    for bag in bags:
        rms, n, reason = descent_rms(bag, args.ns)
        print("%s descent rms %.1f cm (%d ticks) final %s" % (os.path.basename(bag), 100 * rms, n,
                                                                reason))


if __name__ == "__main__":
    main()
