#!/usr/bin/env python3
"""Compares the risk-aware planner with its conventional baselines ([Xiao2020risk: the planner, Algorithm 2], Fig 4.7, where the additive state-risk Dijkstra's path has risk 0.31 and the formal
planner's 0.14 under Eq 3.7) and writes the table into docs/validation.md, between the
planning-validation markers (appended at the end of the file when they are absent; nothing
outside them is touched).

For every task of the shipped scenarios below, `tava plan --baselines` plans the formal path to
the viewpoint of best utility, then the shortest path and the additive state-risk path to the
same viewpoint, and values all three by the same formula (docs/formats.md, "tava plan").

Usage: validate_planning.py --tava build/tava [--out docs/validation.md] [--work out/validation]
"""
import datetime
import json
import subprocess
import sys

from validation_common import ROOT, paragraph, source_state, tasks_of, write_section
from validation_common import arguments as validation_arguments

BEGIN = "<!-- planning-validation:begin -->"
END = "<!-- planning-validation:end -->"
SCENARIOS = ("indoor-mockup", "disaster-city-prop133", "staircase")
# Risks closer than this are the same path's (or an equally risky one's).
SAME_RISK = 1e-9


def run(command):
    return subprocess.run(command, capture_output=True, text=True, check=False)


def plan(tava, work, scenario, task, viewpoint=None):
    """`tava plan --baselines`; with `viewpoint`, to that viewpoint (`--viewpoint`). None when
    this tava has no `--viewpoint` option."""
    suffix = "" if viewpoint is None else "-best-reward"
    out = work / f"plan-{scenario.stem}-{task}{suffix}.json"
    command = [str(tava), "--quiet", "plan", "--scenario", str(scenario), "--task", task,
               "--baselines", "--out", str(out)]
    if viewpoint is not None:
        command += ["--viewpoint", ",".join(f"{x:.6f}" for x in viewpoint)]
    done = run(command)
    if done.returncode == 4:
        return {"infeasible": done.stderr.strip().splitlines()[-1] if done.stderr else "exit 4"}
    if done.returncode == 2 and viewpoint is not None and "--viewpoint" in done.stderr:
        return None
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return json.loads(out.read_text(encoding="utf-8"))


def best_reward_viewpoint(tava, scenario, task):
    """The task's candidate of highest reward (`tava viewpoints`, best first)."""
    command = [str(tava), "--quiet", "viewpoints", "--scenario", str(scenario), "--task", task,
               "--limit", "1"]
    done = run(command)
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({done.returncode}):\n{done.stderr}")
    return json.loads(done.stdout)["candidates"][0]["position"]


def risk_text(entry):
    if not entry["feasible"]:
        return f"infeasible ({entry['reason']})"
    return f"{entry['risk']:.4f}"


def riskier(formal, baseline):
    if not baseline["feasible"]:
        return "infeasible"
    difference = baseline["risk"] - formal["risk"]
    if difference > SAME_RISK:
        return f"**yes** (+{difference:.4f})"
    if difference < -SAME_RISK:
        return f"no, safer ({difference:.4f})"
    return "no (same risk)"


def rows(results):
    """The table's lines and (riskier, compared): how often the additive baseline's path was
    riskier than the formal planner's."""
    lines = ["| scenario | task | viewpoint (reward) | formal risk | length | contacts | "
             "shortest risk | length | contacts | additive risk | length | contacts | "
             "additive riskier than formal? |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    riskier_count = 0
    compared = 0
    for scenario, task, result in results:
        if "infeasible" in result:
            lines.append(f"| {scenario} | {task} | no plan: {result['infeasible']} "
                         "| | | | | | | | | | |")
            continue
        baselines = result["baselines"]
        formal = baselines["formal"]
        shortest = baselines["shortest"]
        additive = baselines["additive_state_risk"]
        position = ", ".join(f"{x:.2f}" for x in result["viewpoint"]["position"])
        verdict = riskier(formal, additive)
        compared += 1
        riskier_count += verdict.startswith("**yes")
        lines.append(
            f"| {scenario} | {task} | ({position}) ({result['reward']:.3f}) | "
            f"{formal['risk']:.4f} | {formal['length_m']:.2f} | {formal['max_contacts']} | "
            f"{risk_text(shortest)} | {shortest['length_m']:.2f} | {shortest['max_contacts']} | "
            f"{risk_text(additive)} | {additive['length_m']:.2f} | {additive['max_contacts']} | "
            f"{verdict} |")
    return lines, riskier_count, compared


def table(chosen, best_reward):
    lines = [BEGIN, "", "## Risk-aware planning against its baselines", "",
             paragraph(f"Measured {datetime.date.today().isoformat()} on {source_state()} by "
                       "`make validate` (`scripts/validate_planning.py`; do not edit between "
                       "the markers). For every task of the shipped scenarios, `tava plan "
                       "--baselines` plans the formal min-risk path to a viewpoint, then the "
                       "shortest path and the conventional additive state-risk path to the "
                       "same viewpoint, and values all three by Eq 3.7 with the tether's "
                       "contacts planned along each (docs/formats.md, \"tava plan\"). The "
                       "additive planner sums each entered voxel's locale risk and a straight "
                       "tether's traverse risk; it cannot hold the action elements or a wrapped "
                       "tether. Lengths in metres; contacts: the most at once; risk: the "
                       "probability of not finishing the path."), ""]
    summary = []
    for title, results in (("To the viewpoint of best utility (reward / risk), as `tava plan` "
                            "chooses it", chosen),
                           ("To the task's viewpoint of highest reward (`tava viewpoints`' "
                            "first candidate, `--viewpoint`)", best_reward)):
        if results is None:
            lines += [f"### {title}", "", "Not measured: this `tava plan` has no `--viewpoint`.",
                      ""]
            continue
        table_lines, riskier_count, compared = rows(results)
        lines += [f"### {title}", "", *table_lines, ""]
        summary.append(f"{riskier_count} of {compared} tasks to the viewpoint of "
                       + ("best utility" if results is chosen else "highest reward"))
    lines += [paragraph("The additive baseline picked a riskier path than the formal planner in "
                        + " and ".join(summary) + " (the paper: 0.31 against 0.14, Fig 4.7). "
                        "Where the viewpoint is a few voxels from the start, all three planners "
                        "find the same path. The formal search is exact for the locale and "
                        "action elements, not for the traverse ones once the tether wraps "
                        "([Xiao2020risk: the planner, Algorithm 2]), so a baseline could in principle come out below "
                        "it; a row saying \"safer\" would be such a case."), "", END]
    return "\n".join(lines) + "\n"


def main():
    arguments = validation_arguments(__doc__.split("\n\n")[0])
    chosen, best_reward = [], []
    for name in SCENARIOS:
        scenario = ROOT / "scenarios" / f"{name}.yaml"
        for task in tasks_of(scenario):
            print(f"planning {name} / {task}", file=sys.stderr, flush=True)
            chosen.append((name, task, plan(arguments.tava, arguments.work, scenario, task)))
            if best_reward is not None:
                viewpoint = best_reward_viewpoint(arguments.tava, scenario, task)
                result = plan(arguments.tava, arguments.work, scenario, task, viewpoint)
                best_reward = None if result is None else best_reward + [(name, task, result)]
    section = table(chosen, best_reward)
    write_section(arguments.out, section, BEGIN, END)
    print(section)
    print(f"wrote {arguments.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
