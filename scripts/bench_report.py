#!/usr/bin/env python3
"""Writes docs/performance.md from a Google Benchmark JSON run, timing SciPy in the same run.

Each row sets a tava kernel beside its reference (a slow, obviously correct implementation
in the same binary, or SciPy on the very same input) and gives the ratio. Targets come from
the design's performance table. Uses Debian's python3-numpy and python3-scipy.
"""
import argparse
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

# (label, case, fast benchmark, reference benchmark or "scipy-edt", metric, target text,
#  predicate on the ratio reference/fast or on the fast figure)
ROWS = [
    ("exact EDT", "128³, 2 % random obstacles, 1 thread",
     "BM_DistanceField128/threads:1/real_time", "scipy-edt", "time", "≥ 4× faster than SciPy",
     lambda ratio, fast: ratio >= 4.0),
    ("exact EDT (vs brute force)", "24³, 2 % random obstacles, 1 thread",
     "BM_DistanceField24", "BM_DistanceFieldBruteForce24", "time", "(correctness reference)",
     None),
    ("ray casting", "random rays of ≤ 100 cells, 128³ grid, 1 thread",
     "BM_RayCast", "BM_RayCastReference", "rays", "≥ 4 M rays/s",
     lambda ratio, fast: fast >= 4e6),
    ("ray casting", "random rays of ≤ 100 cells, indoor scenario, 1 thread",
     "BM_RayCastRoom", "BM_RayCastRoomReference", "rays", "≥ 4 M rays/s",
     lambda ratio, fast: fast >= 4e6),
    ("line of sight", "random segments of ≤ 100 cells, 128³ grid, 1 thread",
     "BM_LineOfSight", "BM_RayCastReference", "rays", "≥ 4 M rays/s",
     lambda ratio, fast: fast >= 4e6),
    ("visibility field", "indoor scenario at 0.1 m, 64 directions, 1 thread",
     "BM_VisibilityField", "BM_VisibilityFieldNaive/iterations:2", "time", "≥ 10× faster than naive",
     lambda ratio, fast: ratio >= 10.0),
    ("UPGMA", "2,000 samples in 4-D, seuclidean distances + average linkage, 1 thread",
     "BM_AverageLinkage2000", "scipy-linkage", "time", "no slower than SciPy",
     lambda ratio, fast: ratio >= 1.0),
    ("UPGMA, linkage only", "the same samples, distances made beforehand",
     "BM_AverageLinkage2000LinkageOnly", "scipy-linkage-only", "time", "(the linkage alone)",
     None),
    ("UPGMA (vs textbook)", "300 samples in 4-D, linkage only",
     "BM_AverageLinkage300", "BM_AverageLinkageReference300", "time", "(correctness reference)",
     None),
    # OpenMP: the same kernels on every core against themselves on one (why they are parallel).
    ("exact EDT, OpenMP", "128³, all cores vs 1 thread",
     "BM_DistanceField128/threads:0/real_time", "BM_DistanceField128/threads:1/real_time", "time",
     "(speed-up from threads)", None),
    ("visibility field, OpenMP", "indoor scenario, all cores vs 1 thread",
     "BM_VisibilityFieldParallel/real_time", "BM_VisibilityField", "time",
     "(speed-up from threads)", None),
    # Tether: reference None where the kernel has no peer (the row gives its figure alone).
    ("tether localization", "one sample, catenary model (vs the numerical half-catenary)",
     "BM_LocalizeCatenary", "BM_LocalizeCatenaryNumerical", "time", "≤ 1 µs",
     lambda ratio, fast: fast <= 1e-6),
    ("tether localization, two-ended", "one sample, two-ended catenary (vs RK4 along the curve)",
     "BM_LocalizeTwoEnded", "BM_LocalizeTwoEndedNumerical", "time", "≤ 1 µs",
     lambda ratio, fast: fast <= 1e-6),
    ("tether localization, straight", "one sample, straight model (vs catenary)",
     "BM_LocalizeStraight", "BM_LocalizeCatenary", "time", "(the catenary correction's cost)",
     None),
    ("control tick", "PathFollower::tick, 2 contacts, catenary, position primitive + view",
     "BM_PathFollowerTick", None, "time", "≤ 20 µs", lambda ratio, fast: fast <= 20e-6),
    ("control tick, velocity", "the same with the velocity primitive",
     "BM_PathFollowerTickVelocity", None, "time", "≤ 20 µs", lambda ratio, fast: fast <= 20e-6),
    # Planning: the min-risk field against the plain Dijkstra on the same grid and moves.
    ("min-risk field", "indoor scenario at 0.1 m, 27 components, all elements, tether label, 1 thread",
     "BM_MinRiskFieldIndoor/iterations:2", "BM_PlainDijkstraIndoor", "time", "≤ 3 s (aim 1 s)",
     lambda ratio, fast: fast <= 3.0),
    ("min-risk field, first version", "the same field by the first version of the search (kept as "
     "the reference)", "BM_MinRiskFieldIndoor/iterations:2",
     "BM_MinRiskFieldIndoorReference/iterations:1", "time", "(speed-up over the first version)",
     None),
    # `tava plan` as a user runs it (metric "cli": best wall-clock time of the command, from
    # loading the scenario to writing the JSON).
    ("`tava plan`, end to end", "indoor-mockup, grasp-sensor, viewpoint by utility",
     "cli-plan-utility", None, "cli", "≤ 1 s", lambda ratio, fast: fast <= 1.0),
    ("`tava plan`, manual viewpoint", "indoor-mockup, grasp-sensor to the paper's viewpoint "
     "(4.95, 2.25, 1.55), A*", "cli-plan-manual", None, "cli", "≤ 1 s",
     lambda ratio, fast: fast <= 1.0),
    # The simulator: metric "rtf" gives its real_time_factor counter (simulated s per wall s).
    ("simulator, hover", "iros-column, take-off and 60 s of hover, default SimConfig",
     "BM_SimHover60s/real_time", None, "rtf", "≫ 100× real time",
     lambda ratio, fast: fast >= 100.0),
    ("simulator, transit", "iros-column, behind the shaft (2 contacts) and back, landing",
     "BM_SimTransit/real_time", None, "rtf", "≫ 100× real time",
     lambda ratio, fast: fast >= 100.0),
]


