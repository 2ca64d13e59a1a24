"""Co-simulation consistency (issue 6): the chapter's rigid inner race as a host model coupled to
BearingElement converges to the monolithic RollingBearing run as the communication step shrinks,
and the stiffness-corrected coupling (directional derivatives) beats explicit coupling.

The study code is the example's (examples/rotor_coupling), so the example is what is tested."""

import sys

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples" / "rotor_coupling"))
import rigid_race  # noqa: E402
from cosim import BearingInstance, rigid_race_host  # noqa: E402

FS = 51200.0
DURATION = 0.12  # 50 ms start-up + 70 ms compared (8 outer-race spall passages)


@pytest.fixture(scope="module")
def or3(built):
    study = rigid_race.Study("OR3", DURATION, ref_oversample=2, fmu_dir=built["BearingElement"].parent)
    yield study
    study.close()


@pytest.fixture(scope="module")
def or3_errors(or3):
    errs = {}
    for scheme, steps in (("gauss-seidel", (1, 0.5)), ("jacobi", (1, 0.5)), ("corrected", (2, 1))):
        for s in steps:
            errs[scheme, s] = or3.error(s / FS, scheme)[0]
    print({f"{k[0]} h={k[1]}/51200": f"{100 * v:.3f} %" for k, v in errs.items()})
    return errs


def test_host_starts_at_the_rigs_equilibrium(or3, built):
    """The host's race starts where RollingBearing's does, and there the BearingElement's force
    balances the load and the centring spring: the race starts at rest without a kick."""
    x0 = (or3.init["inner.x"], or3.init["inner.y"])
    assert 1e-6 < x0[1] < 1e-5 and abs(x0[0]) < 1e-12
    br = BearingInstance(or3.element, or3.params, journal0=x0)
    f = br.force()
    outer = br.get(["outer.x", "outer.y"])
    br.close()
    host = rigid_race_host(*rigid_race.RIG.values(), load=rigid_race.LOAD)
    residual = host.external(0.0) + f - host.K @ np.array(x0)
    assert np.all(np.abs(residual) < 1e-6 * 50.0), residual
    # the element's housing starts where the rig's does
    assert abs(outer[1] - or3.init["outer.y"]) < 1e-9 * abs(or3.init["outer.y"]), (outer, or3.init)
    assert abs(outer[0] - or3.init["outer.x"]) < 1e-15


def test_explicit_coupling_converges_first_order(or3_errors):
    for scheme in ("gauss-seidel", "jacobi"):
        e1, e05 = or3_errors[scheme, 1], or3_errors[scheme, 0.5]
        assert e05 < 0.65 * e1, (scheme, e1, e05)
        assert e1 < 0.1, (scheme, e1)


def test_corrected_coupling_meets_the_target_at_51200(or3_errors):
    """<= 1 % relative RMS error of sensor.ay at a communication step of 1/51200 s."""
    assert or3_errors["corrected", 1] <= 0.01, or3_errors["corrected", 1]
    assert or3_errors["corrected", 1] < 0.6 * or3_errors["corrected", 2]


def test_corrected_coupling_allows_a_markedly_larger_step(or3_errors):
    """Twice the step of the explicit scheme and still less than half its error; at equal step
    a third of it or less."""
    assert or3_errors["corrected", 1] < 0.5 * or3_errors["gauss-seidel", 0.5]
    assert or3_errors["corrected", 1] < 0.33 * or3_errors["gauss-seidel", 1]
    assert or3_errors["corrected", 1] < 0.33 * or3_errors["jacobi", 1]


def test_healthy_bearing_smooth_forces_second_order(built):
    """Without spall edges (force discontinuities, whose timing inside a step no scheme can know)
    the corrected coupling is second order and two orders of magnitude better than explicit."""
    study = rigid_race.Study("healthy", 0.09, ref_oversample=1, fmu_dir=built["BearingElement"].parent)
    try:
        e2 = study.error(2 / FS, "corrected")[0]
        e1 = study.error(1 / FS, "corrected")[0]
        gs = study.error(1 / FS, "gauss-seidel")[0]
    finally:
        study.close()
    print(f"healthy: corrected {100 * e2:.3f} % (2/51200), {100 * e1:.3f} % (1/51200); gauss-seidel {100 * gs:.3f} %")
    assert e1 < 0.005
    assert e1 < 0.3 * e2
    assert e1 < 0.03 * gs


