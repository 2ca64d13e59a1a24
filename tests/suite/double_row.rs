//! Double-row bearings (`bearing.rows = 2`, docs/model.md §3b): two rows of Z balls between the
//! same two races. Under a radial load the rows share it, each row's balls keep their own load
//! zone and spall edges, the defect lines are those of one row, and a spall on one row strikes
//! only that row's balls.

use crate::common;

use bearing_fmu::bearing::geometry::BearingGeometry;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

/// `p` as a double-row bearing whose second row is `stagger` of a ball pitch behind the first.
fn double(p: &Params, stagger: f64) -> Params {
    Params {
        rows: 2,
        row_stagger: stagger,
        ..p.clone()
    }
}

/// At rest under `load_x` N along +x (ball 1 of row 1 on the load line at t = 0): the peak ball
/// load and the force the balls carry.
fn at_rest(p: &Params, load_x: f64) -> (f64, f64) {
    let o = common::at_rest_under_x(p, load_x);
    (o.max_ball_load, o.contact_fx)
}

#[test]
fn two_identical_rows_halve_each_rows_static_peak_load() {
    // At zero clearance the load zone's shape does not depend on the load (Stribeck), so
    // Q_max ∝ F: two identical rows side by side each carry half, and their peak is half the
    // one-row peak. The shaft support's share (k_i·y_i, under 1 % of F) grows with the
    // deflection, so the halving holds to the 1 % the brief asks, not to the bit.
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let (one, _) = at_rest(&p, 500.0);
    let (two, carried) = at_rest(&double(&p, 0.0), 500.0);
    assert!(
        (two - 0.5 * one).abs() < 0.01 * 0.5 * one,
        "two rows {two} N, one row {one} N"
    );
    // Stribeck per row: Z·Q_max/(F/2) = 4.37 for balls (the discrete sum for Z = 12 with a
    // ball on the load line is 4.373).
    let z = f64::from(p.n_balls);
    let per_row = two * z / (0.5 * carried);
    assert!(
        (per_row - 4.37).abs() < 0.01 * 4.37,
        "Z·Q_max/F_row = {per_row}"
    );
}