def time_scipy_edt(grid_path: str, repeats: int = 5) -> float:
    """Best-of wall time, in seconds, of scipy's exact EDT on the grid the benchmark wrote."""
    import numpy as np
    from scipy import ndimage
    occupancy = np.load(grid_path)
    free = occupancy == 0  # scipy measures from non-zero elements to the nearest zero
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        ndimage.distance_transform_edt(free)
        best = min(best, time.perf_counter() - start)
    return best


def time_scipy_linkage(samples_path: str, with_distances: bool, repeats: int = 5) -> float:
    """Best-of wall time, in seconds, of SciPy's UPGMA on the samples the benchmark wrote:
    linkage(X, 'average', metric='seuclidean') computes pdist itself; without distances it
    gets the condensed matrix made beforehand."""
    import numpy as np
    from scipy.cluster.hierarchy import linkage
    from scipy.spatial.distance import pdist
    samples = np.load(samples_path).astype(np.float64)  # float32 on disk, exact
    condensed = pdist(samples, "seuclidean")
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        if with_distances:
            linkage(samples, "average", metric="seuclidean")
        else:
            linkage(condensed, "average")
        best = min(best, time.perf_counter() - start)
    return best


def time_tava_plan(tava: str, arguments: list, repeats: int = 3) -> float:
    """Best wall-clock seconds of `tava plan` with `arguments`, the JSON written and dropped."""
    best = float("inf")
    for _ in range(repeats):
        started = time.perf_counter()
        subprocess.run([tava, "--quiet", "plan", *arguments, "--out", "/dev/null"], check=True,
                       stdout=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - started)
    return best


