"""TaskEnv: one navigation task of the paper's symbolic domain as a Gymnasium-style environment.

Observations are symbolic states (a Discrete index into `state_names`, the paper's near/in
keys); actions are symbolic actions (a Discrete index into `action_names`: approach, open_door
and go_through of each door), executed in the physics as tmprl's C++ agents execute them. The
reward of an action is minus the simulated seconds it took; a failed action gets the failure
reward and ends the episode. docs/python.md has the details.

    from tmprl.env import TaskEnv
    env = TaskEnv("office", start="start_area", goal="target", seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(info["action_mask"].argmax())
"""

import numpy as np

from . import _core
from .spaces import Discrete

try:  # pragma: no cover - depends on what is installed
    import gymnasium

    _Base = gymnasium.Env
except ImportError:
    _Base = object


class TaskEnv(_Base):
    """`world` is a name ("office"), a path or a loaded WorldSpec; `start` a landmark; `goal`
    a region.

    seed: the experiment seed. Its motion planner (roadmap) is seeded as an experiment's, and
        the k-th reset() without a seed runs the world of episode k of run 0 of an experiment
        with this seed, so that the same actions give the same simulated times as in C++.
    time_of_day: the time of day every episode starts (HH:MM[:SS]); `at` is its old spelling.
    max_actions: an episode is truncated after this many actions.
    """

    metadata = {"render_modes": []}

    def __init__(self, world, start, goal, seed=None, time_of_day=None, door_timeout=120.0,
                 failure_reward=-300.0, max_actions=50, *, at=None):
        if time_of_day is not None and at is not None:
            raise ValueError("give time_of_day= or its old spelling at=, not both")
        time_of_day = time_of_day or at or "09:00"
        spec = world if isinstance(world, _core.WorldSpec) else _core.load_world(str(world))
        self.spec = spec
        self.start, self.goal = start, goal
        self._seed = 1 if seed is None else int(seed)
        self._session = _core.TaskSession(spec, start, goal, self._seed, time_of_day, door_timeout,
                                          failure_reward)
        self.failure_reward = failure_reward
        self.max_actions = max_actions
        self.state_names = list(self._session.state_names)
        self.action_names = list(self._session.action_names)
        self.observation_space = Discrete(self._session.num_states)
        self.action_space = Discrete(self._session.num_actions)
        self._episode = 0
        self._actions = 0
        self._done = True
        self.render_mode = None

    # --- the Gymnasium API --------------------------------------------------------------------
    def reset(self, seed=None, options=None):
        """Starts an episode at the start landmark. `seed` restarts the episode sequence from
        that seed; options={"episode_seed": S} runs the world of seed S itself."""
        if _Base is not object:
            super().reset(seed=seed)  # gymnasium's own np_random
        if seed is not None:
            self._seed = int(seed)
            self._episode = 0
            self.action_space.seed(seed)
            self.observation_space.seed(seed)
        if options and "episode_seed" in options:
            world_seed = int(options["episode_seed"])
        else:
            world_seed = _core.episode_seed(self._seed, 0, self._episode)
            self._episode += 1
        obs = self._session.reset(world_seed)
        self._actions = 0
        self._done = False
        return int(obs), self._info(world_seed=world_seed)

    def step(self, action):
        """Executes one symbolic action. An action that does not apply in the state moves
        nothing, ends the episode and gets the failure reward (status "not_applicable")."""
        if self._done:
            raise RuntimeError("the episode has ended; call reset()")
        action = int(action)
        self._actions += 1
        if not self._session.mask()[action]:
            self._done = True
            info = self._info(status="not_applicable", action_time=0.0, distance=0.0)
            return self._session.observation(), float(self.failure_reward), True, False, info
        r = self._session.step(action)
        reward = float(r.reward)
        truncated = not r.terminated and self._actions >= self.max_actions
        self._done = r.terminated or truncated
        info = self._info(status=r.status, action_time=r.sim_time, distance=r.distance)
        return int(r.observation), reward, bool(r.terminated), bool(truncated), info

    def close(self):
        pass

    # --- for learners that plan -----------------------------------------------------------------
    def motion_cost(self, action):
        """The motion planner's length (metres) of `action` from the state now, as the paper's
        Algorithm 1 evaluates it: 0 for open_door, inf without a path, None where it does not
        apply."""
        return self._session.motion_cost(int(action))

    def motion_costs(self):
        return [self._session.motion_cost(a) for a in range(self.action_space.n)]

    def action_mask(self):
        return np.array(self._session.mask(), dtype=np.int8)

    @property
    def world(self):
        """The running tmprl.World (pose, scan, doors) of this environment."""
        return self._session.world

    def _info(self, **extra):
        info = {
            "state": self._session.state_name(),
            "action_mask": self.action_mask(),
            "sim_time": self._session.time(),
            "time_of_day": self._session.time_of_day(),
            "at_goal": self._session.at_goal(),
        }
        info.update(extra)
        return info


