"""Co-simulation of a linear host rotor model with BearingElement FMUs (fmpy as the loader, a
Python master loop).

The host is any linear structural model  M q'' + C q' + K q = F(t) + sum_b S_b^T f_b  whose
degrees of freedom include, for every bearing b, the journal displacements (x_b, y_b) = S_b q.
Each bearing is one BearingElement instance: journal position and velocity in, the bearing's force
on the journal f_b = (journal.fx, journal.fy) out, with direct feedthrough. Within a
communication step [t_c, t_c + h] the FMU moves the journal linearly,
x(t) = journal.x + journal.vx (t - t_c) (docs/fmu-usage.md, docs/interface.md).

Coupling schemes (`scheme=`):
- ``jacobi``: both sides step from the values at t_c. The FMU gets (x_c, v_c), the host holds the
  force f_c over the step (zero-order hold).
- ``jacobi-lagged``: as a master that reads every output right after the steps and only then sets
  the inputs (libcosim's fixed-step algorithm): the host gets the force computed after the step
  with the journal input of the step's start, f(x_c, housing at t_{c+1}).
- ``gauss-seidel``: the host steps first with f_c held; the FMU then moves the journal along the
  chord from x_c to the host's x_{c+1} (journal.vx = (x_{c+1} - x_c)/h), so the journal path it
  sees is continuous.
- ``corrected``: stiffness-corrected (linearly implicit) step. The master reads the bearing's
  tangent stiffness K_b = d(journal.fx, journal.fy)/d(journal.x, journal.y) through
  fmi2GetDirectionalDerivative and the host integrates with f_b(t) = f_c + K_b (x(t) - x_c) +
  g_b (t - t_c), i.e. with the bearing's stiffness inside the host's implicit (exact) step;
  g_b is the force rate not explained by the journal motion (housing motion, ball passage),
  extrapolated linearly from the previous two steps. The FMU follows the chord as in Gauss-Seidel. With ``iterations`` > 0
  the step is repeated from a saved FMU state (fmi2GetFMUstate/fmi2SetFMUstate): the host
  re-integrates with the force the FMU actually produced at the end of the step, corrected by
  K_b for the change of the journal path (a quasi-Newton fixed-point iteration on the interface).

The host side is integrated exactly (matrix exponential of the linear system with the affine
force model of the step), so every error left is a coupling error.
"""

from __future__ import annotations

import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = ROOT / "target" / "fmu"

SCHEMES = ("jacobi", "jacobi-lagged", "gauss-seidel", "corrected")


