#!/usr/bin/env python3
"""A navigation policy learned from the lidar, on tmprl.vector.NavVectorEnv, with numpy only.

    PYTHONPATH=build/python python3 examples/python/learn_to_navigate.py [--generations N] [--out F]

The policy is small: a one-hidden-layer network from the pooled lidar, the goal's distance and
bearing and the robot's velocity to (v, omega). It is trained by evolution strategies (Salimans
et al. 2017, "Evolution Strategies as a Scalable Alternative to Reinforcement Learning"):
antithetic Gaussian perturbations of the weights, each scored by its mean return over the same
episodes (common random numbers), ranks instead of raw returns, and Adam on the estimated
gradient. Every candidate of a generation drives in its own environment of one batch, so that a
generation is one rollout of the whole batch in C++.

At the end it drives held-out episodes (world seeds never trained on) three ways, the learned
policy, a random policy and tmprl's own Navigator (the global planner and pure pursuit), and
prints their success rates and SPL. --out writes the figures as JSON.
"""

import argparse
import json
import sys
import time

import numpy as np

from tmprl.vector import NavVectorEnv

BEAMS = 16
HIDDEN = 16
TRAIN_SEEDS = 1_000_000  # training episodes' world seeds count from here; held-out ones from 0


def features(obs, range_max):
    """Observations scaled to about [-1, 1]: near ranges count, far ones saturate at 5 m."""
    lidar = np.minimum(obs[:, :BEAMS], 5.0) / 5.0
    goal = obs[:, BEAMS:BEAMS + 4] / np.array([10.0, np.pi, 1.0, 2.0], dtype=np.float32)
    bearing = obs[:, BEAMS + 1:BEAMS + 2]
    return np.concatenate([lidar, goal, np.sin(bearing), np.cos(bearing), np.ones((len(obs), 1), np.float32)], axis=1)


class Policy:
    """x -> tanh(W2 tanh(W1 x)): v from its first output (forward only), omega from its second."""

    def __init__(self, inputs, max_speed, max_turn):
        self.shape1, self.shape2 = (HIDDEN, inputs), (2, HIDDEN)
        self.size = HIDDEN * inputs + 2 * HIDDEN
        self.max_speed, self.max_turn = max_speed, max_turn

    def act(self, theta, x):
        """theta: (k, size) weights; x: (k, inputs) features. Returns (k, 2) commands."""
        w1 = theta[:, :HIDDEN * x.shape[1]].reshape(-1, *self.shape1)
        w2 = theta[:, HIDDEN * x.shape[1]:].reshape(-1, *self.shape2)
        h = np.tanh(np.einsum("kij,kj->ki", w1, x))
        out = np.tanh(np.einsum("kij,kj->ki", w2, h))
        return np.stack([0.5 * (out[:, 0] + 1.0) * self.max_speed, out[:, 1] * self.max_turn], axis=1)


def rollout(envs, act, episode_seeds):
    """Runs one episode in every environment (its world seed given); returns the returns and the
    end-of-episode infos (success, SPL)."""
    obs, _ = envs.reset(options={"episode_seeds": episode_seeds})
    n = envs.num_envs
    returns, done = np.zeros(n), np.zeros(n, dtype=bool)
    success, spl = np.zeros(n), np.zeros(n)
    while not done.all():
        obs, rewards, terminated, truncated, info = envs.step(act(obs))
        returns += np.where(done, 0.0, rewards)
        ended = (terminated | truncated) & ~done
        if ended.any():
            success[ended] = info["metrics"]["success"][ended]
            spl[ended] = info["metrics"]["spl"][ended]
        done |= ended
    return returns, success, spl


def centred_ranks(x):
    ranks = np.empty(len(x))
    ranks[np.argsort(x)] = np.arange(len(x))
    return ranks / (len(x) - 1) - 0.5


