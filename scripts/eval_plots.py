"""Plots of an evaluation, in the spirit of the paper's figures, and its Table 1."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def write_all(out, trials, summary, paper):
    with_data = [t for t in trials if t.vehicle_gt]
    if with_data:
        first = with_data[0]
        trajectory_3d(os.path.join(out, "fig10_trajectory_3d.png"), with_data)
        raw_vs_filtered(os.path.join(out, "fig12_raw_vs_filtered.png"), first)
        descent_views(os.path.join(out, "fig13_14_descent.png"), with_data)
    error_scatter(os.path.join(out, "landing_errors.png"), trials)
    table1(os.path.join(out, "table1.md"), summary, paper)


def trajectory_3d(path, trials):
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(111, projection="3d")
    for i, t in enumerate(trials):
        v = t.vehicle_gt
        ax.plot([p[1] for p in v], [p[2] for p in v], [p[3] for p in v], lw=1,
                color="C0", alpha=0.8, label="vehicle" if i == 0 else None)
        pad = t.pad_gt
        ax.plot([p[1] for p in pad], [p[2] for p in pad], [p[3] for p in pad], lw=2,
                color="C1", alpha=0.8, label="pad" if i == 0 else None)
    ax.set_xlabel("x east (m)")
    ax.set_ylabel("y north (m)")
    ax.set_zlabel("z up (m)")
    ax.set_title("Ground-truth trajectories (cf. paper fig. 10)")
    ax.legend()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def raw_vs_filtered(path, trial):
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    t0 = trial.vehicle_gt[0][0]  # the simulation's start
    vis = [f for f in trial.filtered if f[4]]
    gt = ground_truth_relative(trial)
    for k, (ax, name) in enumerate(zip(axes, ("x", "y"))):
        if trial.raw:
            ax.plot([r[0] - t0 for r in trial.raw], [r[1 + k] for r in trial.raw], ".", ms=4,
                    color="C3", label="raw detection (capture time)")
        if vis:
            ax.plot([f[0] - t0 for f in vis], [f[1 + k] for f in vis], "-", lw=1, color="C0",
                    label="filtered, latency-compensated")
        if gt:
            ax.plot([g[0] - t0 for g in gt], [g[1 + k] for g in gt], "-", lw=1, color="k",
                    alpha=0.6, label="ground truth")
        ax.set_ylabel("pad %s rel. (m)" % name)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[1].set_xlabel("time since start (s)")
    axes[0].set_title("Raw vs filtered horizontal vision, trial seed %d (cf. paper fig. 12)"
                      % trial.seed)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def ground_truth_relative(trial):
    """Pad minus vehicle in a frame with the vehicle's heading (yaw 0 in the simulator
    unless commanded), sampled at the vehicle ground-truth times."""
    out = []
    pads = trial.pad_gt
    j = 0
    for t, x, y, z in trial.vehicle_gt:
        while j + 1 < len(pads) and pads[j + 1][0] <= t:
            j += 1
        if pads:
            out.append((t, pads[j][1] - x, pads[j][2] - y, pads[j][3] - z))
    return out


def descent_views(path, trials):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for t in trials:
        rel = ground_truth_relative(t)
        axes[0].plot([-r[1] for r in rel], [-r[3] for r in rel], lw=1, alpha=0.7)
        axes[1].plot([-r[2] for r in rel], [-r[3] for r in rel], lw=1, alpha=0.7)
    for ax, name in zip(axes, ("X", "Y")):
        ax.set_xlabel("vehicle %s relative to the pad (m)" % name)
        ax.set_ylabel("height above the pad (m)")
        ax.set_xlim(-2.0, 2.0)
        ax.set_ylim(0.0, 6.0)
        ax.grid(True, alpha=0.3)
    axes[0].set_title("X-Z descent (cf. fig. 13)")
    axes[1].set_title("Y-Z descent (cf. fig. 14)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def error_scatter(path, trials):
    fig, ax = plt.subplots(figsize=(5, 5))
    ok = [t for t in trials if t.success and t.error_x_cm is not None]
    ax.plot([t.error_x_cm for t in ok], [t.error_y_cm for t in ok], "o", label="landed")
    bad = [t for t in trials if not t.success and t.error_x_cm is not None]
    if bad:
        ax.plot([t.error_x_cm for t in bad], [t.error_y_cm for t in bad], "rx",
                label="failed")
    ax.add_patch(plt.Circle((0, 0), 8.5, fill=False, ls="--", color="gray"))
    ax.text(0, 8.8, "paper max 8.5 cm", ha="center", fontsize=8, color="gray")
    lim = max([10.0] + [abs(t.error_x_cm) + 1 for t in ok + bad] +
              [abs(t.error_y_cm) + 1 for t in ok + bad])
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("error x (cm, pad frame)")
    ax.set_ylabel("error y (cm, pad frame)")
    ax.set_title("Touchdown error, ground truth")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def table1(path, summary, paper):
    def cell(s, k):
        v = s.get(k)
        return "n/a" if v is None else "%.2f" % v

    rows = [("ground truth", summary["error_x_cm"], summary["error_y_cm"]),
            ("filtered vision", summary["vision_error_x_cm"], summary["vision_error_y_cm"])]
    lines = ["# Landing error (cf. paper Table 1), %d/%d landed" % (summary["successes"],
                                                                 summary["trials"]),
             "",
             "| source | mean abs x | max abs x | min abs x | mean abs y | max abs y | min abs y |",
             "|---|---|---|---|---|---|---|"]
    for name, sx, sy in rows:
        lines.append("| this stack, %s (cm) | %s | %s | %s | %s | %s | %s |" % (
            name, cell(sx, "mean"), cell(sx, "max"), cell(sx, "min"), cell(sy, "mean"),
            cell(sy, "max"), cell(sy, "min")))
    lines.append("| paper, filtered vision (cm) | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
        paper["x"]["mean"], paper["x"]["max"], paper["x"]["min"], paper["y"]["mean"],
        paper["y"]["max"], paper["y"]["min"]))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
