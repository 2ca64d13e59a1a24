//! The constant linear part A of the bearing's equations of motion (docs/model.md §1): the
//! springs and dampers of the shaft (rig only), the housing and the resonator, with the state
//! layouts of `bearing::dynamics`. The exponential integrator (`solver.method = exponential`)
//! integrates ẏ = A y exactly and approximates only the rest, f − A y: the Hertz forces, the
//! load and the unbalance. Both axes alike; quadrature rows and columns are zero.

use crate::bearing::dynamics::{BodyProps, Structure};
use crate::solver::{LinearPart, Watched};

/// The sensor accelerations are watched by the error control besides the states: the healthy
/// signal (≈ 5e-5 m/s² RMS) is ≈ 6e-15 m of resonator motion against the housing, a hundred
/// times below the displacements' absolute tolerance, and unwatched the step's approximated
/// forcing rang the resonator at 25 % of that signal (docs/model.md §7). Their relative
/// tolerance per step is 100 rtol (5e-5 at the default): the resonator forgets an error within
/// ≈ 1/(ζω) = 0.2 ms, a few steps, so the per-step error is about the signal's (100 gave
/// 2.0e-4 healthy, 300 3.2e-4, 1000 7.8e-4 at rtol 5e-7, 0.2 s).
const SENSOR_REL_TOL_PER_RTOL: f64 = 50.0;
/// ...and their absolute tolerance per unit of rtol (m/s²), as the velocities' 1e-2 m/s: a floor
/// for the instants both ends of a step are near a zero of the signal.
const SENSOR_ABS_TOL_PER_RTOL: f64 = 1e-2;

/// Positions of the outer race and the resonator, then their velocities, of one axis.
struct Housing {
    pos_o: usize,
    pos_r: usize,
    vel_o: usize,
    vel_r: usize,
}

/// m_o ẍ_o = −k_o x_o − c_o ẋ_o + k_r (x_r − x_o) + c_r (ẋ_r − ẋ_o) and
/// m_r ẍ_r = −k_r (x_r − x_o) − c_r (ẋ_r − ẋ_o), written into `a`.
fn housing<const N: usize>(a: &mut [[f64; N]; N], h: &Housing, o: &BodyProps, r: &BodyProps) {
    a[h.pos_o][h.vel_o] = 1.0;
    a[h.pos_r][h.vel_r] = 1.0;
    let (io, ir) = (1.0 / o.mass, 1.0 / r.mass);
    a[h.vel_o][h.pos_o] = -(o.stiffness + r.stiffness) * io;
    a[h.vel_o][h.pos_r] = r.stiffness * io;
    a[h.vel_o][h.vel_o] = -(o.damping + r.damping) * io;
    a[h.vel_o][h.vel_r] = r.damping * io;
    a[h.vel_r][h.pos_o] = r.stiffness * ir;
    a[h.vel_r][h.pos_r] = -r.stiffness * ir;
    a[h.vel_r][h.vel_o] = r.damping * ir;
    a[h.vel_r][h.vel_r] = -r.damping * ir;
}

/// The sensor's acceleration ÿ_r = −[c_r (ẏ_r − ẏ_o) + k_r (y_r − y_o)] / m_r of one axis as
/// a functional of the state, watched by the error control.
fn sensor<const N: usize>(h: &Housing, r: &BodyProps, rtol: f64) -> Watched<N> {
    let mut weights = [0.0; N];
    let ir = 1.0 / r.mass;
    weights[h.pos_o] = r.stiffness * ir;
    weights[h.pos_r] = -r.stiffness * ir;
    weights[h.vel_o] = r.damping * ir;
    weights[h.vel_r] = -r.damping * ir;
    Watched {
        weights,
        abs_tol: SENSOR_ABS_TOL_PER_RTOL * rtol,
        rel_tol: SENSOR_REL_TOL_PER_RTOL * rtol,
    }
}

/// A of the rig, [x_i, y_i, x_o, y_o, x_r, y_r, velocities, quadratures…]: the inner race on
/// its support, the housing with its resonator; the sensor watched at tolerance `rtol`.
pub fn rig<const N: usize>(s: &Structure, rtol: f64) -> LinearPart<N> {
    let mut a = [[0.0; N]; N];
    let mut watched = vec![];
    let i = &s.inner;
    for axis in 0..2 {
        a[axis][6 + axis] = 1.0;
        a[6 + axis][axis] = -i.stiffness / i.mass;
        a[6 + axis][6 + axis] = -i.damping / i.mass;
        let h = Housing {
            pos_o: 2 + axis,
            pos_r: 4 + axis,
            vel_o: 8 + axis,
            vel_r: 10 + axis,
        };
        housing(&mut a, &h, &s.outer, &s.resonator);
        watched.push(sensor(&h, &s.resonator, rtol));
    }
    LinearPart { matrix: a, watched }
}

/// A of the force element, [x_o, y_o, x_r, y_r, velocities, quadratures…], the sensor watched.
pub fn element<const N: usize>(s: &Structure, rtol: f64) -> LinearPart<N> {
    let mut a = [[0.0; N]; N];
    let mut watched = vec![];
    for axis in 0..2 {
        let h = Housing {
            pos_o: axis,
            pos_r: 2 + axis,
            vel_o: 4 + axis,
            vel_r: 6 + axis,
        };
        housing(&mut a, &h, &s.outer, &s.resonator);
        watched.push(sensor(&h, &s.resonator, rtol));
    }
    LinearPart { matrix: a, watched }
}
