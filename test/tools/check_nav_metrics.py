#!/usr/bin/env python3
"""check_nav_metrics.py JSON TRAJECTORY PEOPLE: recomputes, independently and from the files that
`tmprl navigate --json --trajectory --people` wrote, the metrics its JSON reports (docs/metrics.md):
time, path length, SPL, the least clearance to a person, personal-space compliance and the time
in each of Hall's zones. Jerk and time to collision are left out: third differences of positions
rounded to 0.1 mm at 20 Hz are noise. Exits 1 naming the first that disagrees."""

import csv
import json
import math
import sys
from collections import defaultdict


def main(report, trajectory, people_file):
    m = json.load(open(report))["metrics"]
    tr = [(float(r["t"]), float(r["x"]), float(r["y"])) for r in csv.DictReader(open(trajectory))]
    people = defaultdict(list)
    for r in csv.DictReader(open(people_file)):
        people[float(r["t"])].append((float(r["x"]), float(r["y"]), float(r["radius"])))
    times = sorted(people)
    robot_r = 0.25
    length = sum(math.dist(a[1:], b[1:]) for a, b in zip(tr, tr[1:]))
    nearest, zones, kept, total = math.inf, [0.0, 0.0, 0.0], 0.0, 0.0
    j = -1
    for k, (t, x, y) in enumerate(tr):
        w = tr[k + 1][0] - t if k + 1 < len(tr) else 0.0
        total += w
        while j + 1 < len(times) and times[j + 1] <= t + 1e-9:
            j += 1
        here = people[times[j]] if j >= 0 and t - times[j] <= 1.0 else []
        c = min((max(0.0, math.dist((x, y), p[:2]) - robot_r - p[2]) for p in here), default=math.inf)
        nearest = min(nearest, c)
        kept += w if c >= 0.5 else 0.0
        for z, (lo, hi) in enumerate([(0, 0.45), (0.45, 1.2), (1.2, 3.6)]):
            zones[z] += w if lo <= c < hi else 0.0
    spl = (m["shortest_path_m"] / max(length, m["shortest_path_m"])) if m["success"] else 0.0
    checks = [("time_s", tr[-1][0] - tr[0][0], 0.002), ("path_length_m", length, 0.01), ("spl", spl, 0.001),
              ("min_person_distance_m", nearest, 0.002), ("personal_space_compliance", kept / total, 0.005),
              ("time_intimate_s", zones[0], 0.11), ("time_personal_s", zones[1], 0.11),
              ("time_social_s", zones[2], 0.11)]
    for name, mine, tol in checks:
        theirs = m[name]
        if theirs is None or abs(theirs - mine) > tol:
            print(f"{name}: the report says {theirs}, the files give {mine}")
            return 1
    if not any(zones):
        print("the drive met nobody: it checks nothing of the people")
        return 1
    print("metrics agree: " + ", ".join(f"{n} {m[n]:.3f}" for n, _, _ in checks))
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
