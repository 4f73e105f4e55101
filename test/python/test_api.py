"""The native API from Python: worlds, the physics, navigation, task planning, errors, and the
GIL released during long calls."""

import sys
import threading

import numpy as np
import pytest

import tmprl


def test_a_world_loads_by_name_with_its_regions_doors_and_landmarks():
    spec = tmprl.load_world("small")
    assert spec.name == "small"
    assert spec.regions == ["corridor", "room_a", "room_b"]
    assert spec.doors == ["door_a", "door_b", "door_ab"]
    assert "west_end" in spec.landmarks
    assert spec.door_regions("door_ab") == ("room_a", "room_b")
    assert spec.place("west_end") == pytest.approx((1.0, 1.0, 0.0))
    assert spec.region_kind("corridor") == "corridor"


def test_a_broken_world_raises_load_error_with_file_line_column(source):
    bad = source / "test/data/broken_worlds/06_door_not_in_wall.yaml"
    with pytest.raises(tmprl.LoadError) as e:
        tmprl.load_world(str(bad))
    assert f"{bad}:13:5: error: door 'door' does not sit in a wall" in str(e.value)
    assert isinstance(e.value, ValueError)
    with pytest.raises(tmprl.LoadError, match="cannot open"):
        tmprl.load_world("no_such_world_anywhere")


def test_the_robot_drives_and_the_lidar_scans_as_float32():
    w = tmprl.World(tmprl.load_world("office"), seed=1)
    w.command(0.5, 0.0)
    w.step(100)
    x, y, yaw = w.pose()
    assert w.time() == pytest.approx(1.0)
    assert 2.2 < x < 2.6 and y == pytest.approx(10.1, abs=1e-3)  # 1 s at up to 0.5 m/s from (2, 10.1)
    scan = w.scan()
    assert scan.dtype == np.float32 and scan.shape == (360,)
    assert 0.05 < scan.min() < scan.max() <= 20.0
    assert w.scan_angles().shape == (360,)


def test_reset_with_a_seed_gives_the_same_run_again():
    w = tmprl.World(tmprl.load_world("small"), seed=3)

    def drive():
        w.reset(5)
        w.command(0.8, 0.3)
        w.step(300)
        return w.pose(), w.scan().copy()

    (p1, s1), (p2, s2) = drive(), drive()
    assert p1 == p2
    assert np.array_equal(s1, s2)
    w.reset(6)
    w.command(0.8, 0.3)
    w.step(300)
    assert not np.array_equal(w.scan(), s1)  # another seed, other lidar noise


def test_doors_open_when_their_delay_has_passed():
    w = tmprl.World(tmprl.load_world("small"), seed=2)
    assert not w.door_open("door_ab")
    when = w.request_open("door_ab")  # N(5 s, 1 s)
    assert 0.0 < when < 12.0
    w.step_for(when - 0.05)
    assert not w.door_open("door_ab")
    w.step_for(0.1)
    assert w.door_open(2)
    with pytest.raises(ValueError, match="unknown door 'nope'"):
        w.door_open("nope")
    with pytest.raises(IndexError):
        w.request_open(7)


def test_step_for_jumps_over_quiet_time_to_the_same_world():
    spec = tmprl.load_world("small")
    worlds = [tmprl.World(spec, seed=3, quiet_jumps=jumps) for jumps in (True, False)]
    for w in worlds:
        w.request_open("door_b")  # N(60 s, 10 s): a long wait, standing still
        w.step_for(90.0)
        w.command(0.5, 0.2)
        w.step_for(2.0)
    (jumped, stepped) = worlds
    assert jumped.steps_skipped > 5000 and stepped.steps_skipped == 0
    assert jumped.pose() == stepped.pose() and jumped.time() == stepped.time()
    assert jumped.door_open("door_b") and stepped.door_open("door_b")
    assert np.array_equal(jumped.scan(), stepped.scan())  # the same noise, to the bit


def test_a_hinged_leaf_swings_open_and_shut():
    w = tmprl.World(tmprl.load_world("office"), seed=2)
    assert w.leaf_state("door_1") == "shut"
    answered = w.request_open("door_1")
    w.step_for(answered - w.time() + 1.0)
    assert w.leaf_state("door_1") == "opening"
    assert 0.2 < w.leaf_angle("door_1") < 1.4
    assert not w.door_open("door_1")
    w.step_for(1.5)
    assert w.door_open("door_1")
    assert w.leaf_angle("door_1") == pytest.approx(np.pi / 2)
    w.close_door("door_1")
    assert w.leaf_state("door_1") == "closing"
    w.step_for(3.0)
    assert w.leaf_state("door_1") == "shut"
    assert w.leaf_angle("door_1") == 0.0


