#!/usr/bin/env python3
"""check_bench.py NAME FILE: a benchmark's figures asserted on their meaning, not on their keys:
navigations reached their goals, comparisons found no mismatch, counts are what the run did.
Speeds are only required to be positive here (benchmarks report speeds; tests do not time)."""

import json
import math
import sys


def check(name, j):
    assert j["bench"] == name, j["bench"]
    if name == "sim":
        assert j["rtf"] > 0 and j["sim_seconds"] > 0
        assert j["scans_compared"] > 0 and j["lidar_vs_raytest_within_1cm"] > 0.5, j
        assert j["lidar_vs_raytest_median_abs_diff_m"] < 0.01, j
        # hinged against vanishing doors: the same commands, interleaved, three drives of each
        assert len(j["rtf_hinged_doors_runs"]) == len(j["rtf_vanishing_doors_runs"]) == len(j["rtf_runs"]) == 3, j
        assert j["rtf_hinged_over_vanishing"] > 0 and j["vanishing_same_commands"] is True, j
    elif name == "wait":
        # the jumped wait ended in the world the stepped one did, having skipped nearly all of it
        assert j["same_world_after"] is True, j
        assert abs(j["steps"] - j["wait_s"] * 100) <= 1 and abs(j["scans"] - j["steps"] / 10) <= 1, j
        assert j["steps_skipped"] > 0.95 * j["steps"], j
        assert j["cost_ratio"] > 0 and len(j["stepped_ms_runs"]) == len(j["jumped_ms_runs"]) >= 3, j
    elif name == "plan":
        assert j["problems"] > 0 and j["quality_mismatches"] == 0 and j["clingo_failures"] == 0, j
    elif name == "nav":
        assert j["failures"] == 0 and j["pairs"] > 0, j
        assert j["navigation"]["outcome"] == "reached", j["navigation"]
        assert 1.0 - 1e-9 <= j["ratio_median"] <= j["ratio_max"] < 1.05, j  # against the exact optimum
        assert j["rtf"] > 0
        # the navigator's commands replayed without it drive the robot to the same pose, to the bit
        assert j["bare_physics_same_drive"] is True and j["rtf_over_bare_physics"] > 0, j
    elif name == "experiment":
        assert j["identical"] is True, j
        assert j["episodes"] == j["agents"] * j["runs"] * j["episodes_per_run"] > 0, j
    elif name == "render":
        assert j["images"] > 0 and j["ms_per_png"] > 0 and j["png_bytes_zlib6"] > 1000, j
    elif name == "realmap":
        assert j["navigation"]["outcome"] == "reached", j["navigation"]
        assert (j["regions"], j["doors"]) == (32, 25), j
        assert j["rtf"] > 0 and j["load_ms"] > 0
    elif name == "replay":
        assert j["drive"]["outcome"] == "reached" and j["codec"] in ("libx264", "h264"), j
        assert j["frames"] > 0 and j["fps"] > 0 and j["size"] == [1280, 720] and j["video_bytes"] > 0, j
    elif name == "floor":
        assert j["navigation"]["outcome"] == "reached", j["navigation"]
        assert (j["cells"], j["regions"], j["doors"], j["repairs"]) == ([2000, 1000], 60, 40, 0), j
        assert j["walls"] > 512 and j["rtf"] > 0 and j["import_and_load_s"] > 0, j
    elif name == "crowd":
        assert j["outcomes"] == {"reached": j["goals"]} and j["goals"] > 0, j["outcomes"]
        assert j["people"] >= 30 and j["person_contacts_robot_moving"] == 0, j
        # person_step_us is a difference of two timings: on a loaded machine it can come out at
        # or below zero, so only its presence is checked.
        assert j["rtf"] > 0 and math.isfinite(j["person_step_us"]), j
    elif name == "fleet":
        fleet = j["fleet"]
        assert fleet["robots"] == 3 and fleet["goals"] >= 3, fleet
        assert fleet["outcomes"] == {"reached": fleet["goals"]}, fleet["outcomes"]
        assert fleet["robot_touches_by_a_moving_robot"] == 0 and fleet["person_contacts_robot_moving"] == 0, fleet
        assert j["one_robot"]["robots"] == 1 and j["rtf"] > 0 and j["rtf_one_robot"] > 0, j
        assert abs(j["rtf_per_robot"] - 3 * j["rtf"]) < 1e-6 * j["rtf_per_robot"], j
    else:
        raise SystemExit(f"check_bench: no checks for '{name}'")


if __name__ == "__main__":
    name, file = sys.argv[1], sys.argv[2]
    check(name, json.load(open(file)))
    print(f"ok: bench {name}")
