#!/usr/bin/env python3
"""Independent NumPy/SciPy reference implementation ("oracle") of the RollingBearing model.

Implements docs/model.md sections 1-4 with the section 5 defaults:

* six degrees of freedom (inner race + shaft, outer race + housing, unit resonator; x and y),
* Hertz contact of N_b balls, K from geometry and material with exact elliptic integrals,
* localized faults (outer race, inner race, ball) with the geometric depth limit and the
  rectangular (default) or ball_path profile,
* slip OFF (phi_slip = 0): this oracle is meant for sample-by-sample comparisons,
* constant shaft speed and constant load, so the angles are exact linear functions of time,
* start at rest in the static equilibrium solved with the fault as it stands at t = 0,
* integration with scipy.integrate.solve_ivp (DOP853), piecewise between the exact spall
  entry/exit times, so that every discontinuity of the right-hand side is a step boundary.

It was written from the project's original specification (now docs/model.md and docs/interface.md) only, without reading the project's Rust sources.

Command line::

    python tests/python/reference_model.py --case OR3 --duration 0.2 --out ref.csv
"""
from __future__ import annotations

import argparse
import math
import sys
import time as _time
from dataclasses import dataclass, field, replace

import numpy as np
from scipy.integrate import DOP853, RK45, solve_ivp
from scipy.special import ellipe, ellipk
from scipy.optimize import brentq

TWO_PI = 2.0 * math.pi

# Output columns, named as in docs/interface.md.
OUTPUTS = (
    "sensor.ay", "sensor.ax",
    "inner.x", "inner.y", "outer.x", "outer.y", "resonator.x", "resonator.y",
    "contact.fx", "contact.fy", "contact.max_ball_load", "contact.loaded_balls", "cage.angle",
)


# --------------------------------------------------------------------------------------------
# Parameters
# --------------------------------------------------------------------------------------------
@dataclass
class Params:
    # bearing (1204, one row carrying the whole load)
    n_balls: int = 12
    pitch_diameter: float = 34.44e-3
    ball_diameter: float = 7.12e-3
    contact_angle: float = 0.0
    radial_clearance: float = 0.0
    inner_groove_curvature: float = 0.52
    outer_raceway: str = "spherical"  # or "groove"
    outer_groove_curvature: float = 0.53
    # material
    youngs_modulus: float = 2.08e11
    poisson_ratio: float = 0.3
    # contact
    contact_stiffness: float = 0.0  # 0 = from geometry
    contact_exponent: float = 1.5
    # bodies
    inner_mass: float = 1.507
    inner_stiffness: float = 1.47e5
    inner_damping: float = 1376.8
    outer_mass: float = 1.043
    outer_stiffness: float = 3.13e8
    outer_damping: float = 2210.7
    resonator_mass: float = 1.0
    resonator_stiffness: float = 4.535e9
    resonator_damping: float = 4812.0
    # fault
    fault_location: str = "none"  # none | outer_race | inner_race | ball
    fault_width: float = 1.0e-3
    fault_depth: float = 0.75e-3
    fault_angle: float = math.pi / 2
    fault_ball: int = 1  # 1-based
    fault_profile: str = "rectangular"  # or "ball_path"
    # operating point (constant)
    shaft_speed: float = TWO_PI * 25.0
    load_x: float = 0.0
    load_y: float = 50.0
    unbalance_mass_eccentricity: float = 0.0
    # initial cage position phi_0 (docs/model.md: 0); used by the "straddling" check
    phi0: float = 0.0


CASES = {
    "healthy": dict(fault_location="none"),
    "OR1": dict(fault_location="outer_race", fault_width=0.5e-3, fault_depth=0.3e-3),
    "OR2": dict(fault_location="outer_race", fault_width=0.75e-3, fault_depth=0.5e-3),
    "OR3": dict(fault_location="outer_race", fault_width=1.0e-3, fault_depth=0.75e-3),
    "IR1": dict(fault_location="inner_race", fault_width=0.5e-3, fault_depth=0.3e-3),
    "IR2": dict(fault_location="inner_race", fault_width=0.75e-3, fault_depth=0.5e-3),
    "IR3": dict(fault_location="inner_race", fault_width=1.0e-3, fault_depth=0.75e-3),
    "BALL": dict(fault_location="ball", fault_width=0.5e-3, fault_depth=0.5e-3),
}

PRESETS = {
    "default": dict(),
    "chapter": dict(resonator_stiffness=8.88e9, resonator_damping=9424.8),
}


