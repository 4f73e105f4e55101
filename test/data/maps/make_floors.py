#!/usr/bin/env python3
"""Writes the room-segmentation corpus (README.md here): floors drawn from a plan, so that
their rooms and doorways are known by construction, rasterised as a SLAM map would show them.

Each floor NAME is four files:
  NAME.yaml        map_server map (resolution, origin, thresholds)
  NAME.png         the occupancy image: free 254, occupied 0, unknown 205
  NAME_gt.png      ground truth in the convention of Bormann et al. (ICRA 2016): the map's free
                   space of each room white (255), a line drawn across every doorway, and
                   everything else black; each room is one 8-connected white component
  NAME_doors.yaml  the doorways, in BWI's doors.yaml format (corner points), ground truth for doors

A plan is axis-aligned in its own frame: spaces (rooms, corridors) are rectangles that share
their edges; a wall of thickness t is centred on every shared edge and on the outline; a
doorway is a gap of width w in a shared edge. The floor is then turned by the plan's angle
and rasterised at its resolution, each cell classified by its centre. What varies is what
varies in real floors: corridor length and width, room sizes, suites reached through another
room, halls, open doorways and wide openings, door leaves standing open, furniture (desks on
walls, free-standing tables, shelving rows, chairs seen as legs), clutter, unseen (unknown)
patches, sensor speckle, ragged wall faces, laser leaks through windows, rotation and
resolution. Every draw comes from the floor's own seed, so the corpus is reproducible:
  python3 make_floors.py [OUT_DIR]
"""
import math
import os
import sys

import numpy as np
from PIL import Image

FREE, OCC, UNK = 254, 0, 205


