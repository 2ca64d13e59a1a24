"""The rigid-race consistency scenario with libcosimpy (the Open Simulation Platform's libcosim) as
the co-simulation master: RigidRaceHost.fmu (host_fmu/, built by build_host_fmu.py) connected to
BearingElement.fmu, compared with the monolithic RollingBearing run (fmpy) on the same grid.

    python examples/rotor_coupling/libcosim_master.py [--steps-ns 19532,9766,4883]

What libcosim can and cannot do here (libcosimpy 0.0.6):
- its fixed-step algorithm is Jacobi: every slave steps over [t, t+h], then all connected outputs are
  read and copied to the inputs. It never calls fmi2GetDirectionalDerivative and cannot repeat a
  step, so the stiffness-corrected coupling cannot run in it: only the explicit scheme can.
- the outputs it reads from BearingElement right after its step were computed with the journal
  input of the step's start (the journal.x set at t_c: direct feedthrough is re-evaluated only
  when inputs are set), so the host receives f(x_c, housing at t_{c+1}) instead of
  f(x_{c+1}, housing at t_{c+1}): the force lags the journal by one more step than in a Jacobi
  loop that sets the journal before reading the force.
- it ignores FMI 2.0 Enumeration variables ("Enumeration variable type not supported, variable
  ... will be ignored"), so fault.location, fault.profile and bearing.outer_raceway cannot be set:
  only the healthy bearing (the enumerations' defaults) can be run; the fault cases cannot.
- time is an integer number of nanoseconds: 1/51200 s = 19531.25 ns is not representable; the
  step used is 19532 ns (>= 1/51200 s) and the reference runs on the same grid.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from cosim import FMU_DIR, BearingInstance, Fmu, cosimulate, rel_rms, rigid_race_host, rolling_bearing_reference  # noqa: E402
import rigid_race  # noqa: E402

STARTUP = 0.05


def run_libcosim(element_fmu: Path, host_fmu: Path, params: dict, x0, h_ns: int, t_end: float):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    element = Fmu(element_fmu)
    host = Fmu(host_fmu)
    ex = CosimExecution.from_step_size(h_ns)
    ih = ex.add_local_slave(CosimLocalSlave(fmu_path=str(host_fmu), instance_name="race"))
    ib = ex.add_local_slave(CosimLocalSlave(fmu_path=str(element_fmu), instance_name="bearing"))
    for name, value in zip(("mass", "stiffness", "damping"), rigid_race.RIG.values()):
        ex.real_initial_value(ih, host.vr[name], float(value))
    ex.real_initial_value(ih, host.vr["load.x"], rigid_race.LOAD[0])
    ex.real_initial_value(ih, host.vr["load.y"], rigid_race.LOAD[1])
    ex.real_initial_value(ih, host.vr["x0"], x0[0])
    ex.real_initial_value(ih, host.vr["y0"], x0[1])
    skipped = [n for n in params if element.types[n] == "Enumeration"]
    if skipped:
        raise ValueError(f"libcosim ignores Enumeration variables (cannot set {skipped})")
    for name, value in {**params, "journal.x": x0[0], "journal.y": x0[1],
                        "shaft.speed": rigid_race.SPEED}.items():
        if element.types[name] == "Real":
            ex.real_initial_value(ib, element.vr[name], float(value))
        else:
            ex.integer_initial_value(ib, element.vr[name], int(value))
    for out, inp in (("x", "journal.x"), ("y", "journal.y"), ("vx", "journal.vx"), ("vy", "journal.vy")):
        ex.connect_real_variables(ih, host.vr[out], ib, element.vr[inp])
    for out, inp in (("journal.fx", "fx"), ("journal.fy", "fy")):
        ex.connect_real_variables(ib, element.vr[out], ih, host.vr[inp])
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = int(round(t_end / (h_ns * 1e-9)))
    vr_ay = element.vr["sensor.ay"]
    ay = np.empty(n + 1)
    ex.step(1)  # libcosim's first call initialises and takes the first step
    ay[0] = np.nan
    ay[1] = obs.last_real_values(ib, [vr_ay])[0]
    for k in range(2, n + 1):
        ex.step(1)
        ay[k] = obs.last_real_values(ib, [vr_ay])[0]
    status = ex.status()
    element.close()
    host.close()
    return ay, status


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default="healthy", choices=sorted(rigid_race.CASES),
                    help="only 'healthy' runs: libcosim cannot set fault.location (an Enumeration)")
    ap.add_argument("--duration", type=float, default=0.12)
    ap.add_argument("--steps-ns", default="19532,9766,4883",
                    help="communication steps in ns (39063 = 2/51200 s is unstable with libcosim: the "
                         "journal diverges and the bearing integrator crawls)")
    ap.add_argument("--fmu-dir", default=str(FMU_DIR))
    ap.add_argument("--host-fmu-dir", help="where to build RigidRaceHost.fmu (default: --fmu-dir)")
    args = ap.parse_args(argv)
    import build_host_fmu

    fmu_dir = Path(args.fmu_dir)
    host_fmu = build_host_fmu.build(args.host_fmu_dir or fmu_dir)
    params = rigid_race.CASES[args.case]
    rig = Fmu(fmu_dir / "RollingBearing.fmu")
    element = Fmu(fmu_dir / "BearingElement.fmu")
    rows = []
    for h_ns in (int(s) for s in args.steps_ns.split(",")):
        h = h_ns * 1e-9
        t, ref, init = rolling_bearing_reference(
            rig, {**params, **rigid_race.RIG}, args.duration, h,
            inputs={"load.x": rigid_race.LOAD[0], "load.y": rigid_race.LOAD[1], "shaft.speed": rigid_race.SPEED})
        ay, status = run_libcosim(fmu_dir / "BearingElement.fmu", host_fmu, params,
                                  (init["inner.x"], init["inner.y"]), h_ns, args.duration)
        keep = t >= STARTUP
        err = rel_rms(ay[keep], ref["sensor.ay"][keep])
        py = {}
        for scheme in ("jacobi", "corrected"):
            br = BearingInstance(element, params, journal0=(init["inner.x"], init["inner.y"]),
                                 speed0=rigid_race.SPEED)
            res = cosimulate(rigid_race_host(*rigid_race.RIG.values(), load=rigid_race.LOAD), [br],
                             [init["inner.x"], init["inner.y"], 0.0, 0.0], args.duration, h, scheme)
            br.close()
            py[scheme] = rel_rms(res.outputs[0]["sensor.ay"][keep], ref["sensor.ay"][keep])
        rows.append({"h_ns": h_ns, "libcosim": err, **py})
        print(f"h = {h_ns} ns = {h * 51200:.4f}/51200 s: rel. RMS error of sensor.ay: libcosim (Jacobi) "
              f"{100 * err:.3f} %, Python jacobi {100 * py['jacobi']:.3f} %, Python corrected "
              f"{100 * py['corrected']:.3f} %  (libcosim ended at t = {status.current_time * 1e-9:.4f} s)",
              flush=True)
    rig.close()
    element.close()
    return rows


if __name__ == "__main__":
    main()