def test_libcosimpy_master_runs_the_scenario_as_a_lagged_jacobi(built, tmp_path):
    """libcosimpy (libcosim's fixed-step algorithm) couples RigidRaceHost.fmu to BearingElement.
    It is a Jacobi master that reads the outputs right after the step: the Python master's
    `jacobi-lagged` scheme reproduces it to round-off, and it converges as the step shrinks.
    (Healthy only: libcosim ignores Enumeration variables such as fault.location.)"""
    import build_host_fmu
    import libcosim_master
    from cosim import Fmu, cosimulate, rel_rms, rolling_bearing_reference

    host_fmu = build_host_fmu.build(tmp_path)
    fmu_dir = built["BearingElement"].parent
    params = rigid_race.CASES["healthy"]
    rig, element = Fmu(fmu_dir / "RollingBearing.fmu"), Fmu(fmu_dir / "BearingElement.fmu")
    errs = []
    try:
        for h_ns in (9766, 4883):
            h = h_ns * 1e-9
            t, ref, init = rolling_bearing_reference(rig, {**params, **rigid_race.RIG}, 0.08, h)
            x0 = (init["inner.x"], init["inner.y"])
            ay, _ = libcosim_master.run_libcosim(fmu_dir / "BearingElement.fmu", host_fmu, params, x0, h_ns, 0.08)
            br = BearingInstance(element, params, journal0=x0)
            res = cosimulate(rigid_race_host(), [br], [x0[0], x0[1], 0.0, 0.0], 0.08, h, "jacobi-lagged")
            br.close()
            py = res.outputs[0]["sensor.ay"]
            assert len(ay) == len(py) == len(t)
            assert rel_rms(ay[1:], py[1:]) < 1e-6
            keep = t >= 0.05
            errs.append(rel_rms(ay[keep], ref["sensor.ay"][keep]))
    finally:
        rig.close()
        element.close()
    print(f"libcosim healthy: {100 * errs[0]:.2f} % (9766 ns), {100 * errs[1]:.2f} % (4883 ns)")
    assert errs[1] < 0.6 * errs[0]
    with pytest.raises(ValueError, match="Enumeration"):
        libcosim_master.run_libcosim(fmu_dir / "BearingElement.fmu", host_fmu, rigid_race.CASES["OR3"],
                                     (0.0, 3e-6), 9766, 0.001)


def test_jeffcott_takes_the_speed_profile_syntax_of_bearing_simulate(capsys):
    """--speed-profile ramp:F0:F1:T as in `bearing simulate`; the old --run-up F0:F1:T gives the same
    ramp with a deprecation note; a bad profile is one line."""
    import jeffcott

    parse = jeffcott.main_parser().parse_args
    assert jeffcott.speed_profile(parse(["--speed-profile", "ramp:10:40:1.2"])) == (10.0, 40.0, 1.2)
    assert jeffcott.speed_profile(parse([])) is None
    assert jeffcott.speed_profile(parse(["--run-up", "10:40:1.2"])) == (10.0, 40.0, 1.2)
    assert "--run-up is deprecated: use --speed-profile ramp:10:40:1.2" in capsys.readouterr().err
    for bad in (["--speed-profile", "ramp:10:40"], ["--speed-profile", "10:40:1"], ["--speed-profile", "ramp:1:2:0"]):
        with pytest.raises(SystemExit) as e:
            jeffcott.speed_profile(parse(bad))
        assert "ramp:F0_HZ:F1_HZ:T_S" in str(e.value)


def test_jeffcott_run_up_fault_line_follows_the_speed(built, tmp_path):
    """The rotor example: a run-up 20 -> 30 Hz on two BearingElements with an outer-race spall;
    the envelope's order spectrum peaks at BPFO's order and the tracked line follows freq.bpfo."""
    import jeffcott

    cols, summary = jeffcott.run(jeffcott.main_parser().parse_args(
        ["--speed-profile", "ramp:20:30:0.3", "--duration", "0.3", "--fmu-dir", str(built["BearingElement"].parent),
         "--out-dir", str(tmp_path), "--no-plot", "--slip", "0"]))
    assert abs(summary["detected_order"] - summary["expected_order"]) <= 1.5 * summary["order_resolution"]
    assert summary["peak_over_median"] > 10
    speeds = cols["shaft.speed"] / (2 * np.pi)
    assert speeds[0] == pytest.approx(20.0) and speeds[-1] == pytest.approx(30.0)
    for t_mid, expected, detected in summary["tracking"]:
        assert abs(detected / expected - 1) < 0.03, (t_mid, expected, detected)
    # the run-up really moved the line: first and last windows differ by the speed ratio
    first, last = summary["tracking"][0], summary["tracking"][-1]
    assert last[2] / first[2] > 1.15  # speed ratio of the window centres: 26.7 / 21.7 = 1.23
    # the rotor carries its weight through both bearings: on average each pushes up by half of it
    W = (8.0 + 2 * 0.5) * 9.81
    assert np.mean(cols["bearingA.fy"]) == pytest.approx(-W / 2, rel=0.02)
