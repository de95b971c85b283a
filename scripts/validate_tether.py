#!/usr/bin/env python3
"""Reproduces the tethered-motion experiments in the simulator with `tava fly` and writes
their tables into docs/validation.md (between the tether-validation markers).

  1. localization (SSRR 2018, [Xiao2018loc: reported results]): 24 targets on the -45 degree azimuth
     half-plane, flown and held with the straight, the paper's half-catenary and the
     two-ended catenary model;
  2. motion primitives (SSRR 2019, [Xiao2019prim: motion primitives]): paths 1 and 2 at five waypoint spacings, both
     primitives, three seeds each;
  3. tether contacts (IROS 2018, [Xiao2018plan: reported results]): the three iros-column paths, six seeds each.

Usage: validate_tether.py --tava build/tava [--out docs/validation.md] [--work out/validation]
"""
import json
import math
import statistics
import subprocess
import sys

from validation_common import ROOT, write_section
from validation_common import arguments as validation_arguments

BEGIN = "<!-- tether-validation:begin -->"
END = "<!-- tether-validation:end -->"
REEL = (0.0, 0.0, 1.15)  # scenarios/motion-lab.yaml
SPACINGS = ("0.2", "0.5", "1", "1.5", "3")


def fly(tava, work, name, scenario, path, *extra):
    out = work / f"{name}.json"
    command = [str(tava), "--quiet", "fly", "--scenario", str(scenario), "--path", str(path),
               "--out", str(out), *extra]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return json.loads(out.read_text(encoding="utf-8"))


def localization(tava, work, failures):
    scenario = ROOT / "scenarios" / "motion-lab.yaml"
    rows = []
    for model in ("straight", "catenary", "two-ended"):
        errors, lengths, below = [], [], []
        index = 0
        for distance in (0.5, 1.0, 1.5, 2.0, 2.5, 3.0):
            for height in (0.5, 1.0, 1.5, 2.0):
                index += 1
                target = (REEL[0] + distance / math.sqrt(2), REEL[1] - distance / math.sqrt(2),
                          REEL[2] + height)
                path = work / f"target-{index}.txt"
                path.write_text(f"{REEL[0]} {REEL[1]} {REEL[2] + 1.0}\n"
                                f"{target[0]:.4f} {target[1]:.4f} {target[2]:.4f}\n",
                                encoding="utf-8")
                report = fly(tava, work, f"loc-{model}-{index}", scenario, path,
                             "--localization", model, "--hold", "15", "--settle", "10",
                             "--seed", str(index))
                if not report["completed"] or report["hold"] is None:
                    failures.append(f"target {index} ({model}): {report['reason']}")
                    continue
                hold = report["hold"]
                errors.append(hold["position_error_m"])
                lengths.append(math.hypot(distance, height))
                below.append(target[2] - hold["mean_position"][2])
        rows.append((model, errors, lengths, below))
    return rows


def primitives(tava, work):
    scenario = ROOT / "scenarios" / "motion-lab.yaml"
    results = {}
    for path_name in ("path1", "path2"):
        for spacing in SPACINGS:
            path = ROOT / "scenarios" / "paths" / "motion-lab" / f"{path_name}-{spacing}m.txt"
            for primitive in ("position", "velocity"):
                runs = [fly(tava, work, f"{path_name}-{spacing}-{primitive}-{seed}", scenario,
                            path, "--primitive", primitive, "--seed", str(seed))
                        for seed in (1, 2, 3)]
                results[(path_name, spacing, primitive)] = runs
    return results


def contacts(tava, work):
    scenario = ROOT / "scenarios" / "iros-column.yaml"
    results = {}
    for name in ("ray-casting", "one-contact-relax", "two-contacts"):
        path = ROOT / "scenarios" / "paths" / "iros-column" / f"{name}.txt"
        results[name] = [fly(tava, work, f"iros-{name}-{seed}", scenario, path, "--seed",
                             str(seed)) for seed in range(1, 7)]
    return results


def mean(values):
    return statistics.fmean(values) if values else float("nan")


