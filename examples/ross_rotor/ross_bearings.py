"""BearingElement FMUs as the bearings of a ROSS rotor, run through ROSS's own Newmark solver.

What ROSS 2.3 does (ross/rotor_assembly.py ``integrate_system``, ross/utils.py ``newmark``): with
``method="newmark"`` it solves, for step s = 1 .. len(t)-1,

    M a_s + (C + Omega_s G) v_s + (K + alpha_s Ksdt) y_s = F[s] + add_to_RHS(s, disp_resp=y_{s-1}, ...)

with the average-acceleration Newmark rule (gamma 1/2, beta 1/4) and Newton iterations on the
(linear) residual until ||res|| < tol (N). The hook is called once per step, *before* the step, with
the state of the previous step; what it returns is the load at the end of the step, t_s. Newmark
starts from y = v = a = 0 (``ic`` only reaches the default ``lsim`` path, which ignores the hook).

The coupling (stiffness-corrected, as ``corrected`` in examples/rotor_coupling/cosim.py):

* Coordinates: ROSS's y is the displacement from the static equilibrium q0 (q = q0 + y), solved
  beforehand with the FMUs' forces. Then y = v = 0 is the true initial state and a = 0 the true
  initial acceleration: Newmark's start from rest *is* the start from equilibrium.
* Implicit part (scheme "tangent", the default): ``ross.utils.newmark`` with a per-step
  ``func`` that adds the FMU's tangent stiffness K_b = -d(journal.fx, fy)/d(journal.x, y) at the
  last communication point (fmi2GetDirectionalDerivative, housing held) to ROSS's K at the
  journal's DOFs, so ROSS's implicit step carries the stiff part of the bearing. (Scheme
  "add_to_RHS": ROSS's own ``run_time_response`` hook, with linear ``BearingElement``s holding the
  tangent stiffness at q0.)
* Explicit part: the load carries what the stiffness does not explain, the force rate g of the
  housing's motion, the ball passage and the spall, extrapolated over the step (``predictor``).
* Momentum: the FMU's mean force over each step (journal.fx_mean, fy_mean: the impulse it
  integrated across the spall's edges) against the momentum ROSS's trapezoid gave the journals
  for that step; the difference is added to the next step's load (``FmuBearings.defect``), which
  makes the coupling second order.
* The FMUs run one step behind ROSS: at the call for step s the hook first moves each journal along
  the chord from x_{s-2} to x_{s-1} (journal.vx = chord velocity; the bearing has no contact
  damping, so the velocity only shapes the path), steps the FMU over [t_{s-2}, t_{s-1}], and reads
  the force at x_{s-1} (direct feedthrough). After the run ``finish`` steps the last chord, so every
  output exists at every t_k.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
sys.path.insert(0, str(ROOT / "examples" / "rotor_coupling"))
from cosim import FMU_DIR, BearingInstance, Fmu, rel_rms  # noqa: E402,F401

import ross as rs  # noqa: E402

FS = 51200.0
LOAD_DOWN = 1.5 * np.pi  # ROSS's gravity is -y: the load zone (and the spall) at the bottom
LATERAL = ("x", "y", "alpha", "beta")  # the DOFs gravity and the bearings act on


@dataclass
class Station:
    """A bearing station: the shaft node that carries the journal and the FMU's parameters."""

    node: int
    params: dict = field(default_factory=dict)
    name: str = ""

    def dofs(self, rotor):
        return [rotor.number_dof * self.node, rotor.number_dof * self.node + 1]


def faulty_and_healthy(node_a, node_b, spall=(1.0e-3, 0.75e-3), n_balls=12):
    """Station A with an outer-race spall (W, D) in the load zone, station B healthy; slip on (the
    FMU's default 0.01 rad), a seed per bearing. The spall is centred half a ball pitch past the
    bottom: at t = 0 a ball sits at the bottom (ball 1 at angle 0), and the equilibrium is that of
    t = 0, which should not be the rare instant with a ball in the spall."""
    common = {"load.angle": LOAD_DOWN}
    a = {**common, "fault.location": 1, "fault.width": spall[0], "fault.depth": spall[1],
         "fault.angle": LOAD_DOWN + np.pi / n_balls, "slip.seed": 1}
    return [Station(node_a, a, "A (outer-race spall)"), Station(node_b, {**common, "slip.seed": 2}, "B (healthy)")]


def with_bearings(rotor, bearings, point_masses=()):
    """ROSS's rotor (its shaft and disks) on other bearing elements."""
    return rs.Rotor(rotor.shaft_elements, rotor.disk_elements, list(bearings), list(point_masses))