def test_a_time_of_day_is_checked_and_kept():
    spec = tmprl.load_world("small")
    assert tmprl.World(spec, seed=1, time_of_day="10:52").time_of_day() == "10:52:00"
    with pytest.raises(ValueError, match="HH:MM"):
        tmprl.World(spec, seed=1, time_of_day="25:00")
    # reset keeps the time of day unless given a new one
    w = tmprl.World(spec, seed=1, time_of_day="10:52")
    w.reset(2)
    assert w.time_of_day() == "10:52:00"
    w.reset(2, time_of_day="14:00")
    assert w.time_of_day() == "14:00:00"


def test_at_is_the_old_spelling_of_time_of_day():
    spec = tmprl.load_world("small")
    assert tmprl.World(spec, seed=1, at="10:52").time_of_day() == "10:52:00"
    with pytest.raises(ValueError, match="not both"):
        tmprl.World(spec, seed=1, time_of_day="10:52", at="11:00")


def test_the_navigator_reaches_a_landmark_through_the_physics():
    w = tmprl.World(tmprl.load_world("small"), seed=1)
    r = tmprl.Navigator(w).navigate("east_end")
    assert r["outcome"] == "reached"
    assert r["distance"] == pytest.approx(10.0, rel=0.1)
    assert r["sim_time"] == pytest.approx(w.time())
    x, y, _ = w.pose()
    assert abs(x - 11.0) < 0.3 and abs(y - 1.0) < 0.3
    # A closed door in the way: blocked in front of it.
    r = tmprl.Navigator(w).navigate("desk_b", doors="open")
    assert r["outcome"] == "blocked" and r["blocked_door"] == "door_b"
    with pytest.raises(ValueError, match="unknown landmark"):
        tmprl.Navigator(w).navigate("nowhere")


def test_the_task_planner_plans_and_honours_rho_and_the_bound():
    planner = tmprl.TaskPlanner(tmprl.load_world("small"))
    plan = planner.plan("west_end", "room_b")
    assert plan == ["approach(door_b)", "open_door(door_b)", "go_through(door_b)"]
    full = planner.plan_full("west_end", "room_b")
    assert full["status"] == "found"
    # No plan beats a quality above the best one's.
    assert planner.plan("west_end", "room_b", bound=full["quality"]) == []
    # door_b's opening made expensive: through room_a instead.
    rho = {("near(door_b),in(corridor)", "open_door(door_b)"): -1000.0}
    assert planner.plan("west_end", "room_b", rho=rho)[-1] == "go_through(door_ab)"
    with pytest.raises(ValueError, match="not a state key"):
        planner.plan("west_end", "room_b", rho={("nowhere", "open_door(door_b)"): -1.0})


def spins_beside(call):
    """Runs `call` (one native call) in another thread while this one spins; returns how often
    it spun while the call ran (between the worker's flags just before and just after it). While
    the call holds the GIL this thread runs only when the interpreter hands the GIL over between
    two of the worker's Python steps, for 0.1 ms each time (a few hundred spins); while it
    releases the GIL, this thread spins throughout (tens of thousands and more, even on a loaded
    machine). No clock is read: the flags order the events."""
    go = threading.Event()
    inside = [False]

    def worker():
        go.wait()
        inside[0] = True
        call()
        inside[0] = False

    previous = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    spins = 0
    try:
        t = threading.Thread(target=worker)
        t.start()
        go.set()
        while t.is_alive():
            if inside[0]:
                spins += 1
        t.join()
    finally:
        sys.setswitchinterval(previous)
    return spins


def test_long_calls_release_the_gil():
    w = tmprl.World(tmprl.load_world("office"), seed=1)
    w.command(0.3, 0.1)
    assert spins_beside(lambda: w.step_for(300.0)) > 5000
    nav = tmprl.Navigator(w)
    w.reset(1)
    assert spins_beside(lambda: nav.navigate("door_top@corridor_n8", doors="closed")) > 5000


def test_a_fleet_drives_each_robot_by_number_or_name():
    w = tmprl.World(tmprl.load_world("office-fleet"), seed=2)
    assert w.robots == ["alpha", "beta", "gamma"]
    before = [w.pose(robot=r) for r in range(3)]
    w.command(0.5, 0.0, robot="beta")
    w.step(100)
    assert w.pose(robot=0) == before[0] and w.pose() == before[0]  # alpha, robot 0, stands
    assert w.pose(robot="beta")[0] > before[1][0] + 0.2  # beta drove east
    assert w.scan(robot="gamma").shape == (360,)
    assert w.robot_touches() == []
    with pytest.raises(KeyError):
        w.pose(robot="delta")
    with pytest.raises(IndexError):
        w.command(0.1, 0.0, robot=3)