def render(localization_rows, primitive_results, contact_results, failures):
    lines = [BEGIN, "", "## Tethered motion in the simulator", "",
             "Written by `make validate` (scripts/validate_tether.py) with the simulator's "
             "defaults (`SimConfig` in include/tava/sim/tethered_uav_sim.hpp): hover wander "
             "0.1 m per axis (correlation 1.5 s), encoder noise 3 mm, angle noise 0.005 rad, "
             "free tether a catenary with 0.0061 kg/m and a horizontal tension of 0.19 N, "
             "contacts slip along their edges and release 0.05 rad past straight after 0.5 s "
             "wrapped, 20 Hz control, contact feedback on (the follower moves its contacts "
             "along their edges). Every figure below is measured "
             "here; the published figure stands beside it.", ""]

    lines += ["### Localization: 24 targets on the -45° half-plane ([Xiao2018loc: reported results])", "",
              "Each target is flown to from the hover point and held for 15 s; the error is the "
              "distance from the mean true position over the last 5 s to the target (the paper: "
              "mean of 5 s of motion capture after the UAV settles; the first 10 s of the hold "
              "are the settling).", "",
              "| model | targets reached | mean error (m), sim | published | max (m) | mean height "
              "below target (m) | error vs tether length (slope, m/m) |",
              "|---|---|---|---|---|---|---|"]
    published = {"straight": "0.5335", "catenary": "0.3675", "two-ended": "–"}
    for model, errors, lengths, below in localization_rows:
        slope = statistics.linear_regression(lengths, errors).slope
        lines.append(f"| {model} | {len(errors)}/24 | {mean(errors):.4f} | {published[model]} | "
                     f"{max(errors):.3f} | "
                     f"{mean(below):+.3f} | {slope:+.3f} |")
    straight, catenary = mean(localization_rows[0][1]), mean(localization_rows[1][1])
    two_ended = mean(localization_rows[2][1])
    lines += ["", f"Improvement of the half-catenary (`catenary`): "
              f"{100 * (straight - catenary) / straight:.1f} % (published 31.12 %). The "
              "horizontal tension of the simulated tether (0.19 N) is the one constant fitted to "
              "the published straight-model error; the catenary figures are predictions. The two-ended catenary "
              "(`two-ended`, the default), with its tension from the free-body "
              f"diagram: {100 * (straight - two_ended) / straight:.1f} % better than straight; "
              "what is left is the hover wander's mean over 5 s and the settling.", ""]
    if failures:
        lines += ["Targets not reached:", ""] + [f"- {failure}" for failure in failures] + [""]

    lines += ["### Motion primitives: paths 1 and 2 at five spacings ([Xiao2019prim: motion primitives])", "",
              "Three seeds per cell; cross-track error is the mean distance of the true "
              "position to the path polyline between the first and the last waypoint; "
              "smoothness is the mean angle between consecutive displacements of the true "
              "trajectory resampled every 0.5 m (finer steps measure the hover jitter, not the path). The velocity primitive is the composite: it "
              "switches to position control within 15° of the zenith above the active anchor. "
              "The paper gives these results only as figures (no numbers).", "",
              "| path | spacing (m) | waypoints | primitive | completed | cross-track mean (m) | "
              "max (m) | smoothness (°) | duration (s) | cone ticks |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for (path_name, spacing, primitive), runs in primitive_results.items():
        done = sum(1 for run in runs if run["completed"])
        lines.append(
            f"| {path_name} | {spacing} | {runs[0]['waypoints']} | {primitive} | {done}/3 | "
            f"{mean([r['cross_track_error_m']['mean'] for r in runs]):.3f} | "
            f"{max(r['cross_track_error_m']['max'] for r in runs):.3f} | "
            f"{mean([r['smoothness_deg'] for r in runs]):.1f} | "
            f"{mean([r['duration_s'] for r in runs]):.1f} | "
            f"{mean([r.get('position_in_cone_ticks', 0) for r in runs]):.0f} |")
    lines += [""]

    lines += ["### Tether contacts in iros-column ([Xiao2018plan: reported results])", "",
              "Six seeds per path (the paper: six trials per set); collisions are the UAV's sphere "
              "touching the shaft or the floor, summed over the six flights.", "",
              "| set | path | waypoints | planned contacts (max) | formed in sim (mean) | "
              "completed | collisions | cross-track mean (m), sim | published |",
              "|---|---|---|---|---|---|---|---|---|"]
    published = {"ray-casting": "0.5565", "one-contact-relax": "0.9623",
                 "two-contacts": "1.0942"}
    for name, runs in contact_results.items():
        done = sum(1 for run in runs if run["completed"])
        lines.append(
            f"| {name} | scenarios/paths/iros-column/{name}.txt | {runs[0]['waypoints']} | "
            f"{runs[0]['contacts']['planned_max']} | "
            f"{mean([r['contacts']['formed'] for r in runs]):.1f} | {done}/6 | "
            f"{sum(r['collisions'] for r in runs)} | "
            f"{mean([r['cross_track_error_m']['mean'] for r in runs]):.4f} | "
            f"{published[name]} |")
    lines += ["", END]
    return "\n".join(lines) + "\n"


def main():
    args = validation_arguments(__doc__)
    work = args.work
    failures = []
    section = render(localization(args.tava, work, failures), primitives(args.tava, work),
                     contacts(args.tava, work), failures)
    write_section(args.out, section, BEGIN, END)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
