#!/usr/bin/env python3
"""Prints the human summary of `tava map info` JSON for `make demo` (standard library only)."""
import json
import sys


def main(path: str) -> None:
    with open(path, encoding="utf-8") as handle:
        info = json.load(handle)
    nx, ny, nz = info["dims"]
    res = info["resolution"]
    print(f"\n== tava map info: {info['scenario']} ({info['source']})")
    print(f"grid        {nx} x {ny} x {nz} voxels at {res} m "
          f"= {nx * res:.1f} x {ny * res:.1f} x {nz * res:.1f} m, {info['voxels']:,} voxels")
    print(f"occupied    {100 * info['occupied_fraction']:.2f} %   "
          f"inflated by {info['uav_radius']} m: {100 * info['inflated_fraction']:.2f} %")
    reel = ", ".join(f"{v:.2f}" for v in info["reel"])
    print(f"tether reel ({reel})")
    print("objects     " + ", ".join(
        f"{o['name']}{' (contact ok)' if o['tether_contact'] else ''}" for o in info["objects"]))
    for task in info["tasks"]:
        point = ", ".join(f"{v:.2f}" for v in task["point"])
        print(f"task        {task['name']:<14} {task['affordance']:<15} at ({point}), "
              f"{task['distance_to_obstacle_m']:.2f} m from obstacles, "
              f"mean isovist {task['visibility_m']:.2f} m")
    timings = ", ".join(f"{k} {v:.1f} ms" for k, v in info["timings_ms"].items())
    print(f"timings     {timings}\n")


if __name__ == "__main__":
    main(sys.argv[1])
