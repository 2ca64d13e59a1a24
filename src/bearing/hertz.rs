//! The Hertzian load–deflection constant K of Q = K δ^{3/2} from geometry and material
//! (Harris; docs/model.md §3). The chapter's eqs. 3.9–3.13 are this formula's steel special case in mm.

use super::geometry::{BearingGeometry, OuterRaceway};
use std::f64::consts::PI;

/// Principal curvatures (1/m) of one ball–race contact, ball and race summed per direction:
/// `rolling` along the rolling direction, `transverse` across it. Concave race curvatures are negative.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactCurvature {
    /// Σ of ball and race curvature along the rolling direction (1/m).
    pub rolling: f64,
    /// Σ of ball and race curvature across the rolling direction (1/m).
    pub transverse: f64,
}

impl ContactCurvature {
    /// Curvature sum Σρ.
    pub fn sum(&self) -> f64 {
        self.rolling + self.transverse
    }

    /// Curvature difference F(ρ) = (ρ_x − ρ_y)/Σρ, 0 for a circular contact.
    pub fn difference(&self) -> f64 {
        ((self.rolling - self.transverse) / self.sum()).abs()
    }
}

/// How the ellipticity and the elliptic integrals of a contact are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EllipticMethod {
    /// κ solved from F(ρ) with exact complete elliptic integrals.
    Exact,
    /// Hamrock–Brewe curve fits (within ≈ 2 %).
    HamrockBrewe,
}

/// The raceway shape parameters that, with the geometry, fix both contacts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Raceways {
    /// f_i: the inner groove radius over D_b (> 0.5).
    pub inner_groove_curvature: f64,
    /// The outer raceway's shape.
    pub outer: OuterRaceway,
    /// f_o: the outer groove radius over D_b (> 0.5; used by [`OuterRaceway::Groove`] only).
    pub outer_groove_curvature: f64,
}

impl Raceways {
    /// The chapter's 1204: an inner groove of 0.52·D_b and a spherical outer raceway.
    pub const CHAPTER_1204: Raceways = Raceways {
        inner_groove_curvature: 0.52,
        outer: OuterRaceway::Spherical,
        outer_groove_curvature: 0.53,
    };
}

/// Steel-like isotropic material of both ball and races.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// E (Pa).
    pub youngs_modulus_pa: f64,
    /// ν.
    pub poisson_ratio: f64,
}

impl Material {
    /// E = 208 GPa, ν = 0.3 (docs/model.md §5).
    pub const BEARING_STEEL: Material = Material {
        youngs_modulus_pa: 2.08e11,
        poisson_ratio: 0.3,
    };

    /// E' = E / (1 − ν²) for two bodies of the same material.
    pub fn plane_strain_modulus(&self) -> f64 {
        self.youngs_modulus_pa / (1.0 - self.poisson_ratio * self.poisson_ratio)
    }
}

/// The curvatures of the ball–inner-race contact: the ball (2/D_b each way) with the convex
/// race along the rolling direction and the concave groove f_i·D_b across it.
pub fn inner_contact_curvature(g: &BearingGeometry, r: &Raceways) -> ContactCurvature {
    let db = g.ball_diameter_m;
    let gamma = g.gamma();
    ContactCurvature {
        rolling: 2.0 / db + 2.0 * gamma / (db * (1.0 - gamma)),
        transverse: 2.0 / db - 1.0 / (r.inner_groove_curvature * db),
    }
}