def case_params(case: str = "healthy", preset: str = "default", **overrides) -> Params:
    if case not in CASES:
        raise ValueError(f"unknown case {case!r}; expected one of {', '.join(CASES)}")
    kw = dict(PRESETS[preset])
    kw.update(CASES[case])
    kw.update(overrides)
    return Params(**kw)


# --------------------------------------------------------------------------------------------
# Hertz contact constant from geometry (Harris / Hamrock), exact elliptic integrals
# --------------------------------------------------------------------------------------------
def _ellipticity_exact(rx: float, ry: float):
    """Ellipticity kappa = a/b and complete elliptic integrals (F first kind, E second kind)
    of a point contact with effective radii rx (rolling direction) and ry (transverse).

    kappa solves  F(rho) = [(k^2 + 1) E(m) - 2 K(m)] / [(k^2 - 1) E(m)],  m = 1 - 1/k^2,
    with the curvature difference F(rho) = |1/rx - 1/ry| / (1/rx + 1/ry)  (Harris)."""
    a, b = 1.0 / rx, 1.0 / ry
    frho = abs(a - b) / (a + b)
    if frho < 1e-14:
        return 1.0, math.pi / 2, math.pi / 2
    def g(k):
        m = 1.0 - 1.0 / (k * k)
        return ((k * k + 1.0) * ellipe(m) - 2.0 * ellipk(m)) / ((k * k - 1.0) * ellipe(m)) - frho
    # the major axis lies along the direction of the larger effective radius
    ratio = max(rx, ry) / min(rx, ry)
    kappa = brentq(g, 1.0 + 1e-9, 10.0 * ratio + 10.0, xtol=1e-15, rtol=1e-15, maxiter=200)
    m = 1.0 - 1.0 / (kappa * kappa)
    return kappa, float(ellipk(m)), float(ellipe(m))


def _ellipticity_hamrock_brewe(rx: float, ry: float):
    if ry < rx:
        rx, ry = ry, rx
    kappa = 1.0339 * (ry / rx) ** 0.636
    E = 1.0003 + 0.5968 * rx / ry
    F = 1.5277 + 0.6023 * math.log(ry / rx)
    return kappa, F, E


def hertz_constants(p: Params, method: str = "exact"):
    """Return (K_i, K_o, K) in N/m^1.5 for the ball contacts of p (docs/model.md §3)."""
    Db, Dp, alpha = p.ball_diameter, p.pitch_diameter, p.contact_angle
    gam = Db * math.cos(alpha) / Dp
    Eprime = p.youngs_modulus / (1.0 - p.poisson_ratio ** 2)
    ell = _ellipticity_exact if method == "exact" else _ellipticity_hamrock_brewe

    def k_of(rho_x: float, rho_y: float) -> float:
        # rho_x, rho_y: curvature sums in rolling / transverse planes (1/m)
        sum_rho = rho_x + rho_y
        R = 1.0 / sum_rho
        kappa, F, E = ell(1.0 / rho_x, 1.0 / rho_y)
        return math.pi * kappa * Eprime * math.sqrt(2.0 * E * R / 9.0) / F ** 1.5

    Rb = Db / 2.0
    # inner: ball (2/Db both planes) on a convex race (rolling) with a concave groove (transverse)
    rho_ix = 2.0 / Db + (2.0 / Db) * gam / (1.0 - gam)
    rho_iy = 2.0 / Db - 1.0 / (p.inner_groove_curvature * Db)
    Ki = k_of(rho_ix, rho_iy)
    if p.outer_raceway == "spherical":
        Rs = Dp / (2.0 * math.cos(alpha)) + Db / 2.0
        rho = 1.0 / Rb - 1.0 / Rs  # each plane; circular contact
        Ko = math.pi * Eprime * math.sqrt(2.0 * (math.pi / 2) * (1.0 / (2.0 * rho)) / 9.0) / (math.pi / 2) ** 1.5
    elif p.outer_raceway == "groove":
        rho_ox = 2.0 / Db - (2.0 / Db) * gam / (1.0 + gam)
        rho_oy = 2.0 / Db - 1.0 / (p.outer_groove_curvature * Db)
        Ko = k_of(rho_ox, rho_oy)
    else:
        raise ValueError(f"outer_raceway must be spherical or groove, not {p.outer_raceway!r}")
    n = 1.5
    K = ((1.0 / Ki) ** (1.0 / n) + (1.0 / Ko) ** (1.0 / n)) ** (-n)
    return Ki, Ko, K