def cpu_times() -> list:
    """The machine's CPU time counters (/proc/stat: user, nice, system, idle, ..., steal)."""
    with open("/proc/stat", encoding="utf-8") as handle:
        return [int(field) for field in handle.readline().split()[1:]]


INDOOR_MISSION = ["--task", "pass-gap", "--task", "grasp-sensor"]


def loop_run(tava: str, scenarios: str, busy_cores: int, recording: str) -> dict:
    """The indoor mission in the live loop at real time (`tava run --speed 1`), recorded to
    `recording`, with `busy_cores` processes spinning beside it (as another build would); its
    report's `loop`."""
    burners = [subprocess.Popen([sys.executable, "-c", "while True: pass"])
               for _ in range(busy_cores)]
    before = cpu_times()
    try:
        result = subprocess.run(
            [tava, "--quiet", "run", "--scenario", f"{scenarios}/indoor-mockup.yaml",
             *INDOOR_MISSION, "--speed", "1", "--record", recording],
            check=True, capture_output=True, text=True)
    finally:
        for burner in burners:
            burner.kill()
            burner.wait()
    after = cpu_times()
    report = json.loads(result.stdout)
    loop = report["loop"]
    spent = [b - a for a, b in zip(before, after)]
    loop["steal"] = spent[7] / max(sum(spent), 1) if len(spent) > 7 else 0.0
    loop["simulated_s"] = report["simulated_s"]
    loop["recording"] = report["recording"]
    loop["plan_ms"] = [plan["timings_ms"]["risk_field"] + plan["timings_ms"]["selection"] +
                       plan["timings_ms"]["views"] for plan in report["plans"]]
    return loop


def recorded_minute(tava: str, scenarios: str, recording: str) -> dict:
    """The indoor mission in simulated time, recorded: the file's size per simulated minute."""
    result = subprocess.run(
        [tava, "--quiet", "run", "--scenario", f"{scenarios}/indoor-mockup.yaml", *INDOOR_MISSION,
         "--speed", "0", "--record", recording], check=True, capture_output=True, text=True)
    report = json.loads(result.stdout)
    minutes = report["simulated_s"] / 60.0
    return {"simulated_s": report["simulated_s"], **report["recording"],
            "bytes_per_minute": report["recording"]["bytes"] / minutes,
            "messages_per_minute": report["recording"]["messages"] / minutes}


def seconds_per_iteration(run: dict) -> float:
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[run["time_unit"]]
    return run["real_time"] * scale


def format_seconds(seconds: float) -> str:
    if seconds >= 1.0:
        return f"{seconds:.2f} s"
    if seconds >= 1e-3:
        return f"{seconds * 1e3:.1f} ms"
    if seconds >= 1e-6:
        return f"{seconds * 1e6:.1f} µs"
    return f"{seconds * 1e9:.0f} ns"


