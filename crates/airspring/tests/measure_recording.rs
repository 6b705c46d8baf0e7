//! `measure` on a recording built from known sines (issue 4): the thesis
//! measurement of the two potentiometer signals returns the sines' amplitude
//! ratio within 0.5%, and their frequency.

use airspring::analysis::bench::{measure_recording, MeasureOptions};
use airspring::io::recording::Recording;

/// x_s = A_s sin(ωt + φ), x_t = A_t sin(ωt), written as the bench gives them:
/// `sprung_abs`, `relative = x_s − x_t`, plus an offset on each potentiometer.
fn csv(a_s: f64, a_t: f64, w: f64, phase: f64, offset: f64, inches: bool) -> String {
    let unit = if inches { "in" } else { "m" };
    let mut text = format!("time_s,sprung_abs_{unit},relative_{unit}\n");
    let dt = 0.002;
    for i in 0..=6000 {
        let t = i as f64 * dt;
        let xs = a_s * (w * t + phase).sin();
        let xt = a_t * (w * t).sin();
        text.push_str(&format!(
            "{t:.4},{:.9},{:.9}\n",
            xs + offset,
            xs - xt + 0.5 * offset
        ));
    }
    text
}

#[test]
fn known_sines_give_their_amplitude_ratio() {
    for (a_s, a_t, w, phase) in [
        (0.03, 0.01, 8.2, -0.7),
        (0.004, 0.0127, 15.0, -2.5),
        (0.0127, 0.0127, 4.0, -0.1),
    ] {
        let rec = Recording::parse(&csv(a_s, a_t, w, phase, 0.0, false)).unwrap();
        let m = measure_recording(&rec, &MeasureOptions::default()).measurement;
        let want = a_s / a_t;
        for got in [m.transmissibility, m.transmissibility_maxmin] {
            assert!(
                (got - want).abs() < 0.005 * want,
                "T = {got}, sines {want}: {m:?}"
            );
        }
        let hz = w / std::f64::consts::TAU;
        assert!(
            (m.sprung_response_hz.unwrap() - hz).abs() < 0.01 * hz,
            "{m:?}"
        );
        assert!(
            (m.tire_response_hz.unwrap() - hz).abs() < 0.01 * hz,
            "{m:?}"
        );
    }
}

#[test]
fn detrending_removes_potentiometer_offsets() {
    // Inches, and offsets larger than the swings (2 in on the sprung signal, 1 in on
    // the relative one), so the raw signals never cross zero.
    let rec = Recording::parse(&csv(1.2, 0.5, 6.0, -1.0, 2.0, true)).unwrap();
    let raw = measure_recording(&rec, &MeasureOptions::default()).measurement;
    let opts = MeasureOptions {
        detrend: true,
        ..MeasureOptions::default()
    };
    let m = measure_recording(&rec, &opts).measurement;
    assert!(
        (m.transmissibility_maxmin - 2.4).abs() < 0.005 * 2.4,
        "{m:?}"
    );
    assert!(
        (m.tire_amplitude_m - 0.5 * 0.0254).abs() < 0.005 * 0.5 * 0.0254,
        "{m:?}"
    );
    assert!(
        (raw.transmissibility_maxmin - 2.4).abs() > 0.05,
        "the offset should bias the raw measurement: {raw:?}"
    );
}