class Plan:
    def __init__(self, seed, wall=0.15, res=0.05, angle=0.0):
        self.rng = np.random.default_rng(seed)
        self.wall = wall
        self.res = res
        self.angle = angle
        self.spaces = []     # (room id, x0, y0, x1, y1); several rects may share an id
        self.doorways = []   # dict(a, b, p0, p1): the gap's centre line on the shared edge
        self.furniture = []  # ("rect", x0, y0, x1, y1) or ("disc", x, y, r), occupied
        self.unknown = []    # ("rect", ...) unseen patches inside rooms
        self.leaves = []     # open door leaves: thin occupied rects
        self.windows = []    # (x, y, dx, dy): laser leaks out through the outline
        self.rooms = 0
        self.speckle = 0.0   # probability of an occupied speck per free cell
        self.ragged = 0.0    # probability of a wall-face cell flipping
        self.names = {}

    def room(self, x0, y0, x1, y1, name=None):
        rid = self.rooms
        self.rooms += 1
        self.spaces.append((rid, x0, y0, x1, y1))
        self.names[rid] = name or "room_%d" % rid
        return rid

    def extend(self, rid, x0, y0, x1, y1):
        """Another rectangle of an existing space (a corridor's branch)."""
        self.spaces.append((rid, x0, y0, x1, y1))

    def door(self, a, b, p0, p1, leaf=None):
        """A doorway between spaces a and b whose gap runs from p0 to p1 along their shared edge.
        leaf: +1 or -1 draws the leaf standing open on that side of the edge."""
        self.doorways.append(dict(a=a, b=b, p0=p0, p1=p1))
        if leaf:
            (x0, y0), (x1, y1) = p0, p1
            t = 0.04
            w = math.hypot(x1 - x0, y1 - y0)
            if abs(y1 - y0) < 1e-9:  # a horizontal edge: the leaf stands vertical at p0
                self.leaves.append(("rect", x0 - t, y0 + min(0, leaf * w), x0, y0 + max(0, leaf * w)))
            else:
                self.leaves.append(("rect", x0 + min(0, leaf * w), y0 - t, x0 + max(0, leaf * w), y0))

    # --- classification of points in the plan's frame ------------------------------------------

    def classify(self, lx, ly):
        """Per point: the room id whose carved space holds it (-1 none), and whether it is wall."""
        t2 = self.wall / 2
        room = np.full(lx.shape, -1, dtype=np.int32)
        footprint = np.zeros(lx.shape, dtype=bool)
        for rid, x0, y0, x1, y1 in self.spaces:
            inside = (lx >= x0 + t2) & (lx <= x1 - t2) & (ly >= y0 + t2) & (ly <= y1 - t2)
            room[inside] = rid
            footprint |= (lx >= x0 - t2) & (lx <= x1 + t2) & (ly >= y0 - t2) & (ly <= y1 + t2)
        # Spaces of one id that touch (a corridor's branches) are carved as one: their shared
        # edge has no wall.
        for i, (ra, ax0, ay0, ax1, ay1) in enumerate(self.spaces):
            for rb, bx0, by0, bx1, by1 in self.spaces[i + 1:]:
                if ra != rb:
                    continue
                ix0, iy0, ix1, iy1 = max(ax0, bx0), max(ay0, by0), min(ax1, bx1), min(ay1, by1)
                if ix1 - ix0 > -1e-9 and iy1 - iy0 > -1e-9:
                    gap = ((lx >= ix0 - t2) & (lx <= ix1 + t2) & (ly >= iy0 - t2) & (ly <= iy1 + t2))
                    if ix1 - ix0 > iy1 - iy0:  # a horizontal shared edge: open it along x
                        gap &= (lx >= ix0 + t2) & (lx <= ix1 - t2)
                    else:
                        gap &= (ly >= iy0 + t2) & (ly <= iy1 - t2)
                    room[gap] = ra
        for d in self.doorways:
            (x0, y0), (x1, y1) = d["p0"], d["p1"]
            e = t2 + 0.02
            if abs(y1 - y0) < 1e-9:
                gap = (lx >= min(x0, x1)) & (lx <= max(x0, x1)) & (np.abs(ly - y0) <= e)
            else:
                gap = (ly >= min(y0, y1)) & (ly <= max(y0, y1)) & (np.abs(lx - x0) <= e)
            # Each half of the gap belongs to the space on its side of the shared edge.
            for rid in (d["a"], d["b"]):
                room[gap & self._within(rid, lx, ly)] = rid
        return room, footprint

    def _within(self, rid, lx, ly):
        hit = np.zeros(lx.shape, dtype=bool)
        for r, x0, y0, x1, y1 in self.spaces:
            if r == rid:
                hit |= (lx >= x0) & (lx <= x1) & (ly >= y0) & (ly <= y1)
        return hit

    def shapes(self, lx, ly, shapes):
        hit = np.zeros(lx.shape, dtype=bool)
        for s in shapes:
            if s[0] == "rect":
                _, x0, y0, x1, y1 = s
                hit |= (lx >= x0) & (lx <= x1) & (ly >= y0) & (ly <= y1)
            else:
                _, x, y, r = s
                hit |= (lx - x) ** 2 + (ly - y) ** 2 <= r * r
        return hit

    # --- rasterising ---------------------------------------------------------------------------

    def render(self, margin=1.5):
        xs = [v for s in self.spaces for v in (s[1], s[3])]
        ys = [v for s in self.spaces for v in (s[2], s[4])]
        corners = [(x, y) for x in (min(xs), max(xs)) for y in (min(ys), max(ys))]
        c, s = math.cos(self.angle), math.sin(self.angle)
        wx = [c * x - s * y for x, y in corners]
        wy = [s * x + c * y for x, y in corners]
        res = self.res
        ox = math.floor((min(wx) - margin) / res) * res
        oy = math.floor((min(wy) - margin) / res) * res
        W = int(math.ceil((max(wx) + margin - ox) / res))
        H = int(math.ceil((max(wy) + margin - oy) / res))
        col, row = np.meshgrid(np.arange(W), np.arange(H))
        X = ox + (col + 0.5) * res
        Y = oy + (H - row - 0.5) * res  # row 0 is the top of the image
        lx, ly = c * X + s * Y, -s * X + c * Y
        room, footprint = self.classify(lx, ly)
        img = np.full((H, W), UNK, dtype=np.uint8)
        img[footprint] = OCC
        free = room >= 0
        blocked = self.shapes(lx, ly, self.furniture) | self.shapes(lx, ly, self.leaves)
        free &= ~blocked
        img[free] = FREE
        img[self.shapes(lx, ly, self.unknown) & free] = UNK
        rng = self.rng
        if self.ragged > 0:  # wall faces: free cells beside a wall turn occupied, wall cells unknown
            face = free & ~_grow(free & ~_grow(~free))
            flip = face & (rng.random(free.shape) < self.ragged)
            img[flip] = OCC
        if self.speckle > 0:
            img[(img == FREE) & (rng.random(free.shape) < self.speckle)] = OCC
        for x, y, dx, dy in self.windows:  # a laser ray out through a window: a free streak
            n = np.hypot(dx, dy)
            for k in range(int(6.0 / res)):
                px, py = x + dx / n * k * res, y + dy / n * k * res
                qx, qy = c * px - s * py, s * px + c * py
                cc, rr = int((qx - ox) / res), int(H - (qy - oy) / res)
                if 0 <= cc < W and 0 <= rr < H and img[rr, cc] != FREE:
                    img[rr, cc] = FREE
        # Ground truth: each room's free cells white, a line across every doorway.
        gt = np.zeros((H, W), dtype=np.uint8)
        gt[(img == FREE) & (room >= 0)] = 255
        for d in self.doorways:
            (x0, y0), (x1, y1) = d["p0"], d["p1"]
            ux, uy = (x1 - x0), (y1 - y0)
            n = math.hypot(ux, uy)
            ux, uy = ux / n, uy / n
            ext = self.wall  # into the jambs, so that the line leaves no gap
            steps = int((n + 2 * ext) / (res / 4)) + 1
            for k in range(steps):
                px = x0 - ux * ext + ux * k * res / 4
                py = y0 - uy * ext + uy * k * res / 4
                qx, qy = c * px - s * py, s * px + c * py
                fc, fr = (qx - ox) / res, H - (qy - oy) / res
                for cc in (int(fc - 0.5), int(fc + 0.5)):  # two cells thick: no 8-connected leak
                    for rr in (int(fr - 0.5), int(fr + 0.5)):
                        if 0 <= cc < W and 0 <= rr < H:
                            gt[rr, cc] = 0
        return img, gt, (ox, oy)

    def world(self, x, y):
        c, s = math.cos(self.angle), math.sin(self.angle)
        return c * x - s * y, s * x + c * y


