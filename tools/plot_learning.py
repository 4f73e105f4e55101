#!/usr/bin/python3
"""Learning curves of an experiment: mean reward per episode over runs, with one standard
deviation shaded, one line per agent (the paper's Figure 4 style).

    tools/plot_learning.py RESULTS_DIR [--out FILE.png] [--title TEXT]

Reads RESULTS_DIR/summary.json (written by `tmprl experiment`); writes
RESULTS_DIR/learning_curves.png unless --out says otherwise. Headless (Agg backend).
"""
import argparse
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


if __name__ == "__main__":
    main()
