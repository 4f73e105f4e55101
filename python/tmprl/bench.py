"""python3 -m tmprl.bench [--episodes N] [--out FILE]: what driving tmprl from Python costs.

The same episodes (the office's top-door plan, seeded as run 0 of an experiment) are run twice
in one process: action by action through tmprl.env.TaskEnv from Python, and by the same native
session in one C++ call. Prints one JSON object with both rates and their ratio (target >= 0.9),
and writes it to --out when given. The rates are wall-clock figures, the only ones here.
"""

import argparse
import json
import sys
import time

from . import _core
from .env import TaskEnv

PLAN = ["approach(door_top)", "open_door(door_top)", "go_through(door_top)"]


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m tmprl.bench", description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=20)
    p.add_argument("--out")
    a = p.parse_args(argv)

    env = TaskEnv("office", "start_area", "target", seed=1)
    plan = [env.action_names.index(name) for name in PLAN]
    seeds = [_core.episode_seed(1, 0, k) for k in range(a.episodes)]

    def python_episodes(batch):
        times = []
        for s in batch:
            env.reset(options={"episode_seed": s})
            for action in plan:
                _, _, terminated, truncated, info = env.step(action)
                if terminated or truncated:
                    break
            times.append(info["sim_time"])
        return times

    # One of each first, so that neither side pays for the motion planner's cold caches; then
    # the two alternate in rounds, so that both see the same machine.
    python_episodes(seeds[:1])
    env._session.run_episodes(plan, seeds[:1])
    py_wall = cpp_wall = 0.0
    py_times, cpp_times = [], []
    for k in range(0, len(seeds), 5):
        batch = seeds[k:k + 5]
        t0 = time.perf_counter()
        py_times += python_episodes(batch)
        py_wall += time.perf_counter() - t0
        t0 = time.perf_counter()
        cpp_times += list(env._session.run_episodes(plan, batch))
        cpp_wall += time.perf_counter() - t0

    py_rate, cpp_rate = a.episodes / py_wall, a.episodes / cpp_wall
    out = {
        "bench": "python",
        "episodes": a.episodes,
        "episodes_per_s_python": py_rate,
        "episodes_per_s_cpp": cpp_rate,
        "ratio": py_rate / cpp_rate,
        "same_sim_times": py_times == cpp_times,
        "sim_s": sum(py_times),
        "targets": {"ratio": 0.9},
    }
    text = json.dumps(out, indent=2, sort_keys=True)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")
    return 0 if out["same_sim_times"] else 1


if __name__ == "__main__":
    sys.exit(main())
