#!/usr/bin/env python3
"""Writes the motion-primitive benchmark paths (Xiao et al., SSRR 2019; [Xiao2019prim: motion primitives])
for scenarios/motion-lab.yaml into scenarios/paths/motion-lab/.

The published paths, in the Fotokite frame (x, y up, z) relative to the reel:
  Path 1: (-1.5, 1, 1.5) -> (1.5, 1, 1.5) -> (1.5, 1.9, -1.5)   3 m, a 90 degree turn, 3 m climbing
  Path 2: (1.5, 1.5, 1.5) -> (-1.5, 1.5, -1.5)                   a diagonal over the reel
Ours is (x, y, z) = (z, x, y) of the Fotokite frame, offset by the reel at (0, 0, 1.15).
Each leg is split into 3 m / spacing equal steps (its extent along the axes is 3 m), which
gives the published 31, 13, 7, 5 and 3 waypoints of Path 1 at 0.2, 0.5, 1, 1.5 and 3 m.
"""
import pathlib

REEL = (0.0, 0.0, 1.15)
SPACINGS = (0.2, 0.5, 1.0, 1.5, 3.0)
PATHS = {
    "path1": [(-1.5, 1.0, 1.5), (1.5, 1.0, 1.5), (1.5, 1.9, -1.5)],
    "path2": [(1.5, 1.5, 1.5), (-1.5, 1.5, -1.5)],
}


def to_world(fotokite):
    x_f, y_f, z_f = fotokite
    return (z_f + REEL[0], x_f + REEL[1], y_f + REEL[2])


def waypoints(corners, spacing):
    points = [to_world(corners[0])]
    for start, end in zip(corners, corners[1:]):
        a, b = to_world(start), to_world(end)
        steps = round(3.0 / spacing)
        for n in range(1, steps + 1):
            t = n / steps
            points.append(tuple(p + t * (q - p) for p, q in zip(a, b)))
    return points


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    out = root / "scenarios" / "paths" / "motion-lab"
    out.mkdir(parents=True, exist_ok=True)
    for name, corners in PATHS.items():
        for spacing in SPACINGS:
            points = waypoints(corners, spacing)
            label = f"{spacing:g}"
            lines = [
                f"# motion-lab {name} (SSRR 2019, [Xiao2019prim: motion primitives]), waypoints every {label} m",
                f"# {len(points)} waypoints, world frame, metres: x y z",
                "# written by scripts/make_motion_lab_paths.py",
            ]
            lines += [f"{x:.4f} {y:.4f} {z:.4f}" for x, y, z in points]
            (out / f"{name}-{label}m.txt").write_text("\n".join(lines) + "\n", encoding="utf-8")
            print(f"{name}-{label}m.txt: {len(points)} waypoints")


if __name__ == "__main__":
    main()