def contact_stiffness(p: Params) -> float:
    if p.contact_stiffness > 0:
        return p.contact_stiffness
    if abs(p.contact_exponent - 1.5) > 1e-15:
        raise ValueError("contact.exponent != 1.5 requires an explicit contact.stiffness > 0")
    return hertz_constants(p)[2]


# --------------------------------------------------------------------------------------------
# Kinematics and frequencies
# --------------------------------------------------------------------------------------------
def kinematics(p: Params):
    """(omega_c, omega_spin) for constant shaft speed (docs/model.md §2)."""
    gam = p.ball_diameter / p.pitch_diameter * math.cos(p.contact_angle)
    ws = p.shaft_speed
    wc = 0.5 * ws * (1.0 - gam)
    wspin = ws * p.pitch_diameter / (2.0 * p.ball_diameter) * (1.0 - gam * gam)
    return wc, wspin


def frequencies(p: Params):
    gam = p.ball_diameter / p.pitch_diameter * math.cos(p.contact_angle)
    fs = p.shaft_speed / TWO_PI
    return dict(
        ftf=fs / 2 * (1 - gam),
        bpfo=fs * p.n_balls / 2 * (1 - gam),
        bpfi=fs * p.n_balls / 2 * (1 + gam),
        bsf=fs / 2 * p.pitch_diameter / p.ball_diameter * (1 - gam * gam),
    )


def _wrap_pi(a):
    """Wrap to [-pi, pi)."""
    return (np.asarray(a) + math.pi) % TWO_PI - math.pi


# --------------------------------------------------------------------------------------------
# Faults (docs/model.md §4)
# --------------------------------------------------------------------------------------------
@dataclass
class FaultGeometry:
    location: str
    half_width_angle: float = 0.0   # half angular width on the carrying surface (rad)
    depth: float = 0.0              # effective depth (outer race / inner race spall)
    depth_in: float = 0.0           # ball spall: depth felt at the inner race
    depth_out: float = 0.0          # ball spall: depth felt at the outer race
    radius: float = 0.0             # radius of the carrying surface (for ball_path arc length)
    curv_in: float = 0.0            # ball_path: 1/R_b + 1/r_i
    curv_out: float = 0.0           # ball_path: 1/R_b - 1/r_o


def fault_geometry(p: Params) -> FaultGeometry:
    loc = p.fault_location
    if loc == "none":
        return FaultGeometry("none")
    Db, Dp = p.ball_diameter, p.pitch_diameter
    W, D = p.fault_width, p.fault_depth
    if not (0.0 < W < Db):
        raise ValueError(f"fault.width must be in (0, D_b = {Db}), got {W}")
    if not D > 0:
        raise ValueError("fault.depth must be > 0")
    Rb = Db / 2.0
    ro, ri = (Dp + Db) / 2.0, (Dp - Db) / 2.0
    x = W / 2.0
    Cdr = Rb - math.sqrt(Rb * Rb - x * x)
    Cdo = ro - math.sqrt(ro * ro - x * x)
    Cdi = ri - math.sqrt(ri * ri - x * x)
    cin, cout = 1.0 / Rb + 1.0 / ri, 1.0 / Rb - 1.0 / ro
    if loc == "outer_race":
        return FaultGeometry(loc, x / ro, min(D, Cdr - Cdo), radius=ro, curv_out=cout)
    if loc == "inner_race":
        return FaultGeometry(loc, x / ri, min(D, Cdr + Cdi), radius=ri, curv_in=cin)
    if loc == "ball":
        if not 1 <= p.fault_ball <= p.n_balls:
            raise ValueError("fault.ball out of range")
        return FaultGeometry(loc, x / Rb, depth_in=min(D, Cdr + Cdi), depth_out=min(D, Cdr - Cdo),
                             radius=Rb, curv_in=cin, curv_out=cout)
    raise ValueError(f"unknown fault location {loc!r}")


