//! The rig's parameters (`rig.*` in the variable table; docs/model.md "The rig around the
//! bearing"). Every default switches its feature off, so a model with the defaults computes
//! the bits it computed before the rig existed.

use serde::{Deserialize, Serialize};

/// How many structural modes the transfer path from the bearing to the sensor may have.
pub const MAX_MODES: usize = 4;

/// One structural mode of the transfer path: a single-degree-of-freedom oscillator
/// ü + 2ζω_n u̇ + ω_n² u = g F driven by the force F on the housing, whose acceleration ü adds
/// to the sensor.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeParams {
    /// `rig.modeK.frequency`: undamped natural frequency f_n = ω_n/2π, Hz.
    pub frequency_hz: f64,
    /// `rig.modeK.damping`: damping ratio ζ (fraction of critical), in (0, 1).
    pub damping_ratio: f64,
    /// `rig.modeK.gain`: g, the mode's accelerance above resonance (m/s² per N = 1/kg, the
    /// inverse of the modal mass seen at the sensor); 0 switches the mode off.
    pub gain_per_kg: f64,
}

/// Every `rig.*` parameter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RigParams {
    /// `rig.resonator.gain`: factor on the 15 kHz resonator's acceleration in the sensor
    /// signal (1: as before the rig; 0: the resonator is not on the sensor's path).
    pub resonator_gain: f64,
    /// `rig.mode1.*` … `rig.mode4.*`.
    pub modes: [ModeParams; MAX_MODES],
    /// `rig.mount.*`: the machine on its mounts, the housing's rigid-body mode. Driven by the
    /// same force on the housing as the modes; on a flexible support (its frequency below the
    /// shaft speed) the housing moves as a mass at the shaft lines, g F: the direct path.
    pub mount: ModeParams,
    /// `rig.shaft.unbalance`: m_u e of the rotor's unbalance, kg·m: a force m_u e ω_s² rotating
    /// at 1× on the housing's transfer path.
    pub unbalance_kg_m: f64,
    /// `rig.shaft.misalignment`: amplitude of the 2× force of a misaligned coupling, N.
    pub misalignment_n: f64,
    /// `rig.shaft.looseness`: amplitude of the 1× component of a looseness series along the
    /// load direction, N; the k-th harmonic has `looseness_n · decay^(k−1)`.
    pub looseness_n: f64,
    /// `rig.shaft.looseness_decay`: ratio of successive looseness harmonics, in [0, 1).
    pub looseness_decay: f64,
    /// `rig.background.force_psd`: one-sided PSD of white force noise on the transfer path,
    /// N²/Hz (structural and process excitation, coloured by the modes).
    pub force_psd_n2_per_hz: f64,
    /// `rig.background.lowfreq_rms`: RMS of a first-order low-pass acceleration noise, m/s².
    pub lowfreq_rms_m_per_s2: f64,
    /// `rig.background.lowfreq_corner`: its corner frequency, Hz.
    pub lowfreq_corner_hz: f64,
    /// `rig.speed.fluctuation_rms`: RMS of the relative shaft-speed fluctuation.
    pub speed_fluctuation_rms: f64,
    /// `rig.speed.fluctuation_frequency`: the highest frequency of the fluctuation, Hz.
    pub speed_fluctuation_hz: f64,
    /// `rig.ball.wander`: RMS change of a ball's spin-axis angle per pass of the spall, rad;
    /// 0 keeps the spin axis fixed (the spall strikes at every pass).
    pub ball_wander_rad: f64,
    /// `rig.ball.strike_halfangle`: how far from the contact track (rad, on the ball) the
    /// spall still meets a race.
    pub ball_strike_halfangle_rad: f64,
    /// `rig.drive.line_frequency`: the supply's electrical frequency f_e, Hz (the magnetic
    /// forces beat at 2 f_e).
    pub drive_line_hz: f64,
    /// `rig.drive.modulation`: depth of the tones' amplitude modulation at 2 f_e, in [0, 1].
    pub drive_modulation: f64,
    /// `rig.drive.carrier_frequency`: the drive's tone series' fundamental, Hz.
    pub drive_carrier_hz: f64,
    /// `rig.drive.carrier_level`: RMS of the fundamental at the sensor, m/s²; 0 switches the
    /// drive's tones off.
    pub drive_carrier_level_m_per_s2: f64,
    /// `rig.drive.carrier_decay`: ratio of successive harmonics of the series, in [0, 1).
    pub drive_carrier_decay: f64,
    /// `rig.seed`: seed of the rig's random draws (its own streams, none shared with slip or
    /// sensor noise).
    pub seed: i32,
    /// `sensor.antialias_hz`: the acquisition's anti-alias low-pass, its −3 dB corner, Hz;
    /// 0 switches it off (the sensor signal as sampled, unfiltered).
    pub antialias_hz: f64,
    /// `sensor.antialias_order`: the low-pass's Butterworth order, 1–8.
    pub antialias_order: i32,
}

/// Default modes: plausible housing modes of a small machine (1.5–11 kHz, 3 % of critical),
/// all switched off by a gain of 0.
const DEFAULT_MODES: [ModeParams; MAX_MODES] = [
    ModeParams {
        frequency_hz: 1500.0,
        damping_ratio: 0.03,
        gain_per_kg: 0.0,
    },
    ModeParams {
        frequency_hz: 3500.0,
        damping_ratio: 0.03,
        gain_per_kg: 0.0,
    },
    ModeParams {
        frequency_hz: 6000.0,
        damping_ratio: 0.03,
        gain_per_kg: 0.0,
    },
    ModeParams {
        frequency_hz: 11000.0,
        damping_ratio: 0.03,
        gain_per_kg: 0.0,
    },
];

/// Default mount: a machine on elastomer isolators (10 Hz, 10 % of critical), switched off by
/// a gain of 0.
const DEFAULT_MOUNT: ModeParams = ModeParams {
    frequency_hz: 10.0,
    damping_ratio: 0.1,
    gain_per_kg: 0.0,
};

impl Default for RigParams {
    fn default() -> Self {
        RigParams {
            resonator_gain: 1.0,
            modes: DEFAULT_MODES,
            mount: DEFAULT_MOUNT,
            unbalance_kg_m: 0.0,
            misalignment_n: 0.0,
            looseness_n: 0.0,
            looseness_decay: 0.5,
            force_psd_n2_per_hz: 0.0,
            lowfreq_rms_m_per_s2: 0.0,
            lowfreq_corner_hz: 20.0,
            speed_fluctuation_rms: 0.0,
            speed_fluctuation_hz: 1.0,
            ball_wander_rad: 0.0,
            ball_strike_halfangle_rad: 0.3,
            drive_line_hz: 60.0,
            drive_modulation: 0.5,
            drive_carrier_hz: 4000.0,
            drive_carrier_level_m_per_s2: 0.0,
            drive_carrier_decay: 0.5,
            seed: 0,
            antialias_hz: 0.0,
            antialias_order: 4,
        }
    }
}

impl RigParams {
    /// Whether any mode of the transfer path is on (the mount's included).
    pub fn has_modes(&self) -> bool {
        self.modes.iter().any(|m| m.gain_per_kg > 0.0) || self.mount.gain_per_kg > 0.0
    }

    /// Whether the sensor signal differs from the bare model's: a resonator gain other than 1,
    /// a mode, the low-frequency background or the drive's tones.
    pub fn changes_sensor(&self) -> bool {
        self.resonator_gain != 1.0
            || self.has_modes()
            || self.lowfreq_rms_m_per_s2 > 0.0
            || self.drive_carrier_level_m_per_s2 > 0.0
    }
}
