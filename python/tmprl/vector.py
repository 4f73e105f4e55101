"""NavVectorEnv: n motion-level environments stepped together in C++, Gymnasium 1.x style.

    from tmprl.vector import NavVectorEnv
    envs = NavVectorEnv(32, "office-day", seed=1, people_obs=4)
    obs, info = envs.reset(seed=1)                    # obs: (32, m) float32
    obs, rewards, terminated, truncated, info = envs.step(envs.action_space.sample())

The environments are stepped on C++ threads with the GIL released; observations, rewards and
flags come back as numpy arrays of shape (n, ...). Autoreset is Gymnasium's NEXT_STEP mode
(metadata["autoreset_mode"]): the step after an episode ends resets that environment, ignores
its action and returns its first observation with reward 0. Infos are dicts of arrays with
`_key` masks; an episode's end carries info["metrics"] (docs/metrics.md) and info["episode"]
(return "r", length "l" in steps, simulated time "t"). docs/python.md, "Motion level", has the
observation, action, reward and termination.
"""

import math

import numpy as np

from . import _core
from .spaces import Box, Discrete, MultiDiscrete

try:  # pragma: no cover - depends on what is installed
    import gymnasium
    from gymnasium.vector import AutoresetMode

    _VectorBase = gymnasium.vector.VectorEnv
    _NEXT_STEP = AutoresetMode.NEXT_STEP
except ImportError:
    _VectorBase = object
    _NEXT_STEP = "NextStep"

OUTCOMES = ("running", "reached", "collision", "timeout")
COLLISION_TYPES = ("", "wall", "person", "robot")


def _spec(world):
    return world if isinstance(world, _core.WorldSpec) else _core.load_world(str(world))


def single_spaces(batch):
    """The observation and action spaces of one environment of a _core.NavBatch."""
    m = batch.observation_size
    inf = np.inf
    low = np.full(m, -inf, dtype=np.float32)
    high = np.full(m, inf, dtype=np.float32)
    b = batch.beams
    low[:b], high[:b] = 0.0, batch.range_max  # pooled ranges
    low[b], high[b] = 0.0, inf  # goal distance
    low[b + 1], high[b + 1] = -math.pi, math.pi  # goal bearing
    obs = Box(low, high, dtype=np.float32)
    if batch.discrete:
        act = Discrete(len(batch.discrete_actions))
    else:
        act = Box(np.array([-batch.max_speed, -batch.max_turn], dtype=np.float32),
                  np.array([batch.max_speed, batch.max_turn], dtype=np.float32), dtype=np.float32)
    return obs, act


def end_info(batch, ended, infos):
    """Adds the ended episodes' metrics, outcomes and statistics to a vector info dict."""
    if not ended.any():
        return infos
    m = batch.metrics()
    metrics = {}
    for name in _core.nav_metric_names():
        metrics[name] = np.where(ended, m[name], 0.0)
        metrics["_" + name] = ended.copy()
    infos["metrics"], infos["_metrics"] = metrics, ended.copy()
    infos["outcome"] = np.array([OUTCOMES[c] if e else "" for c, e in zip(m["outcome"], ended)], dtype=object)
    infos["_outcome"] = ended.copy()
    infos["collision"] = np.array([COLLISION_TYPES[c] if e else "" for c, e in zip(m["collision_type"], ended)],
                                  dtype=object)
    infos["_collision"] = ended.copy()
    episodes = [batch.episode(i) if e else None for i, e in enumerate(ended)]
    infos["episode"] = {
        "r": np.array([e["return"] if e else 0.0 for e in episodes]),
        "l": np.array([e["steps"] if e else 0 for e in episodes], dtype=np.int64),
        "t": np.array([e["sim_time"] if e else 0.0 for e in episodes]),
        "_r": ended.copy(), "_l": ended.copy(), "_t": ended.copy(),
    }
    infos["_episode"] = ended.copy()
    return infos


