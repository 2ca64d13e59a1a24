//! Static equilibrium (Newton on the contact forces) and the linearised modes about it.

use super::contact::ContactModel;
use super::dynamics::BodyProps;
use nalgebra::{DMatrix, Matrix2, Vector2};

/// Rig equilibrium under a constant load: positions of inner race and housing (the resonator
/// sits on the housing at rest: x_r = x_o).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigEquilibrium {
    /// (x, y) of the inner race (m).
    pub inner: (f64, f64),
    /// (x, y) of the housing and outer race (m), and of the resonator.
    pub outer: (f64, f64),
}

/// Solves g(d) = 0 in two unknowns by damped Newton, with the Jacobian supplied.
fn newton2(
    mut x: Vector2<f64>,
    scale: f64,
    mut residual: impl FnMut(Vector2<f64>) -> (Vector2<f64>, Matrix2<f64>),
) -> Result<Vector2<f64>, String> {
    let (mut r, mut j) = residual(x);
    for _ in 0..200 {
        if r.norm() <= 1e-13 * scale {
            return Ok(x);
        }
        let step = j
            .lu()
            .solve(&(-r))
            .ok_or("singular Jacobian in the static equilibrium")?;
        // Backtrack until the residual decreases: the contact law is only C¹ at δ = 0.
        let mut lambda = 1.0;
        loop {
            let trial = x + step * lambda;
            let (rt, jt) = residual(trial);
            if rt.norm() < r.norm() || lambda < 1e-12 {
                x = trial;
                r = rt;
                j = jt;
                break;
            }
            lambda *= 0.5;
        }
        if (step * lambda).norm() <= 1e-16 * (1.0 + x.norm()) {
            return Ok(x);
        }
    }
    if r.norm() <= 1e-9 * scale {
        Ok(x)
    } else {
        Err(format!(
            "static equilibrium did not converge (residual {:e})",
            r.norm()
        ))
    }
}

/// Initial relative displacement along the load: Stribeck's peak load 5F/Z on one ball.
fn stribeck_guess(contact: &ContactModel, load: Vector2<f64>) -> Vector2<f64> {
    let f = load.norm();
    if f == 0.0 {
        return Vector2::zeros();
    }
    let z = contact.balls.len() as f64;
    let q = 5.0 * f / z;
    let delta =
        (q / contact.law.stiffness).powf(1.0 / contact.law.exponent) + contact.law.clearance_m;
    load / f * delta
}

/// The rig at rest under `load` at time t (with the spall as it stands then).
pub fn rig_equilibrium(
    contact: &ContactModel,
    t: f64,
    inner: &BodyProps,
    outer: &BodyProps,
    load: (f64, f64),
) -> Result<RigEquilibrium, String> {
    let f_ext = Vector2::new(load.0, load.1);
    let compliance = 1.0 / inner.stiffness + 1.0 / outer.stiffness;
    // d = x_i − x_o; k_i x_i = F − f(d); k_o x_o = f(d)  ⇒  d − (F − f)/k_i + f/k_o = 0.
    let d = newton2(
        stribeck_guess(contact, f_ext),
        f_ext.norm().max(1.0) / inner.stiffness,
        |d| {
            let c = contact.detail(t, d.x, d.y);
            let f = Vector2::new(c.fx, c.fy);
            let kf = Matrix2::new(
                c.stiffness[0][0],
                c.stiffness[0][1],
                c.stiffness[1][0],
                c.stiffness[1][1],
            );
            (
                d - (f_ext - f) / inner.stiffness + f / outer.stiffness,
                Matrix2::identity() + kf * compliance,
            )
        },
    )?;
    let c = contact.detail(t, d.x, d.y);
    let outer_pos = (c.fx / outer.stiffness, c.fy / outer.stiffness);
    Ok(RigEquilibrium {
        inner: (outer_pos.0 + d.x, outer_pos.1 + d.y),
        outer: outer_pos,
    })
}

/// Housing position at rest for a journal held at `journal`: k_o x_o = f(journal − x_o).
pub fn element_equilibrium(
    contact: &ContactModel,
    t: f64,
    outer: &BodyProps,
    journal: (f64, f64),
) -> Result<(f64, f64), String> {
    let j = Vector2::new(journal.0, journal.1);
    let x = newton2(Vector2::zeros(), 1e-6, |x| {
        let c = contact.detail(t, j.x - x.x, j.y - x.y);
        let kf = Matrix2::new(
            c.stiffness[0][0],
            c.stiffness[0][1],
            c.stiffness[1][0],
            c.stiffness[1][1],
        );
        (
            (x * outer.stiffness - Vector2::new(c.fx, c.fy)) / outer.stiffness,
            (Matrix2::identity() * outer.stiffness + kf) / outer.stiffness,
        )
    })?;
    Ok((x.x, x.y))
}

/// Natural frequencies (Hz) of the rig linearised about a contact stiffness `kc` (2×2),
/// undamped (sorted) and damped (imaginary parts of the state-space eigenvalues, sorted).
pub fn rig_modes(
    inner: &BodyProps,
    outer: &BodyProps,
    resonator: &BodyProps,
    kc: [[f64; 2]; 2],
) -> (Vec<f64>, Vec<f64>) {
    let masses = [
        inner.mass,
        inner.mass,
        outer.mass,
        outer.mass,
        resonator.mass,
        resonator.mass,
    ];
    let mut k = DMatrix::<f64>::zeros(6, 6);
    let mut c = DMatrix::<f64>::zeros(6, 6);
    for a in 0..2 {
        k[(a, a)] += inner.stiffness;
        c[(a, a)] += inner.damping;
        k[(2 + a, 2 + a)] += outer.stiffness + resonator.stiffness;
        c[(2 + a, 2 + a)] += outer.damping + resonator.damping;
        k[(2 + a, 4 + a)] -= resonator.stiffness;
        k[(4 + a, 2 + a)] -= resonator.stiffness;
        k[(4 + a, 4 + a)] += resonator.stiffness;
        c[(2 + a, 4 + a)] -= resonator.damping;
        c[(4 + a, 2 + a)] -= resonator.damping;
        c[(4 + a, 4 + a)] += resonator.damping;
        for b in 0..2 {
            // The contact couples inner and outer race through their relative displacement.
            k[(a, b)] += kc[a][b];
            k[(2 + a, 2 + b)] += kc[a][b];
            k[(a, 2 + b)] -= kc[a][b];
            k[(2 + a, b)] -= kc[a][b];
        }
    }
    let inv_sqrt_m = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
        6,
        masses.iter().map(|m| 1.0 / m.sqrt()),
    ));
    let sym = &inv_sqrt_m * &k * &inv_sqrt_m;
    let mut undamped: Vec<f64> = sym
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .map(|l| l.max(0.0).sqrt() / std::f64::consts::TAU)
        .collect();
    undamped.sort_by(f64::total_cmp);
    let mut a = DMatrix::<f64>::zeros(12, 12);
    for i in 0..6 {
        a[(i, 6 + i)] = 1.0;
        for j in 0..6 {
            a[(6 + i, j)] = -k[(i, j)] / masses[i];
            a[(6 + i, 6 + j)] = -c[(i, j)] / masses[i];
        }
    }
    let mut damped: Vec<f64> = a
        .complex_eigenvalues()
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| l.im / std::f64::consts::TAU)
        .collect();
    damped.sort_by(f64::total_cmp);
    (undamped, damped)
}