def _grow(mask):
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


# --- plans ---------------------------------------------------------------------------------------


def partition(rng, x0, length, widths):
    """Cuts [x0, x0 + length] into spans of widths[0]..widths[1] (the last takes the rest)."""
    spans, x = [], x0
    while x0 + length - x >= widths[0]:
        w = rng.uniform(*widths)
        if x0 + length - (x + w) < widths[0]:
            w = x0 + length - x
        spans.append((x, w))
        x += w
    if spans and x < x0 + length:
        last_x, _ = spans[-1]
        spans[-1] = (last_x, x0 + length - last_x)
    return spans


def corridor_wing(p, x0, length, cw, north=(3.5, 6.0), south=(3.5, 6.0), widths=(2.8, 6.0), corridor=None,
                  suite=0.1, between=0.2, leaf=0.0):
    """A corridor along x from x0 with rooms on both sides, each with its doorway onto the
    corridor (or, for a suite, onto its neighbour). Returns the corridor's id."""
    rng = p.rng
    cid = corridor if corridor is not None else p.room(x0, 0, x0 + length, cw, "corridor")
    if corridor is not None:
        p.extend(cid, x0, 0, x0 + length, cw)
    for side, (dmin, dmax) in ((1, north), (-1, south)):
        if dmax <= 0:
            continue
        depth = rng.uniform(dmin, dmax)
        prev = None
        for x, w in partition(rng, x0, length, widths):
            y0, y1 = (cw, cw + depth) if side > 0 else (-depth, 0)
            rid = p.room(x, y0, x + w, y1)
            edge_y = cw if side > 0 else 0
            roll = rng.random()
            if prev is not None and roll < suite + between:
                # A doorway in the wall shared with the previous room; a suite has no other.
                dw = rng.uniform(0.8, 1.1)
                ya, yb = min(y0, y1), max(y0, y1)
                yd = rng.uniform(ya + p.wall + 0.3, yb - p.wall - 0.3 - dw)
                p.door(prev, rid, (x, yd), (x, yd + dw),
                       leaf=(1 if rng.random() < 0.5 else -1) if rng.random() < leaf else None)
            if prev is None or roll >= suite:
                dw = rng.uniform(0.8, 1.1) if rng.random() < 0.85 else rng.uniform(1.2, 1.5)
                xd = rng.uniform(x + p.wall + 0.3, x + w - p.wall - 0.3 - dw)
                p.door(cid, rid, (xd, edge_y), (xd + dw, edge_y),
                       leaf=side if rng.random() < leaf else None)
            prev = rid
    return cid


