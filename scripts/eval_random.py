#!/usr/bin/python3
"""make eval-random N=100 SEED=1: landings on scenarios drawn at random from the
distribution of scripts/random_scenarios.py (what users fly), one trial each.

Every drawn scenario is written to OUT/scenarios/ (replay one with
`make eval SCENARIO=OUT/scenarios/random_007.yaml TRIALS=1`); scenarios no stack could
land (random_scenarios.feasibility) are written to OUT/rejected/ and counted apart, so
N counts feasible scenarios. Each trial is graded like the fault campaign's
(scripts/faults.py: landed / held safely / unsafe). OUT/summary.json and OUT/summary.md
list the landed share, the radial error percentiles and every failure with its reason
and scenario file. Exit status 1 when a trial was unsafe.
"""
import argparse
import json
import os
import random
import sys
import time
import types

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import eval as evaluation  # noqa: E402
import faults  # noqa: E402
import random_scenarios  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def percentile(values, q):
    if not values:
        return None
    v = sorted(values)
    return v[min(len(v) - 1, max(0, int(-(-q * len(v) // 1)) - 1))]


def describe(s):
    p, c = s["platform"], s["camera"]
    tags = random_scenarios.board_tags(s)
    t = dict(tags[0], family=random_scenarios.board_family(s))  # the main tag: the board's first
    board = " + %d small" % (len(tags) - 1) if len(tags) > 1 else ""
    return "%s %.2f m/s, %s %.2f m%s, %dx%d %.0f deg %.0f Hz %.2f s, tau %.2f s" % (
        p["motion"], p["speed"], t["family"], t["size"], board, c["width"], c["height"],
        c["hfov_deg"], c["rate_hz"], c["latency_s"], s["vehicle"]["tau_s"])


def generate(n, seed, out, stack_max_speed):
    """n feasible scenarios (and the rejected ones met on the way), written to out."""
    rng = random.Random(seed)
    accepted, rejected = [], []
    os.makedirs(os.path.join(out, "scenarios"), exist_ok=True)
    os.makedirs(os.path.join(out, "rejected"), exist_ok=True)
    index = 0
    while len(accepted) < n:
        scenario = random_scenarios.draw(rng, index)
        reason = random_scenarios.feasibility(scenario, stack_max_speed)
        folder = "rejected" if reason else "scenarios"
        path = os.path.join(out, folder, "random_%03d.yaml" % index)
        fit, detect = random_scenarios.heights(scenario)
        header = ("# make eval-random SEED=%d, scenario %d: %s\n# board fits the image above "
                  "%.2f m, decodable below %.2f m%s\n" % (
                      seed, index, describe(scenario), fit, detect,
                      "\n# rejected: " + reason if reason else ""))
        with open(path, "w") as f:
            f.write(header + yaml.safe_dump(scenario, default_flow_style=None, sort_keys=False))
        (rejected if reason else accepted).append((path, scenario, reason))
        index += 1
    return accepted, rejected


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--n", type=int, default=100, help="feasible scenarios to fly")
    p.add_argument("--seed", type=int, default=1, help="seed of the scenario generator")
    p.add_argument("--out", default=os.path.join(ROOT, "out", "eval_random"))
    p.add_argument("--config-dir", default="",
                   help="parameter overrides instead of launch/config/sitl (see eval.py)")
    p.add_argument("--only", default="",
                   help="comma-separated scenario numbers (random_NNN) to fly (all by default)")
    p.add_argument("--generate-only", action="store_true",
                   help="write the scenarios, fly none")
    p.add_argument("--wall-limit", type=float, default=0.0,
                   help="wall seconds per trial before it is stopped (default 6 x duration: "
                        "a 1920x1080 camera at 30 Hz runs the lockstep simulator at ~0.1 x "
                        "real time on a loaded 2-core machine)")
    args = p.parse_args()
    if args.wall_limit <= 0:
        args.wall_limit = 6.0 * random_scenarios.DURATION_S
    os.makedirs(args.out, exist_ok=True)
    limits = faults.fsm_limits()
    accepted, rejected = generate(args.n, args.seed, args.out, limits["max_horizontal_speed"])
    for path, _, reason in rejected:
        print("rejected %s: %s" % (os.path.basename(path), reason))
    if args.generate_only:
        print("%d scenarios in %s, %d rejected" % (len(accepted), args.out, len(rejected)))
        return 0
    rows = []
    t0 = time.time()
    trial_dir = os.path.join(args.out, "trials")
    os.makedirs(trial_dir, exist_ok=True)
    only = {int(x) for x in args.only.split(",") if x}
    for i, (path, scenario, _) in enumerate(accepted):
        if only and int(os.path.basename(path)[len("random_"):-len(".yaml")]) not in only:
            continue
        targs = types.SimpleNamespace(
            scenario=path, console=False, ns="uav", record=False, real_time_factor=0.0,
            wall_limit=args.wall_limit, duration_s=float(scenario["duration_s"]),
            config_dir=args.config_dir)
        trial = evaluation.run_trial(targs, i, int(scenario["seed"]), trial_dir)
        log = os.path.join(trial_dir, "trial_%03d.log" % i)
        category, reasons = faults.grade(trial, limits, scenario, log)
        row = {"scenario": path, "description": describe(scenario), "category": category,
               "reason": trial.reason, "details": reasons, "error_radial_cm": trial.error_radial_cm,
               "flight_time_s": trial.flight_time_s, "retries": trial.retries,
               "final_state": trial.final_state, "final_reason": trial.final_reason}
        rows.append(row)
        print("%3d/%d %-16s %-6s %s cm  %s  (%s)%s" % (
            i + 1, len(accepted), os.path.basename(path), category.upper(),
            evaluation.fmt(trial.error_radial_cm), row["description"], trial.reason,
            ("  [" + "; ".join(reasons) + "]") if reasons else ""), flush=True)
    summary = summarize(args, rows, rejected, time.time() - t0)
    write(args.out, summary)
    print(summary_lines(summary)[0])
    return 1 if summary["unsafe"] else 0


def summarize(args, rows, rejected, wall):
    landed = [r for r in rows if r["category"] == "landed"]
    errors = [r["error_radial_cm"] for r in landed if r["error_radial_cm"] is not None]
    by_motion = {}
    for r in rows:
        motion = r["description"].split()[0]
        m = by_motion.setdefault(motion, {"trials": 0, "landed": 0, "errors": []})
        m["trials"] += 1
        if r["category"] == "landed":
            m["landed"] += 1
            m["errors"].append(r["error_radial_cm"])
    for m in by_motion.values():
        m["p95_cm"] = percentile(m.pop("errors"), 0.95)
    return {
        "generator_seed": args.seed, "trials": len(rows), "landed": len(landed),
        "held": sum(r["category"] == "held" for r in rows),
        "unsafe": sum(r["category"] == "unsafe" for r in rows),
        "landed_share": len(landed) / len(rows) if rows else 0.0,
        "rejected": [{"scenario": p, "reason": reason} for p, _, reason in rejected],
        "error_radial_cm": {"p50": percentile(errors, 0.5), "p95": percentile(errors, 0.95),
                            "max": max(errors) if errors else None,
                            "mean": sum(errors) / len(errors) if errors else None},
        "by_motion": by_motion, "wall_time_s": wall,
        "failures": [r for r in rows if r["category"] != "landed"], "trials_detail": rows,
    }


def summary_lines(s):
    e = s["error_radial_cm"]
    lines = ["eval-random SEED=%d: %d/%d landed (%.0f %%), %d held, %d unsafe, %d rejected; "
             "radial error p50 %s, p95 %s, max %s cm; %.0f s wall" % (
                 s["generator_seed"], s["landed"], s["trials"], 100 * s["landed_share"],
                 s["held"], s["unsafe"], len(s["rejected"]), evaluation.fmt(e["p50"]),
                 evaluation.fmt(e["p95"]), evaluation.fmt(e["max"]), s["wall_time_s"]), "",
             "| motion | trials | landed | p95 radial error (cm) |", "|---|---|---|---|"]
    for motion, m in sorted(s["by_motion"].items()):
        lines.append("| %s | %d | %d | %s |" % (motion, m["trials"], m["landed"],
                                               evaluation.fmt(m["p95_cm"])))
    lines += ["", "Failures:", ""] + [
        "- %s (%s): %s, %s; FSM %s (%s)" % (
            os.path.basename(r["scenario"]), r["description"], r["category"], r["reason"],
            r["final_state"], r["final_reason"]) + (" [%s]" % "; ".join(r["details"])
                                                    if r["details"] else "")
        for r in s["failures"]] + ["", "Rejected:", ""] + [
        "- %s: %s" % (os.path.basename(r["scenario"]), r["reason"]) for r in s["rejected"]]
    return lines


def write(out, summary):
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(summary_lines(summary)) + "\n")


if __name__ == "__main__":
    sys.exit(main())