/// The curvatures of the ball–outer-race contact: the ball with the concave race, a sphere
/// (circular contact) or a groove f_o·D_b across the rolling direction.
pub fn outer_contact_curvature(g: &BearingGeometry, r: &Raceways) -> ContactCurvature {
    let db = g.ball_diameter_m;
    match r.outer {
        OuterRaceway::Spherical => {
            // A sphere of radius R_s: the same curvature in both directions, a circular contact.
            let rs = g.pitch_diameter_m / (2.0 * g.contact_angle_rad.cos()) + 0.5 * db;
            let per_direction = 2.0 / db - 1.0 / rs;
            ContactCurvature {
                rolling: per_direction,
                transverse: per_direction,
            }
        }
        OuterRaceway::Groove => {
            let gamma = g.gamma();
            ContactCurvature {
                rolling: 2.0 / db - 2.0 * gamma / (db * (1.0 + gamma)),
                transverse: 2.0 / db - 1.0 / (r.outer_groove_curvature * db),
            }
        }
    }
}

/// Complete elliptic integrals of the first and second kind, K(m) and E(m), parameter m = k²,
/// by the arithmetic–geometric mean (quadratic convergence, full precision in ≈ 6 iterations).
pub fn complete_elliptic_integrals(m: f64) -> (f64, f64) {
    assert!(
        (0.0..1.0).contains(&m),
        "elliptic parameter {m} outside [0, 1)"
    );
    let (mut a, mut b) = (1.0_f64, (1.0 - m).sqrt());
    let mut c2_sum = 0.5 * m; // Σ 2^{n−1} c_n², starting with c_0² = m
    let mut weight = 0.5;
    for _ in 0..40 {
        let c = 0.5 * (a - b);
        weight *= 2.0;
        c2_sum += weight * c * c;
        let (an, bn) = (0.5 * (a + b), (a * b).sqrt());
        a = an;
        b = bn;
        if c.abs() < 1e-17 * a {
            break;
        }
    }
    let k = PI / (2.0 * a);
    (k, k * (1.0 - c2_sum))
}

/// Ellipticity κ = a/b and the integrals (𝓕, ℰ) of a contact.
pub fn ellipticity(curv: &ContactCurvature, method: EllipticMethod) -> (f64, f64, f64) {
    let f_rho = curv.difference();
    match method {
        EllipticMethod::HamrockBrewe => {
            let (rx, ry) = (
                1.0 / curv.rolling.max(curv.transverse),
                1.0 / curv.rolling.min(curv.transverse),
            );
            let ratio = ry / rx;
            (
                1.0339 * ratio.powf(0.636),
                1.5277 + 0.6023 * ratio.ln(),
                1.0003 + 0.5968 / ratio,
            )
        }
        EllipticMethod::Exact => {
            if f_rho < 1e-12 {
                return (1.0, PI / 2.0, PI / 2.0);
            }
            // F(ρ) = [(κ²+1)ℰ − 2𝓕] / [(κ²−1)ℰ] with modulus² 1 − 1/κ², monotone in κ: bisect ln κ.
            let f_of = |kappa: f64| {
                let (kk, ee) = complete_elliptic_integrals(1.0 - 1.0 / (kappa * kappa));
                ((kappa * kappa + 1.0) * ee - 2.0 * kk) / ((kappa * kappa - 1.0) * ee)
            };
            let (mut lo, mut hi) = (1e-9_f64, 6.0_f64); // ln κ: κ up to e^6 ≈ 400
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f_of(mid.exp()) < f_rho {
                    lo = mid;
                } else {
                    hi = mid;
                }
                if hi - lo < 1e-15 {
                    break;
                }
            }
            let kappa = (0.5 * (lo + hi)).exp();
            let (kk, ee) = complete_elliptic_integrals(1.0 - 1.0 / (kappa * kappa));
            (kappa, kk, ee)
        }
    }
}

/// K_k = π κ E' √(2ℰ R / 9) / 𝓕^{3/2} with R = 1/Σρ, in N/m^1.5 (docs/model.md §3).
pub fn contact_constant(
    curv: &ContactCurvature,
    material: &Material,
    method: EllipticMethod,
) -> f64 {
    let (kappa, first, second) = ellipticity(curv, method);
    let r = 1.0 / curv.sum();
    PI * kappa * material.plane_strain_modulus() * (2.0 * second * r / 9.0).sqrt() / first.powf(1.5)
}