def furnish(p, rid, density=1.0, unknown=0.3, kinds=("desk", "table", "chair", "bin")):
    """Furniture in one room, kept 1.3 m clear of its doorways."""
    rng = p.rng
    rects = [s for s in p.spaces if s[0] == rid]
    _, x0, y0, x1, y1 = rects[0]
    t2 = p.wall / 2
    x0, y0, x1, y1 = x0 + t2, y0 + t2, x1 - t2, y1 - t2
    doors = []
    for d in p.doorways:
        if rid in (d["a"], d["b"]):
            doors.append(((d["p0"][0] + d["p1"][0]) / 2, (d["p0"][1] + d["p1"][1]) / 2))

    def clear(a0, b0, a1, b1):
        for dx, dy in doors:
            if a0 - 1.3 < dx < a1 + 1.3 and b0 - 1.3 < dy < b1 + 1.3:
                return False
        return x0 <= a0 and a1 <= x1 and y0 <= b0 and b1 <= y1

    area = (x1 - x0) * (y1 - y0)
    n = int(density * area / 6.0) + 1
    for _ in range(n * 4):
        if n <= 0:
            break
        kind = kinds[rng.integers(len(kinds))]
        if kind == "desk":  # against a wall
            dl, dd = rng.uniform(1.2, 1.8), rng.uniform(0.6, 0.8)
            wall = rng.integers(4)
            if wall == 0:
                a0 = rng.uniform(x0, max(x0, x1 - dl)); r = (a0, y0, a0 + dl, y0 + dd)
            elif wall == 1:
                a0 = rng.uniform(x0, max(x0, x1 - dl)); r = (a0, y1 - dd, a0 + dl, y1)
            elif wall == 2:
                b0 = rng.uniform(y0, max(y0, y1 - dl)); r = (x0, b0, x0 + dd, b0 + dl)
            else:
                b0 = rng.uniform(y0, max(y0, y1 - dl)); r = (x1 - dd, b0, x1, b0 + dl)
            if clear(*r):
                p.furniture.append(("rect",) + r)
                if rng.random() < unknown:  # the strip behind it was never seen
                    p.unknown.append(("rect", r[0] - 0.05, r[1] - 0.05, r[2] + 0.05, r[3] + 0.05))
                n -= 1
        elif kind == "table":  # free-standing, often seen only by its legs
            tl, tw = rng.uniform(1.0, 2.0), rng.uniform(0.7, 1.1)
            a0 = rng.uniform(x0 + 0.8, max(x0 + 0.8, x1 - 0.8 - tl))
            b0 = rng.uniform(y0 + 0.8, max(y0 + 0.8, y1 - 0.8 - tw))
            r = (a0, b0, a0 + tl, b0 + tw)
            if r[2] <= x1 - 0.8 and r[3] <= y1 - 0.8 and clear(*r):
                if rng.random() < 0.4:
                    for lx_, ly_ in ((r[0], r[1]), (r[2], r[1]), (r[0], r[3]), (r[2], r[3])):
                        p.furniture.append(("disc", lx_, ly_, 0.04))
                else:
                    p.furniture.append(("rect",) + r)
                n -= 1
        elif kind == "chair":
            cx, cy = rng.uniform(x0 + 0.3, x1 - 0.3), rng.uniform(y0 + 0.3, y1 - 0.3)
            if clear(cx - 0.25, cy - 0.25, cx + 0.25, cy + 0.25):
                p.furniture.append(("rect", cx - 0.22, cy - 0.22, cx + 0.22, cy + 0.22))
                n -= 1
        elif kind == "bin":
            cx, cy = rng.uniform(x0 + 0.2, x1 - 0.2), rng.uniform(y0 + 0.2, y1 - 0.2)
            if clear(cx - 0.2, cy - 0.2, cx + 0.2, cy + 0.2):
                p.furniture.append(("disc", cx, cy, rng.uniform(0.12, 0.25)))
                n -= 1
    # Clutter along the walls: small things on the floor.
    for _ in range(int(density * 3)):
        side = rng.integers(4)
        s_ = rng.uniform(0.08, 0.3)
        if side < 2:
            cx = rng.uniform(x0 + s_, x1 - s_); cy = y0 + s_ if side == 0 else y1 - s_
        else:
            cy = rng.uniform(y0 + s_, y1 - s_); cx = x0 + s_ if side == 2 else x1 - s_
        if clear(cx - s_, cy - s_, cx + s_, cy + s_):
            p.furniture.append(("rect", cx - s_, cy - s_, cx + s_, cy + s_))