def linear_element(node, K, n_link=None, C=None, tag=None):
    """ROSS BearingElement of the 2x2 stiffness K (force = -K x) and damping C."""
    C = np.zeros((2, 2)) if C is None else C
    return rs.BearingElement(node, kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1],
                             cxx=C[0, 0], cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1], n_link=n_link, tag=tag)


def lateral_dofs(rotor):
    names = list(rotor.shaft_elements[0].dof_mapping())[: rotor.number_dof]
    local = [i for i, n in enumerate(names) if n.split("_")[0] in LATERAL]
    return np.array([node * rotor.number_dof + i for node in range(len(rotor.nodes)) for i in local])


def bearing_at(element, params, x, speed):
    """Force on the journal and tangent stiffness df/dx (housing held) of a fresh BearingElement
    with its journal at x: the FMU initialises housing and resonator in equilibrium with it."""
    br = BearingInstance(element, params, journal0=x, speed0=speed)
    f, k = br.force(), br.stiffness()
    br.close()
    return f, k


def housing_stiffness(params):
    return params.get("outer.stiffness", 3.13e8)


def static_equilibrium(rotor, stations, element, speed, weight=None, tol=1e-14, iterations=40):
    """q0 with K q0 = W + sum S^T f_b(S q0): ROSS's shaft and disks (their stiffness and ROSS's
    gravity, -y), the bearing forces from the FMUs. Newton; the Jacobian has each bearing's contact
    stiffness in series with its housing spring, which follows in a static problem.
    ``weight``: the static load (default ROSS's gravitational_force()).
    Returns q0 (all DOFs) and, per station, the journal force f0 and contact stiffness df/dx."""
    bare = with_bearings(rotor, [rs.BearingElement(st.node, kxx=0.0, cxx=0.0) for st in stations])
    K = bare.K(speed)
    W = rotor.gravitational_force() if weight is None else weight
    lat = lateral_dofs(rotor)
    q = np.zeros(rotor.ndof)
    for st in stations:  # a start inside the load zone: the contact needs a few um to carry it
        q[st.dofs(rotor)[1]] = -5e-6
    for _ in range(iterations):
        R, J = K @ q - W, K.copy()
        forces, stiff = [], []
        for st in stations:
            d = st.dofs(rotor)
            f, kc = bearing_at(element, st.params, q[d], speed)
            forces.append(f)
            stiff.append(kc)
            series = np.linalg.solve(np.eye(2) - kc / housing_stiffness(st.params), kc)
            R[d] -= f
            J[np.ix_(d, d)] -= series
        dq = np.linalg.solve(J[np.ix_(lat, lat)], -R[lat])
        q[lat] += dq
        if np.max(np.abs(dq)) < tol:
            break
    else:
        raise RuntimeError(f"static equilibrium: no convergence, last step {np.max(np.abs(dq)):.3e} m")
    return q, forces, stiff


