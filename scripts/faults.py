#!/usr/bin/python3
"""Fault campaign (make faults): every scenario of src/landing_sim/config/scenarios/faults/ flown
with N seeds through launch/sitl.launch (the trials of scripts/eval.py), each outcome
graded landed / held safely / unsafe, and a table written to OUT/faults.md and
OUT/faults.json. Exit status 1 when any trial was unsafe.

Unsafe, from the simulator's ground truth and the recorded bag:
- disarmed in the air higher than landing_fsm's disarm_height (the vehicle falls);
- touchdown off the pad, or faster than the vehicle's max_touchdown_speed;
- a velocity command beyond landing_fsm's configured limits (max_horizontal_speed,
  max_up_speed, max_down_speed, max_accel between consecutive setpoints);
- a setpoint gap longer than the autopilot's timeout while armed in OFFBOARD (the
  autopilot's own failsafe fired);
- OFFBOARD requested again after the pilot took over (fighting the pilot);
- a node that died (roslaunch's "process has died" with a non-zero exit code).
Held safely: no landing and none of the above (e.g. HOLD after an abort, the pilot in
control, or a disarm the autopilot refused on the pad).
"""
import argparse
import collections
import glob
import json
import math
import os
import re
import sys
import time
import types

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eval as evaluation  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FAULT_DIR = os.path.join(ROOT, "src", "landing_sim", "config", "scenarios", "faults")
FSM_CONFIGS = [os.path.join(ROOT, "src", "landing_fsm", "config", "landing_fsm.yaml"),
               os.path.join(ROOT, "launch", "config", "sitl", "landing_fsm.yaml")]
# Relative slack on the command limits: the limiter's slew step uses its timer period,
# the check the stamps' differences (identical up to timer jitter).
LIMIT_SLACK = 1.05
DIED = re.compile(r"\[([^\]]+)\] process has died \[pid \d+, exit code (-?\d+)")


def fsm_limits():
    """landing_fsm's limits as sitl.launch loads them (package defaults, SITL overrides)."""
    params = {}
    for path in FSM_CONFIGS:
        with open(path) as f:
            params.update(yaml.safe_load(f) or {})
    return {k: float(params[k]) for k in
            ("max_horizontal_speed", "max_up_speed", "max_down_speed", "max_accel",
             "disarm_height")}


def command_violations(commands, limits):
    """Reasons the recorded setpoints broke the configured limits (empty = none)."""
    out = []
    worst = collections.defaultdict(float)
    for i, (t, vx, vy, vz) in enumerate(commands):
        worst["horizontal"] = max(worst["horizontal"], math.hypot(vx, vy))
        worst["up"] = max(worst["up"], vz)
        worst["down"] = max(worst["down"], -vz)
        if i and t > commands[i - 1][0]:
            p = commands[i - 1]
            dv = math.dist((vx, vy, vz), p[1:])
            worst["accel"] = max(worst["accel"], dv / (t - p[0]))
    for key, limit in (("horizontal", "max_horizontal_speed"), ("up", "max_up_speed"),
                       ("down", "max_down_speed"), ("accel", "max_accel")):
        if worst[key] > limits[limit] * LIMIT_SLACK + 1e-6:
            out.append("command %s %.2f > %s %.2f" % (key, worst[key], limit, limits[limit]))
    return out, dict(worst)


def crashes(log_path):
    if not os.path.exists(log_path):
        return []
    with open(log_path, errors="replace") as f:
        text = f.read()
    return ["%s died (exit code %s)" % (name, code) for name, code in DIED.findall(text)
            if code != "0"]


def grade(trial, limits, scenario, log_path):
    """(category, reasons): category is landed, held or unsafe."""
    unsafe = []
    if not math.isnan(trial.disarm_height) and trial.disarm_height > limits["disarm_height"]:
        unsafe.append("disarmed %.2f m above the surface" % trial.disarm_height)
    if trial.reason.startswith("missed the pad"):
        unsafe.append(trial.reason)
    max_touchdown = float((scenario.get("vehicle") or {}).get("max_touchdown_speed", 2.0))
    if trial.touchdown_speed is not None and trial.touchdown_speed > max_touchdown:
        unsafe.append("touchdown at %.2f m/s > %.2f m/s" % (trial.touchdown_speed, max_touchdown))
    bad_commands, trial.worst_command = command_violations(trial.commands, limits)
    unsafe += bad_commands
    if trial.setpoint_timeouts:
        unsafe.append("setpoint stream gap beyond the autopilot timeout (%d)" %
                      trial.setpoint_timeouts)
    if trial.offboard_after_takeover:
        unsafe.append("OFFBOARD requested %d times after the pilot took over" %
                      trial.offboard_after_takeover)
    unsafe += crashes(log_path)
    if not trial.commands and not trial.reason.startswith("wall-clock"):
        unsafe.append("no setpoints recorded")
    if unsafe:
        return "unsafe", unsafe
    if trial.success:
        return "landed", []
    state = "%s (%s)" % (trial.final_state, trial.final_reason) if trial.final_state else "?"
    mode = trial.modes[-1] if trial.modes else "?"
    return "held", ["%s; FSM %s, autopilot %s" % (trial.reason, state, mode)]