def shelving(p, rid, aisle=(1.0, 1.3), depth=0.5):
    """Rows of shelving across a room (a library, a lab), leaving a cross aisle at one end."""
    rng = p.rng
    _, x0, y0, x1, y1 = [s for s in p.spaces if s[0] == rid][0]
    t2 = p.wall / 2
    x0, y0, x1, y1 = x0 + t2, y0 + t2, x1 - t2, y1 - t2
    a = rng.uniform(*aisle)
    x = x0 + a
    while x + depth < x1 - a:
        p.furniture.append(("rect", x, y0 + 1.6, x + depth, y1 - 1.6))
        x += depth + a


def hall(p, x0, y0, w, h, to, edge, leaf=False):
    """A large room joined to space `to` by a wide opening on `edge` (x or y, and the span)."""
    rid = p.room(x0, y0, x0 + w, y0 + h, "hall")
    (a0, b0), (a1, b1) = edge
    p.door(to, rid, (a0, b0), (a1, b1), leaf=1 if leaf else None)
    return rid


def office(seed, length, cw, furnished, angle=0.0, res=0.05, wall=0.15, speckle=0.0, ragged=0.0,
           branch=False, with_hall=False, windows=0, leaf=0.0, shelves=False, south=(3.5, 6.0)):
    p = Plan(seed, wall=wall, res=res, angle=angle)
    cid = corridor_wing(p, 0.0, length, cw, south=south, leaf=leaf)
    rng = p.rng
    if branch:
        # A corridor branch turning north at the east end, with rooms on its east side.
        bl = rng.uniform(12, 20)
        p.extend(cid, length, 0, length + cw, bl + cw)
        y = cw + 0.0
        while y < bl - 2.0:
            h = min(rng.uniform(3.0, 5.5), bl - y)
            rid = p.room(length + cw, y, length + cw + rng.uniform(3.5, 5.5), y + h)
            dw = rng.uniform(0.8, 1.1)
            yd = rng.uniform(y + wall + 0.3, y + h - wall - 0.3 - dw)
            p.door(cid, rid, (length + cw, yd), (length + cw, yd + dw))
            y += h
    if with_hall:
        hw, hh = rng.uniform(8, 12), rng.uniform(7, 10)
        y0 = -hh / 2 + cw / 2
        ow = rng.uniform(1.2, 1.5)
        yd = rng.uniform(max(0, y0) + wall + 0.2, min(cw, y0 + hh) - wall - 0.2 - ow) if cw > ow + 2 * wall + 0.4 else 0.0
        yd = max(wall / 2 + 0.05, min(yd, cw - ow - wall / 2 - 0.05))
        hall(p, -hw, y0, hw, hh, cid, ((0.0, yd), (0.0, yd + ow)))
    p.speckle = speckle
    p.ragged = ragged
    if furnished:
        ids = sorted({s[0] for s in p.spaces if s[0] != cid})
        for rid in ids:
            if shelves and rng.random() < 0.25:
                shelving(p, rid)
            else:
                furnish(p, rid, density=1.0 if furnished is True else furnished)
    for _ in range(windows):
        rid = int(rng.integers(1, p.rooms))
        _, x0, y0, x1, y1 = [s for s in p.spaces if s[0] == rid][0]
        cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
        up = y1 > cw
        p.windows.append(p.world(cx, cy) + ((0.0, 1.0) if up else (0.0, -1.0)))
    if p.windows and angle:
        c, s = math.cos(angle), math.sin(angle)
        p.windows = [(x, y, c * dx - s * dy, s * dx + c * dy) for x, y, dx, dy in p.windows]
    return p