class FaultModel:
    """Spall depth felt by each ball, and the exact times at which the felt depth switches.

    All angles are linear in t (constant speed, slip off): the relative angle between ball j and
    the spall centre is  a_j(t) = a_j0 + rate * t  (for the ball spall, the spin angle)."""

    def __init__(self, p: Params):
        self.p = p
        self.g = fault_geometry(p)
        wc, wspin = kinematics(p)
        ws = p.shaft_speed
        nb = p.n_balls
        offs = p.phi0 + TWO_PI * np.arange(nb) / nb
        loc = self.g.location
        if loc == "outer_race":
            # ball angle minus fixed spall centre
            self.a0 = offs - p.fault_angle
            self.rate = wc
            self.centres = (0.0,)
        elif loc == "inner_race":
            # ball angle minus rotating spall centre theta_s + phi_d0
            self.a0 = offs - p.fault_angle
            self.rate = wc - ws
            self.centres = (0.0,)
        elif loc == "ball":
            k = p.fault_ball - 1
            self.a0 = np.array([0.0])  # theta_b(0) = 0: facing the inner race
            self.ball_index = k
            self.rate = wspin
            self.centres = (0.0, math.pi)  # facing inner race / outer race
        else:
            self.a0 = np.zeros(0)
            self.rate = 0.0
            self.centres = ()

    def breakpoints(self, t0: float, t1: float):
        """Sorted times in (t0, t1) at which some ball enters or leaves a spall window."""
        if self.g.location == "none" or self.rate == 0.0:
            return np.zeros(0)
        hw = self.g.half_width_angle
        out = []
        r = self.rate
        for c in self.centres:
            for edge in (c - hw, c + hw):
                # solve a0 + r t = edge + 2 pi m
                for a0 in np.atleast_1d(self.a0):
                    # t = (edge + 2 pi m - a0) / r  for integer m with t in (t0, t1)
                    lo, hi = sorted(((a0 + r * t0 - edge) / TWO_PI, (a0 + r * t1 - edge) / TWO_PI))
                    for m in range(math.floor(lo), math.ceil(hi) + 1):
                        t = (edge + TWO_PI * m - a0) / r
                        if t0 < t < t1:
                            out.append(t)
        return np.array(sorted(out))

    def state(self, t: float):
        """Membership on the smooth piece containing t (call with a piece's midpoint).

        Returns (mask, kind) where mask[j] is True when ball j is inside a window and kind[j]
        tells which window: 0 = race spall / ball spall facing the inner race, 1 = ball spall
        facing the outer race."""
        nb = self.p.n_balls
        mask = np.zeros(nb, dtype=bool)
        kind = np.zeros(nb, dtype=int)
        if self.g.location == "none":
            return mask, kind
        hw = self.g.half_width_angle
        if self.g.location in ("outer_race", "inner_race"):
            rel = _wrap_pi(self.a0 + self.rate * t)
            mask[:] = np.abs(rel) < hw
        else:
            th = self.rate * t
            k = self.ball_index
            if abs(_wrap_pi(th)) < hw:
                mask[k] = True
                kind[k] = 0
            elif abs(_wrap_pi(th - math.pi)) < hw:
                mask[k] = True
                kind[k] = 1
        return mask, kind

    def depth_function(self, mask, kind):
        """A function t -> depth array (beta_j C_d) valid on the piece with this membership."""
        nb = self.p.n_balls
        g = self.g
        depth = np.zeros(nb)
        if not mask.any():
            return (lambda t: depth), False
        if g.location == "ball":
            d_in, d_out = g.depth_in, g.depth_out
        else:
            d_in = d_out = g.depth
        const = np.where(kind == 0, d_in, d_out) * mask
        if self.p.fault_profile == "rectangular":
            return (lambda t: const), False
        if self.p.fault_profile != "ball_path":
            raise ValueError(f"unknown fault.profile {self.p.fault_profile!r}")
        # ball_path: h(u) = min(C_d, u^2/2 * curv), u arc length from the nearer edge
        hw = g.half_width_angle
        R = g.radius
        if g.location == "outer_race":
            curv = np.full(nb, g.curv_out)
        elif g.location == "inner_race":
            curv = np.full(nb, g.curv_in)
        else:
            curv = np.where(kind == 0, g.curv_in, g.curv_out)
        centre = np.array(self.centres)[kind] if g.location == "ball" else np.zeros(nb)
        idx = np.nonzero(mask)[0]
        a0 = np.atleast_1d(self.a0)
        rate = self.rate

        def f(t):
            d = np.zeros(nb)
            if g.location == "ball":
                rel = _wrap_pi(rate * t - centre[idx])
            else:
                rel = _wrap_pi(a0[idx] + rate * t)
            u = R * np.maximum(hw - np.abs(rel), 0.0)
            d[idx] = np.minimum(const[idx], 0.5 * u * u * curv[idx])
            return d
        return f, True