def train(envs, policy, generations, pairs, episodes, sigma, lr, rng, log):
    theta = np.zeros(policy.size)
    theta[HIDDEN * (BEAMS + 7):] = rng.normal(0.0, 0.3, 2 * HIDDEN)  # the output layer starts mixed
    m, v = np.zeros_like(theta), np.zeros_like(theta)
    for g in range(generations):
        eps = rng.normal(size=(pairs, policy.size))
        candidates = np.concatenate([theta + sigma * eps, theta - sigma * eps])  # 2 * pairs
        seeds = TRAIN_SEEDS + g * episodes + np.arange(episodes)
        weights = np.repeat(candidates, episodes, axis=0)  # environment j runs candidate j // episodes
        returns, success, _ = rollout(envs, lambda o: policy.act(weights, features(o, 20.0)),
                                      list(np.tile(seeds, 2 * pairs)))
        fitness = returns.reshape(2 * pairs, episodes).mean(axis=1)
        r = centred_ranks(fitness)
        grad = ((r[:pairs] - r[pairs:])[:, None] * eps).sum(axis=0) / (2 * pairs * sigma)
        m = 0.9 * m + 0.1 * grad  # Adam, ascending
        v = 0.999 * v + 0.001 * grad * grad
        theta += lr * (m / (1 - 0.9 ** (g + 1))) / (np.sqrt(v / (1 - 0.999 ** (g + 1))) + 1e-8)
        log(f"generation {g + 1:3d}: mean return {fitness.mean():7.2f}, best {fitness.max():7.2f}, "
            f"success {success.mean():.2f}")
    return theta


def evaluate(envs, act, seeds):
    """Success rate and mean SPL over held-out seeds, in batches of the batch's size."""
    n = envs.num_envs
    success, spl = [], []
    for k in range(0, len(seeds), n):
        batch = list(seeds[k:k + n]) + [seeds[0]] * (n - len(seeds[k:k + n]))  # pad the last batch
        _, s, p = rollout(envs, act, batch)
        success += list(s[:len(seeds[k:k + n])])
        spl += list(p[:len(seeds[k:k + n])])
    return float(np.mean(success)), float(np.mean(spl))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--world", default="office")
    p.add_argument("--generations", type=int, default=40)
    p.add_argument("--pairs", type=int, default=8, help="antithetic pairs per generation")
    p.add_argument("--episodes", type=int, default=4, help="episodes each candidate is scored on")
    p.add_argument("--sigma", type=float, default=0.1)
    p.add_argument("--lr", type=float, default=0.05)
    p.add_argument("--heldout", type=int, default=64, help="held-out episodes evaluated")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--out")
    p.add_argument("--quiet", action="store_true")
    a = p.parse_args(argv)
    log = (lambda s: None) if a.quiet else print
    t0 = time.perf_counter()
    # Goals 2 to 6 m away in a random free spot, doors propped open, 20 s each.
    options = dict(beams=BEAMS, min_distance=2.0, max_distance=6.0, time_limit=20.0, max_speed=0.8)
    envs = NavVectorEnv(2 * a.pairs * a.episodes, a.world, seed=a.seed, threads=a.threads, **options)
    policy = Policy(BEAMS + 7, envs.single_action_space.high[0], envs.single_action_space.high[1])
    rng = np.random.default_rng(a.seed)
    theta = train(envs, policy, a.generations, a.pairs, a.episodes, a.sigma, a.lr, rng, log)
    trained_s = time.perf_counter() - t0

    heldout = list(range(a.seed * 10_000, a.seed * 10_000 + a.heldout))
    n = envs.num_envs
    learned = evaluate(envs, lambda o: policy.act(np.repeat(theta[None], n, axis=0), features(o, 20.0)), heldout)
    act_rng = np.random.default_rng(a.seed + 1)
    random_policy = evaluate(envs, lambda o: act_rng.uniform(envs.single_action_space.low,
                                                            envs.single_action_space.high, size=(n, 2)), heldout)
    navigator = [envs.navigator_episode(0, s)["metrics"] for s in heldout]
    nav = (float(np.mean([m["success"] for m in navigator])), float(np.mean([m["spl"] for m in navigator])))
    out = {
        "world": a.world,
        "generations": a.generations,
        "training_episodes": a.generations * 2 * a.pairs * a.episodes,
        "training_s": trained_s,
        "heldout_episodes": a.heldout,
        "success": {"learned": learned[0], "random": random_policy[0], "navigator": nav[0]},
        "spl": {"learned": learned[1], "random": random_policy[1], "navigator": nav[1]},
    }
    print(f"held-out success over {a.heldout} episodes: learned {learned[0]:.2f} (SPL {learned[1]:.2f}), "
          f"random {random_policy[0]:.2f} (SPL {random_policy[1]:.2f}), "
          f"tmprl's Navigator {nav[0]:.2f} (SPL {nav[1]:.2f}); trained in {trained_s:.0f} s")
    if a.out:
        with open(a.out, "w") as f:
            json.dump(out, f, indent=2, sort_keys=True)
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