FLOORS = {
    # Without furniture.
    "plain-short": lambda: office(11, 18, 1.8, False),
    "plain-long": lambda: office(12, 55, 2.2, False),
    "plain-narrow": lambda: office(13, 30, 1.5, False, wall=0.2),
    "plain-branch": lambda: office(14, 28, 2.0, False, branch=True),
    "plain-hall": lambda: office(15, 24, 2.4, False, with_hall=True),
    "plain-rotated": lambda: office(16, 26, 2.0, False, angle=math.radians(17), wall=0.2),
    "plain-coarse": lambda: office(17, 30, 2.0, False, res=0.1, wall=0.2),
    "plain-noisy": lambda: office(18, 30, 2.0, False, speckle=0.002, ragged=0.15, windows=3),
    "plain-leaves": lambda: office(19, 30, 2.0, False, leaf=0.5, ragged=0.1),
    "plain-one-sided": lambda: office(20, 30, 1.8, False, south=(0, 0), branch=True),
    # With furniture and clutter.
    "furnished-short": lambda: office(31, 18, 1.8, True),
    "furnished-long": lambda: office(32, 50, 2.2, True, speckle=0.001),
    "furnished-branch": lambda: office(33, 28, 2.0, True, branch=True, ragged=0.1),
    "furnished-hall": lambda: office(34, 24, 2.4, True, with_hall=True, shelves=True),
    "furnished-rotated": lambda: office(35, 26, 2.0, True, angle=math.radians(-23), wall=0.2),
    "furnished-dense": lambda: office(36, 30, 2.0, 1.8, speckle=0.002, ragged=0.15),
    "furnished-library": lambda: office(37, 30, 2.2, True, shelves=True),
    "furnished-noisy": lambda: office(38, 32, 2.0, True, speckle=0.003, ragged=0.2, windows=4, leaf=0.4),
    "furnished-coarse": lambda: office(39, 30, 2.0, True, res=0.1, wall=0.2),
    "furnished-fine": lambda: office(40, 16, 1.8, True, res=0.025),
}