class NavVectorEnv(_VectorBase):
    """`n` environments of `world` (a name, a path or a WorldSpec), stepped on `threads` C++
    threads (0: one per core). `seed` seeds environment i with seed + i until reset(seed=...).
    Every other keyword is an option of tmprl.env.NavEnv (beams, people_obs, discrete,
    control_hz, time_limit, goal_radius, scenario, min_distance, max_distance, doors,
    time_of_day, max_speed, max_turn, lidar_noise, reward, planner_seed)."""

    metadata = {"autoreset_mode": _NEXT_STEP, "render_modes": []}

    def __init__(self, n, world, *, seed=0, threads=0, **options):
        self.spec = _spec(world)
        self._batch = _core.NavBatch(self.spec, int(n), int(threads), int(seed), True, options)
        self.num_envs = int(n)
        self.single_observation_space, self.single_action_space = single_spaces(self._batch)
        o = self.single_observation_space
        self.observation_space = Box(np.broadcast_to(o.low, (self.num_envs,) + o.shape),
                                     np.broadcast_to(o.high, (self.num_envs,) + o.shape), dtype=np.float32)
        if self._batch.discrete:
            self.action_space = MultiDiscrete(np.full(self.num_envs, self.single_action_space.n))
        else:
            a = self.single_action_space
            self.action_space = Box(np.broadcast_to(a.low, (self.num_envs, 2)),
                                    np.broadcast_to(a.high, (self.num_envs, 2)), dtype=np.float32)
        self.discrete_actions = self._batch.discrete_actions
        self.closed = False

    @property
    def threads(self):
        return self._batch.threads

    def reset(self, *, seed=None, options=None):
        """seed: an int (environment i gets seed + i), a list of one per environment, or None to
        go on with each environment's own. options["episode_seeds"]: run exactly these episodes
        (world seeds, one per environment), as held-out evaluations do."""
        options = options or {}
        if "episode_seeds" in options:
            seeds = [int(s) for s in options["episode_seeds"]]
            if len(seeds) != self.num_envs:
                raise ValueError(f"episode_seeds needs {self.num_envs} seeds, not {len(seeds)}")
            obs = np.stack([self._batch.reset_episode(i, s) for i, s in enumerate(seeds)])
        else:
            if seed is None:
                seeds = None
            elif isinstance(seed, (int, np.integer)):
                seeds = [int(seed) + i for i in range(self.num_envs)]
            else:
                seeds = [int(s) for s in seed]
            obs = self._batch.reset(seeds)
        info = {"episode_seed": np.array([self._batch.episode(i)["episode_seed"] for i in range(self.num_envs)],
                                         dtype=np.uint64),
                "_episode_seed": np.ones(self.num_envs, dtype=bool)}
        return obs, info

    def step(self, actions):
        obs, rewards, terminated, truncated, reset_now = self._batch.step(np.asarray(actions, dtype=np.float32))
        infos = {}
        if reset_now.any():
            infos["reset"], infos["_reset"] = reset_now, reset_now.copy()
        end_info(self._batch, terminated | truncated, infos)
        return obs, rewards, terminated, truncated, infos

    def navigator_episode(self, i, episode_seed):
        """The episode of `episode_seed` driven in environment i by tmprl's own Navigator (the
        same task and time limit); a dict with "outcome" and "metrics". Environment i must be
        reset afterwards."""
        return self._batch.navigator(int(i), int(episode_seed))

    def record(self, i, on=True):
        """Records environment i's episodes from its next reset (tmprl.env.NavEnv.record)."""
        self._batch.set_recording(int(i), bool(on))

    def save_recording(self, i, path):
        """Writes environment i's latest recorded episode, for `tmprl replay`."""
        self._batch.save_recording(int(i), str(path))

    def run_in_cpp(self, steps, actions):
        """`steps` batch steps with the same actions, all in C++ (the benchmark's baseline)."""
        return self._batch.run(int(steps), np.asarray(actions, dtype=np.float32))

    def close(self, **kwargs):
        self.closed = True

    def __repr__(self):
        return f"<NavVectorEnv {self.num_envs} x '{self.spec.name}' on {self.threads} threads>"
