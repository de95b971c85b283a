#!/usr/bin/env python3
"""Prints the human summary of a `tava assist` report for `make demo` (standard library only)."""
import json
import sys


def point(values) -> str:
    return "(" + ", ".join(f"{v:.2f}" for v in values) + ")"


def main(path: str) -> None:
    with open(path, encoding="utf-8") as handle:
        report = json.load(handle)
    print(f"\n== tava assist: {report['scenario']}, tasks {', '.join(report['tasks'])}, "
          f"seed {report['seed']}")
    outcome = report["outcome"]
    if report["mission_outcome"] != outcome:  # unsafe: the executive's own outcome beside it
        outcome += f", the executive's {report['mission_outcome']}"
    print(f"outcome     {outcome}" + (f" ({report['reason']})" if report["reason"] else ""))
    print(f"served      {', '.join(report['tasks_served']) or 'none'}; landed on the platform: "
          f"{'yes' if report['landed'] else 'no'}")
    for plan in report["plans"]:
        view = plan["viewpoint"]
        print(f"plan        {plan['task']['name']:<14} viewpoint {point(view['position'])} "
              f"({view['viewpoint']}), reward {plan['reward']:.3f}, risk {plan['risk']:.3f}, "
              f"utility {plan['utility']:.2f}, {len(plan['path'])} waypoints, "
              f"{plan['max_contacts']} contacts, {plan['timings_ms']['risk_field']:.0f} ms")
    for leg in report["legs"]:
        name = leg["task"] or leg["kind"]
        if not leg["planned"]:
            print(f"leg         {leg['kind']:<8} {name:<14} not planned: {leg['reason']}")
            continue
        print(f"leg         {leg['kind']:<8} {name:<14} {leg['outcome']}, "
              f"{leg['waypoints_reached']}/{leg['waypoints']} waypoints, "
              f"{leg['end_time_s'] - leg['start_time_s']:.0f} s, cross-track "
              f"{leg['cross_track_error_m']['mean']:.2f} m mean, localization "
              f"{leg['localization_error_m']['mean']:.2f} m mean")
    contacts = report["contacts"]
    print(f"sim         {report['simulated_s']:.0f} s simulated in "
          f"{report['timings_ms']['total'] / 1000:.1f} s; {report['collisions']} collisions, "
          f"{contacts['formed']} contacts formed, {contacts['forbidden']} on forbidden objects")
    clearance = report["clearance"]
    if clearance["min_m"] is not None:
        print(f"clearance   closest {clearance['min_m']:.2f} m to an obstacle (airframe "
              f"{clearance['body_m']:.2f} m, flight tolerance {clearance['tolerance_m']:.2f} m, "
              f"{clearance['below_tolerance_s']:.1f} s inside it)")
    if "figure" in report:
        print(f"figure      {report['figure']}")
    print()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: mission_summary.py REPORT.json")
    main(sys.argv[1])