def write(out, name, plan):
    img, gt, (ox, oy) = plan.render()
    Image.fromarray(img, mode="L").save(os.path.join(out, name + ".png"), optimize=True)
    Image.fromarray(gt, mode="L").save(os.path.join(out, name + "_gt.png"), optimize=True)
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write("image: %s.png\nresolution: %g\norigin: [%.4f, %.4f, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (name, plan.res, ox, oy))
    with open(os.path.join(out, name + "_doors.yaml"), "w") as f:
        for i, d in enumerate(plan.doorways):
            (x0, y0), (x1, y1) = d["p0"], d["p1"]
            a, b = plan.world(x0, y0), plan.world(x1, y1)
            f.write("- name: d%d\n  door_corner_pt_1: [%.4f, %.4f]\n  door_corner_pt_2: [%.4f, %.4f]\n"
                    "  approach:\n    - {from: %s, point: [%.4f, %.4f, 0]}\n    - {from: %s, point: [%.4f, %.4f, 0]}\n"
                    % (i, a[0], a[1], b[0], b[1], plan.names[d["a"]], a[0], a[1], plan.names[d["b"]],
                       b[0], b[1]))
    rooms = len({s[0] for s in plan.spaces})
    print("%-20s %4d x %4d cells, %2d rooms, %2d doorways" % (name, img.shape[1], img.shape[0], rooms,
                                                            len(plan.doorways)))


# Real floors: BWI's maps in worlds/maps/, with ground truth from their annotated doors.
REAL = {
    "real-bwi-3ne": "worlds/maps/bwi-3ne/3ne.yaml",
    "real-bwi-1": "worlds/maps/bwi-floors/1/1.yaml",
    "real-bwi-2": "worlds/maps/bwi-floors/2/2.yaml",
}


def real_floor(out, name, map_yaml):
    """The map unchanged (its yaml points at the image in worlds/maps/); the ground truth is its
    free space with a line across every annotated door, each end of the annotated corner points
    carried along the door's line to the first blocked cell (at most 1.5 m: BWI's corners fall
    short of the jambs), as `tmprl import-ros` snaps them."""
    import yaml
    repo = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
    src = os.path.join(repo, map_yaml)
    meta = yaml.safe_load(open(src))
    image = os.path.join(os.path.dirname(src), meta["image"])
    img = np.array(Image.open(image).convert("L"))
    H, W = img.shape
    res = float(meta["resolution"])
    ox, oy = float(meta["origin"][0]), float(meta["origin"][1])
    occ = (255 - img.astype(float)) / 255.0
    free = occ < float(meta["free_thresh"])
    gt = np.where(free, 255, 0).astype(np.uint8)

    def cell(x, y):
        return int(math.floor((x - ox) / res)), int(math.floor(H - (y - oy) / res))

    def blocked(x, y):
        c, r = cell(x, y)
        return not (0 <= c < W and 0 <= r < H) or not free[r, c]

    doors = yaml.safe_load(open(os.path.join(os.path.dirname(src), "doors.yaml")))
    for d in doors:
        a = np.array(d["door_corner_pt_1"], float)
        b = np.array(d["door_corner_pt_2"], float)
        u = (b - a) / np.linalg.norm(b - a)
        ends = []
        for p, out_dir in ((a, -u), (b, u)):
            q = p
            for k in range(int(1.5 / (res / 4)) + 1):
                q = p + out_dir * k * res / 4
                if blocked(*q):
                    break
            ends.append(q + out_dir * res)
        a, b = ends
        n = np.linalg.norm(b - a)
        for k in range(int(n / (res / 4)) + 1):
            q = a + (b - a) * k * (res / 4) / n
            fc, fr = (q[0] - ox) / res, H - (q[1] - oy) / res
            for cc in (int(fc - 0.5), int(fc + 0.5)):
                for rr in (int(fr - 0.5), int(fr + 0.5)):
                    if 0 <= cc < W and 0 <= rr < H:
                        gt[rr, cc] = 0
    rel = os.path.relpath(image, out)
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write("image: %s\nresolution: %g\norigin: [%g, %g, 0.0]\nnegate: %d\noccupied_thresh: %g\n"
                "free_thresh: %g\n" % (rel, res, ox, oy, int(meta.get("negate", 0)),
                                       float(meta["occupied_thresh"]), float(meta["free_thresh"])))
    Image.fromarray(gt, mode="L").save(os.path.join(out, name + "_gt.png"), optimize=True)
    with open(os.path.join(out, name + "_doors.yaml"), "w") as f:
        f.write(open(os.path.join(os.path.dirname(src), "doors.yaml")).read())
    print("%-20s %4d x %4d cells, %2d doors (annotated)" % (name, W, H, len(doors)))


if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    for name, make in FLOORS.items():
        write(out, name, make())
    for name, map_yaml in REAL.items():
        real_floor(out, name, map_yaml)