class FmuBearings:
    """The BearingElement instances of all stations, stepped one step behind ROSS's Newmark.

    Two couplings (module docstring):
    * ``system(step, dt, y, ydot, y2dot)``, the per-step function of ``ross.utils.newmark``
      (scheme "tangent"): ROSS's M, C + Omega_s G, K + alpha_s Ksdt plus, at each journal, the FMU's
      tangent stiffness at the last communication point, K_s = -df/dx(t_{s-1}); the load
      F[s] + S^T (f_{s-1} - f0 + K_s S y_{s-1} + g h), g the force rate not explained by the
      journal's motion (housing, ball passage), extrapolated to the step's midpoint.
    * ``__call__``, ROSS's ``add_to_RHS`` (scheme "add_to_RHS"): ROSS's own K with the fixed
      stiffness K_L at q0 in its bearing elements, the hook returning the remainder
      f - f0 + K_L S y extrapolated to t_s. Simple, but explicit in the stiffness change.
    ``speed`` is the shaft speed per time step (an array like ROSS's t) or a constant."""

    def __init__(self, element, stations, rotor, q0, K_L, h, speed, predictor=1, record=("sensor.ay",),
                 momentum=True, initial_load=None):
        self.rotor, self.stations, self.h, self.predictor = rotor, stations, h, predictor
        self.dofs = [st.dofs(rotor) for st in stations]
        self.x0 = [q0[d] for d in self.dofs]
        self.K_L = K_L
        self.speed = speed
        self.record = tuple(record)
        self.bearings = [BearingInstance(element, st.params, journal0=x, speed0=self.speed_at(0))
                         for st, x in zip(stations, self.x0)]
        self.f0 = [br.force() for br in self.bearings]
        self.x = [x.copy() for x in self.x0]  # journals at the FMUs' time t_k
        self.k = 0
        nb = len(stations)
        self.history = [np.zeros(2 * nb)] * 3  # remainder r at t_k, t_{k-1}, t_{k-2}
        self.K_now = [-br.stiffness() for br in self.bearings]  # -df/dx at t_k
        self.K_prev = self.K_now
        self.rate, self.rate_last = np.zeros(2 * nb), np.zeros(2 * nb)
        self.forces, self.remainders = [np.concatenate(self.f0)], [np.zeros(2 * nb)]
        self.outputs = [{n: [v] for n, v in zip(self.record, br.get(self.record))} for br in self.bearings]
        self.matrices = None
        # Momentum correction (see ``defect``): the bearing force ROSS's step used, as a law
        # B = base - K x of the journal (absolute), per step; B~ at t_k evaluated with it.
        self.momentum = momentum
        self.step_law = None  # (base, K) per bearing of the step ROSS is solving
        self.used = np.concatenate(self.f0)  # B~_k: the bearing force ROSS's state at t_k holds
        self.correction = np.zeros(rotor.ndof)
        # Newmark starts with a_0 = 0, which a load at t = 0 (an unbalance) contradicts: the
        # first step then misses h/2 F[0] of momentum. Returned like a bearing's defect.
        if momentum and initial_load is not None:
            self.correction += 0.5 * np.asarray(initial_load, dtype=float)
        self.defects = [np.zeros(2 * nb)]

    def speed_at(self, k):
        return float(self.speed[k]) if np.ndim(self.speed) else float(self.speed)

    def advance(self, y_next):
        """Steps every FMU from t_k to t_{k+1}, the journal along the chord to x0 + y_next."""
        t, h = self.k * self.h, self.h
        w = self.speed_at(self.k)
        nb = len(self.bearings)
        r, f_all, unexplained = np.empty(2 * nb), np.empty(2 * nb), np.empty(2 * nb)
        mean, used = np.empty(2 * nb), np.empty(2 * nb)
        K_new = []
        for b, (br, d) in enumerate(zip(self.bearings, self.dofs)):
            x_new = self.x0[b] + y_next[d]
            v = (x_new - self.x[b]) / h
            br.fmu.setReal(br.vr_speed, [w])
            br.set_journal(self.x[b], v)
            br.fmu.doStep(t, h)
            br.set_journal(x_new, v)  # the journal reached x_new; force read there (feedthrough)
            f = br.force()
            mean[2 * b:2 * b + 2] = br.mean_force()
            sl = slice(2 * b, 2 * b + 2)
            if self.step_law is not None:
                base, K = self.step_law[b]
                used[sl] = base - K @ x_new
            # the force change the journal's motion does not explain (df/dx = -K_now)
            unexplained[sl] = f - self.forces[-1][sl] + self.K_now[b] @ (x_new - self.x[b])
            f_all[sl] = f
            r[sl] = f - self.f0[b] + self.K_L[b] @ (x_new - self.x0[b])
            K_new.append(-br.stiffness() if self.matrices is not None else self.K_L[b])
            for n, val in zip(self.record, br.get(self.record)):
                self.outputs[b][n].append(val)
            self.x[b] = x_new
        self.k += 1
        self.K_prev, self.K_now = self.K_now, K_new
        self.rate_last, self.rate = self.rate, unexplained / h  # at the midpoint of the step just done
        self.history = [r] + self.history[:2]
        self.forces.append(f_all)
        self.remainders.append(r)
        if self.step_law is not None:
            self.defect(mean, used)
        self.step_law = None

    def defect(self, mean, used):
        """The momentum ROSS's step missed, returned in the next step.

        Newmark's average-acceleration rule gives the rotor the bearing's momentum
        h/2 (B~_{k-1} + B~_k) over a step [t_{k-1}, t_k], B~_k step k's force law at the solved
        journal x_k (the start enters through a_{k-1}, so B~_{k-1} is step k-1's law at x_{k-1}). The FMU integrated the force across the step, spall edges included: its mean
        (journal.fx_mean, fy_mean) times h is the impulse the journals really received. The
        difference e is added to the load of the step ROSS solves next as e/h: through that
        step's acceleration, which the step after reuses, the rotor receives e/h·h/2 twice, i.e.
        exactly e, delivered 1.5 steps late. A momentum error of O(h ΔF) per spall edge, left
        in, shifts the journal by O(h) for ever (first order); returned within O(h), it moves
        it by O(h^2) (second order)."""
        e = self.h * mean - 0.5 * self.h * (self.used + used)
        self.used = used
        self.defects.append(e)
        for b, d in enumerate(self.dofs):
            self.correction[d] += e[2 * b:2 * b + 2] / self.h

    def take_correction(self):
        """The pending momentum correction (N, every DOF), now handed to ROSS's step."""
        c = self.correction if self.momentum else np.zeros(self.rotor.ndof)
        self.correction = np.zeros(self.rotor.ndof)
        return c

    def extrapolated(self):
        r0, r1, r2 = self.history
        if self.predictor == 0 or self.k < 1:
            return r0
        if self.predictor == 1 or self.k < 2:
            return 2 * r0 - r1
        return 3 * r0 - 3 * r1 + r2

    def __call__(self, step, time_step=None, disp_resp=None, velc_resp=None, accl_resp=None):
        # ROSS asks for the load at t_step and passes the state at t_{step-1}
        if step - 1 > self.k:
            self.advance(disp_resp)
        r = self.extrapolated()
        rhs = self.take_correction()
        law = []
        for b, d in enumerate(self.dofs):
            rhs[d] += r[2 * b:2 * b + 2]
            # ROSS's element -K_L y plus the hook: f0 - K_L (x - x0) + r
            law.append((self.f0[b] + self.K_L[b] @ self.x0[b] + r[2 * b:2 * b + 2], self.K_L[b]))
        self.step_law = law
        return rhs

    def use_tangent(self, M, C, G, K, Ksdt, F, speed, accel):
        """Scheme "tangent": the matrices of ROSS's integrate_system (C, K with the stations' linear
        elements at zero stiffness), F the load array, speed/accel per step (arrays) or constants."""
        self.matrices = (M, C, G, K, Ksdt, F, speed, accel)

    def system(self, step, dt=None, y=None, ydot=None, y2dot=None):
        """``func`` of ross.utils.newmark: (M, C, K, RHS) of step `step` from the state at step-1."""
        M, C, G, K, Ksdt, F, speed, accel = self.matrices
        if step - 1 > self.k:
            self.advance(y)
        w = speed[step] if np.ndim(speed) else speed
        a = accel[step] if np.ndim(accel) else accel
        Ks = K + Ksdt * a if a else K.copy()
        rhs = F[step] + self.take_correction()
        if self.predictor == 0 or self.k < 1:
            g = np.zeros_like(self.rate)
        elif self.predictor == 1 or self.k < 2:
            g = self.rate
        else:
            g = 2 * self.rate - self.rate_last
        law = []
        for b, d in enumerate(self.dofs):
            sl = slice(2 * b, 2 * b + 2)
            Kb = self.K_now[b]
            Ks[np.ix_(d, d)] += Kb
            rhs[d] += self.forces[-1][sl] - self.f0[b] + Kb @ (self.x[b] - self.x0[b]) + g[sl] * self.h
            # the force this step puts on the journal: f_k - Kb (x - x_k) + g h
            law.append((self.forces[-1][sl] + Kb @ self.x[b] + g[sl] * self.h, Kb))
        self.step_law = law
        return M, C + G * w, Ks, rhs

    def finish(self, yout):
        """Steps the FMUs over the chords ROSS's loop has not handed to the hook (the last one)."""
        while self.k < len(yout) - 1:
            self.advance(yout[self.k + 1])
        return {"force": np.array(self.forces), "remainder": np.array(self.remainders),
                "momentum_defect": np.array(self.defects),
                "outputs": [{n: np.array(v) for n, v in o.items()} for o in self.outputs]}

    def close(self):
        for br in self.bearings:
            try:
                br.close()
            except Exception:  # an instance in the Error state (a failed step) can only be freed
                br.fmu.freeInstance()


