#!/usr/bin/env python3
"""Writes the messy-annotation corpus (README.md here): one small office floor, annotated badly
in each of the ways real hand annotation goes wrong, alone and together.

Each map is a folder with a map_server map (map.yaml, map.pgm), BWI-style doors.yaml,
locations.yaml and objects.yaml, and the expected outcome: repairs.txt (the notes that
`tmprl import-ros` prints, in order) and strict.txt (the errors of `--strict`). The expected
files are written by hand and checked by test/world/test_map_repair.cpp; this script only
writes the maps. Run it from anywhere: python3 make_maps.py
"""
import os

RES = 0.05
W, H = 160, 100  # cells: an 8 m x 5 m floor, origin at (0, 0)
HERE = os.path.dirname(os.path.abspath(__file__))


class Floor:
    def __init__(self):
        self.px = [[254] * W for _ in range(H)]  # free

    def fill(self, x0, y0, x1, y1, value=0):
        """Cells whose centres lie in [x0, x1] x [y0, y1] (metres) get `value` (0 occupied)."""
        for row in range(H):
            y = (H - row - 0.5) * RES
            if not y0 <= y <= y1:
                continue
            for col in range(W):
                x = (col + 0.5) * RES
                if x0 <= x <= x1:
                    self.px[row][col] = value

    def pgm(self):
        return b"P5\n%d %d\n255\n" % (W, H) + bytes(v for row in self.px for v in row)


def base_floor(db=(5.4, 6.4), dab_open=True):
    """A corridor along the south side, room A (west) and room B (east) north of it. Doorways:
    dA from the corridor into A, dB into B, dAB between A and B."""
    f = Floor()
    f.fill(0, 0, 8, 0.1)
    f.fill(0, 4.9, 8, 5)
    f.fill(0, 0, 0.1, 5)
    f.fill(7.9, 0, 8, 5)
    # The corridor's north wall, with doorways dA (1.2..2.2) and dB.
    f.fill(0, 1.6, 1.2, 1.7)
    f.fill(2.2, 1.6, db[0], 1.7)
    f.fill(db[1], 1.6, 8, 1.7)
    # The wall between A and B, with doorway dAB (2.8..3.8).
    f.fill(3.4, 1.7, 3.5, 2.8)
    f.fill(3.4, 3.8, 3.5, 4.9)
    if not dab_open:
        f.fill(3.4, 2.8, 3.5, 3.8)
    return f


def rect(x0, y0, x1, y1):
    """A pixel polygon (BWI: pixel corners, row 0 at the top) for a world rectangle."""
    px = lambda x: round(x / RES)
    py = lambda y: round(H - y / RES)
    return [px(x0), py(y0), px(x1), py(y0), px(x1), py(y1), px(x0), py(y1), px(x0), py(y0)]


CORRIDOR = rect(0.05, 0.05, 7.95, 1.65)
ROOM_A = rect(0.05, 1.65, 3.45, 4.95)
ROOM_B = rect(3.45, 1.65, 7.95, 4.95)
LAB = rect(0.05, 1.65, 7.95, 4.95)  # A and B drawn as one


def door(name, c1, c2, a, b):
    """A BWI door: corners, and approach points (region, x, y, yaw)."""
    lines = ["- approach:"]
    for region, x, y, yaw in (a, b):
        lines += ["  - from: %s" % region, "    point: [%g, %g, %g]" % (x, y, yaw)]
    lines += ["  door_corner_pt_1: [%g, %g]" % c1, "  door_corner_pt_2: [%g, %g]" % c2, "  name: %s" % name]
    return "\n".join(lines) + "\n"


def d_a(room="roomA", y_in=2.45):
    return door("dA", (1.2, 1.65), (2.2, 1.65), ("corridor", 1.7, 0.85, -1.5708), (room, 1.7, y_in, 1.5708))


def d_b(room="roomB", corners=((5.4, 1.65), (6.4, 1.65))):
    return door("dB", corners[0], corners[1], ("corridor", 5.9, 0.85, -1.5708), (room, 5.9, 2.45, 1.5708))


