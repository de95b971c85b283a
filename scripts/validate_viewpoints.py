#!/usr/bin/env python3
"""Flies `tava assist` to manual viewpoints sampled over the shipped scenarios, several seeds
each, and requires every flight to be clean (no collision, no tether contact on an object that
forbids it) or refused before it leaves the hover point (exit 4: no safe plan). Writes the
counts and every unsafe or failed flight into docs/validation.md, between the
viewpoint-validation markers (appended at the end of the file when they are absent; nothing
outside them is touched), and exits non-zero when any flight was unsafe or failed.

The viewpoints: for each task of each scenario in scenarios/ that has tasks, the voxels
`tava viewpoints` values (within the study's band of distances from the task, free of the map
inflated by the flight tolerance, not below the task, with line of sight to it: the views a
user could pick), and from them, with a fixed seed, an equal share of --count per task (the
remainder to tasks drawn by the same seed), uniformly at random without replacement; each flown
to the voxel's centre with every seed of --seeds.

Usage: validate_viewpoints.py --tava build/tava [--count 200] [--seeds 1 2 3] [--hold S]
       [--jobs N] [--sample-seed K] [--out docs/validation.md] [--work out/validation]
"""
import collections
import concurrent.futures
import json
import os
import random
import subprocess
import sys
import time

from validation_common import ROOT, paragraph, source_state, tasks_of, write_section
from validation_common import arguments as validation_arguments

BEGIN = "<!-- viewpoint-validation:begin -->"
END = "<!-- viewpoint-validation:end -->"
# A flight whose estimate was this far off the truth at some tick is counted (not failed), m.
LOCALIZED_OFF_M = 0.5
# `tava viewpoints` lists its candidates best first, at most --limit: this lists them all.
ALL_CANDIDATES = 10_000_000


def options(parser):
    parser.add_argument("--count", type=int, default=200,
                        help="viewpoints in all, shared equally among the tasks")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3],
                        help="simulator seeds each viewpoint is flown with")
    parser.add_argument("--hold", type=float, default=None,
                        help="seconds at the viewpoint (tava assist's default when omitted)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="flights at once")
    parser.add_argument("--sample-seed", type=int, default=20261216,
                        help="the seed of the viewpoint sample")


def scenarios_with_tasks():
    """(scenario file, task name) for every task of the shipped scenarios that have tasks."""
    pairs = []
    for scenario in sorted((ROOT / "scenarios").glob("*.yaml")):
        text = scenario.read_text(encoding="utf-8")
        if "\ntasks:" in text or text.startswith("tasks:"):
            pairs += [(scenario, task) for task in tasks_of(scenario)]
    return pairs


def candidates(tava, work, scenario, task):
    """The voxel centres `tava viewpoints` values for the task (positive reward)."""
    out = work / f"viewpoints-{scenario.stem}-{task}.json"
    command = [str(tava), "--quiet", "viewpoints", "--scenario", str(scenario), "--task", task,
               "--limit", str(ALL_CANDIDATES), "--out", str(out)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)}: exit {done.returncode}\n{done.stderr}")
    listed = json.loads(out.read_text(encoding="utf-8"))
    out.unlink()  # tens of MB for the finer maps; the sample is what the section keeps
    if len(listed["candidates"]) != listed["candidate_count"]:
        sys.exit(f"{scenario.stem} {task}: {listed['candidate_count']} candidates, "
                 f"{len(listed['candidates'])} listed")
    return [tuple(candidate["position"]) for candidate in listed["candidates"]], listed["band_m"]