class Fmu:
    """One extracted FMU (shared by all its instances) with name -> value reference lookup."""

    def __init__(self, path: Path | str):
        self.path = str(path)
        self.md = read_model_description(self.path)
        self.dir = extract(self.path, unzipdir=tempfile.mkdtemp(prefix="rotor_fmu_"))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.count = 0

    def instantiate(self, start_values: dict, inputs: dict | None = None, tolerance: float | None = None):
        """Instantiates, sets parameters and inputs, runs initialization; returns the FMU2Slave."""
        self.count += 1
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                        modelIdentifier=self.md.coSimulation.modelIdentifier,
                        instanceName=f"{self.md.modelName}{self.count}")
        fmu.instantiate()
        fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
        for name, value in {**start_values, **(inputs or {})}.items():
            kind = self.types[name]
            if kind == "Real":
                fmu.setReal([self.vr[name]], [float(value)])
            else:
                fmu.setInteger([self.vr[name]], [int(value)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


def rolling_bearing_reference(rig: Fmu, params: dict, t_end: float, h: float, inputs=None,
                              outputs=("sensor.ay",), speed=None):
    """The monolithic RollingBearing run: outputs at t_k = k h (k = 0..n), and the initial
    outputs (static equilibrium) as a dict. `speed(t)` (optional) is the shaft speed held over
    each step."""
    fmu = rig.instantiate(params, inputs)
    vr = [rig.vr[n] for n in outputs]
    n = int(round(t_end / h))
    out = np.empty((n + 1, len(outputs)))
    out[0] = fmu.getReal(vr)
    init = dict(zip(("inner.x", "inner.y", "outer.x", "outer.y"),
                    fmu.getReal([rig.vr[k] for k in ("inner.x", "inner.y", "outer.x", "outer.y")])))
    for k in range(n):
        if speed is not None:
            fmu.setReal([rig.vr["shaft.speed"]], [speed(k * h)])
        fmu.doStep(k * h, h)
        out[k + 1] = fmu.getReal(vr)
    fmu.terminate()
    fmu.freeInstance()
    return np.arange(n + 1) * h, {name: out[:, i] for i, name in enumerate(outputs)}, init


@dataclass
class LinearHost:
    """M q'' + C q' + K q = F(t) + sum_b S_b^T f_b, with journal DOFs journals[b] = (ix, iy)."""

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    journals: list  # [(index of x, index of y)] per bearing
    force: callable = None  # F(t) -> array (n,), external load (constant if None: zeros)
    names: list = field(default_factory=list)

    @property
    def n(self):
        return self.M.shape[0]

    def external(self, t):
        return np.zeros(self.n) if self.force is None else np.asarray(self.force(t), dtype=float)


def expm(A, d=None):
    """Matrix exponential by scaling and squaring of a degree-16 Taylor polynomial (truncation
    ~1e-19 for ||A/2^s||_1 <= 1/2), of D^-1 A D with D = diag(d) when d is given. Only matrix
    products: scipy.linalg.expm and even a 12 x 12 LAPACK solve are pathologically slow with the
    BLAS build of this machine (17 ms and 50 us measured), and this runs once per step."""
    if d is not None:
        A = A * d[None, :] / d[:, None]
    norm = np.abs(A).sum(axis=0).max()
    s = max(0, int(np.ceil(np.log2(norm / 0.5)))) if norm > 0.5 else 0
    X = A / 2.0 ** s
    I = np.eye(A.shape[0])
    E = I + X / 16.0
    for k in range(15, 0, -1):
        E = I + (X @ E) / k
    for _ in range(s):
        E = E @ E
    if d is not None:
        E = E * d[:, None] / d[None, :]
    return E


class HostStepper:
    """Exact step of the host over [t, t + h] with bearing forces f_b(tau) = a0_b + a1_b tau +
    K_b x_b(tau) (tau = time since t) and the external load linear between its end values.

    With z' = A z + f0 + f1 tau, z(h) = e^{Ah} z(0) + G0 f0 + G1 f1, where e^{Ah}, G0 = int e^{A(h-s)} ds
    and G1 = int e^{A(h-s)} s ds are the top blocks of expm([[A, I, 0], [0, 0, I], [0, 0, 0]] h)
    (Van Loan). Cached per step size when the bearings' stiffness is not folded in."""

    def __init__(self, host: LinearHost):
        self.host = host
        n = host.n
        self.Minv = np.linalg.inv(host.M)
        self.S = np.zeros((2 * len(host.journals), n))
        for b, (ix, iy) in enumerate(host.journals):
            self.S[2 * b, ix] = 1.0
            self.S[2 * b + 1, iy] = 1.0
        self._cache = {}

    def propagators(self, h, Kb=None):
        if Kb is None and h in self._cache:
            return self._cache[h]
        host, n = self.host, self.host.n
        m = 2 * n
        Keff = host.K if Kb is None else host.K - self.S.T @ Kb @ self.S
        big = np.zeros((3 * m, 3 * m))
        big[:n, n:m] = np.eye(n)
        big[n:m, :n] = -self.Minv @ Keff
        big[n:m, n:m] = -self.Minv @ host.C
        big[:m, m:2 * m] = np.eye(m)
        big[m:2 * m, 2 * m:] = np.eye(m)
        d = np.tile(np.concatenate([np.ones(n), np.full(n, 1.0 / h)]), 3)  # velocities ~ x/h
        E = expm(big * h, d)
        P = (E[:m, :m], E[:m, m:2 * m][:, n:], E[:m, 2 * m:][:, n:])
        if Kb is None:
            self._cache[h] = P
        return P

    def step(self, z, t, h, a0, a1, Kb=None):
        """z = [q, q'] at t; a0, a1: (2 nb,) affine bearing force; Kb: (2 nb, 2 nb) tangent
        stiffness (block diagonal) or None. Returns z at t + h."""
        eAh, G0, G1 = self.propagators(h, Kb)
        F0 = self.host.external(t)
        F1 = (self.host.external(t + h) - F0) / h
        b0 = self.Minv @ (F0 + self.S.T @ a0)
        b1 = self.Minv @ (F1 + self.S.T @ a1)
        return eAh @ z + G0 @ b0 + G1 @ b1


class BearingInstance:
    """A BearingElement instance seen by the master: journal in, force (and stiffness) out."""

    def __init__(self, element: Fmu, params: dict, journal0=(0.0, 0.0), speed0=None, tolerance=None):
        inputs = {"journal.x": journal0[0], "journal.y": journal0[1]}
        if speed0 is not None:
            inputs["shaft.speed"] = speed0
        self.fmu = element.instantiate(params, inputs, tolerance)
        vr = element.vr
        self.vr_in = [vr["journal.x"], vr["journal.y"], vr["journal.vx"], vr["journal.vy"]]
        self.vr_pos = [vr["journal.x"], vr["journal.y"]]
        self.vr_f = [vr["journal.fx"], vr["journal.fy"]]
        self.vr_f_mean = [vr["journal.fx_mean"], vr["journal.fy_mean"]]
        self.vr_speed = [vr["shaft.speed"]]
        self.vr = vr

    def set_journal(self, x, v):
        self.fmu.setReal(self.vr_in, [x[0], x[1], v[0], v[1]])

    def force(self):
        return np.array(self.fmu.getReal(self.vr_f))

    def mean_force(self):
        """journal.fx_mean, fy_mean: the force averaged over the last step (its impulse / h)."""
        return np.array(self.fmu.getReal(self.vr_f_mean))

    def stiffness(self):
        """d(journal.fx, journal.fy)/d(journal.x, journal.y), 2x2, by fmi2GetDirectionalDerivative."""
        cx = self.fmu.getDirectionalDerivative(self.vr_f, [self.vr_pos[0]], [1.0])
        cy = self.fmu.getDirectionalDerivative(self.vr_f, [self.vr_pos[1]], [1.0])
        return np.array([[cx[0], cy[0]], [cx[1], cy[1]]])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@dataclass
class CosimResult:
    time: np.ndarray
    q: np.ndarray  # host displacements at the communication points, (n + 1, ndof)
    outputs: list  # per bearing: {name: array (n + 1)}
    forces: np.ndarray  # (n + 1, 2 nb): bearing forces on the journals at t_c
    fmu_steps: int


def cosimulate(host: LinearHost, bearings: list, z0, t_end: float, h: float, scheme: str = "corrected",
               iterations: int = 0, speed=None, record=("sensor.ay",), progress=None) -> CosimResult:
    """Runs the host coupled to `bearings` (BearingInstance, one per host journal) from t = 0 to
    t_end with communication step h. `speed(t)`: shaft speed set on every bearing at each
    communication point (held over the step), or None to leave it at its start value.
    `progress(t, t_end)`: called at t = 0 and then every 5 % of the run, or None."""
    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    stepper = HostStepper(host)
    S = stepper.S
    n_dof, nb = host.n, len(bearings)
    n = int(round(t_end / h))
    z = np.array(z0, dtype=float)
    qs = np.empty((n + 1, n_dof))
    forces = np.empty((n + 1, 2 * nb))
    outs = [{name: np.empty(n + 1) for name in record} for _ in bearings]
    g = np.zeros(2 * nb)  # force rate not explained by the journal motion (corrected scheme)
    prev = None  # (f_c, x_c, K_c) of the previous step
    g_last = np.zeros(2 * nb)
    fmu_steps = 0

    def read_forces(x, v):
        f = np.empty(2 * nb)
        for b, br in enumerate(bearings):
            br.set_journal(x[2 * b:2 * b + 2], v[2 * b:2 * b + 2])
            f[2 * b:2 * b + 2] = br.force()
        return f

    def step_fmus(t, x, v):
        for b, br in enumerate(bearings):
            br.set_journal(x[2 * b:2 * b + 2], v[2 * b:2 * b + 2])
            br.fmu.doStep(t, h)

    every = max(1, n // 20)
    for c in range(n + 1):
        t = c * h
        if progress is not None and c % every == 0:
            progress(t, t_end)
        q, qd = z[:n_dof], z[n_dof:]
        x, v = S @ q, S @ qd
        if speed is not None:
            w = speed(t)
            for br in bearings:
                br.fmu.setReal(br.vr_speed, [w])
        if scheme == "jacobi-lagged" and c > 0:
            f = np.concatenate([br.force() for br in bearings])  # before the inputs are set
            for b, br in enumerate(bearings):
                br.set_journal(x[2 * b:2 * b + 2], v[2 * b:2 * b + 2])
        else:
            f = read_forces(x, v)
        qs[c] = q
        forces[c] = f
        for b, br in enumerate(bearings):
            for name, val in zip(record, br.get(record)):
                outs[b][name][c] = val
        if c == n:
            break
        if scheme in ("jacobi", "jacobi-lagged"):
            step_fmus(t, x, v)
            z = stepper.step(z, t, h, f, np.zeros(2 * nb))
        elif scheme == "gauss-seidel":
            z = stepper.step(z, t, h, f, np.zeros(2 * nb))
            step_fmus(t, x, (S @ z[:n_dof] - x) / h)
        else:
            Kb = np.zeros((2 * nb, 2 * nb))
            for b, br in enumerate(bearings):
                Kb[2 * b:2 * b + 2, 2 * b:2 * b + 2] = br.stiffness()
            if prev is not None:
                f_p, x_p, K_p, h_p = prev
                # the force change of the last step not explained by the journal motion, as a
                # rate at its midpoint; extrapolated linearly to the midpoint of this step
                g_new = (f - f_p - K_p @ (x - x_p)) / h_p
                g = g_new + (g_new - g_last) * (h / h_p) if c > 1 else g_new
                g_last = g_new
            a0 = f - Kb @ x
            z1 = stepper.step(z, t, h, a0, g, Kb)
            for _ in range(iterations):
                x1 = S @ z1[:n_dof]
                states = [br.fmu.getFMUstate() for br in bearings]
                step_fmus(t, x, (x1 - x) / h)
                fmu_steps += 1
                f_end = read_forces(x1, (x1 - x) / h)
                for br, st in zip(bearings, states):
                    br.fmu.setFMUstate(st)
                    br.fmu.freeFMUstate(st)
                a1 = (f_end - f) / h - Kb @ (x1 - x) / h
                z1 = stepper.step(z, t, h, a0, a1, Kb)
            prev = (f, x, Kb, h)
            z = z1
            step_fmus(t, x, (S @ z[:n_dof] - x) / h)
        fmu_steps += 1
    return CosimResult(np.arange(n + 1) * h, qs, outs, forces, fmu_steps)


def rigid_race_host(mass=1.507, stiffness=1.47e5, damping=1376.8, load=(0.0, 50.0)):
    """The chapter's inner race + shaft as a host model: one rigid body (x, y) on the centring
    spring k_i, c_i, loaded by a constant force (docs/model.md eq. 3.1 without the contact)."""
    I2 = np.eye(2)
    return LinearHost(M=mass * I2, C=damping * I2, K=stiffness * I2, journals=[(0, 1)],
                      force=lambda t: np.asarray(load, dtype=float), names=["x", "y"])


def rel_rms(a, b):
    """Relative RMS error of a against the reference b."""
    return float(np.sqrt(np.mean((a - b) ** 2)) / np.sqrt(np.mean(b ** 2)))
