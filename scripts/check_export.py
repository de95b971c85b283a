#!/usr/bin/env python3
"""Checks `tava map export` against independent references (a ctest test).

distance:   SciPy's exact EDT on the exported occupancy, times the resolution.
visibility: an exact NumPy voxel traversal along the sidecar's isovist directions.
Runs on a small scenario written here (a yawed box, a cylinder, a sphere, a ground plane) and on
the shipped iros-column scenario. Exits non-zero with a message on any disagreement.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from scipy import ndimage

SCENARIO = """name: export-check
map:
  bounds: {min: [0, 0, -0.1], max: [2.4, 1.6, 1.2]}
  resolution: 0.1
  visibility: {rays: 24, max_range: 2.5}
  objects:
    - {name: floor, ground: {height: 0.0}}
    - {name: crate, box: {center: [0.8, 0.7, 0.3], size: [0.5, 0.3, 0.6], yaw_deg: 30}}
    - {name: drum, cylinder: {base: [1.7, 1.1, 0.0], radius: 0.22, height: 0.9}}
    - {name: ball, sphere: {center: [1.8, 0.4, 0.7], radius: 0.2}}
ugv: {position: [0.3, 0.3, 0.0], yaw_deg: 0, reel_offset: [0, 0, 0.4]}
tasks:
  - {name: look, affordance: reachability, point: [1.2, 1.2, 0.5], heading_deg: 0}
"""


def export(tava: str, scenario: str, field: str, out: str) -> tuple[np.ndarray, dict]:
    subprocess.run([tava, "-q", "map", "export", "--scenario", scenario, "--field", field,
                    "--out", out], check=True)
    with open(os.path.splitext(out)[0] + ".json", encoding="utf-8") as handle:
        sidecar = json.load(handle)
    array = np.load(out)
    if list(array.shape) != sidecar["shape"]:
        sys.exit(f"{out}: shape {array.shape} differs from the sidecar's {sidecar['shape']}")
    return array, sidecar


def check_distance(occupancy: np.ndarray, distance: np.ndarray, resolution: float, name: str):
    reference = ndimage.distance_transform_edt(occupancy == 0) * resolution
    error = np.abs(reference - distance).max()
    print(f"{name}: distance vs SciPy EDT, max |error| = {error:.2e} m over {distance.size} voxels")
    if error > 1e-4:
        sys.exit(f"{name}: distance field disagrees with SciPy by {error} m")


def crossings(direction: np.ndarray, resolution: float, max_range: float):
    """The voxels a ray from any voxel centre crosses, as integer offsets from its start voxel,
    with the distance at which it enters each; exact, from the sorted grid-plane crossings.

    Every centre sits at the middle of its cube, so the sequence is the same for all of them.
    """
    times = [np.zeros(1)]
    for axis in range(3):
        if direction[axis] != 0.0:
            step = resolution / abs(direction[axis])
            times.append(np.arange(0.5 * step, max_range, step))
    entries = np.unique(np.concatenate(times))
    entries = entries[entries < max_range]
    exits = np.append(entries[1:], max_range)
    middles = 0.5 * (entries + exits)[:, None] * direction[None, :]
    offsets = np.floor(middles / resolution + 0.5).astype(np.int64)
    return offsets, entries


def check_visibility(occupancy: np.ndarray, visibility: np.ndarray, sidecar: dict, name: str):
    resolution = sidecar["resolution"]
    max_range = sidecar["max_range"]
    directions = np.array(sidecar["directions"])
    shape = np.array(occupancy.shape)
    free = np.argwhere(occupancy == 0)
    lengths = np.full((len(free), len(directions)), max_range)
    for d, direction in enumerate(directions):
        offsets, entries = crossings(direction, resolution, max_range)
        cells = free[:, None, :] + offsets[None, :, :]
        inside = np.all((cells >= 0) & (cells < shape), axis=2)
        clipped = np.clip(cells, 0, shape - 1)
        blocked = inside & (occupancy[clipped[..., 0], clipped[..., 1], clipped[..., 2]] != 0)
        hit = blocked.any(axis=1)
        lengths[hit, d] = entries[blocked[hit].argmax(axis=1)]
    reference = lengths.mean(axis=1)
    worst = float(np.abs(reference - visibility[tuple(free.T)]).max())
    print(f"{name}: visibility vs exact NumPy traversal, max |error| = {worst:.2e} m "
          f"over {len(free)} free voxels x {len(directions)} rays")
    if worst > 1e-4:
        sys.exit(f"{name}: visibility field disagrees with the NumPy reference by {worst} m")
    if np.any(visibility[occupancy != 0] != 0):
        sys.exit(f"{name}: occupied voxels must have visibility 0")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--tava", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    small = os.path.join(args.work, "export-check.yaml")
    with open(small, "w", encoding="utf-8") as handle:
        handle.write(SCENARIO)

    for name, scenario, with_visibility in [("export-check", small, True),
                                            ("iros-column", "scenarios/iros-column.yaml", False)]:
        occupancy, sidecar = export(args.tava, scenario, "occupancy",
                                    os.path.join(args.work, f"{name}-occupancy.npy"))
        if not occupancy.any():
            sys.exit(f"{name}: the map has no obstacle; the check would prove nothing")
        distance, _ = export(args.tava, scenario, "distance",
                             os.path.join(args.work, f"{name}-distance.npy"))
        check_distance(occupancy, distance, sidecar["resolution"], name)
        if with_visibility:
            visibility, visibility_sidecar = export(
                args.tava, scenario, "visibility", os.path.join(args.work, f"{name}-visibility.npy"))
            check_visibility(occupancy, visibility, visibility_sidecar, name)


if __name__ == "__main__":
    main()