@dataclass
class CoupledRun:
    t: np.ndarray
    q: np.ndarray  # absolute displacements q0 + y, (len(t), ndof)
    q0: np.ndarray
    bearings: dict  # FmuBearings.finish(): force, remainder, outputs per station
    cpu_s: float
    wall_s: float
    response: object = None  # ross TimeResponseResults of y (from equilibrium)


def coupled_rotor(rotor, stations, K_L):
    """The rotor ROSS integrates: its shaft and disks, a linear element of stiffness K_L at each
    station (for "add_to_RHS" the FMU's tangent at q0, for "tangent" zero: the FMU's current
    tangent is added per step)."""
    return with_bearings(rotor, [linear_element(st.node, K, tag=f"FMU {st.name}")
                                 for st, K in zip(stations, K_L)])


def run_coupled(rotor, stations, element, t_end, h, speed, force=None, predictor=2, record=("sensor.ay",),
                equilibrium=None, scheme="tangent", tol=1e-9, momentum=True):
    """ROSS Newmark with BearingElement FMUs at the stations, from the static equilibrium.
    ``speed``: constant (rad/s) or a function of t (run-up: per step to ROSS's gyroscopic and
    Ksdt terms, and the FMUs' shaft.speed). ``force(t)``: (len(t), ndof) extra load, e.g. ROSS's
    ``unbalance_force_over_time(...).T``. ``scheme``: "tangent" (ross.utils.newmark with the FMUs'
    tangent stiffness per step) or "add_to_RHS" (Rotor.run_time_response with the hook).
    Returns CoupledRun."""
    import time

    from ross.utils import newmark

    n = int(round(t_end / h))
    t = np.arange(n + 1) * h
    w = speed(t) if callable(speed) else speed
    w0 = float(w[0]) if np.ndim(w) else float(w)
    q0, f0, kc = equilibrium if equilibrium is not None else static_equilibrium(rotor, stations, element, w0)
    K_L = [-k for k in kc]
    model = coupled_rotor(rotor, stations, K_L if scheme == "add_to_RHS" else [0 * k for k in K_L])
    F = np.zeros((n + 1, model.ndof)) if force is None else np.asarray(force(t), dtype=float)
    hook = FmuBearings(element, stations, model, q0, K_L, h, w, predictor, record, momentum, F[0])
    cpu, wall = time.process_time(), time.perf_counter()
    try:
        if scheme == "add_to_RHS":
            res = model.run_time_response(w, F, t, method="newmark", add_to_RHS=hook, tol=tol)
            yout = res.yout
        else:
            # what ROSS's integrate_system assembles (_rotor_system_for_integrate), per step
            w_ref = float(np.mean(w)) if np.ndim(w) else w
            accel = np.gradient(w, t) if np.ndim(w) else 0.0
            hook.use_tangent(model.M(), model.C(w_ref), model.G(), model.K(w_ref), model.Ksdt(), F, w, accel)
            yout = newmark(hook.system, t, model.ndof, tol=tol)
            res = rs.TimeResponseResults(model, t, yout, [])
        out = hook.finish(yout)
    finally:
        hook.close()
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    return CoupledRun(t, q0 + yout, q0, out, cpu, wall, res)


