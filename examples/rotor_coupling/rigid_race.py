"""Consistency study: the chapter's rigid inner race (m_i, k_i, c_i, load) as a host model coupled
to BearingElement must converge to the monolithic RollingBearing run as the communication step
shrinks. Prints (and optionally writes) the relative RMS error of sensor.ay against
RollingBearing, after a 50 ms start-up, for each coupling scheme and step.

    python examples/rotor_coupling/rigid_race.py --out-dir examples/rotor_coupling/results
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from cosim import FMU_DIR, BearingInstance, Fmu, cosimulate, rel_rms, rigid_race_host, rolling_bearing_reference  # noqa: E402

FS = 51200.0
STARTUP = 0.05
# The chapter's bearing with an outer-race spall OR3 (W 1 mm, D 0.75 mm), slip off so that the
# runs can be compared sample by sample.
CASES = {
    "OR3": {"fault.location": 1, "fault.width": 1.0e-3, "fault.depth": 0.75e-3, "slip.amplitude": 0.0},
    "healthy": {"slip.amplitude": 0.0},
    "IR3": {"fault.location": 2, "fault.width": 1.0e-3, "fault.depth": 0.75e-3, "slip.amplitude": 0.0},
}
RIG = {"inner.mass": 1.507, "inner.stiffness": 1.47e5, "inner.damping": 1376.8}
LOAD = (0.0, 50.0)
SPEED = 2 * np.pi * 25.0


class Study:
    """Reference run (once) and coupled runs of one case."""

    def __init__(self, case="OR3", t_end=0.15, ref_oversample=4, fmu_dir=FMU_DIR, tolerance=None):
        self.params = dict(CASES[case]) if isinstance(case, str) else dict(case)
        self.case = case
        self.t_end = t_end
        self.tolerance = tolerance
        self.rig = Fmu(Path(fmu_dir) / "RollingBearing.fmu")
        self.element = Fmu(Path(fmu_dir) / "BearingElement.fmu")
        self.h_ref = 1.0 / (FS * ref_oversample)
        self.ref_oversample = ref_oversample
        rig_params = {**self.params, **RIG}
        self.t_ref, ref, self.init = rolling_bearing_reference(
            self.rig, rig_params, t_end, self.h_ref,
            inputs={"load.x": LOAD[0], "load.y": LOAD[1], "shaft.speed": SPEED})
        self.ay_ref = ref["sensor.ay"]

    def coupled(self, h, scheme, iterations=0):
        host = rigid_race_host(*RIG.values(), load=LOAD)
        x0 = (self.init["inner.x"], self.init["inner.y"])
        br = BearingInstance(self.element, self.params, journal0=x0, speed0=SPEED, tolerance=self.tolerance)
        try:
            res = cosimulate(host, [br], [x0[0], x0[1], 0.0, 0.0], self.t_end, h, scheme, iterations)
        finally:
            br.close()
        return res

    def error(self, h, scheme, iterations=0):
        """Relative RMS error of sensor.ay after the start-up, on the communication points that
        lie on the 51.2 kHz grid (on every point for steps above 1/51200 s)."""
        t0 = time.perf_counter()
        res = self.coupled(h, scheme, iterations)
        wall = time.perf_counter() - t0
        ay = res.outputs[0]["sensor.ay"]
        stride_c = max(1, int(round(1.0 / (FS * h))))  # coupled points per 51.2 kHz sample
        stride_r = int(round(h * stride_c / self.h_ref))  # reference points per compared sample
        a = ay[::stride_c]
        b = self.ay_ref[::stride_r]
        m = min(len(a), len(b))
        t = np.arange(m) * h * stride_c
        keep = t >= STARTUP
        return rel_rms(a[:m][keep], b[:m][keep]), wall, res.fmu_steps

    def close(self):
        self.rig.close()
        self.element.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="OR3", choices=sorted(CASES))
    ap.add_argument("--duration", type=float, default=0.15, help="simulated time, s (default 0.15)")
    ap.add_argument("--steps", default="4,2,1,0.5,0.25",
                    help="communication steps in units of 1/51200 s (default 4,2,1,0.5,0.25)")
    ap.add_argument("--schemes", default="jacobi,gauss-seidel,corrected,corrected+1",
                    help="schemes; 'corrected+N' = corrected with N iterations (default %(default)s)")
    ap.add_argument("--rtol", type=float, help="solver.rel_tol of both FMUs (default: the FMUs' default)")
    ap.add_argument("--fmu-dir", default=str(FMU_DIR))
    ap.add_argument("--out-dir", help="write errors_CASE.json, .md and .png here")
    ap.add_argument("--replot", action="store_true", help="only redo table and plot from --out-dir's JSON")
    args = ap.parse_args(argv)
    if args.replot:
        out = Path(args.out_dir)
        rows = json.loads((out / f"errors_{args.case}.json").read_text())
        schemes = list(dict.fromkeys(r["scheme"] for r in rows))
        steps = list(dict.fromkeys(r["step_units"] for r in rows))
        write_outputs(out, args, rows, schemes, steps)
        return rows
    steps = [float(s) for s in args.steps.split(",")]
    schemes = args.schemes.split(",")
    case = dict(CASES[args.case])
    if args.rtol:
        case["solver.rel_tol"] = args.rtol
    study = Study(case, args.duration, ref_oversample=max(1, int(round(1 / min(steps)))),
                  fmu_dir=args.fmu_dir)
    print(f"case {args.case}: reference RollingBearing, {args.duration} s, compared after {STARTUP} s; "
          f"equilibrium inner = ({study.init['inner.x']:.6e}, {study.init['inner.y']:.6e}) m")
    rows = []
    for sch in schemes:
        name, _, it = sch.partition("+")
        for s in steps:
            h = s / FS
            err, wall, nsteps = study.error(h, name, int(it or 0))
            rows.append({"scheme": sch, "step_units": s, "h": h, "rel_rms": err, "wall_s": wall,
                         "fmu_steps": nsteps})
            print(f"{sch:>14}  h = {s:5g}/51200 s  rel. RMS error {100 * err:9.4f} %  "
                  f"({nsteps} FMU steps, {wall:.1f} s)", flush=True)
    study.close()
    if args.out_dir:
        write_outputs(Path(args.out_dir), args, rows, schemes, steps)
    return rows


def write_outputs(out, args, rows, schemes, steps):
    out.mkdir(parents=True, exist_ok=True)
    (out / f"errors_{args.case}.json").write_text(json.dumps(rows, indent=1))
    table = ["| h (s) | h·51200 | " + " | ".join(schemes) + " |",
             "|---|---|" + "---|" * len(schemes)]
    for s in steps:
        cells = []
        for sch in schemes:
            r = next(r for r in rows if r["scheme"] == sch and r["step_units"] == s)
            cells.append(f"{100 * r['rel_rms']:.3g} %")
        table.append(f"| {s / FS:.4g} | {s:g} | " + " | ".join(cells) + " |")
    (out / f"errors_{args.case}.md").write_text("\n".join(table) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("matplotlib not installed: no plot written")
        return
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for sch in schemes:
        rs = [r for r in rows if r["scheme"] == sch]
        ax.loglog([r["h"] for r in rs], [100 * r["rel_rms"] for r in rs], "o-", label=sch)
    ax.axhline(1.0, color="gray", ls="--", lw=0.8)
    ax.axvline(1 / FS, color="gray", ls=":", lw=0.8)
    ax.set_xticks([s / FS for s in steps])
    ax.set_xticklabels([f"{s:g}/51200" for s in steps])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("communication step h (s)")
    ax.set_ylabel("relative RMS error of sensor.ay (%)")
    ax.set_title(f"Rigid race + BearingElement vs RollingBearing ({args.case})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / f"errors_{args.case}.png", dpi=110)
    print(f"wrote {out}/errors_{args.case}.{{json,md,png}}")


if __name__ == "__main__":
    main()