# --------------------------------------------------------------------------------------------
# The model
# --------------------------------------------------------------------------------------------
class RollingBearing:
    def __init__(self, p: Params):
        self.p = p
        self.K = contact_stiffness(p)
        self.n = p.contact_exponent
        self.wc, self.wspin = kinematics(p)
        nb = p.n_balls
        offs = p.phi0 + TWO_PI * np.arange(nb) / nb
        self.c0, self.s0 = np.cos(offs), np.sin(offs)
        self.fault = FaultModel(p)
        self.g = p.radial_clearance

    # ---- geometry of contact ----
    def ball_angles(self, t: float):
        return self.p.phi0 + self.wc * t + TWO_PI * np.arange(self.p.n_balls) / self.p.n_balls

    def cos_sin(self, t: float):
        c, s = math.cos(self.wc * t), math.sin(self.wc * t)
        return c * self.c0 - s * self.s0, s * self.c0 + c * self.s0

    def ball_loads(self, t, dx, dy, depth):
        cp, sp = self.cos_sin(t)
        delta = dx * cp + dy * sp - self.g - depth
        dpos = np.maximum(delta, 0.0)
        Q = self.K * dpos ** self.n
        return Q, delta, cp, sp

    def contact_force(self, t, dx, dy, depth):
        Q, delta, cp, sp = self.ball_loads(t, dx, dy, depth)
        return float(Q @ cp), float(Q @ sp), Q, delta

    def external_load(self, t):
        p = self.p
        fx, fy = p.load_x, p.load_y
        if p.unbalance_mass_eccentricity:
            ws = p.shaft_speed
            th = ws * t
            fu = p.unbalance_mass_eccentricity * ws * ws
            fx += fu * math.cos(th)
            fy += fu * math.sin(th)
        return fx, fy

    # ---- static equilibrium ----
    def static_equilibrium(self, t: float = 0.0, depth=None):
        """Bodies at rest with the constant load; returns (state vector, info dict)."""
        p = self.p
        if depth is None:
            mask, kind = self.fault.state(t + 1e-12)
            depth = self.fault.depth_function(mask, kind)[0](t)
        Fx, Fy = p.load_x, p.load_y
        ki, ko = p.inner_stiffness, p.outer_stiffness
        cp, sp = self.cos_sin(t)
        K, n = self.K, self.n

        def res_jac(d):
            delta = d[0] * cp + d[1] * sp - self.g - depth
            dpos = np.maximum(delta, 0.0)
            Q = K * dpos ** n
            dQ = n * K * dpos ** (n - 1.0)
            f = np.array([Q @ cp, Q @ sp])
            J = np.array([[dQ @ (cp * cp), dQ @ (cp * sp)], [dQ @ (cp * sp), dQ @ (sp * sp)]])
            # d = xi - xo = (F - f)/ki - f/ko
            r = d - ((np.array([Fx, Fy]) - f) / ki - f / ko)
            Jr = np.eye(2) + J * (1.0 / ki + 1.0 / ko)
            return r, Jr, f

        Fm = math.hypot(Fx, Fy)
        if Fm == 0.0 and self.g == 0.0:
            d = np.zeros(2)
        else:
            # guess: Stribeck peak load on the ball closest to the load direction
            dir_ = np.array([Fx, Fy]) / Fm if Fm > 0 else np.array([0.0, 1.0])
            d = dir_ * ((4.37 * Fm / p.n_balls / K) ** (1.0 / n) + self.g + 1e-9)
        for it in range(200):
            r, J, f = res_jac(d)
            step = np.linalg.solve(J, r)
            # damped Newton (the force is only C^1 at contact onset)
            lam = 1.0
            nr = np.linalg.norm(r)
            while lam > 1e-6:
                r2 = res_jac(d - lam * step)[0]
                if np.linalg.norm(r2) < nr or nr == 0:
                    break
                lam *= 0.5
            d = d - lam * step
            if np.linalg.norm(lam * step) < 1e-22:
                break
        r, J, f = res_jac(d)
        xo, yo = f[0] / ko, f[1] / ko
        xi, yi = xo + d[0], yo + d[1]
        y0 = np.array([xi, yi, xo, yo, xo, yo, 0, 0, 0, 0, 0, 0], dtype=float)
        Q, delta, _, _ = self.ball_loads(t, d[0], d[1], depth)
        info = dict(d=d, f=f, Q=Q, delta=delta, residual=float(np.linalg.norm(r)),
                    fraction_through_bearing=(float(np.hypot(*f)) / Fm if Fm else float("nan")))
        return y0, info

    # ---- linearised modes ----
    def linear_modes(self, t: float = 0.0, damped: bool = False):
        """Natural frequencies (Hz) of the model linearised about the static equilibrium."""
        p = self.p
        y0, info = self.static_equilibrium(t)
        cp, sp = self.cos_sin(t)
        delta = info["delta"]
        dQ = self.n * self.K * np.maximum(delta, 0.0) ** (self.n - 1.0)
        Kc = np.array([[dQ @ (cp * cp), dQ @ (cp * sp)], [dQ @ (cp * sp), dQ @ (sp * sp)]])
        M = np.diag([p.inner_mass] * 2 + [p.outer_mass] * 2 + [p.resonator_mass] * 2)
        Ks = np.zeros((6, 6))
        Cs = np.zeros((6, 6))
        I2 = np.eye(2)
        ii, oo, rr = slice(0, 2), slice(2, 4), slice(4, 6)
        for mat, (ci, co, cr) in ((Ks, (p.inner_stiffness, p.outer_stiffness, p.resonator_stiffness)),
                                  (Cs, (p.inner_damping, p.outer_damping, p.resonator_damping))):
            mat[ii, ii] += ci * I2
            mat[oo, oo] += (co + cr) * I2
            mat[oo, rr] -= cr * I2
            mat[rr, oo] -= cr * I2
            mat[rr, rr] += cr * I2
        Ks[ii, ii] += Kc
        Ks[ii, oo] -= Kc
        Ks[oo, ii] -= Kc
        Ks[oo, oo] += Kc
        if not damped:
            w2 = np.linalg.eigvals(np.linalg.solve(M, Ks))
            return np.sort(np.sqrt(np.abs(w2.real))) / TWO_PI
        A = np.zeros((12, 12))
        A[:6, 6:] = np.eye(6)
        A[6:, :6] = -np.linalg.solve(M, Ks)
        A[6:, 6:] = -np.linalg.solve(M, Cs)
        lam = np.linalg.eigvals(A)
        return np.sort(np.abs(lam.imag[lam.imag > 0])) / TWO_PI

    # ---- dynamics ----
    def make_rhs(self, depth_fn):
        p = self.p
        mi, mo, mr = p.inner_mass, p.outer_mass, p.resonator_mass
        ki, ci = p.inner_stiffness, p.inner_damping
        ko, co = p.outer_stiffness, p.outer_damping
        kr, cr = p.resonator_stiffness, p.resonator_damping
        K, n, g = self.K, self.n, self.g
        wc = self.wc
        c0, s0 = self.c0, self.s0
        ext = self.external_load
        cos, sin = math.cos, math.sin
        maximum = np.maximum
        const_depth = depth_fn(0.0)
        varying = getattr(depth_fn, "varying", False)
        offset = g + const_depth

        CS0 = np.vstack([c0, s0])  # 2 x N_b
        sqrt = np.sqrt
        array = np.array
        general_n = n != 1.5
        unbalanced = p.unbalance_mass_eccentricity != 0.0
        F0x, F0y = p.load_x, p.load_y

        def rhs(t, s):
            xi, yi, xo, yo, xr, yr, vxi, vyi, vxo, vyo, vxr, vyr = s.tolist()
            th = wc * t
            c, sn = cos(th), sin(th)
            dx, dy = xi - xo, yi - yo
            # delta_j = dx cos(phi_j) + dy sin(phi_j) - g - depth_j,  phi_j = th + offset_j
            a, b = dx * c + dy * sn, dy * c - dx * sn
            if varying:
                delta = a * c0 + b * s0 - (g + depth_fn(t))
            else:
                delta = a * c0 + b * s0 - offset
            d = maximum(delta, 0.0)
            Q = K * d ** n if general_n else K * (d * sqrt(d))
            u0, u1 = (CS0 @ Q).tolist()
            fx = c * u0 - sn * u1
            fy = sn * u0 + c * u1
            if unbalanced:
                Fx, Fy = ext(t)
            else:
                Fx, Fy = F0x, F0y
            axr = -(cr * (vxr - vxo) + kr * (xr - xo)) / mr
            ayr = -(cr * (vyr - vyo) + kr * (yr - yo)) / mr
            return array([
                vxi, vyi, vxo, vyo, vxr, vyr,
                (Fx - ci * vxi - ki * xi - fx) / mi,
                (Fy - ci * vyi - ki * yi - fy) / mi,
                (fx - (co + cr) * vxo - (ko + kr) * xo + kr * xr + cr * vxr) / mo,
                (fy - (co + cr) * vyo - (ko + kr) * yo + kr * yr + cr * vyr) / mo,
                axr, ayr,
            ])
        return rhs

    def simulate(self, duration: float, fs: float = 51200.0, rtol: float = 1e-9,
                 atol_pos: float = 1e-15, atol_vel: float = 1e-11, max_step: float | None = None,
                 method: str = "DOP853", driver: str = "stepper", stats: dict | None = None):
        """Integrate from the static equilibrium at t = 0; return (t, dict of output arrays).

        The right-hand side is smooth between consecutive spall entry/exit times (computed
        from the angles), so the run is split into pieces at those times and each piece is
        integrated on its own with the ball-in-spall membership fixed.

        driver="stepper" (default) drives scipy's DOP853/RK45 stepper so that every step ends
        exactly on the next sample time or breakpoint: the samples are step end points, not
        interpolated, and no dense output is needed. driver="solve_ivp" calls solve_ivp per
        piece with t_eval (dense-output interpolation); both agree (see the tests)."""
        if max_step is None:
            max_step = 1.0 / 51200.0
        nsamp = int(round(duration * fs)) + 1
        t_out = np.arange(nsamp) / fs
        t_end = t_out[-1]
        y, _ = self.static_equilibrium(0.0)
        atol = np.array([atol_pos] * 6 + [atol_vel] * 6)
        bps = self.fault.breakpoints(0.0, t_end)
        edges = np.concatenate([[0.0], bps, [t_end]])
        Y = np.empty((nsamp, 12))
        depth_at = np.zeros((nsamp, self.p.n_balls))
        nfev = 0
        nsteps = 0
        Y[0] = y
        k = 1  # next sample index to fill (sample 0 is the initial state)
        h = None
        solver_cls = {"DOP853": DOP853, "RK45": RK45}[method]
        for a, b in zip(edges[:-1], edges[1:]):
            if b <= a:
                continue
            mask, kind = self.fault.state(0.5 * (a + b))
            fn, varying = self.fault.depth_function(mask, kind)
            fn.varying = varying  # type: ignore[attr-defined]
            rhs = self.make_rhs(fn)
            if k == 1:
                depth_at[0] = fn(0.0)
            k1 = k
            while k1 < nsamp and t_out[k1] <= b:
                k1 += 1
            if driver == "solve_ivp":
                te = t_out[k:k1]
                sol = solve_ivp(rhs, (a, b), y, method=method, t_eval=te if len(te) else None,
                                rtol=rtol, atol=atol, max_step=max_step, dense_output=True)
                if sol.status != 0:
                    raise RuntimeError(f"integration failed on [{a}, {b}]: {sol.message}")
                nfev += sol.nfev
                if len(te):
                    Y[k:k1] = sol.sol(te).T
                y = sol.sol(b)
            else:
                targets = list(t_out[k:k1])
                if not targets or targets[-1] < b:
                    targets.append(b)
                first = targets[0]
                # max_step a hair above the sample spacing: a full step then overshoots the
                # next sample and is cut exactly onto it (no sliver steps from rounding).
                solver = solver_cls(rhs, a, y, first, rtol=rtol, atol=atol,
                                    max_step=max_step * (1.0 + 1e-9),
                                    first_step=None if h is None else min(h, first - a))
                i = k
                for tt in targets:
                    if tt > solver.t_bound:
                        # move the bound on: the stepper then ends a step exactly on tt
                        solver.t_bound = tt
                        solver.status = "running"
                    while solver.status == "running":
                        solver.step()
                        nsteps += 1
                    if solver.status != "finished":
                        raise RuntimeError(f"integration failed at t = {solver.t}")
                    if i < k1 and tt == t_out[i]:
                        Y[i] = solver.y
                        i += 1
                h = solver.h_abs
                nfev += solver.nfev
                y = solver.y
            for i in range(k, k1):
                depth_at[i] = fn(t_out[i])
            k = k1
        if stats is not None:
            stats["nfev"] = nfev
            stats["steps"] = nsteps
            stats["pieces"] = len(edges) - 1
        return t_out, self.outputs(t_out, Y, depth_at)

    def outputs(self, t, Y, depth_at):
        p = self.p
        kr, cr, mr = p.resonator_stiffness, p.resonator_damping, p.resonator_mass
        out = {}
        out["sensor.ay"] = -(cr * (Y[:, 11] - Y[:, 9]) + kr * (Y[:, 5] - Y[:, 3])) / mr
        out["sensor.ax"] = -(cr * (Y[:, 10] - Y[:, 8]) + kr * (Y[:, 4] - Y[:, 2])) / mr
        for i, name in enumerate(("inner.x", "inner.y", "outer.x", "outer.y", "resonator.x", "resonator.y")):
            out[name] = Y[:, i].copy()
        phi = self.p.phi0 + self.wc * t[:, None] + TWO_PI * np.arange(p.n_balls)[None, :] / p.n_balls
        dx = (Y[:, 0] - Y[:, 2])[:, None]
        dy = (Y[:, 1] - Y[:, 3])[:, None]
        delta = dx * np.cos(phi) + dy * np.sin(phi) - self.g - depth_at
        Q = self.K * np.maximum(delta, 0.0) ** self.n
        out["contact.fx"] = (Q * np.cos(phi)).sum(axis=1)
        out["contact.fy"] = (Q * np.sin(phi)).sum(axis=1)
        out["contact.max_ball_load"] = Q.max(axis=1)
        out["contact.loaded_balls"] = (delta > 0).sum(axis=1)
        out["cage.angle"] = np.mod(self.wc * t, TWO_PI)
        return out


