"""tmprl: a physics testbed for task-motion planning with reinforcement learning.

The native core (tmprl._core, C++ through pybind11) holds the worlds, the Bullet physics, the
navigation stack, the task planner and the experiment runner; this package adds Python names
around it, the Gymnasium-style environments tmprl.env.TaskEnv (task level) and tmprl.env.NavEnv
(motion level), and tmprl.vector.NavVectorEnv (many NavEnvs stepped in C++). docs/python.md has the API.

    import tmprl
    w = tmprl.World(tmprl.load_world("office"), seed=1)
    w.command(0.5, 0.0)
    w.step(100)
    print(w.pose(), w.scan().shape)
"""

from ._core import (  # noqa: F401
    LoadError,
    NavBatch,
    Navigator,
    ResultsExist,
    StepResult,
    TaskPlanner,
    TaskSession,
    World,
    WorldSpec,
    __version__,
    episode_seed,
    load_world,
    run_experiment,
)

__all__ = [
    "LoadError",
    "NavBatch",
    "Navigator",
    "ResultsExist",
    "TaskPlanner",
    "TaskSession",
    "World",
    "WorldSpec",
    "episode_seed",
    "load_world",
    "run_experiment",
]