def d_ab(a="roomA", b="roomB"):
    return door("dAB", (3.45, 2.8), (3.45, 3.8), (a, 2.65, 3.3, 3.1416), (b, 4.25, 3.3, 0))


def d_stale(room="roomB"):
    # An annotation left over from before a renovation: in the middle of the corridor.
    return door("dOld", (3.5, 0.85), (4.5, 0.85), ("corridor", 4.0, 0.4, 1.5708), (room, 4.0, 1.3, -1.5708))


def write(name, floor, regions, doors):
    d = os.path.join(HERE, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "map.pgm"), "wb") as f:
        f.write(floor.pgm())
    with open(os.path.join(d, "map.yaml"), "w") as f:
        f.write("image: map.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    with open(os.path.join(d, "locations.yaml"), "w") as f:
        f.write("data: locations.pgm\nlocations: [%s]\npolygons:\n" % ", ".join(n for n, _ in regions))
        for _, poly in regions:
            f.write("- [%s]\n" % ", ".join(str(v) for v in poly))
    with open(os.path.join(d, "doors.yaml"), "w") as f:
        f.write("".join(doors))
    with open(os.path.join(d, "objects.yaml"), "w") as f:
        f.write("- name: start\n  point: [0.8, 0.85, 0.0]\n- name: desk_b\n  point: [6.9, 4.1, 0.0]\n")


def main():
    three = [("corridor", CORRIDOR), ("roomA", ROOM_A), ("roomB", ROOM_B)]
    write("clean", base_floor(), three, [d_a(), d_b(), d_ab()])

    # One polygon over two rooms that only door dAB joins; dAB is approached from 'lab' twice.
    write("split_region", base_floor(), [("corridor", CORRIDOR), ("lab", LAB)],
          [d_a("lab"), d_b("lab"), d_ab("lab", "lab")])

    # Room A's polygon runs 0.2 m past the middle of its east wall into room B.
    write("overlap", base_floor(), [("corridor", CORRIDOR), ("roomA", rect(0.05, 1.65, 3.65, 4.95)),
                                    ("roomB", ROOM_B)], [d_a(), d_b(), d_ab()])

    # A 2.2 m doorway (4.6..6.8) whose door is annotated 0.7 m short at each end.
    write("door_short", base_floor(db=(4.6, 6.8)), three,
          [d_a(), d_b(corners=((5.3, 1.65), (6.1, 1.65))), d_ab()])

    # A stale door in the middle of the corridor, far from any wall along its line.
    write("door_stale", base_floor(), three, [d_a(), d_b(), d_ab(), d_stale()])

    # A closet annotated over the corridor's north wall: no free space in it at all.
    write("empty_region", base_floor(), three + [("closet", rect(2.4, 1.6, 3.3, 1.7))], [d_a(), d_b(), d_ab()])

    # Doorway dAB painted over as wall.
    write("painted_door", base_floor(dab_open=False), three, [d_a(), d_b(), d_ab()])

    # A cabinet beside dA's approach point in room A (it moves), and shelving in front of dB in
    # room B (no clear pose within 1.5 m: dB is kept but unreachable from room B).
    f = base_floor()
    f.fill(1.85, 2.2, 2.3, 2.6)
    f.fill(5.3, 1.75, 6.5, 3.9)
    write("cluttered_approach", f, three, [d_a(), d_b(), d_ab()])

    # Everything at once: A and B drawn as one 'lab', the corridor's polygon drawn through
    # doorway dA into room A, dB annotated short in a wide doorway, dAB painted over, a stale
    # door, and a cabinet beside dA's approach point in room A.
    f = base_floor(db=(4.6, 6.8), dab_open=False)
    f.fill(1.85, 2.2, 2.3, 2.6)
    corridor_through_dA = [1, 99, 159, 99, 159, 67, 46, 67, 46, 54, 22, 54, 22, 67, 1, 67, 1, 99]
    write("everything", f, [("corridor", corridor_through_dA), ("lab", LAB)],
          [d_a("lab"), d_b("lab", ((5.3, 1.65), (6.1, 1.65))), d_ab("lab", "lab"), d_stale("lab")])


if __name__ == "__main__":
    main()
