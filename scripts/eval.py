#!/usr/bin/python3
"""Monte Carlo landings in the simulator (make eval / make demo).

Runs N seeded trials of launch/sitl.launch one after the other (each with its own
roscore on a free port, so nothing leaks between trials), records a bag per trial,
and writes OUT/summary.json, OUT/trials.csv, OUT/table1.md and the plots of
scripts/eval_plots.py. Prints a progress line per trial.
"""
import argparse
import csv
import json
import math
import os
import signal
import socket
import subprocess
import sys
import time

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eval_bag  # noqa: E402
import eval_plots  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SITL = os.path.join(ROOT, "launch", "sitl.launch")

# Zhao et al. 2017, Table 1: 20 outdoor landings, errors from their filtered vision.
PAPER_TABLE1_CM = {"x": {"mean": 2.99, "max": 5.6, "min": 0.33},
                   "y": {"mean": 2.78, "max": 8.5, "min": 0.12}}


def scenario_value(path, key):
    """One value of the scenario as landing_sim's parser reads it (its defaults included):
    landing_sim/scenario_params. Exits with the parser's message (naming the key at fault)
    when the file does not parse."""
    proc = subprocess.run(["rosrun", "landing_sim", "scenario_params", path, key],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.exit("eval: " + (proc.stderr.strip() or "scenario_params %s %s failed" % (path, key)))
    return yaml.safe_load(proc.stdout)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def stats(values):
    if not values:
        return {"mean": None, "max": None, "min": None, "p95": None}
    v = sorted(values)
    p95 = v[min(len(v) - 1, int(math.ceil(0.95 * len(v))) - 1)]
    return {"mean": sum(v) / len(v), "max": v[-1], "min": v[0], "p95": p95}


# A free port can be taken between free_port() and roscore binding it (another eval on the
# same machine starting at that moment): the master then fails before anything of the stack
# ran, so the trial is started again on another port, at most this many times in all.
PORT_ATTEMPTS = 3
PORT_TAKEN = "Address already in use"


def run_trial(args, index, seed, out_dir):
    for attempt in range(PORT_ATTEMPTS):
        trial = launch_trial(args, index, seed, out_dir)
        log = os.path.join(out_dir, "trial_%03d.log" % index)
        if trial.result_stamp is not None or os.path.exists(
                os.path.join(out_dir, "trial_%03d.bag" % index)):
            break
        with open(log) as f:
            if PORT_TAKEN not in f.read():
                break
        print("eval: trial %d: the master's port was taken, starting again (%d of %d)"
              % (index + 1, attempt + 2, PORT_ATTEMPTS), flush=True)
    return trial


def launch_trial(args, index, seed, out_dir):
    bag = os.path.join(out_dir, "trial_%03d.bag" % index)
    log = os.path.join(out_dir, "trial_%03d.log" % index)
    port = free_port()
    env = dict(os.environ)
    env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
    env["ROS_HOSTNAME"] = "127.0.0.1"
    env.pop("ROS_IP", None)
    cmd = ["roslaunch", "-p", str(port), "--screen" if args.console else "--no-summary", SITL,
           "scenario:=%s" % os.path.abspath(args.scenario), "seed:=%d" % seed,
           "ns:=%s" % args.ns, "rviz:=false", "bag:=%s" % bag,
           "record_images:=%s" % ("true" if args.record else "false"),
           "real_time_factor:=%g" % args.real_time_factor]
    if getattr(args, "config_dir", ""):
        cmd.append("config_dir:=%s" % os.path.abspath(args.config_dir))
    wall_limit = args.wall_limit if args.wall_limit > 0 else args.duration_s * 2.0 + 60.0
    start = time.time()
    with open(log, "w") as logf:
        proc = subprocess.Popen(cmd, env=env, stdout=None if args.console else logf,
                                stderr=None if args.console else subprocess.STDOUT,
                                start_new_session=True)
        try:
            proc.wait(timeout=wall_limit)
            timed_out = False
        except subprocess.TimeoutExpired:
            timed_out = True
            os.killpg(proc.pid, signal.SIGINT)
            try:
                proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
    wall = time.time() - start
    trial = eval_bag.read_trial(bag, args.ns) if os.path.exists(bag) else None
    if trial is None:
        trial = eval_bag.Trial()
        trial.reason = ("wall-clock limit of %.0f s reached" % wall_limit if timed_out
                        else "no bag recorded (see %s)" % log)
    elif timed_out and not trial.success and trial.result_stamp is None:
        # Stopped from outside before the simulator gave its result: say so, it is not
        # the stack's outcome (a machine too loaded for the trial's images).
        trial.reason = "wall-clock limit of %.0f s reached before the landing result" % wall_limit
    trial.index, trial.seed, trial.wall_time_s = index, seed, wall
    return trial


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scenario", required=True)
    p.add_argument("--trials", type=int, default=20)
    p.add_argument("--seed", type=int, default=None,
                   help="seed of the first trial (default: the scenario's seed)")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "eval"))
    p.add_argument("--ns", default="uav")
    p.add_argument("--record", action="store_true", help="also record camera images")
    p.add_argument("--verbose", action="store_true",
                   help="print each trial's state transitions")
    p.add_argument("--console", action="store_true",
                   help="show the stack's console output instead of logging it to OUT")
    p.add_argument("--real-time-factor", type=float, default=0.0)
    p.add_argument("--config-dir", default="",
                   help="a folder of parameter overrides instead of launch/config/sitl "
                        "(landing_fsm.yaml, tag_servo.yaml, uwb_localizer.yaml)")
    p.add_argument("--wall-limit", type=float, default=0.0,
                   help="wall seconds per trial before it is stopped (default 2 x duration + 60)")
    args = p.parse_args()
    if not os.path.isfile(args.scenario):
        sys.exit("eval: scenario file not found: %s" % args.scenario)
    # The simulator's parser reads the scenario first: a misspelt or invalid key is named
    # here, before any trial (launch files derive the stack's parameters the same way).
    base_seed = args.seed if args.seed is not None else int(scenario_value(args.scenario, "seed"))
    args.duration_s = float(scenario_value(args.scenario, "duration_s"))
    os.makedirs(args.out, exist_ok=True)

    trials = []
    t0 = time.time()
    for i in range(args.trials):
        t = run_trial(args, i, base_seed + i, args.out)
        trials.append(t)
        print("trial %d/%d seed %d: %s  error x %s cm, y %s cm, radial %s cm, "
              "sim %.1f s, wall %.1f s  (%s)" % (
                  i + 1, args.trials, t.seed, "LANDED" if t.success else "FAILED",
                  fmt(t.error_x_cm), fmt(t.error_y_cm), fmt(t.error_radial_cm),
                  t.sim_time_s or 0.0, t.wall_time_s, t.reason), flush=True)
        if args.verbose:
            for line in t.transitions:
                print("    " + line)
    wall_total = time.time() - t0
    summary = summarize(args, trials, wall_total)
    write_outputs(args.out, trials, summary)
    eval_plots.write_all(args.out, trials, summary, PAPER_TABLE1_CM)
    print("%d/%d landed; radial error mean %s cm, max %s cm; wall %.0f s; results in %s" % (
        summary["successes"], summary["trials"], fmt(summary["error_radial_cm"]["mean"]),
        fmt(summary["error_radial_cm"]["max"]), wall_total, args.out))
    return 0 if summary["successes"] == summary["trials"] else 1