# --------------------------------------------------------------------------------------------
# Convenience
# --------------------------------------------------------------------------------------------
def run_case(case: str, duration: float, preset: str = "default", fs: float = 51200.0,
             stats: dict | None = None, **kw):
    """Simulate a named case; kw are Params overrides, or simulate() options prefixed 'sim_'."""
    sim = {k[4:]: v for k, v in kw.items() if k.startswith("sim_")}
    pkw = {k: v for k, v in kw.items() if not k.startswith("sim_")}
    model = RollingBearing(case_params(case, preset, **pkw))
    return model.simulate(duration, fs=fs, stats=stats, **sim)


_CACHE: dict = {}


def cached_run(case: str, duration: float, **kw):
    """run_case memoised for the life of the process (one pytest session shares it)."""
    key = (case, float(duration), tuple(sorted(kw.items())))
    if key not in _CACHE:
        st: dict = {}
        t0 = _time.perf_counter()
        t, out = run_case(case, duration, stats=st, **kw)
        st["seconds"] = _time.perf_counter() - t0
        _CACHE[key] = (t, out, st)
    return _CACHE[key]


def sensor_rms(t, y, t_from: float = 0.05, t_to: float | None = None) -> float:
    s = t >= t_from - 1e-12
    if t_to is not None:
        s &= t < t_to - 1e-12
    return float(np.sqrt(np.mean(np.asarray(y)[s] ** 2)))


