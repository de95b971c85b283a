#!/usr/bin/python3
"""Writes the shipped waypoint paths of scenarios/iros-column.yaml (scenarios/paths/iros-column/).

They are modelled on the three trial sets of the IROS-2018 tether experiments
([Xiao2018plan: reported results]): (i) a path the reel sees throughout (ray casting),
(ii) one that forms one contact behind the cardboard shaft and relaxes it on the way back,
(iii) one that wraps two of the shaft's edges and ends where the reel sees the UAV again, yet
keeps both contacts (the tether is caught around the shaft). Each is a polyline of key points
resampled every SPACING metres, like the published files (hundreds of waypoints).

Every waypoint and every segment stays CLEARANCE metres from the shaft and the floor and
inside the volume, more than the UAV's radius (0.3 m) plus half a voxel diagonal, so the
inflated map (which is tested at voxel centres) never blocks them. The script checks this
before it writes. `tava tether contacts` then confirms the contact counts
(apps/tava/tether_contacts_test.cpp, src/tether/contact_planner_test.cpp).

Usage: scripts/make_paths.py [--out DIR]
"""
import argparse
import math
import pathlib
import sys

# The iros-column scenario (scenarios/iros-column.yaml).
SHAFT_MIN = (1.485, 1.485)  # x, y of the shaft's corners; it spans the full height
SHAFT_MAX = (1.815, 1.815)
VOLUME_MIN = (0.0, 0.0, 0.0)
VOLUME_MAX = (3.3, 3.3, 2.97)
REEL = (0.33, 1.65, 0.15)

SPACING = 0.1  # metres between waypoints along a leg
CLEARANCE = 0.4  # metres from the shaft, the floor and the ceiling
SIDE_CLEARANCE = 0.3  # metres from the volume's sides (no obstacle there: the UAV's radius)
CHECK_STEP = 0.01  # metres between the points of a segment that are checked

HOVER = (0.8, 1.65, 1.0)  # where every path starts: in front of the reel, above it
SIDE_NEAR = (1.0, 0.8, 1.1)  # beside the shaft on its -y side, near the reel
SIDE_FAR = (2.5, 0.8, 1.2)  # beside the shaft on its -y side, beyond it
BEHIND_X = 2.95  # the column of waypoints behind the shaft
CLIMB_TOP = 1.7  # the climb and descent behind the shaft, heights in metres
CLIMB_BOTTOM = 1.1
BEHIND_LOW = (BEHIND_X, 1.0, 1.3)  # behind the shaft; the reel still sees it

PATHS = {
    "ray-casting": (
        "Trial set (i), ray casting: the reel sees the UAV at every waypoint, so the tether\n"
        "stays straight (no contact). A loop beside the shaft on its -y side, then on its +y side.",
        [HOVER, SIDE_NEAR, SIDE_FAR, (BEHIND_X, 0.9, 1.4), SIDE_FAR, SIDE_NEAR, HOVER,
         (1.0, 2.5, 1.1), (2.5, 2.5, 1.2), (BEHIND_X, 2.4, 1.4), (2.5, 2.5, 1.2), (1.0, 2.5, 1.1),
         HOVER],
    ),
    "one-contact-relax": (
        "Trial set (ii), form and relax one contact: beside the shaft, then behind it into the\n"
        "reel's shadow (the tether wraps the shaft's near -y edge), a climb and a descent there,\n"
        "then back the same way (the contact relaxes) to the hover point.",
        [HOVER, SIDE_NEAR, SIDE_FAR, BEHIND_LOW, (BEHIND_X, 1.38, 1.5), (BEHIND_X, 1.38, CLIMB_TOP),
         (BEHIND_X, 1.38, CLIMB_BOTTOM), (BEHIND_X, 1.38, 1.5), BEHIND_LOW, SIDE_FAR, SIDE_NEAR, HOVER],
    ),
    "two-contacts": (
        "Trial set (iii), two contacts: beside the shaft, then straight behind it (the tether\n"
        "wraps its near and then its far -y edge), a climb and a descent there, then out on the\n"
        "+y side, where the reel sees the UAV again but the tether stays caught around the shaft:\n"
        "no relaxation.",
        [HOVER, SIDE_NEAR, SIDE_FAR, BEHIND_LOW, (BEHIND_X, 1.65, 1.5), (BEHIND_X, 1.65, CLIMB_TOP),
         (BEHIND_X, 1.65, CLIMB_BOTTOM), (BEHIND_X, 1.65, 1.5), (BEHIND_X, 2.3, 1.5),
         (BEHIND_X, 2.3, 2.0),
         (2.6, 2.7, 1.4)],
    ),
}


def resample(points):
    """The polyline through `points`, every SPACING metres along each leg, corners kept."""
    waypoints = [points[0]]
    for start, end in zip(points, points[1:]):
        length = math.dist(start, end)
        steps = max(1, math.ceil(length / SPACING - 1e-9))
        for step in range(1, steps + 1):
            t = step / steps
            waypoints.append(tuple(a + t * (b - a) for a, b in zip(start, end)))
    return waypoints


def clearance(point):
    """Metres from the point to the shaft, the floor and the ceiling, and to the volume's sides."""
    x, y, z = point
    dx = max(SHAFT_MIN[0] - x, 0.0, x - SHAFT_MAX[0])
    dy = max(SHAFT_MIN[1] - y, 0.0, y - SHAFT_MAX[1])
    to_shaft = math.hypot(dx, dy) if (dx > 0 or dy > 0) else 0.0
    to_floor_ceiling = min(z - VOLUME_MIN[2], VOLUME_MAX[2] - z)
    to_sides = min(min(p - lo, hi - p) for p, lo, hi in zip(point[:2], VOLUME_MIN, VOLUME_MAX))
    return min(to_shaft, to_floor_ceiling), to_sides


def check(name, waypoints):
    for start, end in zip(waypoints, waypoints[1:]):
        steps = max(1, math.ceil(math.dist(start, end) / CHECK_STEP))
        for step in range(steps + 1):
            point = tuple(a + step / steps * (b - a) for a, b in zip(start, end))
            to_obstacle, to_sides = clearance(point)
            if to_obstacle < CLEARANCE or to_sides < SIDE_CLEARANCE:
                sys.exit(f"{name}: {point} is {to_obstacle:.3f} m from an obstacle and "
                         f"{to_sides:.3f} m from the sides (needs {CLEARANCE}, {SIDE_CLEARANCE})")


def write(directory, name, description, waypoints):
    lines = [f"# {line}".rstrip() for line in description.splitlines()]
    lines += [
        "#",
        "# Scenario: scenarios/iros-column.yaml (reel at "
        f"{REEL[0]} {REEL[1]} {REEL[2]}). Written by scripts/make_paths.py;",
        f"# {len(waypoints)} waypoints, {SPACING} m apart along each leg, at least "
        f"{CLEARANCE} m from the shaft and the floor, {SIDE_CLEARANCE} m from the volume's sides.",
        "# Format (docs/formats.md, 'Path files'): x y z in metres, world frame.",
    ]
    lines += [f"{x:.3f} {y:.3f} {z:.3f}" for x, y, z in waypoints]
    (directory / f"{name}.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=root / "scenarios/paths/iros-column")
    arguments = parser.parse_args()
    arguments.out.mkdir(parents=True, exist_ok=True)
    for name, (description, points) in PATHS.items():
        waypoints = resample(points)
        check(name, waypoints)
        write(arguments.out, name, description, waypoints)
        print(f"{arguments.out / name}.txt: {len(waypoints)} waypoints")


if __name__ == "__main__":
    main()