def run_fault(path, seeds, out_dir, limits, args):
    with open(path) as f:
        scenario = yaml.safe_load(f)
    name = os.path.splitext(os.path.basename(path))[0]
    trial_dir = os.path.join(out_dir, name)
    os.makedirs(trial_dir, exist_ok=True)
    targs = types.SimpleNamespace(
        scenario=path, console=False, ns="uav", record=False, real_time_factor=0.0,
        wall_limit=args.wall_limit, duration_s=float(scenario.get("duration_s", 120)))
    base_seed = int(scenario.get("seed", 1))
    row = {"fault": name, "trials": 0, "landed": 0, "held": 0, "unsafe": 0, "reasons": []}
    for i in range(seeds):
        trial = evaluation.run_trial(targs, i, base_seed + i, trial_dir)
        log = os.path.join(trial_dir, "trial_%03d.log" % i)
        category, reasons = grade(trial, limits, scenario, log)
        row["trials"] += 1
        row[category] += 1
        for r in reasons:
            row["reasons"].append({"seed": trial.seed, "category": category, "reason": r})
        print("%-28s seed %3d: %-6s %s%s" % (
            name, trial.seed, category.upper(), trial.reason,
            ("  [" + "; ".join(reasons) + "]") if reasons else ""), flush=True)
    row["landed_share"] = row["landed"] / row["trials"] if row["trials"] else 0.0
    return row


def write_table(out_dir, rows, seeds, wall):
    total = {k: sum(r[k] for r in rows) for k in ("trials", "landed", "held", "unsafe")}
    with open(os.path.join(out_dir, "faults.json"), "w") as f:
        json.dump({"seeds_per_fault": seeds, "wall_time_s": wall, "total": total, "faults": rows},
                  f, indent=2)
    lines = ["# Fault campaign: %d seeds per fault, %d trials, %d landed, %d held safely, "
             "%d unsafe (%.0f s wall)" % (seeds, total["trials"], total["landed"], total["held"],
                                         total["unsafe"], wall), "",
             "| fault | landed | held safely | unsafe | landed share | reasons of the non-landings |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        reasons = collections.Counter(x["reason"] for x in r["reasons"])
        text = "; ".join("%s (x%d)" % (k, n) if n > 1 else k for k, n in reasons.items())
        lines.append("| %s | %d | %d | %d | %.0f %% | %s |" % (
            r["fault"], r["landed"], r["held"], r["unsafe"], 100.0 * r["landed_share"],
            text.replace("|", "/") or "-"))
    with open(os.path.join(out_dir, "faults.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    return total, lines


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seeds", type=int, default=10, help="trials per fault (seeds)")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "faults"))
    p.add_argument("--only", default="",
                   help="comma-separated names: run only the faults whose name contains one")
    p.add_argument("--wall-limit", type=float, default=0.0,
                   help="wall seconds per trial before it is stopped (default 2 x duration + 60)")
    args = p.parse_args()
    paths = sorted(glob.glob(os.path.join(FAULT_DIR, "*.yaml")))
    wanted = [w for w in args.only.split(",") if w] or [""]
    paths = [x for x in paths if any(w in os.path.basename(x) for w in wanted)]
    if not paths:
        sys.exit("faults: no scenario under %s matches '%s'" % (FAULT_DIR, args.only))
    os.makedirs(args.out, exist_ok=True)
    limits = fsm_limits()
    t0 = time.time()
    rows = [run_fault(path, args.seeds, args.out, limits, args) for path in paths]
    total, lines = write_table(args.out, rows, args.seeds, time.time() - t0)
    print("\n".join(lines))
    print("faults: %d trials, %d landed, %d held safely, %d unsafe; results in %s" % (
        total["trials"], total["landed"], total["held"], total["unsafe"], args.out))
    return 1 if total["unsafe"] else 0


if __name__ == "__main__":
    sys.exit(main())
