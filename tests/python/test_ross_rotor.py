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


def test_coupling_from_rest_is_stable_and_converged_at_51200(setup, equilibrium):
    """A constant-speed run with unbalance, h = 1/51200 s against h/4: bounded (an unstable
    coupling grows until the FMU stops at its deflection limit), and journal displacement and
    sensor.ay within a few per cent."""
    rotor, stations, element = setup
    conv_st = studies.example_stations(slip=0.0)  # slip off: the runs compare sample by sample
    rows, runs = studies.convergence(rotor, conv_st, element, duration=0.03, speed_hz=20.0,
                                     steps=(1,), ref=0.25)
    run = runs["tangent", 2, 1]
    assert not isinstance(run, str), run  # the FMU's step failed: the coupling went unstable
    y = run.q - run.q0
    assert np.all(np.isfinite(y))
    dof = conv_st[0].dofs(rotor)[1]
    assert np.max(np.abs(y[:, dof])) < 5e-6, np.max(np.abs(y[:, dof]))
    # at rest in equilibrium: the first steps move the journal by far less than its static sag
    assert np.max(np.abs(y[:20, dof])) < 1e-3 * abs(run.q0[dof])
    row = rows[0]
    print(row)
    # measured 4.2 % and 4.8 % over these 30 ms (3.9 % and 4.9 % over 0.1 s, RESULTS.md; the
    # spall's edges make it first order); an unstable coupling is off by far more
    assert row["journal_y"] < 0.06, row
    assert row["sensor_ay"] < 0.07, row


def test_first_critical_speed_matches_ross_linear_bearings(setup, equilibrium):
    rotor, stations, element = setup
    c = studies.critical_check(rotor, stations, element, duration=0.2, equilibrium=equilibrium)
    print(c)
    assert abs(c["deviation_forward"]) < 0.02, c
    assert abs(c["deviation_backward_at_speed"]) < 0.02, c
