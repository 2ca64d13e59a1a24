"""ROSS's example rotor on two BearingElement FMUs, through ROSS's Newmark (issue 17): it starts
in the static equilibrium found with the FMUs' forces, the stiffness-corrected coupling is stable
and converged at 1/51200 s, and the first critical speeds agree with ROSS's linear bearings of the
FMU's tangent stiffness. The study code is the example's (examples/ross_rotor)."""

import sys
import time
import warnings

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples" / "ross_rotor"))
warnings.filterwarnings("ignore", message=".*REFPROP.*")  # ross imports ccp, which looks for REFPROP
import ross_bearings as rb  # noqa: E402
import studies  # noqa: E402

SPEED = 2 * np.pi * 20.0


@pytest.fixture(scope="module")
def setup(built):
    start = time.process_time()
    rotor, stations, element = studies.example_setup(built["BearingElement"].parent)
    yield rotor, stations, element
    element.close()
    print(f"test_ross_rotor CPU: {time.process_time() - start:.1f} s")


@pytest.fixture(scope="module")
def convergence(setup):
    """h = 2 and 1 x 1/51200 s against 0.25/51200 s over 30 ms at 20 Hz with unbalance, with and
    without the momentum correction: (rows, runs) of studies.convergence."""
    rotor, _, element = setup
    conv_st = studies.example_stations(slip=0.0)  # slip off: the runs compare sample by sample
    return studies.convergence(rotor, conv_st, element, duration=0.03, speed_hz=20.0, steps=(2, 1), ref=0.25,
                               schemes=(("tangent", 2, True), ("tangent", 2, False)))


@pytest.fixture(scope="module")
def equilibrium(setup):
    rotor, stations, element = setup
    return rb.static_equilibrium(rotor, stations, element, SPEED)


def test_equilibrium_balances_weight_with_the_fmus_forces(setup, equilibrium):
    """K q0 = W + S^T f(S q0), every force read from a fresh FMU at the journal; the reactions are
    the statically determinate ones of the two-bearing rotor."""
    rotor, stations, element = setup
    q0, f0, kc = equilibrium
    bare = rb.with_bearings(rotor, [rb.rs.BearingElement(st.node, kxx=0.0, cxx=0.0) for st in stations])
    R = bare.K(SPEED) @ q0 - rotor.gravitational_force()
    for st in stations:
        f, _ = rb.bearing_at(element, st.params, q0[st.dofs(rotor)], SPEED)
        R[st.dofs(rotor)] -= f
    weight = -rotor.gravitational_force()[1::rotor.number_dof].sum()
    assert np.max(np.abs(R[rb.lateral_dofs(rotor)])) < 1e-9 * weight
    assert abs(sum(f[1] for f in f0) - weight) < 1e-9 * weight
    assert abs(f0[0][1] - f0[1][1]) < 1e-3 * weight  # symmetric rotor: half the weight each
    for st in stations:  # the journals sit in the load zone, some um down
        assert -50e-6 < q0[st.dofs(rotor)[1]] < -1e-6


def test_static_response_matches_ross_linear_bearings(setup):
    """Shaft bending and the response to +5 % weight (what the tangent stiffness linearises)
    within 2 % of ROSS on linear bearings of the FMU's tangent stiffness."""
    rotor, stations, element = setup
    s = studies.static_check(rotor, stations, element, SPEED)
    for fmu, lin in zip(s["bending_disk_um"], s["linear_bending_disk_um"]):
        assert abs(fmu / lin - 1) < 0.02, (fmu, lin)
    for part in ("journals", "disks"):
        for fmu, lin in zip(s["increment_5pct_fmu_um"][part], s["increment_5pct_linear_um"][part]):
            assert abs(fmu / lin - 1) < 0.02, (part, fmu, lin)


def test_coupling_from_rest_is_stable_and_converged_at_51200(setup, convergence):
    """A constant-speed run with unbalance, h = 1/51200 s against h/4: bounded (an unstable
    coupling grows until the FMU stops at its deflection limit), and journal displacement and
    sensor.ay within a few per cent."""
    rotor, stations, _ = setup
    rows, runs = convergence
    run = runs["tangent", 2, True, 1]
    assert not isinstance(run, str), run  # the FMU's step failed: the coupling went unstable
    y = run.q - run.q0
    assert np.all(np.isfinite(y))
    dof = stations[0].dofs(rotor)[1]
    assert np.max(np.abs(y[:, dof])) < 5e-6, np.max(np.abs(y[:, dof]))
    # at rest in equilibrium: the first steps move the journal by far less than its static sag
    assert np.max(np.abs(y[:20, dof])) < 1e-3 * abs(run.q0[dof])
    row = _row(rows, True, 1)
    print(row)
    # measured 2.5 % and 3.9 % over these 30 ms (0.1 s: 2.1 % and 3.8 %, RESULTS.md); an
    # unstable coupling is off by far more
    assert row["journal_y"] < 0.035, row
    assert row["sensor_ay"] < 0.06, row


def test_the_momentum_correction_makes_the_coupling_second_order(convergence):
    """The trapezoid of the endpoint forces misses (theta - 1/2) h dF of momentum at each spall
    edge; left in, that is first order (halving h halves the error). With the FMU's mean force
    (journal.fx_mean) the defect is returned one step later: halving h quarters the error of the
    journal's displacement (against h/4, whose own error is 1/16 of h's: a ratio near 4 for
    second order, near 2 for first)."""
    rows, _ = convergence
    print(rows)
    with_m = _row(rows, True, 2)["journal_y"] / _row(rows, True, 1)["journal_y"]
    without = _row(rows, False, 2)["journal_y"] / _row(rows, False, 1)["journal_y"]
    # measured over these 30 ms: 4.2 with the correction, 2.9 without
    assert with_m > 3.5, (with_m, without)
    assert _row(rows, True, 1)["journal_y"] < 0.7 * _row(rows, False, 1)["journal_y"], rows


def _row(rows, momentum, s):
    return next(r for r in rows if r["momentum"] == momentum and r["h_times_51200"] == s)


def test_first_critical_speed_matches_ross_linear_bearings(setup, equilibrium):
    rotor, stations, element = setup
    c = studies.critical_check(rotor, stations, element, duration=0.2, equilibrium=equilibrium)
    print(c)
    assert abs(c["deviation_forward"]) < 0.02, c
    assert abs(c["deviation_backward_at_speed"]) < 0.02, c
