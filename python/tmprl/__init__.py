"""tmprl: a physics testbed for task-motion planning with reinforcement learning.

The native core (tmprl._core, C++ through pybind11) holds the worlds, the Bullet physics, the
navigation stack, the task planner and the experiment runner; this package adds Python names
around it and the Gymnasium-style environment tmprl.env.TaskEnv. docs/python.md has the API.

    import tmprl
    w = tmprl.World(tmprl.load_world("office"), seed=1)
    w.command(0.5, 0.0)
    w.step(100)
    print(w.pose(), w.scan().shape)
"""

from ._core import (  # noqa: F401
    LoadError,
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
