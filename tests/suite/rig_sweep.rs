//! The sweep plan keys `rig = "FILE"` and `randomize = "field"` (docs/sweep.md).

use bearing_fmu::sweep::Plan;
use bearing_fmu::sweep::dataset::{columns, row};
use bearing_fmu::sweep::field::field_variables;
use std::f64::consts::TAU;

const FIELD_PLAN: &str = "duration = 0.01\nseed = 5\nrandomize = \"field\"\nrepeats = 4\n[set]\n\"rig.mode2.frequency\" = 2500.0\n";

#[test]
fn randomize_field_draws_every_rig_parameter_per_run_deterministically() {
    let plan = Plan::parse(FIELD_PLAN).unwrap();
    let a = plan.run(1).unwrap().spec.values.params;
    let b = plan.run(2).unwrap().spec.values.params;
    assert_eq!(
        plan.run(1).unwrap().spec.values.params,
        a,
        "the same run, the same draw"
    );
    assert_ne!(a.rig, b.rig, "each run its own draw");
    // what the plan fixes stays fixed
    assert_eq!(a.rig.modes[1].frequency_hz, 2500.0);
    assert_eq!(b.rig.modes[1].frequency_hz, 2500.0);
    // at 51.2 kHz every mode lies below 0.4 fs and the resonator's 15 kHz is kept
    for p in [&a, &b] {
        assert!(p.rig.modes.iter().all(|m| m.frequency_hz <= 20_480.0));
        assert!(p.rig.has_modes() && p.rig.resonator_gain > 0.0);
        assert!(p.rig.ball_wander_rad > 0.0 && p.noise_rms_m_per_s2 > 0.0);
    }
}

#[test]
fn a_field_run_records_its_rig_in_its_row() {
    let plan = Plan::parse(FIELD_PLAN).unwrap();
    let cols = columns(&plan);
    for name in field_variables() {
        assert!(cols.iter().any(|c| c == name), "{name} not a column");
    }
    let run = plan.run(3).unwrap();
    let r = row(&plan, &run, None);
    let gain: f64 = r["rig.mode1.gain"].parse().unwrap();
    assert_eq!(gain, run.spec.values.params.rig.modes[0].gain_per_kg);
}

#[test]
fn below_30_khz_the_15_khz_resonator_is_off_and_modes_stay_under_the_anti_alias_corner() {
    let plan =
        Plan::parse(&FIELD_PLAN.replace("duration = 0.01", "duration = 0.01\nsample_rate = 12000"))
            .unwrap();
    for id in 0..4 {
        let p = plan.run(id).unwrap().spec.values.params;
        assert_eq!(p.rig.resonator_gain, 0.0);
        for (k, m) in p.rig.modes.iter().enumerate() {
            assert!(
                k == 1 || m.frequency_hz <= 4800.0,
                "mode {} at {}",
                k + 1,
                m.frequency_hz
            );
        }
    }
}

