#!/usr/bin/python3
"""Plots of an experiment, headless (Agg backend):

  learning_curves.png    mean reward per episode over runs, one standard deviation shaded,
                         one line per agent (the paper's Figure 3b)
  plan_distribution.png  episodes spent on each distinct plan, per agent (Figure 3c)
  transfer_curves.png    with a task schedule: each task's curves side by side (Figure 4b)

    tools/plot_learning.py RESULTS_DIR [--out FILE.png] [--title TEXT]

Reads RESULTS_DIR/summary.json and episodes.csv (written by `tmprl experiment`); --out renames
the learning curves only.
"""
import argparse
import collections
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {"tmp": ("#1f77b4", "TMP (PETLON-like)"), "tp-rl": ("#d62728", "TP-RL (PEORL-like)"),
         "tmp-rl": ("#2ca02c", "TMP-RL")}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("results")
    p.add_argument("--out")
    p.add_argument("--title")
    a = p.parse_args()
    path = os.path.join(a.results, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_learning: cannot read {path}: {e}")
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=150)
    for name, data in summary["agents"].items():
        eps = data["episodes"]
        x = [e["episode"] for e in eps]
        m = [e["reward_mean"] for e in eps]
        s = [e["reward_sd"] for e in eps]
        colour, label = STYLE.get(name, (None, name))
        ax.plot(x, m, color=colour, label=label, linewidth=1.6)
        ax.fill_between(x, [a - b for a, b in zip(m, s)], [a + b for a, b in zip(m, s)], color=colour, alpha=0.18,
                        linewidth=0)
    for seg in next(iter(summary["agents"].values()))["segments"][1:]:
        ax.axvline(seg["first_episode"] - 0.5, color="0.5", linestyle=":", linewidth=1)
    ax.set_xlabel("episode")
    ax.set_ylabel("reward (negative simulated seconds)")
    world = os.path.splitext(os.path.basename(summary["world"]))[0]
    ax.set_title(a.title or f"{world}: {summary['runs']} runs, {summary['motion_units']} for motion costs")
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", frameon=False)
    fig.tight_layout()
    out = a.out or os.path.join(a.results, "learning_curves.png")
    fig.savefig(out)
    print(out)
    print(plan_distribution(a.results, summary))
    if len(next(iter(summary["agents"].values()))["segments"]) > 1:
        print(transfer_curves(a.results, summary))


def plan_label(plan):
    """How a plan goes: the doors it goes through, and its length."""
    actions = plan.split()
    doors = [x[len("go_through("):-1] for x in actions if x.startswith("go_through(")]
    return ("through " + ", ".join(doors) if doors else "no plan") + f" ({len(actions)})"


def plan_distribution(results, summary):
    counts = collections.OrderedDict((agent, collections.Counter()) for agent in summary["agents"])
    with open(os.path.join(results, "episodes.csv")) as f:
        for row in csv.DictReader(f):
            counts.setdefault(row["agent"], collections.Counter())[plan_label(row["plan"])] += 1
    # Most episodes first; ties by name, so the picture does not depend on Python's string hashing.
    plans = sorted({p for c in counts.values() for p in c}, key=lambda p: (-sum(c[p] for c in counts.values()), p))
    fig, ax = plt.subplots(figsize=(7.0, 0.5 + 0.45 * max(3, len(plans))), dpi=150)
    height = 0.8 / max(1, len(counts))
    for i, (agent, c) in enumerate(counts.items()):
        colour, label = STYLE.get(agent, (None, agent))
        ys = [j + i * height for j in range(len(plans))]
        ax.barh(ys, [c[p] for p in plans], height=height, color=colour, label=label)
    ax.set_yticks([j + 0.4 - height / 2 for j in range(len(plans))])
    ax.set_yticklabels(plans, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("episodes (all runs)")
    ax.set_title("episodes spent on each plan")
    ax.legend(frameon=False, fontsize=8)
    fig.tight_layout()
    out = os.path.join(results, "plan_distribution.png")
    fig.savefig(out)
    return out


def transfer_curves(results, summary):
    segments = next(iter(summary["agents"].values()))["segments"]
    fig, axes = plt.subplots(1, len(segments), figsize=(3.2 * len(segments), 3.2), dpi=150, sharey=True, squeeze=False)
    for k, seg in enumerate(segments):
        ax = axes[0][k]
        lo, hi = seg["first_episode"], seg["first_episode"] + seg["episodes"]
        for name, data in summary["agents"].items():
            eps = [e for e in data["episodes"] if lo <= e["episode"] < hi]
            colour, label = STYLE.get(name, (None, name))
            ax.plot([e["episode"] - lo for e in eps], [e["reward_mean"] for e in eps], color=colour, label=label)
        ax.set_title(f"task {k + 1}: {seg['task']}", fontsize=9)
        ax.set_xlabel("episode of the task")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("reward")
    axes[0][-1].legend(frameon=False, fontsize=7)
    fig.tight_layout()
    out = os.path.join(results, "transfer_curves.png")
    fig.savefig(out)
    return out


if __name__ == "__main__":
    main()
