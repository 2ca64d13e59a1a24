#!/usr/bin/env python3
"""Runs `bearing diagnose` over every run of a `bearing sweep` dataset and prints the confusion
matrix (true label x verdict) and the accuracy by noise level (and by any other column given).

    python3 scripts/diagnose_dataset.py DATASET [--bearing 1204] [--by sensor.noise_rms]
        [--jobs N] [--markdown FILE] [--bearing-exe PATH]

Standard library only: reads runs.csv with csv, runs the CLI once per run (in parallel), and
takes each run's shaft speed from the table's shaft_speed_hz column, as a user who knows the
machine's nominal speed would give it."""

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
from collections import Counter, defaultdict
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

LABELS = ["healthy", "outer_race", "inner_race", "ball"]


def find_bearing(given):
    if given:
        return given
    exe = os.environ.get("BEARING_EXE") or shutil.which("bearing")
    if exe:
        return exe
    built = Path(__file__).resolve().parents[1] / "target" / "release" / "bearing"
    if built.exists():
        return str(built)
    sys.exit("diagnose_dataset: no bearing CLI found: build it (bash scripts/build.sh) or give --bearing-exe")


def diagnose(exe, dataset, row, bearing):
    """The verdict for one run, or 'error: ...' when the CLI refused the signal."""
    cmd = [exe, "diagnose", str(dataset / row["signal"]), "--bearing", bearing,
           "--shaft-hz", row["shaft_speed_hz"], "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return "error: " + r.stderr.strip()
    return json.loads(r.stdout)["verdict"]


def confusion(rows, verdicts):
    """{true label: Counter(verdict)}"""
    m = defaultdict(Counter)
    for row, v in zip(rows, verdicts):
        m[row["label"]][v] += 1
    return m


def table(m, columns):
    """A Markdown table: true label down, verdict across."""
    lines = ["| true \\ verdict | " + " | ".join(columns) + " | accuracy |",
             "|---" * (len(columns) + 2) + "|"]
    for label in LABELS:
        if label not in m:
            continue
        row = m[label]
        n = sum(row.values())
        lines.append(f"| {label} | " + " | ".join(str(row[c]) for c in columns)
                     + f" | {row[label] / n:.2f} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dataset", type=Path)
    ap.add_argument("--bearing", default="1204", help="bearing geometry for diagnose (default 1204, the model's)")
    ap.add_argument("--by", action="append", default=None,
                    help="table column to break the accuracy down by (repeatable; default sensor.noise_rms)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--markdown", type=Path, help="also write the results as Markdown to this file")
    ap.add_argument("--bearing-exe", help="path of the bearing CLI (default: $BEARING_EXE, PATH, target/release)")
    args = ap.parse_args()
    exe = find_bearing(args.bearing_exe)
    table_path = args.dataset / "runs.csv"
    if not table_path.exists():
        sys.exit(f"diagnose_dataset: {table_path} not found: is the sweep complete? (run it again to finish)")
    with open(table_path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    if not rows:
        sys.exit(f"diagnose_dataset: {table_path} has no completed run")
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        verdicts = list(pool.map(lambda r: diagnose(exe, args.dataset, r, args.bearing), rows))
    errors = [(r["run_id"], v) for r, v in zip(rows, verdicts) if v.startswith("error")]
    verdicts = ["error" if v.startswith("error") else v for v in verdicts]
    # every verdict seen, the fault labels first ("inconclusive": lines found, no clear pattern)
    columns = LABELS + sorted(set(verdicts) - set(LABELS) - {"error"}) + (["error"] if errors else [])
    correct = sum(r["label"] == v for r, v in zip(rows, verdicts))
    out = [f"# Diagnosis of {args.dataset.name}: {len(rows)} runs\n",
           f"`bearing diagnose --bearing {args.bearing} --shaft-hz <the run's speed>` on each run's first channel.\n",
           f"Accuracy: **{correct / len(rows):.3f}** ({correct} of {len(rows)}).\n",
           "## Confusion matrix\n", table(confusion(rows, verdicts), columns), ""]
    for col in args.by or ["sensor.noise_rms"]:
        groups = defaultdict(list)
        for r, v in zip(rows, verdicts):
            groups[r.get(col, "")].append((r, v))
        def key(k):
            try:
                return (0, float(k))
            except ValueError:
                return (1, k)
        out.append(f"## Accuracy by {col}\n")
        out.append(f"| {col} | runs | accuracy | " + " | ".join(f"{l} recall" for l in LABELS) + " |")
        out.append("|---" * (3 + len(LABELS)) + "|")
        for k in sorted(groups, key=key):
            g = groups[k]
            acc = sum(r["label"] == v for r, v in g) / len(g)
            recalls = []
            for l in LABELS:
                of = [v for r, v in g if r["label"] == l]
                recalls.append(f"{sum(v == l for v in of) / len(of):.2f}" if of else "-")
            out.append(f"| {k} | {len(g)} | {acc:.3f} | " + " | ".join(recalls) + " |")
        out.append("")
    if errors:
        out.append(f"{len(errors)} runs the CLI refused, e.g. run {errors[0][0]}: {errors[0][1]}\n")
    text = "\n".join(out)
    print(text)
    if args.markdown:
        args.markdown.write_text(text)


if __name__ == "__main__":
    main()