#[test]
fn a_rig_file_is_found_beside_the_plan_and_randomize_draws_around_it() {
    let dir = std::env::temp_dir().join(format!("rig_sweep_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("machine.toml"),
        "\"rig.mode1.frequency\" = 3000.0\n\"rig.mode1.gain\" = 1.0\n\"rig.mode1.damping\" = 0.03\n\"sensor.noise_rms\" = 0.02\n[meta]\nsource = \"test\"\n",
    )
    .unwrap();
    let fixed = Plan::parse_at("duration = 0.01\nrig = \"machine.toml\"\n", &dir, None).unwrap();
    let p = fixed.run(0).unwrap().spec.values.params;
    assert_eq!(p.rig.modes[0].frequency_hz, 3000.0);
    assert_eq!(p.noise_rms_m_per_s2, 0.02);
    let around = Plan::parse_at(
        "duration = 0.01\nrig = \"machine.toml\"\nrandomize = \"field\"\n",
        &dir,
        None,
    )
    .unwrap();
    for id in 0..8 {
        let p = around.run(id).unwrap().spec.values.params;
        // ±10 % in frequency, a factor 1.5 in gain; the unfitted modes stay off
        assert!((2727.0..=3300.0).contains(&p.rig.modes[0].frequency_hz));
        assert!((0.66..=1.5).contains(&p.rig.modes[0].gain_per_kg));
        assert_eq!(p.rig.modes[2].gain_per_kg, 0.0);
    }
    let e = Plan::parse_at("duration = 0.01\nrig = \"missing.toml\"\n", &dir, None)
        .err()
        .unwrap();
    assert!(e.to_string().contains("rig"), "{e}");
    let e = Plan::parse("duration = 0.01\nrandomize = \"lab\"\n")
        .err()
        .unwrap();
    assert!(e.to_string().contains("field"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_field_draw_stands_about_half_the_machines_on_a_flexible_mount_below_the_shaft_speed() {
    let plan = Plan::parse(
        "duration = 0.01\nrandomize = \"field\"\nrepeats = 90\n[set]\n\"shaft.speed\" = \"30Hz\"\n",
    )
    .unwrap();
    let mut flexible = 0;
    for id in 0..90 {
        let m = plan.run(id).unwrap().spec.values.params.rig.mount;
        // a flexible support (ISO 20816-1): the machine-on-mount frequency 0.2–0.7 × 1×, so
        // the shaft lines see the mass line; 10–300 kg of machine
        assert!((6.0..=21.0).contains(&m.frequency_hz), "run {id}: {m:?}");
        assert!((0.05..=0.2).contains(&m.damping_ratio), "run {id}: {m:?}");
        assert!(
            m.gain_per_kg == 0.0 || (1.0 / 300.0..=0.1).contains(&m.gain_per_kg),
            "run {id}: {m:?}"
        );
        flexible += usize::from(m.gain_per_kg > 0.0);
    }
    // binomial(90, 1/2): 45 ± 4.7; ±3.5 σ
    assert!((29..=61).contains(&flexible), "{flexible} of 90 on mounts");
}

#[test]
fn every_field_machine_has_an_anti_alias_filter_below_half_its_sample_rate() {
    let plan = Plan::parse(&FIELD_PLAN.replace("repeats = 4", "repeats = 40")).unwrap();
    let mut orders = std::collections::BTreeSet::new();
    for id in 0..40 {
        let r = plan.run(id).unwrap().spec.values.params.rig;
        // 0.39–0.45 f_s at the default 51.2 kHz (docs/sweep.md), Butterworth order 4–8
        assert!(
            (0.39 * 51_200.0..0.45 * 51_200.0).contains(&r.antialias_hz),
            "run {id}: {}",
            r.antialias_hz
        );
        assert!((4..=8).contains(&r.antialias_order), "run {id}");
        orders.insert(r.antialias_order);
    }
    // five orders equally likely: forty runs miss one with probability 5 · 0.8^40 = 7e-4
    assert_eq!(orders.len(), 5, "{orders:?}");
}

#[test]
fn the_field_draws_the_unbalance_the_bearing_carries_unless_the_plan_gives_it() {
    // half a 2–50 kg rotor's at grades G 1–16 mm/s: m_u e = (M/2) G / ω
    let plan = Plan::parse(
        "duration = 0.01\nrandomize = \"field\"\nrepeats = 20\n[set]\n\"shaft.speed\" = \"30Hz\"\n",
    )
    .unwrap();
    let omega = TAU * 30.0;
    for id in 0..20 {
        let u = plan.run(id).unwrap().spec.values.params.unbalance_kg_m;
        assert!((1e-3 / omega..=0.4 / omega).contains(&u), "run {id}: {u}");
    }
    let varied = Plan::parse(
        "duration = 0.01\nrandomize = \"field\"\nrepeats = 2\n[vary]\n\"unbalance.mass_eccentricity\" = [1e-6, 2e-6]\n",
    )
    .unwrap();
    let given: Vec<f64> = (0..4)
        .map(|id| varied.run(id).unwrap().spec.values.params.unbalance_kg_m)
        .collect();
    assert_eq!(given, [1e-6, 1e-6, 2e-6, 2e-6]);
}

#[test]
fn switching_the_filter_off_leaves_every_other_field_draw_as_it_was() {
    // the filter is drawn after every rig draw and before the rotor load only: [set] of its
    // corner to 0 changes nothing else (docs/sweep.md: the earlier field bit for bit)
    let on = Plan::parse(FIELD_PLAN).unwrap();
    let off = Plan::parse(&format!("{FIELD_PLAN}\"sensor.antialias_hz\" = 0.0\n")).unwrap();
    for id in 0..4 {
        let a = on.run(id).unwrap().spec.values.params;
        let mut b = off.run(id).unwrap().spec.values.params;
        assert_eq!(b.rig.antialias_hz, 0.0);
        b.rig.antialias_hz = a.rig.antialias_hz;
        assert_eq!(a, b, "run {id}");
    }
}