def sample(pairs, population, count, seed):
    """{pair: [viewpoint, ...]}: count // len(pairs) each, the remainder to pairs the seed
    draws, uniformly without replacement within each pair's population."""
    rng = random.Random(seed)
    share = {pair: count // len(pairs) for pair in pairs}
    for pair in rng.sample(pairs, count % len(pairs)):
        share[pair] += 1
    return {pair: rng.sample(population[pair], min(share[pair], len(population[pair])))
            for pair in pairs}


def text_of(point):
    return ",".join(f"{value:.4f}" for value in point)


def fly(tava, work, scenario, task, point, seed, hold):
    """One mission: (flight dict, wall seconds)."""
    name = f"assist-vp-{scenario.stem}-{task}-{text_of(point)}-seed{seed}".replace(",", "_")
    out = work / f"{name}.json"
    mission = ["assist", "--scenario", str(scenario.relative_to(ROOT)), "--task", task,
               "--viewpoint", f"{task}={text_of(point)}", "--seed", str(seed)]
    if hold is not None:
        mission += ["--hold", f"{hold:g}"]
    start = time.monotonic()
    done = subprocess.run([str(tava), "--quiet", *mission, "--out", str(out)], cwd=ROOT,
                          capture_output=True, text=True, check=False)
    seconds = time.monotonic() - start
    flight = {"scenario": scenario.stem, "task": task, "viewpoint": point, "seed": seed,
              "exit": done.returncode, "command": " ".join(mission)}
    if done.returncode in (0, 4, 5):
        report = json.loads(out.read_text(encoding="utf-8"))
        flight.update(outcome=report["outcome"], mission_outcome=report["mission_outcome"],
                      reason=report["reason"], collisions=report["collisions"],
                      forbidden=report["contacts"]["forbidden"],
                      inside_tolerance_s=report["clearance"]["below_tolerance_s"],
                      simulated_s=report["simulated_s"],
                      localization_max_m=max(
                          (leg["localization_error_m"]["max"] for leg in report["legs"]
                           if leg.get("localization_error_m")), default=0.0))
        out.unlink()
    else:
        lines = done.stderr.strip().splitlines()
        flight.update(outcome="error", reason=lines[-1] if lines else "")
    # Exit 4 is a refusal only when nothing touched anything; exit 5 says it did.
    if done.returncode == 0 and flight["outcome"] != "unsafe":
        flight["verdict"] = "clean"
    elif done.returncode == 4 and flight["outcome"] == "partial":
        flight["verdict"] = "refused"
    elif done.returncode == 5 and flight["outcome"] == "unsafe":
        flight["verdict"] = "unsafe"
    else:
        flight["verdict"] = "error"
    return flight, seconds


def section(pairs, bands, population, flights, arguments, wall):
    seeds = ", ".join(str(seed) for seed in arguments.seeds)
    hold = "tava assist's default 15 s" if arguments.hold is None else f"{arguments.hold:g} s"
    per_mission = sum(seconds for _, seconds in flights) / max(1, len(flights))
    lines = [BEGIN, "", "## The assist mission to sampled manual viewpoints", "",
             paragraph(f"Measured on {source_state()} by `make validate` "
                       "(`scripts/validate_viewpoints.py`; do not edit between the markers). "
                       "For each task of the shipped scenarios, the voxels `tava viewpoints` "
                       "values (in the study's band of distances from the task, free of the map "
                       "inflated by the flight tolerance `uav.radius`, not below the task, with "
                       "line of sight to it: the views a user could pick by hand) are the "
                       f"population; {arguments.count} of them in all, an equal share per task, "
                       f"drawn uniformly with sample seed {arguments.sample_seed}, are each flown "
                       f"with `tava assist --viewpoint TASK=x,y,z` (the voxel's centre) and "
                       f"seeds {seeds}, {hold} at the viewpoint, the simulator's defaults "
                       "otherwise. A flight must be clean (no collision of the airframe, no "
                       "tether contact on an object that forbids it; any executive outcome) or "
                       "refused (exit 4: the planner found no safe plan, and the UAV lands "
                       "again from its hover point above the reel); unsafe (exit 5) and failed runs (any other exit) "
                       "fail `make validate`. Inside the tolerance: the mean time per flown "
                       "mission the true UAV spent closer to obstacles than `uav.radius`. "
                       f"Localized off: the flown missions whose estimate was more than "
                       f"{LOCALIZED_OFF_M} m from the truth at some tick of a leg (reported, not "
                       "failed), and the largest error of any."),
             "",
             "| scenario | task | band (m) | population | viewpoints | flights | clean | "
             "of which ended on a fault | refused | unsafe | failed | inside the tolerance "
             f"(s per flight) | localized off by > {LOCALIZED_OFF_M} m | largest error (m) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    by_pair = collections.defaultdict(list)
    for flight, _ in flights:
        by_pair[(flight["scenario"], flight["task"])].append(flight)
    totals = collections.Counter()
    for scenario, task in pairs:
        group = by_pair[(scenario.stem, task)]
        verdicts = collections.Counter(flight["verdict"] for flight in group)
        faults = sum(1 for flight in group if flight["verdict"] == "clean"
                     and flight["mission_outcome"] != "completed")
        flown = [flight for flight in group if flight["verdict"] in ("clean", "unsafe")]
        inside = (sum(flight["inside_tolerance_s"] for flight in flown) / len(flown)
                  if flown else 0.0)
        off = sum(1 for flight in flown if flight["localization_max_m"] > LOCALIZED_OFF_M)
        largest = max((flight["localization_max_m"] for flight in flown), default=0.0)
        viewpoints = len({tuple(flight["viewpoint"]) for flight in group})
        band = bands[(scenario, task)]
        lines.append(f"| {scenario.stem} | {task} | {band[0]:.1f}–{band[1]:.1f} | "
                     f"{len(population[(scenario, task)])} | {viewpoints} | {len(group)} | "
                     f"{verdicts['clean']} | {faults} | {verdicts['refused']} | "
                     f"{verdicts['unsafe']} | {verdicts['error']} | {inside:.1f} | {off} | "
                     f"{largest:.2f} |")
        totals.update(verdicts)
        totals["off"] += off
        totals["flights"] += len(group)
        totals["viewpoints"] += viewpoints
        totals["faults"] += faults
    lines.append(f"| all | | | | {totals['viewpoints']} | {totals['flights']} | "
                 f"{totals['clean']} | {totals['faults']} | {totals['refused']} | "
                 f"{totals['unsafe']} | {totals['error']} | | {totals['off']} | |")
    lines += ["", paragraph(f"{len(flights)} flights in {wall / 60:.1f} min of wall clock, "
                            f"{arguments.jobs} at a time; one mission takes {per_mission:.1f} s "
                            "(load, fields, planning and the simulated flight).")]
    unsafe = sorted((flight for flight, _ in flights if flight["verdict"] == "unsafe"),
                    key=lambda f: (f["scenario"], f["task"], f["viewpoint"], f["seed"]))
    if unsafe:
        lines += ["", "Unsafe flights:", "",
                  "| scenario | task | viewpoint | seed | executive's outcome | collisions | "
                  "forbidden contacts | reason |", "|---|---|---|---|---|---|---|---|"]
        for flight in unsafe:
            lines.append(f"| {flight['scenario']} | {flight['task']} | "
                         f"{text_of(flight['viewpoint'])} | {flight['seed']} | "
                         f"{flight['mission_outcome']} | {flight['collisions']} | "
                         f"{flight['forbidden']} | {flight['reason']} |")
    else:
        lines += ["", "No flight was unsafe."]
    # Failed runs share their cause far more often than unsafe flights: one row per cause.
    failed = collections.defaultdict(list)
    for flight, _ in flights:
        if flight["verdict"] == "error":
            failed[(flight["scenario"], flight["task"], flight["exit"], flight["reason"])].append(
                flight)
    if failed:
        lines += ["", "Failed runs (no report: the command itself failed):", "",
                  "| scenario | task | exit | flights | viewpoints | error |",
                  "|---|---|---|---|---|---|"]
        for (scenario, task, code, reason), group in sorted(failed.items()):
            points = sorted({text_of(flight["viewpoint"]) for flight in group})
            shown = ", ".join(points[:3]) + (f" and {len(points) - 3} more" if len(points) > 3
                                             else "")
            lines.append(f"| {scenario} | {task} | {code} | {len(group)} | {shown} | {reason} |")
    lines += ["", END, ""]
    return "\n".join(lines)


def main():
    arguments = validation_arguments(__doc__.split("\n\n")[0], options)
    if arguments.count < 1 or arguments.jobs < 1:
        sys.exit("--count and --jobs must be at least 1")
    pairs = scenarios_with_tasks()
    population = {}
    bands = {}
    for scenario, task in pairs:
        print(f"viewpoints of {scenario.stem} {task}", file=sys.stderr, flush=True)
        population[(scenario, task)], bands[(scenario, task)] = candidates(
            arguments.tava, arguments.work, scenario, task)
    chosen = sample(pairs, population, arguments.count, arguments.sample_seed)
    runs = [(scenario, task, point, seed) for (scenario, task), points in chosen.items()
            for point in points for seed in arguments.seeds]
    print(f"flying {len(runs)} missions, {arguments.jobs} at a time", file=sys.stderr, flush=True)
    start = time.monotonic()
    flights = []
    with concurrent.futures.ThreadPoolExecutor(arguments.jobs) as pool:
        futures = [pool.submit(fly, arguments.tava, arguments.work, *run, arguments.hold)
                   for run in runs]
        for future in concurrent.futures.as_completed(futures):
            flight, seconds = future.result()
            flights.append((flight, seconds))
            if flight["verdict"] in ("unsafe", "error"):
                print(f"{flight['verdict']}: tava {flight['command']}: {flight['reason']}",
                      file=sys.stderr, flush=True)
    wall = time.monotonic() - start
    text = section(pairs, bands, population, flights, arguments, wall)
    write_section(arguments.out, text, BEGIN, END)
    print(text)
    print(f"wrote {arguments.out}", file=sys.stderr)
    bad = sum(1 for flight, _ in flights if flight["verdict"] in ("unsafe", "error"))
    if bad:
        sys.exit(f"{bad} of {len(flights)} flights unsafe or failed")


if __name__ == "__main__":
    main()
