#!/usr/bin/env python3
"""Plan a scene, make HRP-2's whole-body motion and plot it, with Pivot's Python module.

    PYTHONPATH=build/release/python python3 examples/plan_move_plot.py scenes/one_passage.json \
        --out plots

writes into --out:
  scene.png       the scene and the plan, drawn headless (pivot.render)
  zmp_top.png     the ZMP path inside the support polygons, seen from above, with the footsteps
  com_zmp.png     CoM and ZMP against time, x and y
  joints.png      each joint against its limits
  bench.png       with --bench FILE.json (pivot bench --json): success and planning time
                  distributions per scene and method or variant
With --motion FILE.json it plots that motion instead of planning one.
"""
import argparse
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pivot  # noqa: E402


def plot_zmp_top(motion, path):
    fig, ax = plt.subplots(figsize=(10, 6))
    t = motion.t
    # A support polygon every 0.5 s, the ZMP path over them, the steps' landing soles.
    step = max(1, int(round(0.5 / motion.dt)))
    for i in range(0, len(t), step):
        poly = motion.support_polygon(i)
        ax.fill(poly[:, 0], poly[:, 1], color="tab:green", alpha=0.08, lw=0)
    zmp = motion.zmp
    ax.plot(zmp[:, 0], zmp[:, 1], color="tab:red", lw=0.8, label="ZMP")
    com = motion.com
    ax.plot(com[:, 0], com[:, 1], color="tab:blue", lw=0.8, label="CoM (floor projection)")
    feet = motion.footsteps
    for foot, colour in (("left", "tab:purple"), ("right", "tab:orange")):
        to = feet["to"][[f == foot for f in feet["foot"]]]
        ax.plot(to[:, 0], to[:, 1], ".", color=colour, ms=3, label=f"{foot} steps")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"ZMP inside the support polygons (shaded), least margin "
                 f"{motion.zmp_margin.min() * 100:.1f} cm")
    ax.legend(loc="best", fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_com_zmp(motion, path):
    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10, 6))
    for k, (ax, name) in enumerate(zip(axes, "xy")):
        ax.plot(motion.t, motion.com[:, k], label=f"CoM {name}", lw=0.8)
        ax.plot(motion.t, motion.zmp[:, k], label=f"ZMP {name}", lw=0.8)
        ax.set_ylabel(f"{name} (m)")
        ax.legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("t (s)")
    fig.suptitle("Centre of mass and ZMP against time")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_joints(motion, path):
    names = motion.joint_names
    lower, upper = motion.joint_limits
    cols = 5
    rows = math.ceil(len(names) / cols)
    fig, axes = plt.subplots(rows, cols, sharex=True, figsize=(3.2 * cols, 1.8 * rows))
    for j, ax in enumerate(axes.flat):
        if j >= len(names):
            ax.axis("off")
            continue
        ax.plot(motion.t, motion.q[:, j], lw=0.7)
        ax.axhline(lower[j], color="tab:red", lw=0.6, ls="--")
        ax.axhline(upper[j], color="tab:red", lw=0.6, ls="--")
        ax.set_title(names[j], fontsize="small")
        ax.tick_params(labelsize="x-small")
    fig.suptitle("Joints (rad) against their limits (dashed), t in s")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_bench(bench_file, path):
    doc = json.loads(pathlib.Path(bench_file).read_text())
    groups = doc["scenes"]
    labels = [f"{g['scene']}\n{g['variant']}" for g in groups]
    times = [[r["time_s"] for r in g["runs"]] for g in groups]
    success = [100.0 * sum(r["status"] == "solved" and r["valid"] for r in g["runs"]) /
               max(1, len(g["runs"])) for g in groups]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(max(6, 1.2 * len(groups)), 7), sharex=True)
    top.bar(range(len(groups)), success, color="tab:green")
    top.set_ylabel("solved and valid (%)")
    top.set_ylim(0, 105)
    bottom.boxplot(times, positions=range(len(groups)))
    bottom.set_ylabel("planning time (s)")
    bottom.set_xticks(range(len(groups)))
    bottom.set_xticklabels(labels, rotation=30, ha="right", fontsize="small")
    fig.suptitle(f"pivot bench: {doc['runs_per_scene']} seeds per scene and {doc['method']}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene", help="pivot-scene/1 file")
    parser.add_argument("--out", required=True, help="folder for the pictures")
    parser.add_argument("--seed", type=int, default=None, help="planner seed (the scene's)")
    parser.add_argument("--motion", help="plot this pivot-motion/1 file instead of planning")
    parser.add_argument("--bench", help="pivot bench --json file to plot as well")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    try:
        scene = pivot.load_scene(args.scene)
        if args.motion:
            motion = pivot.load_motion(args.motion, scene)
            plan = None
        else:
            plan = pivot.plan(scene, seed=args.seed)
            if not plan.solved:
                sys.exit(f"{scene.name}: {plan.status}: {plan.message}")
            print(f"{scene.name}: solved with {plan.regrasps} regrasps in "
                  f"{plan.planning_time_s:.2f} s, about {plan.motion_time_s:.0f} s of motion")
            motion = pivot.make_motion(scene, plan)
    except (pivot.InputError, pivot.MotionError) as e:
        sys.exit(str(e))
    s = motion.summary
    print(f"motion: {motion.duration:.1f} s, {s['pivots']} pivots, {s['steps']} steps, "
          f"ZMP {s['min_zmp_margin_m'] * 100:.1f} cm inside")

    image = pivot.render(scene, plan=plan, size=(1280, 720))
    plt.imsave(out / "scene.png", image)
    plot_zmp_top(motion, out / "zmp_top.png")
    plot_com_zmp(motion, out / "com_zmp.png")
    plot_joints(motion, out / "joints.png")
    written = ["scene.png", "zmp_top.png", "com_zmp.png", "joints.png"]
    if args.bench:
        plot_bench(args.bench, out / "bench.png")
        written.append("bench.png")
    print(f"wrote {', '.join(written)} into {out}")


if __name__ == "__main__":
    main()
