#!/usr/bin/env python3
"""The load-speed-size map (docs/severity.md): runs `bearing diagnose --json` over every run of a
`bearing sweep` dataset made from examples/sweep/severity-map.toml and plots RMS, kurtosis, crest
factor, the fault line's envelope amplitude and the estimated spall width against the true width,
one panel per indicator, one line per race x speed x load.

    python3 scripts/severity_map.py DATASET [--out severity-map.png] [--csv FILE] [--jobs N]
        [--bearing 1204] [--bearing-exe PATH]

Needs numpy and matplotlib (tests/python/requirements.txt). Prints a Markdown summary: the
verdicts of the healthy runs and, per race, how each indicator grows from the narrowest to the
widest spall."""

import argparse
import csv
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from diagnose_dataset import find_bearing  # noqa: E402

LINE = {"outer_race": "outer_race", "inner_race": "inner_race"}
INDICATORS = [("rms", "RMS (m/s²)"), ("kurtosis", "kurtosis"), ("crest_factor", "crest factor"),
              ("line_amplitude", "fault line, envelope amplitude"), ("width_mm", "estimated width (mm)")]


def read(exe, dataset, row, bearing):
    cmd = [exe, "diagnose", str(dataset / row["signal"]), "--bearing", bearing,
           "--shaft-hz", row["shaft_speed_hz"], "--start", "0.05", "--json"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return {"error": r.stderr.strip()}
    d = json.loads(r.stdout)
    label = row["label"]
    fault = d["faults"].get(label) if label in LINE else d["faults"]["outer_race"]
    width = d["severity"]["width_m"]
    return {
        "verdict": d["verdict"],
        "rms": d["indicators"]["rms"],
        "kurtosis": d["indicators"]["kurtosis"],
        "crest_factor": d["indicators"]["crest_factor"],
        "line_amplitude": fault["harmonics"][0]["amplitude"],
        "width_mm": None if width is None else 1e3 * width,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset", type=Path)
    ap.add_argument("--out", type=Path, default=Path("severity-map.png"))
    ap.add_argument("--csv", type=Path)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--bearing", default="1204")
    ap.add_argument("--bearing-exe")
    a = ap.parse_args()
    exe = find_bearing(a.bearing_exe)
    with open(a.dataset / "runs.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "ok"]
    if not rows:
        sys.exit(f"severity_map: {a.dataset}: no complete runs")
    with ThreadPoolExecutor(a.jobs) as pool:
        got = list(pool.map(lambda r: read(exe, a.dataset, r, a.bearing), rows))
    for row, g in zip(rows, got):
        if "error" in g:
            sys.exit(f"severity_map: run {row['run_id']}: {g['error']}")
        row.update(g)
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    faulty = [r for r in rows if r["label"] in LINE]
    fig, axes = plt.subplots(2, len(INDICATORS), figsize=(4.2 * len(INDICATORS), 7.5), squeeze=False)
    for i, label in enumerate(LINE):
        for j, (key, name) in enumerate(INDICATORS):
            ax = axes[i][j]
            groups = sorted({(float(r["shaft_speed_hz"]), float(r["load.y"])) for r in faulty if r["label"] == label})
            for speed, load in groups:
                pts = sorted((float(r["fault.width"]) * 1e3, r[key]) for r in faulty
                             if r["label"] == label and float(r["shaft_speed_hz"]) == speed
                             and float(r["load.y"]) == load and r[key] is not None)
                if pts:
                    ax.plot(*zip(*pts), marker="o", label=f"{speed:g} Hz, {load:g} N")
            if key == "width_mm":
                lim = [0, 3.2]
                ax.plot(lim, lim, "k--", lw=1, label="true width")
            ax.set_title(f"{label}: {name}", fontsize=10)
            ax.set_xlabel("spall width (mm)")
            ax.grid(alpha=0.3)
        axes[i][0].legend(fontsize=7)
    fig.suptitle("Indicators against spall width x speed x load (1204, sensor noise 1 m/s², slip on)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)

    healthy = [r for r in rows if r["label"] == "healthy"]
    print(f"healthy runs: {len(healthy)}, verdicts: "
          + ", ".join(f"{v} {sum(r['verdict'] == v for r in healthy)}" for v in sorted({r['verdict'] for r in healthy})))
    print("\n| race | indicator | narrowest -> widest (median over speed x load) |\n|---|---|---|")
    for label in LINE:
        ws = sorted({float(r["fault.width"]) for r in faulty if r["label"] == label})
        for key, name in INDICATORS:
            med = []
            for w in ws:
                v = sorted(r[key] for r in faulty if r["label"] == label and float(r["fault.width"]) == w and r[key] is not None)
                med.append("—" if not v else f"{v[len(v) // 2]:.3g}")
            print(f"| {label} | {name} | " + " -> ".join(f"{1e3 * w:g} mm: {m}" for w, m in zip(ws, med)) + " |")
    named = sum(r["verdict"] == r["label"] for r in faulty)
    print(f"\nfaults named correctly: {named} of {len(faulty)}; figure: {a.out}")


if __name__ == "__main__":
    main()
