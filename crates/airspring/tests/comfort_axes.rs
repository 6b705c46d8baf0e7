//! ISO 2631-1 beyond the vertical axis (MODEL.md "Ride comfort on a vehicle"):
//! every weighting's digital filter on pure sines, and a seat on a rigid body
//! (heave, pitch, roll) against its closed form.

use std::f64::consts::{SQRT_2, TAU};

use airspring::analysis::ride::rms;
use airspring::measure::{
    BodyAcceleration, ComfortAxis, SeatPoint, SeatRms, SeatWeighting, Weighting, WeightingFilter,
};

/// Ride output rate (1 kHz) and a settle of 20 s for the 0.4 Hz high-pass.
const FS_HZ: f64 = 1000.0;
const SETTLE_S: f64 = 20.0;

/// Samples of `a sin(2π f t)` over the settle and then 20 s of whole periods of
/// every frequency used here (all divide 20 s into whole periods).
fn sine(a: f64, f_hz: f64) -> Vec<f64> {
    let n = ((SETTLE_S + 20.0) * FS_HZ) as usize;
    (0..n)
        .map(|i| a * (TAU * f_hz * i as f64 / FS_HZ).sin())
        .collect()
}

fn tail(x: &[f64]) -> &[f64] {
    &x[(SETTLE_S * FS_HZ) as usize..]
}

#[test]
fn a_sine_in_each_axis_comes_out_scaled_by_its_weighting() {
    // a_w of a sine of rms a_rms is |W(f)| a_rms: to 1e-3 against the digital
    // filter's own gain (what is left is the 20 s settle and the rms of a finite
    // record), and within the table departure (1%) against the standard's analog
    // weighting.
    for axis in ComfortAxis::ALL {
        let w = axis.weighting();
        for f_hz in [0.5, 1.0, 2.5, 4.0, 8.0, 16.0, 40.0] {
            let x = sine(1.3, f_hz);
            let y = WeightingFilter::apply(w, &x, FS_HZ);
            let ratio = rms(tail(&y)) / rms(tail(&x));
            let digital = WeightingFilter::new(w, FS_HZ).gain(f_hz, FS_HZ);
            assert!(
                (ratio / digital - 1.0).abs() < 1e-3,
                "{} ({}) at {f_hz} Hz: {ratio} vs the filter's {digital}",
                axis.name(),
                w.name()
            );
            let analog = w.gain(f_hz);
            assert!(
                (ratio / analog - 1.0).abs() < 0.01,
                "{} at {f_hz} Hz: {ratio} vs the standard's {analog}",
                axis.name()
            );
            // Its share of the total value: k · |W| · a_rms.
            let p = airspring::measure::PointVibration::new().with(axis, rms(tail(&y)));
            let expected = axis.factor() * ratio * rms(tail(&x));
            assert!((p.vibration_total_value_m_s2() / expected - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn a_seat_on_a_pitching_rolling_body_is_its_closed_form() {
    // A seat 0.5 m ahead of the CG and 0.4 m to the right (y = −0.4). Pitch
    // 2 rad/s² at 1 Hz and roll 3 rad/s² at 2.5 Hz; the heave has 1 m/s² at 4 Hz
    // and, in phase, the 1 m/s² at 1 Hz and 1.2 m/s² at 2.5 Hz that the seat's
    // own share of the rotations takes away: z̈ − x θ̈ + y φ̈ leaves the 4 Hz sine
    // alone (a sign wrong in either term would double its share instead).
    let seat = SeatPoint {
        x_m: 0.5,
        y_m: -0.4,
    };
    let (pitch, roll) = (sine(2.0, 1.0), sine(3.0, 2.5));
    let heave: Vec<f64> = sine(1.0, 4.0)
        .iter()
        .zip(sine(1.0, 1.0))
        .zip(sine(1.2, 2.5))
        .map(|((a, b), c)| a + b + c)
        .collect();
    let body: Vec<BodyAcceleration> = (0..heave.len())
        .map(|i| BodyAcceleration {
            heave_m_s2: heave[i],
            pitch_rad_s2: pitch[i],
            roll_rad_s2: roll[i],
        })
        .collect();
    let weighted = SeatWeighting::apply(seat, &body, FS_HZ);
    let column = |pick: fn(&airspring::measure::SeatWeighted) -> f64| {
        rms(tail(&weighted.iter().map(pick).collect::<Vec<_>>()))
    };
    let got = SeatRms {
        vertical_wk_m_s2: column(|s| s.vertical_wk_m_s2),
        roll_we_rad_s2: column(|s| s.roll_we_rad_s2),
        pitch_we_rad_s2: column(|s| s.pitch_we_rad_s2),
    };

    let gain = |w: Weighting, f: f64| WeightingFilter::new(w, FS_HZ).gain(f, FS_HZ);
    let vertical = gain(Weighting::Wk, 4.0) / SQRT_2;
    let roll_we = gain(Weighting::We, 2.5) * 3.0 / SQRT_2;
    let pitch_we = gain(Weighting::We, 1.0) * 2.0 / SQRT_2;
    let close = |a: f64, b: f64, what: &str| {
        assert!((a / b - 1.0).abs() < 1e-3, "{what}: {a} vs {b}");
    };
    close(got.vertical_wk_m_s2, vertical, "seat vertical, Wk");
    close(got.roll_we_rad_s2, roll_we, "roll, We");
    close(got.pitch_we_rad_s2, pitch_we, "pitch, We");

    // The seat surface's total value: vertical k = 1, roll 0.63, pitch 0.40 m/rad.
    let total = (vertical.powi(2) + (0.63 * roll_we).powi(2) + (0.40 * pitch_we).powi(2)).sqrt();
    close(
        got.point_vibration().vibration_total_value_m_s2(),
        total,
        "a_v",
    );

    // The same body at the CG: the vertical axis sees the whole heave.
    let at_cg = SeatWeighting::apply(SeatPoint::default(), &body, FS_HZ);
    let v: Vec<f64> = at_cg.iter().map(|s| s.vertical_wk_m_s2).collect();
    let heave_wk = (gain(Weighting::Wk, 4.0).powi(2)
        + gain(Weighting::Wk, 1.0).powi(2)
        + (1.2 * gain(Weighting::Wk, 2.5)).powi(2))
    .sqrt()
        / SQRT_2;
    close(rms(tail(&v)), heave_wk, "CG vertical, Wk");
}