def burst_intervals(t, y, fs: float = 51200.0, t_from: float = 0.05, band=(8000.0, 22000.0),
                    rel_height: float = 0.3, max_gap: float = 1.5e-3):
    """Entry-exit intervals from the sensor bursts: band-pass the resonance band, take the
    Hilbert envelope, locate its peaks (parabolic refinement) and return the gaps between
    consecutive peaks closer than max_gap (an entry burst followed by its exit burst)."""
    from scipy.signal import butter, find_peaks, hilbert, sosfiltfilt
    s = t >= t_from
    sos = butter(4, band, btype="band", fs=fs, output="sos")
    env = np.abs(hilbert(sosfiltfilt(sos, np.asarray(y)[s])))
    tt = np.asarray(t)[s]
    pk, _ = find_peaks(env, height=rel_height * env.max(), distance=max(1, int(0.15e-3 * fs)))
    pk = pk[(pk > 0) & (pk < len(env) - 1)]
    y0, y1, y2 = env[pk - 1], env[pk], env[pk + 1]
    tp = tt[pk] + 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2) / fs
    gaps = np.diff(tp)
    return gaps[gaps < max_gap]


def write_csv(path: str, t, out, columns=OUTPUTS):
    cols = [out[c] for c in columns]
    data = np.column_stack([t] + cols)
    header = ",".join(("time",) + tuple(columns))
    np.savetxt(path, data, delimiter=",", header=header, comments="", fmt="%.17g")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case", default="healthy", choices=list(CASES))
    ap.add_argument("--preset", default="default", choices=list(PRESETS))
    ap.add_argument("--duration", type=float, default=0.2)
    ap.add_argument("--sample-rate", type=float, default=51200.0)
    ap.add_argument("--profile", choices=("rectangular", "ball_path"), default="rectangular")
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--atol-pos", type=float, default=1e-15)
    ap.add_argument("--atol-vel", type=float, default=1e-11)
    ap.add_argument("--out", default="-")
    a = ap.parse_args(argv)
    st = {}
    t0 = _time.perf_counter()
    t, out = run_case(a.case, a.duration, a.preset, fs=a.sample_rate, stats=st,
                      fault_profile=a.profile, sim_rtol=a.rtol, sim_atol_pos=a.atol_pos,
                      sim_atol_vel=a.atol_vel)
    el = _time.perf_counter() - t0
    write_csv(sys.stdout if a.out == "-" else a.out, t, out)
    print(f"{a.case}: {len(t)} samples, {st['pieces']} pieces, {st['nfev']} RHS evaluations, "
          f"{el:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
