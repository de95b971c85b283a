#!/usr/bin/env python3
"""Checks `tava cluster` against SciPy's linkage, inconsistent and fcluster (a ctest test).

Random CSVs of 1 to 1,000 samples in 1 to 5 dimensions (continuous values, integer grids full
of equal distances, repeated rows, a zero-spread column like the study's fixed radius, a text
column that must be left out) are clustered by tava and by SciPy on the same values:

- seuclidean: SciPy gets V = the variances tava reports (also checked against NumPy's
  var(ddof=1)), with zero-spread columns dropped, as tava leaves them out; where no column
  has zero spread, scipy's own linkage(X, 'average', metric='seuclidean') is checked too.
- linkage: ids and sizes exactly, heights to 1e-9 relative (how many are bit-for-bit equal
  is reported); inconsistency to 1e-9; labels exactly (SciPy's numbering).
One sample is refused with exit code 3, as SciPy's linkage refuses it. Uses Debian's
python3-numpy and python3-scipy; exits non-zero with a message on any disagreement.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from scipy.cluster.hierarchy import fcluster, inconsistent, linkage
from scipy.spatial.distance import pdist

# name, samples, dimensions, kind, metric, cutoff, depth
CASES = [
    ("one-sample", 1, 2, "normal", "seuclidean", 1.15, 2),
    ("two", 2, 1, "normal", "seuclidean", 1.15, 2),
    ("three", 3, 2, "normal", "euclidean", 1.15, 2),
    ("ten", 10, 3, "normal", "seuclidean", 0.8, 3),
    ("ten-equal", 10, 2, "equal", "seuclidean", 1.15, 2),
    ("thirty-study", 30, 4, "study", "seuclidean", 1.15, 2),
    ("thirty-integers", 30, 2, "integers", "euclidean", 1.15, 2),
    ("thirty-text-column", 30, 3, "text", "seuclidean", 1.0, 2),
    ("two-hundred", 200, 5, "normal", "seuclidean", 1.0, 2),
    ("two-hundred-repeated", 200, 3, "repeated", "seuclidean", 1.15, 3),
    ("two-hundred-integers", 200, 4, "integers", "seuclidean", 0.9, 2),
    ("thousand", 1000, 4, "normal", "seuclidean", 1.15, 2),
    ("thousand-integers", 1000, 3, "integers", "euclidean", 1.15, 3),
    ("thousand-line-grid", 1000, 1, "grid", "seuclidean", 0.7, 2),
    ("thousand-line", 1000, 1, "normal", "seuclidean", 1.15, 2),
    ("two-hundred-study", 200, 4, "study", "euclidean", 1.15, 4),
    ("thousand-study", 1000, 4, "study", "seuclidean", 1.15, 2),
]


def make_samples(rng, n, dims, kind):
    """Values and column names; every value is written with repr, so it reads back exactly."""
    names = [f"x{k}" for k in range(dims)]
    if kind == "normal" or kind == "text":
        values = rng.normal(size=(n, dims)) * rng.uniform(0.1, 10.0, size=dims)
    elif kind == "equal":
        values = np.full((n, dims), 0.1)
    elif kind == "integers":
        values = rng.integers(0, 4, size=(n, dims)).astype(float)
    elif kind == "grid":
        values = rng.integers(0, 40, size=(n, dims)).astype(float)
    elif kind == "repeated":
        base = rng.normal(size=(n // 4, dims))
        values = base[rng.integers(0, len(base), size=n)]
    elif kind == "study":
        # radius (fixed, zero spread), elevation and azimuth in degrees, a value.
        names = ["radius_m", "elevation_deg", "azimuth_deg", "value"][:dims]
        values = np.column_stack([np.full(n, 1.5), rng.integers(0, 90, size=n).astype(float),
                                  rng.integers(-180, 180, size=n).astype(float),
                                  rng.normal(size=n)])[:, :dims]
    else:
        raise ValueError(kind)
    return names, values


def write_csv(path, names, values, text_column):
    with open(path, "w", encoding="utf-8") as handle:
        header = (["label"] if text_column else []) + names
        handle.write(",".join(header) + "\n")
        for index, row in enumerate(values):
            cells = ([f"sample-{index}"] if text_column else []) + [repr(float(v)) for v in row]
            handle.write(",".join(cells) + "\n")


def compare_rows(name, what, ours, theirs, tolerance):
    ours = np.asarray(ours, dtype=float).reshape(theirs.shape)
    scale = np.maximum(1.0, np.abs(theirs))
    error = float(np.max(np.abs(ours - theirs) / scale)) if theirs.size else 0.0
    if error > tolerance:
        worst = np.unravel_index(np.argmax(np.abs(ours - theirs) / scale), theirs.shape)
        sys.exit(f"{name}: {what} differs from SciPy by {error:.3g} at {worst}: "
                 f"{ours[worst]} vs {theirs[worst]}")
    return error


def check_linkage(name, ours, theirs):
    ours = np.asarray(ours, dtype=float).reshape(theirs.shape)
    if not np.array_equal(ours[:, [0, 1, 3]], theirs[:, [0, 1, 3]]):
        row = int(np.argmax(np.any(ours[:, [0, 1, 3]] != theirs[:, [0, 1, 3]], axis=1)))
        sys.exit(f"{name}: linkage row {row} is {ours[row].tolist()}, SciPy's is "
                 f"{theirs[row].tolist()}")
    error = compare_rows(name, "linkage height", ours[:, 2], theirs[:, 2], 1e-9)
    return error, int(np.sum(ours[:, 2] == theirs[:, 2]))


def run_case(tava, work, rng, case):
    name, n, dims, kind, metric, cutoff, depth = case
    names, values = make_samples(rng, n, dims, kind)
    csv_path = os.path.join(work, f"{name}.csv")
    out_path = os.path.join(work, f"{name}.json")
    write_csv(csv_path, names, values, text_column=(kind == "text"))
    command = [tava, "-q", "cluster", "--samples", csv_path, "--metric", metric,
               "--cutoff", repr(cutoff), "--depth", str(depth), "--out", out_path]
    completed = subprocess.run(command, capture_output=True, text=True)
    if n < 2:
        # SciPy's linkage refuses a single observation; tava says so with exit code 3.
        if completed.returncode != 3 or "at least 2" not in completed.stderr:
            sys.exit(f"{name}: expected exit 3 for one sample, got {completed.returncode}: "
                     f"{completed.stderr}")
        print(f"{name}: refused with exit 3, as SciPy's linkage refuses one sample")
        return
    if completed.returncode != 0:
        sys.exit(f"{name}: tava failed ({completed.returncode}): {completed.stderr}")
    with open(out_path, encoding="utf-8") as handle:
        result = json.load(handle)
    if result["columns"] != names or result["samples"] != n:
        sys.exit(f"{name}: columns {result['columns']} / samples {result['samples']}, "
                 f"expected {names} / {n}")

    if metric == "seuclidean":
        variances = np.array(result["variances"])
        spread = np.ptp(values, axis=0) > 0
        numpy_variances = np.where(spread, np.var(values, axis=0, ddof=1), 0.0)
        compare_rows(name, "variances", variances, numpy_variances, 1e-12)
        variances_note = ("variances bit-equal to NumPy's" if np.array_equal(variances, numpy_variances)
                          else "variances within 1e-12 of NumPy's")
        keep = variances > 0
        distances = (pdist(values[:, keep], "seuclidean", V=variances[keep]) if keep.any()
                     else np.zeros(n * (n - 1) // 2))
    else:
        distances = pdist(values, "euclidean")
    scipy_linkage = linkage(distances, "average")
    height_error, exact = check_linkage(name, result["linkage"], scipy_linkage)
    note = ""
    if metric == "seuclidean":
        note = f"; {variances_note}"
    if metric == "seuclidean" and spread.all():
        own_error, own_exact = check_linkage(f"{name} (SciPy's own V)", result["linkage"],
                                             linkage(values, "average", metric="seuclidean"))
        note += f"; vs linkage(X, metric='seuclidean') {own_error:.1e} ({own_exact} bit-equal)"

    scipy_inconsistency = inconsistent(scipy_linkage, depth)
    ours = np.asarray(result["inconsistency"], dtype=float).reshape(scipy_inconsistency.shape)
    if not np.array_equal(ours[:, 2], scipy_inconsistency[:, 2]):
        sys.exit(f"{name}: inconsistency counts differ from SciPy's")
    inconsistency_error = compare_rows(name, "inconsistency", ours, scipy_inconsistency, 1e-9)

    scipy_labels = fcluster(scipy_linkage, cutoff, criterion="inconsistent", depth=depth)
    if result["labels"] != scipy_labels.tolist():
        sys.exit(f"{name}: labels differ from SciPy's fcluster:\n  tava  {result['labels']}\n"
                 f"  scipy {scipy_labels.tolist()}")
    if result["cluster_count"] != int(scipy_labels.max()):
        sys.exit(f"{name}: cluster_count {result['cluster_count']}, SciPy {scipy_labels.max()}")
    print(f"{name}: n={n} d={dims} {metric} ({kind}): linkage ids equal, heights max rel "
          f"error {height_error:.1e} ({exact}/{n - 1} bit-equal){note}; inconsistency "
          f"{inconsistency_error:.1e}; labels equal, {result['cluster_count']} clusters")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--tava", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--seed", type=int, default=20240611)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    for case in CASES:
        run_case(args.tava, args.work, rng, case)
    print(f"tava cluster agrees with SciPy on all {len(CASES)} cases")


if __name__ == "__main__":
    main()
