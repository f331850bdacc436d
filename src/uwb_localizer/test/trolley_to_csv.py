#!/usr/bin/python3
"""Converts the planar-trolley UWB dataset (../shared/data/uwb-planar-trolley: its README
gives the file formats, the anchors and the tags' offsets) into uwb_localizer_replay's
inputs, one set per tag:

  anchors.yaml            {A0: [x, y, z], ...}, read from the README's table
  ranges_tag<j>.csv       t,anchor,range on the UWB clock (s since the day's midnight)
  truth_tag<j>.csv        t,x,y,z of tag j: the rigid body's centroid plus its rotation
                          applied to the tag's offset, interpolated at each UWB epoch

The motion-capture clock and quaternion order are not taken on trust: the order of the four
quaternion columns (all 24 readings as w, x, y, z) and the clock offset (+-0.5 s, 50 ms,
then 10 ms around the best) are the pair whose truth explains the ranges best (the
smallest median absolute range residual after a per-anchor median), which needs no
localizer. Both are printed, with how upright the body stays (a trolley's z axis does).
On the "mid" run the best reading is neither of the two the README names: the columns
hold (x, w, z, y) (or (y, w, z, x): x and y are ~0 for a yawing trolley), which keeps the
body upright and leaves 0.047 m of residual for every tag, where w-last leaves 0.09 m
(0.13 m for tag 2) and tilts the body's z axis anywhere.

usage: trolley_to_csv.py DATA_DIR OUT_DIR
"""
import csv
import datetime
import itertools
import json
import os
import re
import sys

import numpy as np


def seconds(stamp):
    t = datetime.datetime.strptime(stamp.strip(), "%Y-%m-%d %H:%M:%S.%f")
    return t.hour * 3600 + t.minute * 60 + t.second + t.microsecond * 1e-6


def read_readme(path):
    text = open(path).read()
    anchors = {}
    for m in re.finditer(r"^\|\s*(\d+)\s*\|\s*([-\d.]+)\s*\|\s*([-\d.]+)\s*\|\s*([-\d.]+)\s*\|",
                         text, re.M):
        anchors[int(m.group(1))] = [float(m.group(k)) for k in (2, 3, 4)]
    tags = {}
    for m in re.finditer(r"tag (\d) \(([-\d.]+),\s*([-\d.]+),\s*([-\d.]+)\)", text):
        tags[int(m.group(1))] = [float(m.group(k)) for k in (2, 3, 4)]
    if len(anchors) != 8 or len(tags) != 3:
        sys.exit("trolley_to_csv: README: expected 8 anchors and 3 tags, got %d and %d"
                 % (len(anchors), len(tags)))
    return [anchors[i] for i in range(8)], [tags[j] for j in range(3)]


def read_ranges(path):
    t, r = [], []
    for row in csv.reader(open(path)):
        if not row:
            continue
        t.append(seconds(row[0]))
        values = []
        for v in row[1:25]:
            try:
                values.append(float(v))
            except ValueError:
                values.append(float("nan"))
        values += [float("nan")] * (24 - len(values))
        r.append(values)
    return np.array(t), np.array(r)  # r[k, 3 i + j]: anchor i to tag j


def read_mocap(path):
    rows = list(csv.reader(open(path)))[1:]
    t = np.array([seconds(row[0]) for row in rows])
    v = np.array([[float(x) for x in row[1:8]] for row in rows])
    return t, v[:, :3], v[:, 3:7]


def rotate(q_wxyz, v):
    w, x, y, z = q_wxyz.T
    r = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)
    return np.einsum("kij,j->ki", r, np.asarray(v))


def tag_truth(mt, centroid, quat, order, offset, at):
    """order: the file's columns that hold w, x, y, z."""
    q = quat[:, list(order)]
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    p = centroid + rotate(q, offset)
    return np.stack([np.interp(at, mt, p[:, k]) for k in range(3)], -1)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    anchors, tags = read_readme(os.path.join(data, "README.md"))
    ut, ranges = read_ranges(os.path.join(data, "uwb_ranges_mid.csv"))
    mt, centroid, quat = read_mocap(os.path.join(data, "motion_capture_mid.csv"))
    a = np.array(anchors)
    inside = (ut > mt[0] + 0.5) & (ut < mt[-1] - 0.5)
    search = np.nonzero(inside)[0][::4]  # every 4th epoch: enough to rank the readings

    def misfit(order, shift, rows=search):
        residuals = []
        for j, offset in enumerate(tags):
            p = tag_truth(mt, centroid, quat, order, offset, ut[rows] + shift)
            for i in range(8):
                r = ranges[rows, 3 * i + j] - np.linalg.norm(p - a[i], axis=1)
                r = r[np.isfinite(r)]
                residuals.append(np.abs(r - np.median(r)))
        return float(np.median(np.concatenate(residuals)))

    coarse = np.round(np.arange(-0.5, 0.5001, 0.05), 3)
    _, order, shift = min((misfit(o, s), o, s) for o in itertools.permutations(range(4))
                          for s in coarse)
    fine = np.round(np.arange(shift - 0.05, shift + 0.0501, 0.01), 3)
    _, shift = min((misfit(order, s), s) for s in fine)
    all_rows = np.nonzero(inside)[0]
    residual = misfit(order, shift, all_rows)
    q = quat[:, list(order)]
    up = rotate(q / np.linalg.norm(q, axis=1, keepdims=True), [0.0, 0.0, 1.0])[:, 2]
    print("trolley_to_csv: quaternion columns (w, x, y, z) = %s, truth clock = UWB clock %+.2f s, "
          "median |range residual| %.3f m (w-last: %.3f m); body z axis up: %.3f +- %.3f"
          % (order, shift, residual, misfit((3, 0, 1, 2), shift, all_rows), up.mean(), up.std()))

    with open(os.path.join(out, "anchors.yaml"), "w") as f:
        f.write("# The planar trolley's anchors (its README), frame of the motion capture.\n")
        for i, p in enumerate(anchors):
            f.write("A%d: [%.4f, %.4f, %.4f]\n" % (i, p[0], p[1], p[2]))
    for j, offset in enumerate(tags):
        with open(os.path.join(out, "ranges_tag%d.csv" % j), "w") as f:
            f.write("t,anchor,range\n")
            for k in np.nonzero(inside)[0]:
                for i in range(8):
                    v = ranges[k, 3 * i + j]
                    if np.isfinite(v):
                        f.write("%.3f,A%d,%.2f\n" % (ut[k], i, v))
        p = tag_truth(mt, centroid, quat, order, offset, ut[inside] + shift)
        with open(os.path.join(out, "truth_tag%d.csv" % j), "w") as f:
            f.write("t,x,y,z\n")
            for t, q in zip(ut[inside], p):
                f.write("%.3f,%.4f,%.4f,%.4f\n" % (t, q[0], q[1], q[2]))
    with open(os.path.join(out, "conversion.json"), "w") as f:
        json.dump({"quaternion_columns_wxyz": list(order), "truth_clock_shift_s": shift,
                   "median_abs_range_residual_m": residual,
                   "epochs": int(inside.sum())}, f)


if __name__ == "__main__":
    main()