/// Two contacts in series carrying the same load: K = [K_i^{−1/n} + K_o^{−1/n}]^{−n}.
pub fn series_constant(k_inner: f64, k_outer: f64, exponent: f64) -> f64 {
    ((1.0 / k_inner).powf(1.0 / exponent) + (1.0 / k_outer).powf(1.0 / exponent)).powf(-exponent)
}

/// The inner, outer and effective load–deflection constants of the bearing (N/m^1.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzConstants {
    /// K_i of the ball–inner-race contact.
    pub inner: f64,
    /// K_o of the ball–outer-race contact.
    pub outer: f64,
    /// K of the two in series ([`series_constant`]): what the contact law uses.
    pub effective: f64,
}

/// K_i, K_o and the series K from the geometry, the raceways and the material (what
/// `bearing.contact_stiffness = 0` computes).
pub fn bearing_hertz_constants(
    g: &BearingGeometry,
    r: &Raceways,
    material: &Material,
    method: EllipticMethod,
) -> HertzConstants {
    let inner = contact_constant(&inner_contact_curvature(g, r), material, method);
    let outer = contact_constant(&outer_contact_curvature(g, r), material, method);
    HertzConstants {
        inner,
        outer,
        effective: series_constant(inner, outer, 1.5),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chapter(method: EllipticMethod) -> HertzConstants {
        bearing_hertz_constants(
            &BearingGeometry::CHAPTER_1204,
            &Raceways::CHAPTER_1204,
            &Material::BEARING_STEEL,
            method,
        )
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn elliptic_integrals_match_tabulated_values() {
        // K(0.5) = 1.854074677301372, E(0.5) = 1.350643881047675 (Abramowitz & Stegun 17.3).
        let (k, e) = complete_elliptic_integrals(0.5);
        assert!((k - 1.854_074_677_301_372).abs() < 1e-14);
        assert!((e - 1.350_643_881_047_675).abs() < 1e-14);
    }

    #[test]
    fn chapter_bearing_constants_match_model_md_reference() {
        let h = chapter(EllipticMethod::Exact);
        assert!(rel(h.inner, 2.420e10) < 0.03, "{h:?}");
        assert!(rel(h.outer, 9.988e9) < 0.03, "{h:?}");
        assert!(rel(h.effective, 5.154e9) < 0.03, "{h:?}");
    }

    #[test]
    fn hamrock_brewe_fits_agree_with_exact_integrals_within_two_percent() {
        let (exact, fit) = (
            chapter(EllipticMethod::Exact),
            chapter(EllipticMethod::HamrockBrewe),
        );
        assert!(rel(fit.inner, exact.inner) < 0.02, "{fit:?} vs {exact:?}");
    }

    #[test]
    fn deep_groove_outer_raceway_gives_model_md_reference() {
        let r = Raceways {
            outer: OuterRaceway::Groove,
            ..Raceways::CHAPTER_1204
        };
        let h = bearing_hertz_constants(
            &BearingGeometry::CHAPTER_1204,
            &r,
            &Material::BEARING_STEEL,
            EllipticMethod::Exact,
        );
        assert!(rel(h.effective, 8.23e9) < 0.03, "{h:?}");
    }

    #[test]
    fn circular_contact_reduces_to_hertz_sphere_on_flat() {
        // Ball of radius R on a flat: Q = (2/3) E' √R δ^{3/2}.
        let rb = 3.56e-3;
        let c = ContactCurvature {
            rolling: 1.0 / rb,
            transverse: 1.0 / rb,
        };
        let k = contact_constant(&c, &Material::BEARING_STEEL, EllipticMethod::Exact);
        let expect = 2.0 / 3.0 * Material::BEARING_STEEL.plane_strain_modulus() * rb.sqrt();
        assert!(rel(k, expect) < 1e-12);
    }
}