def linear_reference(rotor, stations, kc):
    """The same rotor on ROSS linear bearings, the FMU linearised at its load: per station the
    contact's tangent stiffness -df/dx from the journal to a point mass (outer race + housing m_o,
    with the sensor's resonator m_r lumped onto it: its k_r/m_r mode, 10.7 kHz by default, is far
    above the rotor's modes), on the housing spring k_o, c_o to ground: the bodies inside
    BearingElement, with its default parameters unless a station sets them."""
    n = len(rotor.nodes)
    bearings, masses = [], []
    for i, (st, k) in enumerate(zip(stations, kc)):
        p = st.params
        housing = n + i
        ko, co = housing_stiffness(p), p.get("outer.damping", 2210.7)
        bearings += [linear_element(st.node, -k, n_link=housing, tag=f"contact {st.name}"),
                     linear_element(housing, ko * np.eye(2), C=co * np.eye(2), tag=f"housing {st.name}")]
        masses.append(rs.PointMass(housing, m=p.get("outer.mass", 1.043) + p.get("resonator.mass", 1.0)))
    return with_bearings(rotor, bearings, masses)


def linear_static(model, rotor):
    """Static deflection of a ROSS linear model under the rotor's weight (ROSS's gravity, -y; the
    housings and resonators carry no weight of their own, as inside the FMU). Solved on the lateral
    DOFs that have stiffness (the point masses have no rotations)."""
    K = model.K(0.0)
    W = np.zeros(model.ndof)
    W[: rotor.ndof] = rotor.gravitational_force()
    local = np.arange(model.ndof) % model.number_dof
    lat = np.flatnonzero(np.isin(local, [0, 1, 3, 4]) & (np.abs(np.diag(K)) > 0))
    q = np.zeros(model.ndof)
    q[lat] = np.linalg.solve(K[np.ix_(lat, lat)], W[lat])
    return q