def fmt(v):
    return "n/a" if v is None else "%.2f" % v


def summarize(args, trials, wall_total):
    landed = [t for t in trials if t.success]
    summary = {
        "scenario": os.path.abspath(args.scenario),
        "trials": len(trials),
        "successes": len(landed),
        "error_x_cm": stats([abs(t.error_x_cm) for t in landed]),
        "error_y_cm": stats([abs(t.error_y_cm) for t in landed]),
        "error_radial_cm": stats([t.error_radial_cm for t in landed]),
        "vision_error_x_cm": stats([abs(t.vision_error_x_cm) for t in landed
                                    if t.vision_error_x_cm is not None]),
        "vision_error_y_cm": stats([abs(t.vision_error_y_cm) for t in landed
                                    if t.vision_error_y_cm is not None]),
        "touchdown_speed_m_s": stats([t.touchdown_speed for t in landed]),
        "sim_time_s": sum(t.sim_time_s or 0.0 for t in trials),
        "wall_time_s": wall_total,
        "paper_table1_cm": PAPER_TABLE1_CM,
        "failures": [{"seed": t.seed, "reason": t.reason} for t in trials if not t.success],
    }
    return summary


def write_outputs(out, trials, summary):
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    with open(os.path.join(out, "trials.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial", "seed", "success", "reason", "error_x_cm", "error_y_cm",
                    "error_radial_cm", "vision_error_x_cm", "vision_error_y_cm",
                    "touchdown_speed_m_s", "flight_time_s", "sim_time_s", "wall_time_s",
                    "retries"])
        for t in trials:
            w.writerow([t.index, t.seed, int(bool(t.success)), t.reason, t.error_x_cm,
                        t.error_y_cm, t.error_radial_cm, t.vision_error_x_cm,
                        t.vision_error_y_cm, t.touchdown_speed, t.flight_time_s,
                        t.sim_time_s, round(t.wall_time_s, 2), t.retries])


if __name__ == "__main__":
    sys.exit(main())
