#!/usr/bin/env python3
"""Flies the paper's deployments as `tava assist` acceptance runs and writes their
table into docs/validation.md, between the mission-validation markers (appended at the end of
the file when they are absent; nothing outside them is touched).

Usage: validate_missions.py --tava build/tava [--out docs/validation.md] [--work out/validation]
"""
import json
import subprocess
import sys

from validation_common import ROOT, paragraph, source_state, write_section
from validation_common import arguments as validation_arguments

BEGIN = "<!-- mission-validation:begin -->"
END = "<!-- mission-validation:end -->"

# (name, scenario, arguments, what the run stands for). The manual viewpoints are each task's
# viewpoint of highest reward (`tava viewpoints`' first candidate) where the paper flew to a
# view of its choosing; disaster-city's first viewpoint was specified by hand in the paper.
RUNS = (
    ("indoor, autonomous", "indoor-mockup",
     ["--task", "pass-gap", "--task", "grasp-sensor"],
     "both viewpoints chosen by utility"),
    ("indoor, paper's viewpoints", "indoor-mockup",
     ["--task", "pass-gap", "--task", "grasp-sensor", "--viewpoint", "pass-gap=3.35,1.95,1.05",
      "--viewpoint", "grasp-sensor=4.95,2.25,1.55"],
     "the highest-reward views: behind and above the arm; the sensor from the side"),
    ("disaster city", "disaster-city-prop133",
     ["--task", "inspect-car-1", "--viewpoint", "15.38,5.88,3.88", "--task", "insert-car-2"],
     "a manual viewpoint above car 1, then car 2's window by utility; contacts forbidden"),
    ("staircase", "staircase", ["--task", "drop-sensor"],
     "drop-sensor by utility (the dissertation's two-viewpoint choice is a worked-example test)"),
    ("indoor, telemetry lost", "indoor-mockup",
     ["--task", "grasp-sensor", "--viewpoint", "4.95,2.25,1.55", "--fault",
      "lost-telemetry@12:6"],
     "6 s without telemetry in transit: hold, return, land"),
)


def fly(tava, work, index, scenario, arguments):
    out = work / f"assist-{index}-{scenario}.json"
    if not isinstance(index, int):
        out = work / f"assist-{index}.json"
    command = [str(tava), "--quiet", "assist", "--scenario",
               str(ROOT / "scenarios" / f"{scenario}.yaml"), *arguments, "--out", str(out)]
    done = subprocess.run(command, capture_output=True, text=True, check=False)
    # 4: a task had no safe plan; 5: unsafe (tabulated, then the script fails).
    if done.returncode not in (0, 4, 5):
        sys.exit(f"{' '.join(command)}: exit {done.returncode}\n{done.stderr}")
    return json.loads(out.read_text(encoding="utf-8"))


def row(name, purpose, report):
    transits = [leg for leg in report["legs"] if leg["kind"] == "transit" and leg["planned"]]
    risks = ", ".join(f"{leg['risk']:.3f}" for leg in transits) or "–"
    contacts = ", ".join(str(leg["max_contacts"]) for leg in transits) or "–"
    lengths = ", ".join(str(leg["waypoints"]) for leg in transits) or "–"
    cross = ", ".join(f"{leg['cross_track_error_m']['mean']:.2f}" for leg in transits) or "–"
    return (f"| {name} | {purpose} | {report['outcome']} | {len(report['tasks_served'])}/"
            f"{len(report['tasks'])} | {risks} | {lengths} | {contacts} | {cross} | "
            f"{report['collisions']} | {closest(report)} | {report['contacts']['formed']} | "
            f"{'yes' if report['landed'] else 'no'} | {report['simulated_s']:.0f} s |")


def closest(report):
    clearance = report["clearance"]
    return "–" if clearance["min_m"] is None else f"{clearance['min_m']:.2f}"


# The runs that come closest to obstacles, flown again with other seeds.
SEEDED = ("indoor, paper's viewpoints", "disaster city")
SEEDS = range(1, 7)


def main():
    arguments = validation_arguments(__doc__.split("\n\n")[0])
    lines = [BEGIN, "", "## The assist mission: acceptance runs", "",
             paragraph(f"Measured on {source_state()} by `make validate` "
                       "(`scripts/validate_missions.py`; do not edit between the markers), "
                       "seed 1, the simulator's defaults (hover wander 0.1 m per axis, "
                       "contact slip on), two-ended catenary localization with the free-body "
                       "tension, position control, contact "
                       "feedback on, 15 s at each viewpoint. Per transit leg: the plan's risk "
                       "(Eq 3.7), its waypoints, the most contacts at once and the mean "
                       "cross-track error of the true trajectory; for the whole mission: the "
                       "UAV's collisions and the contacts the simulated tether formed."), "",
             "| run | what it stands for | outcome | tasks | risk | waypoints | contacts | "
             "cross-track (m) | collisions | closest (m) | contacts formed | landed | flown |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    unsafe = []
    for index, (name, scenario, extra, purpose) in enumerate(RUNS):
        print(f"flying {name}", file=sys.stderr, flush=True)
        report = fly(arguments.tava, arguments.work, index, scenario, extra)
        if report["outcome"] == "unsafe":
            unsafe.append(name)
        lines.append(row(name, purpose, report))
        if report["reason"]:
            lines.append(f"| | reason: {report['reason']} | | | | | | | | | | | |")
    lines += ["", paragraph("Closest: the nearest the true UAV's centre came to an obstacle over "
                            "the mission; a collision is the airframe (`body_radius`, 0.2 m) "
                            "touching one, while the plan keeps the flight tolerance (0.5 m in "
                            "these scenarios) clear. The two runs that come closest, with "
                            f"seeds {SEEDS.start} to {SEEDS.stop - 1}:"), "",
              "| run | seed | outcome | collisions | closest (m) | s inside the tolerance | "
              "contacts formed | largest localization error (m) |",
              "|---|---|---|---|---|---|---|---|"]
    for name, scenario, extra, _ in RUNS:
        if name not in SEEDED:
            continue
        for seed in SEEDS:
            print(f"flying {name}, seed {seed}", file=sys.stderr, flush=True)
            report = fly(arguments.tava, arguments.work, f"seed-{seed}-{scenario}", scenario,
                         [*extra, "--seed", str(seed)])
            if report["outcome"] == "unsafe":
                unsafe.append(f"{name}, seed {seed}")
            worst = max(leg["localization_error_m"]["max"] for leg in report["legs"])
            lines.append(f"| {name} | {seed} | {report['outcome']} | {report['collisions']} | "
                         f"{closest(report)} | {report['clearance']['below_tolerance_s']:.1f} | "
                         f"{report['contacts']['formed']} | {worst:.2f} |")
    lines += ["", END, ""]
    section = "\n".join(lines)
    write_section(arguments.out, section, BEGIN, END)
    print(section)
    print(f"wrote {arguments.out}", file=sys.stderr)
    if unsafe:
        sys.exit(f"unsafe missions: {'; '.join(unsafe)}")


if __name__ == "__main__":
    main()
