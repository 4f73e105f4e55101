"""python3 -m tmprl.bench [task|nav] [options]: what driving tmprl from Python costs.

task (the default): the same episodes (the office's top-door plan, seeded as run 0 of an
experiment) are run twice in one process: action by action through tmprl.env.TaskEnv from
Python, and by the same native session in one C++ call. Prints one JSON object with both rates
and their ratio (target >= 0.9).

nav: environment steps per second of tmprl.vector.NavVectorEnv on office-day (09:00, its
walkers; and a class break, 30 people) with n = 1, 8 and 32 environments, against the same worlds
stepped by C++ alone with the same actions (two batches with the same seeds, stepped in
alternating rounds, each side first in every other round, so that both do exactly the same work
on the same machine), and the time
spent in Python per batch step. Targets: >= 20000 steps/s and a ratio >= 0.8 at n = 32.

Both write their JSON to --out when given. The rates are wall-clock figures, the only ones here.
"""

import argparse
import json
import sys
import time

from . import _core
from .env import TaskEnv

PLAN = ["approach(door_top)", "open_door(door_top)", "go_through(door_top)"]


def nav_case(world, n, time_of_day, rounds, round_steps, threads, seed=1):
    """Steps two batches with the same seeds and the same actions in alternating rounds: one
    through NavVectorEnv.step from Python, one by C++ alone (run_in_cpp). Both do exactly the
    same work, which the final observations confirm."""
    import numpy as np

    from .vector import NavVectorEnv

    envs = [NavVectorEnv(n, world, seed=seed, threads=threads, time_of_day=time_of_day, people_obs=4)
            for _ in range(2)]
    for e in envs:
        e.reset(seed=seed)
    rng = np.random.default_rng(seed)
    top_turn = envs[0].single_action_space.high[1]
    py_wall = cpp_wall = 0.0
    for r in range(rounds):
        # Forward at random speeds, turning a little: episodes that run, collide and time out.
        actions = np.stack([rng.uniform(0.2, 0.7, n), rng.uniform(-0.15, 0.15, n) * top_turn], axis=1)
        actions = actions.astype(np.float32)
        # Each side goes first in every other round, so that neither gains from the other's cache.
        for side in ((0, 1) if r % 2 == 0 else (1, 0)):
            t0 = time.perf_counter()
            if side == 0:
                for _ in range(round_steps):
                    envs[0].step(actions)
                py_wall += time.perf_counter() - t0
            else:
                envs[1].run_in_cpp(round_steps, actions)
                cpp_wall += time.perf_counter() - t0
    # One more step of each with the same actions shows that they stood in the same states.
    last_py, _, _, _, _ = envs[0].step(actions)
    last_cpp, _, _, _, _ = envs[1].step(actions)
    steps = rounds * round_steps * n
    return {
        "n": n,
        "threads": envs[0].threads,
        "time_of_day": time_of_day,
        "env_steps": steps,
        "steps_per_s": steps / py_wall,
        "steps_per_s_cpp": steps / cpp_wall,
        "ratio_over_cpp": cpp_wall / py_wall,
        "python_ms_per_batch_step": 1000.0 * max(0.0, py_wall - cpp_wall) / (rounds * round_steps),
        "same_trajectories": bool(np.array_equal(last_py, last_cpp)),
    }


def nav(argv):
    p = argparse.ArgumentParser(prog="python3 -m tmprl.bench nav", description="NavVectorEnv's step rate")
    p.add_argument("--world", default="office-day")
    p.add_argument("--rounds", type=int, default=20, help="alternating rounds per case")
    p.add_argument("--round-steps", type=int, default=10, help="batch steps per round")
    p.add_argument("--threads", type=int, default=0, help="C++ threads (0: one per core)")
    p.add_argument("--sizes", default="1,8,32", help="numbers of environments, comma-separated")
    p.add_argument("--out")
    a = p.parse_args(argv)
    cases = [nav_case(a.world, int(n), "09:00", a.rounds, a.round_steps, a.threads)
             for n in a.sizes.split(",")]
    largest = max(int(n) for n in a.sizes.split(","))
    cases.append(nav_case(a.world, largest, "10:55", a.rounds, a.round_steps, a.threads))  # class break
    at = {c["n"]: c for c in cases if c["time_of_day"] == "09:00"}
    out = {
        "bench": "python-nav",
        "world": a.world,
        "control_hz": 10,
        "cases": cases,
        "steps_per_s_n32": at.get(32, {}).get("steps_per_s"),
        "ratio_over_cpp_n32": at.get(32, {}).get("ratio_over_cpp"),
        "steps_per_s_class_break": cases[-1]["steps_per_s"],
        "same_trajectories": all(c["same_trajectories"] for c in cases),
        "targets": {"steps_per_s_n32": 20000, "ratio_over_cpp_n32": 0.8},
    }
    return out


def write(out, path):
    text = json.dumps(out, indent=2, sort_keys=True)
    print(text)
    if path:
        with open(path, "w") as f:
            f.write(text + "\n")


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "nav":
        out = nav(argv[1:])
        write(out, argv[argv.index("--out") + 1] if "--out" in argv else None)
        return 0 if out["same_trajectories"] else 1
    return task(argv[1:] if argv and argv[0] == "task" else argv)


def task(argv):
    p = argparse.ArgumentParser(prog="python3 -m tmprl.bench [task]", description=__doc__.splitlines()[0])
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
    write(out, a.out)
    return 0 if out["same_sim_times"] else 1


if __name__ == "__main__":
    sys.exit(main())
