"""The Q-learning example learns the intended plan; the navigation example's learned policy beats
a random one on held-out goals; run_experiment writes what `tmprl experiment` writes and never
replaces results silently; python3 -m tmprl.bench reports both rates, task and nav."""

import csv
import importlib.util
import json
import subprocess
import sys

import numpy as np
import pytest

import tmprl


def load_example(source, name="q_learning"):
    spec = importlib.util.spec_from_file_location(name, source / f"examples/python/{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_q_learning_learns_the_way_through_room_a(source, capsys):
    # small: door_b opens in N(60 s, 10 s); door_a and door_ab in N(20, 10) and N(5, 1).
    example = load_example(source)
    q, curve, env = example.run(episodes=60, seed=1)
    assert example.greedy_plan(q, env) == [
        "approach(door_a)", "open_door(door_a)", "go_through(door_a)",
        "approach(door_ab)", "open_door(door_ab)", "go_through(door_ab)"]
    assert np.mean(curve[-10:]) > np.mean(curve[:10]) + 20  # seconds saved per episode
    assert "episode  59" in capsys.readouterr().out


def test_the_navigation_policy_learned_reaches_more_held_out_goals_than_a_random_one(source, tmp_path):
    # A short, bounded training: 20 generations of 16 candidates on 4 episodes each (1280
    # episodes, seconds on 2 cores); then 32 held-out goals 2 to 6 m away in the office.
    example = load_example(source, "learn_to_navigate")
    out = tmp_path / "learned.json"
    example.main(["--generations", "20", "--heldout", "32", "--seed", "1", "--quiet", "--out", str(out)])
    figures = json.loads(out.read_text())
    success = figures["success"]
    assert success["learned"] >= success["random"] + 0.4  # 0.69 against 0.00 when written
    assert success["navigator"] >= 0.8  # the planner and pure pursuit, on the same goals
    assert figures["spl"]["learned"] <= success["learned"]


def test_run_experiment_writes_results_and_refuses_to_replace_them(source, tmp_path):
    config = source / "experiments/smoke.yaml"
    out = tmp_path / "smoke"
    report = tmprl.run_experiment(str(config), str(out), threads=2)
    assert report["episodes"] == 30 and report["jobs_run"] == 6
    rows = list(csv.DictReader(open(out / "episodes.csv")))
    assert len(rows) == 30 and {r["agent"] for r in rows} == {"tmp", "tp-rl", "tmp-rl"}
    before = (out / "episodes.csv").read_bytes()
    with pytest.raises(tmprl.ResultsExist, match="--resume"):
        tmprl.run_experiment(str(config), str(out))
    assert (out / "episodes.csv").read_bytes() == before
    tmprl.run_experiment(str(config), str(out), force=True)
    assert (out / "episodes.csv").read_bytes() == before  # the same seeds: the same bytes
    bad = tmp_path / "bad.yaml"
    bad.write_text("world: small\nrunz: 2\ntasks: [{from: west_end, to: room_b}]\n")
    with pytest.raises(tmprl.LoadError, match=r"bad.yaml:2:1: error"):
        tmprl.run_experiment(str(bad), str(tmp_path / "bad"))


def test_the_nav_bench_reports_steps_per_second_against_cpp(tmp_path):
    out = tmp_path / "nav.json"
    r = subprocess.run([sys.executable, "-m", "tmprl.bench", "nav", "--sizes", "1,4", "--rounds", "2",
                        "--out", str(out)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    figures = json.loads(out.read_text())
    assert figures["same_trajectories"] is True  # both sides did the same work
    assert [c["n"] for c in figures["cases"]] == [1, 4, 4]
    assert figures["cases"][-1]["time_of_day"] == "10:55"  # the class break
    for c in figures["cases"]:
        assert c["env_steps"] == 2 * 10 * c["n"] and c["steps_per_s"] > 0 and c["ratio_over_cpp"] > 0


def test_the_bench_reports_python_against_cpp(tmp_path):
    out = tmp_path / "bench.json"
    r = subprocess.run([sys.executable, "-m", "tmprl.bench", "--episodes", "5", "--out", str(out)],
                       capture_output=True, text=True, check=True)
    figures = json.loads(r.stdout)
    assert figures == json.loads(out.read_text())
    assert figures["same_sim_times"] is True
    assert figures["episodes_per_s_python"] > 0 and figures["episodes_per_s_cpp"] > 0
    assert figures["ratio"] == pytest.approx(figures["episodes_per_s_python"] / figures["episodes_per_s_cpp"])
    assert figures["sim_s"] > 5 * 60  # five drives into the office's target room