#[test]
fn a_double_row_roller_bearing_shares_its_load_as_stribeck_says_for_line_contact() {
    // Two rows of the NU 205's 13 rollers: each row carries F/2 with Stribeck's line-contact
    // peak Z·Q_max/(F/2) = 4.08 (the discrete sum 4.093 with a roller on the load line, 1 %).
    let b = bearing_fmu::model::bearings::resolve("NU205").unwrap();
    let p = Params {
        bearing_type: 2,
        n_balls: b.n_balls as i32,
        ball_diameter_m: b.ball_diameter_m,
        pitch_diameter_m: b.pitch_diameter_m,
        roller_length_m: b.roller_length_m.unwrap(),
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let (peak, carried) = at_rest(&double(&p, 0.0), 500.0);
    let per_row = peak * f64::from(p.n_balls) / (0.5 * carried);
    assert!(
        (per_row - 4.08).abs() < 0.01 * 4.08,
        "Z·Q_max/F_row = {per_row}"
    );
}

#[test]
fn staggered_rows_still_share_the_load_about_equally() {
    // Half a pitch of stagger puts row 2's balls between row 1's: the bearing's peak is row
    // 1's ball on the load line, and the balls of both rows together follow one load zone
    // with 2Z balls, so the peak is within 1 % of half the one-row peak as well.
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let (one, _) = at_rest(&p, 500.0);
    let (two, _) = at_rest(&double(&p, 0.5), 500.0);
    assert!(
        (two - 0.5 * one).abs() < 0.01 * 0.5 * one,
        "staggered rows {two} N, one row {one} N"
    );
}

/// The chapter's case `case` (slip on) on row 1 of a double-row 1204 with `stagger`: its
/// envelope line at candidate `expected` of (BPFO, BPFI, 2·BSF) lies within 0.5 % of the one
/// row's kinematic frequency and beats the other two.
fn assert_line_of_one_row(case: &str, stagger: f64, expected: usize) {
    let p = double(&common::case_params(case, true), stagger);
    let f = BearingGeometry::CHAPTER_1204.defect_frequencies(25.0);
    let candidates = [f.bpfo, f.bpfi, 2.0 * f.bsf];
    let what = format!("{case}, stagger {stagger}");
    common::assert_line_dominates(&common::resonance_envelope(&p), candidates, expected, &what);
}

#[test]
fn an_outer_spall_on_one_row_shows_the_one_row_bpfo_with_or_without_stagger() {
    // Each row's Z balls pass the spall at Z·f_c: the other row, staggered or not, adds no
    // line of its own (its balls never meet the spall).
    assert_line_of_one_row("OR3", 0.0, 0);
    assert_line_of_one_row("OR3", 0.5, 0);
}

#[test]
fn an_inner_spall_on_one_row_shows_the_one_row_bpfi_with_or_without_stagger() {
    assert_line_of_one_row("IR3", 0.0, 1);
    assert_line_of_one_row("IR3", 0.3, 1);
}

/// What the balls of each row do over 0.3 s of the chapter's OR3 (slip off, spall under the
/// load at 90°) at `load_y` N: the load each struck ball carried at the sample before it
/// dropped into the spall, the peak load of the ball over the 40 samples after it came out,
/// and how often a ball of each row dropped to zero.
struct Passes {
    before_entry: Vec<f64>,
    after_exit: Vec<f64>,
    drops_per_row: [usize; 2],
}

fn passes(p: &Params, load_y: f64) -> Passes {
    let inputs = Inputs {
        load_y_n: load_y,
        ..Inputs::default()
    };
    let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    let fs = 51200.0;
    let rows = p.rows as usize;
    let mut history: Vec<Vec<f64>> = Vec::new();
    for _ in 0..(0.3 * fs) as usize {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        history.push(sim.ball_loads(&inputs));
    }
    let mut out = Passes {
        before_entry: Vec::new(),
        after_exit: Vec::new(),
        drops_per_row: [0; 2],
    };
    // after the start's transient (50 ms)
    let first = (0.05 * fs) as usize;
    for j in 0..history[0].len() {
        for k in first..history.len() - 40 {
            let (was, is) = (history[k - 1][j], history[k][j]);
            // a ball of the load zone (> 5 N) that drops to nothing has entered the spall
            if was > 5.0 && is == 0.0 {
                out.before_entry.push(was);
                // ball k of row r is element k·rows + r (docs/model.md §3b)
                out.drops_per_row[j % rows] += 1;
            }
            if was == 0.0 && is > 0.0 && history[k + 1][j] > 5.0 {
                let peak = (k..k + 40).map(|i| history[i][j]).fold(0.0, f64::max);
                out.after_exit.push(peak);
            }
        }
    }
    out
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

#[test]
fn a_spall_on_one_row_strikes_its_balls_at_the_rows_own_load() {
    // Row 1 of a double row at 100 N against a single row at 50 N: the struck ball carries its
    // row's share up to the spall's edge (the one-row ball at half the load), within 2 %: the
    // shaft support's share of the load (0.3 %) and the races still ringing from the previous
    // pass, which the two bearings damp differently. Coming out, the double row's ball strikes
    // softer: while it was in the spall the other row held the races, so they sank toward the
    // spall far less than one row alone lets them (measured: 23 N against 35 N).
    let p = common::case_params("OR3", false);
    let two = passes(&double(&p, 0.0), 100.0);
    let one = passes(&p, 50.0);
    assert!(
        !two.before_entry.is_empty() && two.before_entry.len() == one.before_entry.len(),
        "passes: {} and {}",
        two.before_entry.len(),
        one.before_entry.len()
    );
    let (q2, q1) = (mean(&two.before_entry), mean(&one.before_entry));
    assert!(
        (q2 - q1).abs() < 0.02 * q1,
        "before the spall: {q2} N, one row {q1} N"
    );
    let (x2, x1) = (mean(&two.after_exit), mean(&one.after_exit));
    assert!(
        x2 > q2 && x2 < 0.8 * x1,
        "out of the spall: {x2} N, one row {x1} N"
    );
    // only row 1's balls meet the spall
    assert_eq!(two.drops_per_row[1], 0);
    assert_eq!(two.drops_per_row[0], one.drops_per_row[0]);
}

#[test]
fn fault_row_puts_the_spall_on_the_other_row() {
    let mut p = double(&common::case_params("OR3", false), 0.0);
    p.fault_rows[0] = 2;
    let two = passes(&p, 100.0);
    assert_eq!(two.drops_per_row[0], 0);
    assert!(two.drops_per_row[1] > 0);
}

#[test]
fn a_spall_on_a_row_the_bearing_does_not_have_is_refused() {
    let mut p = common::case_params("OR3", false);
    p.fault_rows[0] = 2;
    let e = Simulation::new(ModelKind::RollingBearing, &p, &Inputs::default(), 0.0, None)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("fault.row") && e.contains("bearing.rows"), "{e}");
}

#[test]
fn the_stagger_of_a_single_row_bearing_changes_nothing() {
    // With one row there is no second row to stagger: the run is today's to the bit.
    let p = common::case_params("OR3", true);
    let staggered = Params {
        row_stagger: 0.5,
        ..p.clone()
    };
    let a = common::sensor_signal(&p, 0.05, 51200.0);
    let b = common::sensor_signal(&staggered, 0.05, 51200.0);
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
}

/// The line of the healthy bearing's raw `sensor.ay` spectrum (1 s, slip off, after 0.2 s)
/// within ±1 % of `f`.
fn healthy_line(p: &Params, f: f64) -> f64 {
    use bearing_fmu::analysis::spectrum::{SpectrumOptions, amplitude_spectrum};
    let fs = 51200.0;
    let x = common::sensor_signal(p, 1.2, fs);
    let opts = SpectrumOptions {
        detrend_mean: true,
        ..SpectrumOptions::default()
    };
    let s = amplitude_spectrum(&x[(0.2 * fs) as usize..], fs, &opts).unwrap();
    s.peak_in(0.99 * f, 1.01 * f).unwrap().amplitude
}

#[test]
fn half_a_pitch_of_stagger_cancels_the_healthy_bearings_bpfo_line() {
    // A healthy bearing vibrates at BPFO through its varying compliance (the balls' pattern
    // repeats every ball pitch of cage turn). Staggered by half a pitch, the two rows are one
    // evenly spaced set of 2Z balls, whose pattern repeats every half pitch: the BPFO line
    // goes (to the integration's rounding: 8.5e-14 against 2.4e-6 m/s² measured) and 2·BPFO
    // stays, while rows side by side keep both.
    let f = BearingGeometry::CHAPTER_1204.defect_frequencies(25.0).bpfo;
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let (side_by_side, staggered) = (double(&p, 0.0), double(&p, 0.5));
    let bpfo = healthy_line(&side_by_side, f);
    assert!(healthy_line(&staggered, f) < 1e-4 * bpfo);
    let twice = healthy_line(&side_by_side, 2.0 * f);
    assert!(healthy_line(&staggered, 2.0 * f) > 0.5 * twice);
}