def cpu_name() -> str:
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--bench", required=True, help="Google Benchmark JSON output")
    parser.add_argument("--edt-grid", required=True, help="NPY occupancy the EDT bench used")
    parser.add_argument("--linkage-samples", required=True,
                        help="NPY samples the UPGMA bench used (2000 x 4)")
    parser.add_argument("--tava", required=True, help="the tava command line, for `tava plan`")
    parser.add_argument("--scenarios", required=True, help="the shipped scenarios' folder")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    indoor = ["--scenario", f"{args.scenarios}/indoor-mockup.yaml", "--task", "grasp-sensor"]
    cli_seconds = {
        "cli-plan-utility": time_tava_plan(args.tava, indoor),
        "cli-plan-manual": time_tava_plan(args.tava, [*indoor, "--viewpoint", "4.95,2.25,1.55"]),
    }

    cores = os.cpu_count() or 2
    scratch = tempfile.mkdtemp(prefix="tava-bench-")
    loops = [("idle", loop_run(args.tava, args.scenarios, 0, f"{scratch}/idle.mcap"))]
    for busy in sorted({max(cores - 1, 1), cores}):
        loops.append((f"{busy} of {cores} cores busy",
                      loop_run(args.tava, args.scenarios, busy, f"{scratch}/busy-{busy}.mcap")))
    minute = recorded_minute(args.tava, args.scenarios, f"{scratch}/simulated.mcap")
    shutil.rmtree(scratch)

    with open(args.bench, encoding="utf-8") as handle:
        report = json.load(handle)
    runs = {run["name"]: run for run in report["benchmarks"] if run.get("run_type") != "aggregate"}
    scipy_seconds = time_scipy_edt(args.edt_grid)
    scipy_linkage_seconds = time_scipy_linkage(args.linkage_samples, with_distances=True)
    scipy_references = {
        "scipy-edt": scipy_seconds,
        "scipy-linkage": scipy_linkage_seconds,
        "scipy-linkage-only": time_scipy_linkage(args.linkage_samples, with_distances=False),
    }

    lines = [
        "# Performance",
        "",
        "Written by `make bench` (do not edit by hand). Each tava kernel is measured beside its",
        "reference in the same run on the same input; the ratio is reference time / tava time.",
        "Benchmarks are not tests: no test asserts a time.",
        "",
        f"- machine: {cpu_name()}, {report['context'].get('num_cpus', '?')} CPUs; "
        f"run {datetime.datetime.now().strftime('%Y-%m-%d %H:%M')}",
        "- build: tava by `make build` (Release, -O3, GCC); Google Benchmark is Debian's "
        "package (it reports itself as a debug build, which affects only its own bookkeeping)",
        "",
        "| kernel | case | tava | reference | ratio | target | met |",
        "|---|---|---|---|---|---|---|",
    ]
    for label, case, fast_name, reference_name, metric, target, predicate in ROWS:
        if metric == "cli":
            seconds = cli_seconds[fast_name]
            met = "yes" if predicate(None, seconds) else "**no**"
            lines.append(f"| {label} | {case} | {format_seconds(seconds)} (best of 3) | — | | "
                         f"{target} | {met} |")
            continue
        fast = runs.get(fast_name)
        if fast is None:
            lines.append(f"| {label} | {case} | (benchmark {fast_name} missing) | | | {target} | |")
            continue
        fast_seconds = seconds_per_iteration(fast)
        if metric == "rtf":
            factor = fast["real_time_factor"]
            met = "" if predicate is None else ("yes" if predicate(None, factor) else "**no**")
            lines.append(f"| {label} | {case} | {factor:,.0f}× real time "
                         f"({format_seconds(fast_seconds)}) | — | | {target} | {met} |")
            continue
        if reference_name is None:
            met = "" if predicate is None else ("yes" if predicate(None, fast_seconds) else "**no**")
            lines.append(f"| {label} | {case} | {format_seconds(fast_seconds)} | — | | {target} | "
                         f"{met} |")
            continue
        if reference_name in scipy_references:
            reference_seconds = scipy_references[reference_name]
            reference_text = f"SciPy {format_seconds(reference_seconds)}"
        else:
            reference = runs[reference_name]
            reference_seconds = seconds_per_iteration(reference)
            reference_text = format_seconds(reference_seconds)
        ratio = reference_seconds / fast_seconds
        if metric == "rays":
            fast_figure = fast["items_per_second"]
            fast_text = f"{fast_figure / 1e6:.2f} M rays/s"
            reference_text = f"{runs[reference_name]['items_per_second'] / 1e6:.2f} M rays/s"
        else:
            fast_figure = fast_seconds
            fast_text = format_seconds(fast_seconds)
        met = "" if predicate is None else ("yes" if predicate(ratio, fast_figure) else "**no**")
        # A kernel slower than its peer (the min-risk field beside plain Dijkstra) as 1/N.
        ratio_text = f"{ratio:.1f}×" if ratio >= 0.95 else f"1/{1.0 / ratio:.0f}×"
        lines.append(f"| {label} | {case} | {fast_text} | {reference_text} | {ratio_text} | "
                     f"{target} | {met} |")

    lines += ["", "## The live control loop", "",
              "The indoor mission (`pass-gap`, then `grasp-sensor`) in the live loop at real time",
              "(`tava run --speed 1`): 20 Hz ticks, the plans on their own thread, the UAV holding",
              "meanwhile. Lateness is how long after its due time a tick started (wall clock);",
              "target: p99 ≤ 2 ms, and no tick held up by a plan (max well below the plan times).",
              "Busy cores spin in other processes, as another build would; the loop's thread runs at",
              "SCHED_FIFO where the system allows it (`realtime`). The steal column is the share of",
              "CPU time the hypervisor took from this machine meanwhile (/proc/stat): time no",
              "priority inside the machine can win back.",
              "",
              "| machine load | realtime | steal | ticks | plans (ms each) | lateness p50 | p99 | max "
              "| p99 ≤ 2 ms |",
              "|---|---|---|---|---|---|---|---|---|"]
    for load, loop in loops:
        plans = ", ".join(f"{ms:.0f}" for ms in loop["plan_ms"])
        lateness = loop["lateness_ms"]
        met = "yes" if lateness["p99"] <= 2.0 else "**no**"
        lines.append(f"| {load} | {'yes' if loop['realtime'] else 'no'} | "
                     f"{100.0 * loop['steal']:.1f} % | {loop['ticks']} over {loop['simulated_s']:.1f} s | "
                     f"{loop['plans']} ({plans}) | {lateness['p50']:.2f} ms | "
                     f"{lateness['p99']:.2f} ms | {lateness['max']:.2f} ms | {met} |")
    lines += ["", "Each of these runs records the live bus to MCAP as it flies (`--record`): "
              + ", ".join(f"{load}: {loop['recording']['messages']:,} messages, "
                          f"{loop['recording']['dropped']} dropped"
                          for load, loop in loops) + "."]
    lines += ["", "## The recorder", "",
              "Control ticks as the live channels' messages (telemetry, the estimate's transform",
              "and pose: 3 per tick), serialized and written to MCAP (1 MiB zstd chunks, level 3,",
              "indexes and summary), beside the same JSON written as plain lines.",
              "",
              "| writer | messages/s | JSON MB/s | file for 2,000 ticks |",
              "|---|---|---|---|"]
    for name, label in (("BM_RecordTicksMcap/real_time", "MCAP, zstd chunks"),
                        ("BM_RecordTicksJsonLines/real_time", "JSON lines (reference)")):
        run = runs.get(name)
        if run is None:
            lines.append(f"| {label} | (benchmark {name} missing) | | |")
            continue
        lines.append(f"| {label} | {run['items_per_second'] / 1e3:,.0f} k | "
                     f"{run['bytes_per_second'] / 1e6:.1f} | {run['file_bytes'] / 1e3:,.0f} kB |")
    lines += ["", f"The indoor mission in simulated time (`tava run --speed 0 --record`): "
              f"{minute['messages']:,} messages over {minute['simulated_s']:.1f} s, "
              f"{minute['bytes'] / 1e3:,.0f} kB in {minute['chunks']} chunks: "
              f"{minute['bytes_per_minute'] / 1e3:,.0f} kB and "
              f"{minute['messages_per_minute']:,.0f} messages per simulated minute."]
    lines += ["", "## All benchmark runs", "", "| benchmark | time per iteration | items/s |",
              "|---|---|---|"]
    for name, run in runs.items():
        items = run.get("items_per_second")
        items_text = f"{items / 1e6:.2f} M" if items else ""
        lines.append(f"| {name} | {format_seconds(seconds_per_iteration(run))} | {items_text} |")
    lines += ["", f"SciPy `distance_transform_edt` on the same 128³ grid: "
              f"{format_seconds(scipy_seconds)} (best of 5).",
              "", f"SciPy `linkage(X, 'average', metric='seuclidean')` on the same 2,000 × 4 "
              f"samples: {format_seconds(scipy_linkage_seconds)} (best of 5; pdist included, as "
              f"in BM_AverageLinkage2000).", ""]
    with open(args.out, "w", encoding="utf-8") as handle:
        handle.write("\n".join(lines))


if __name__ == "__main__":
    main()