class NavEnv(_Base):
    """One motion-level environment: a policy drives the base with (v, omega) commands at the
    control rate, from the lidar, the goal and its own velocity (docs/python.md, "Motion level").

    world: a name ("office-day"), a path or a WorldSpec. seed: the environment's seed (its k-th
    episode runs in the world seed tmprl derives from it and k; reset(seed=...) sets it anew).

    Options (every one has a default): beams=60, people_obs=0, discrete=False, control_hz=10,
    time_limit=60 (s), goal_radius=0.3 (m), scenario="random" ("landmarks", "doors"),
    min_distance=2, max_distance=0 (no bound), doors="open" ("closed"), time_of_day="09:00",
    max_speed=0 and max_turn=0 (the robot model's limits), lidar_noise=True, reward={progress: 1,
    time: -0.1, success: 10, collision: -10, personal_space: 0, personal_space_radius: 0.5},
    planner_seed=1.
    """

    metadata = {"render_modes": []}

    def __init__(self, world, *, seed=0, **options):
        from .vector import single_spaces

        spec = world if isinstance(world, _core.WorldSpec) else _core.load_world(str(world))
        self.spec = spec
        self._batch = _core.NavBatch(spec, 1, 1, int(seed), False, options)
        self.observation_space, self.action_space = single_spaces(self._batch)
        self.discrete_actions = self._batch.discrete_actions
        self._done = True

    def reset(self, *, seed=None, options=None):
        """seed: sets the environment's seed (episodes count from 0 again). options:
        {"episode_seed": S} runs exactly the episode of world seed S."""
        options = options or {}
        if "episode_seed" in options:
            obs = self._batch.reset_episode(0, int(options["episode_seed"]))
        else:
            obs = self._batch.reset_one(0, None if seed is None else int(seed))
        self._done = False
        return obs, self._info(self._batch.episode(0))

    def step(self, action):
        if self._done:
            raise RuntimeError("the episode has ended: call reset()")
        a = np.asarray(action, dtype=np.float32).reshape(-1)
        obs, rewards, terminated, truncated, _ = self._batch.step(a)
        e = self._batch.episode(0)
        self._done = bool(terminated[0] or truncated[0])
        return obs[0], float(rewards[0]), bool(terminated[0]), bool(truncated[0]), self._info(e)

    def record(self, on=True):
        """Records every episode from the next reset: a frame per step, the scans, the planner's
        shortest path and the outcome. save_recording(path) writes the latest; `tmprl replay
        PATH --html OUT.html` (or --video) shows it."""
        self._batch.set_recording(0, bool(on))

    def save_recording(self, path):
        """Writes the latest recorded episode (a running one as far as it went)."""
        self._batch.save_recording(0, str(path))

    def navigator_episode(self, episode_seed):
        """The episode of `episode_seed` driven by tmprl's own Navigator (the same task and time
        limit), as the info dict of an ended episode. Call reset() afterwards."""
        self._done = True
        return self._info(self._batch.navigator(0, int(episode_seed)))

    @staticmethod
    def _info(e):
        info = {"episode_seed": e["episode_seed"], "start": e["start"], "goal": e["goal"],
                "shortest_path": e["shortest_path"], "distance_to_goal": e["distance_to_goal"],
                "sim_time": e["sim_time"], "steps": e["steps"]}
        if e["outcome"] != "running":
            info.update(outcome=e["outcome"], collision=e["collision"], hit=e["hit"], metrics=e["metrics"],
                        episode={"r": e["return"], "l": e["steps"], "t": e["sim_time"]})
        return info
