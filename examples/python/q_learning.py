#!/usr/bin/env python3
"""Tabular Q-learning against tmprl.env.TaskEnv: the robot learns, in the physics, which of the
office's doors gets it into the target room fastest.

    PYTHONPATH=build/python python3 examples/python/q_learning.py [--episodes N] [--seed S]

Prints one line per episode (its plan, simulated seconds and reward) and, at the end, the
greedy plan. Rewards are minus simulated seconds, so the values are (minus) expected times.
"""

import argparse
import random

import numpy as np

from tmprl.env import TaskEnv


def greedy(q, obs, mask):
    allowed = np.flatnonzero(mask)
    return int(allowed[np.argmax(q[obs, allowed])])


def run(episodes=60, seed=1, alpha=0.3, epsilon=0.1, world="small", start="west_end", goal="room_b"):
    env = TaskEnv(world, start, goal, seed=seed)
    rng = random.Random(seed)
    q = np.zeros((env.observation_space.n, env.action_space.n))  # 0 > any reward: optimistic
    curve = []
    for episode in range(episodes):
        obs, info = env.reset()
        plan, total, done = [], 0.0, False
        while not done:
            mask = info["action_mask"]
            if rng.random() < epsilon:
                action = int(rng.choice(np.flatnonzero(mask)))
            else:
                action = greedy(q, obs, mask)
            nxt, reward, terminated, truncated, info = env.step(action)
            target = reward if terminated else reward + q[nxt, np.flatnonzero(info["action_mask"])].max()
            q[obs, action] += alpha * (target - q[obs, action])
            plan.append(env.action_names[action])
            total += reward
            obs, done = nxt, terminated or truncated
        curve.append(total)
        print(f"episode {episode:3d}  {info['sim_time']:7.1f} s  reward {total:8.1f}  {' '.join(plan)}")
    # The greedy plan, read off the values from the start without moving the robot.
    env.reset()
    return q, curve, env


def greedy_plan(q, env, limit=20):
    obs, info = env.reset()
    plan = []
    for _ in range(limit):
        action = greedy(q, obs, info["action_mask"])
        plan.append(env.action_names[action])
        obs, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    return plan


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--episodes", type=int, default=60)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    q, curve, env = run(a.episodes, a.seed)
    print("learning curve (mean reward per 10 episodes):",
          " ".join(f"{np.mean(curve[k:k + 10]):.0f}" for k in range(0, len(curve), 10)))
    print("greedy plan:", " ".join(greedy_plan(q, env)))
