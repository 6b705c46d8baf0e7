use super::*;

#[test]
fn the_digital_filters_departure_is_what_the_readme_says() {
    // README.md and MODEL.md: 0.65% at 1 kHz (the rate rides sample at) and
    // 2.6% at 500 Hz; at 2 kHz 0.237% (they round it to 0.25%).
    for (rate_hz, percent) in [(1000.0, "0.65"), (2000.0, "0.24"), (500.0, "2.6")] {
        let d = 100.0 * table_departure(rate_hz);
        let shown = if d < 1.0 {
            format!("{d:.2}")
        } else {
            format!("{d:.1}")
        };
        assert_eq!(shown, percent, "{rate_hz} Hz: {d}%");
    }
}

#[test]
fn the_transfer_functions_give_the_standards_table() {
    // The table is the weighting at the nominal third-octave frequencies rounded
    // to 3 decimals, and the nominal centres (0.63, 1.25, 3.15 Hz …) are themselves
    // rounded from 10^(n/10), which moves the weight by up to ~0.5% where it is
    // steep (2–5 Hz). Observed: 0.28% at most.
    let mut worst = 0.0f64;
    for (f, w) in WK_TABLE {
        let got = wk_gain(f);
        let rel = (got / w - 1.0).abs();
        worst = worst.max(rel);
        assert!(rel < 5e-3, "{f} Hz: {got:.4} vs the table's {w}");
    }
    eprintln!("largest relative difference from the table: {worst:.2e}");
}

#[test]
fn every_weighting_gives_the_standards_table() {
    // Wk's test for Wd, Wc and We (Tables 3 and 4): the analog transfer
    // functions of Table A.2 against the tabulated factors, 0.5–80 Hz, to the
    // same 0.5%. Observed: Wd 0.33%, Wc 0.39%, We 0.36%.
    for w in Weighting::ALL {
        let mut worst = 0.0f64;
        for &(f, table) in w.table() {
            let got = w.gain(f);
            let rel = (got / table - 1.0).abs();
            worst = worst.max(rel);
            assert!(
                rel < 5e-3,
                "{} at {f} Hz: {got:.4} vs the table's {table}",
                w.name()
            );
        }
        eprintln!("{}: largest relative difference {worst:.2e}", w.name());
    }
}

#[test]
fn wd_at_10_hz_is_misprinted_in_the_standard() {
    // WD_TABLE's note: the printed 0.212 is 4.9% above the transfer function,
    // which We's table confirms one octave down (H_t depends on f/f3 only).
    let wd10 = Weighting::Wd.gain(10.0);
    assert!(
        (wd10 / WD_10_HZ_AS_PRINTED - 1.0 + 0.0486).abs() < 5e-4,
        "{wd10}"
    );
    let we5 = WE_TABLE.iter().find(|&&(f, _)| f == 5.0).unwrap().1;
    assert!((wd10 / we5 - 1.0).abs() < 2e-3, "{wd10} vs We(5 Hz) {we5}");
    assert!((Weighting::Wd.gain(10.0) / Weighting::We.gain(5.0) - 1.0).abs() < 1e-4);
}

#[test]
fn the_digital_weightings_departures_are_what_the_docs_say() {
    // WeightingFilter's doc and MODEL.md: Wk / Wd / Wc / We.
    let said = [
        (1000.0, ["0.65", "0.94", "0.65", "0.75"]),
        (2000.0, ["0.24", "0.48", "0.39", "0.45"]),
        (500.0, ["2.6", "3.3", "2.8", "4.0"]),
    ];
    for (rate_hz, percents) in said {
        for (w, percent) in Weighting::ALL.into_iter().zip(percents) {
            let d = 100.0 * w.table_departure(rate_hz);
            let shown = if d < 1.0 {
                format!("{d:.2}")
            } else {
                format!("{d:.1}")
            };
            assert_eq!(shown, percent, "{} at {rate_hz} Hz: {d}%", w.name());
        }
    }
}

#[test]
fn wk_through_either_filter_is_the_same_bit_for_bit() {
    let fs = 1000.0;
    let x: Vec<f64> = (0..3000)
        .map(|k| (0.037 * k as f64).sin() + 0.3 * (0.71 * k as f64).cos())
        .collect();
    let a = WkFilter::apply(&x, fs);
    let b = WeightingFilter::apply(Weighting::Wk, &x, fs);
    assert!(a.iter().zip(&b).all(|(p, q)| p.to_bits() == q.to_bits()));
    assert_eq!(wk_gain(3.7).to_bits(), Weighting::Wk.gain(3.7).to_bits());
}

#[test]
fn the_comfort_axes_take_the_standards_weightings_and_factors() {
    use ComfortAxis::*;
    let expect = [
        (SeatX, Weighting::Wd, 1.0),
        (SeatY, Weighting::Wd, 1.0),
        (SeatZ, Weighting::Wk, 1.0),
        (SeatRoll, Weighting::We, 0.63),
        (SeatPitch, Weighting::We, 0.40),
        (SeatYaw, Weighting::We, 0.20),
        (BackX, Weighting::Wc, 0.80),
        (BackY, Weighting::Wd, 0.50),
        (BackZ, Weighting::Wd, 0.40),
        (FeetX, Weighting::Wk, 0.25),
        (FeetY, Weighting::Wk, 0.25),
        (FeetZ, Weighting::Wk, 0.40),
    ];
    assert_eq!(ComfortAxis::ALL.len(), expect.len());
    for ((axis, w, k), listed) in expect.into_iter().zip(ComfortAxis::ALL) {
        assert_eq!(axis, listed);
        assert_eq!(axis.weighting(), w, "{}", axis.name());
        assert_eq!(axis.factor(), k, "{}", axis.name());
        assert_eq!(axis.is_rotational(), w == Weighting::We, "{}", axis.name());
    }
}

#[test]
fn the_total_value_of_two_equal_axes_is_root_two_of_one() {
    let one = PointVibration::new().with(ComfortAxis::SeatZ, 0.3);
    let two = one.clone().with(ComfortAxis::SeatX, 0.3);
    assert_eq!(one.vibration_total_value_m_s2(), 0.3);
    let r = two.vibration_total_value_m_s2() / one.vibration_total_value_m_s2();
    assert!((r - SQRT_2).abs() < 1e-15, "{r}");
    // A rotation counts k·a_w: 0.5 rad/s² of roll is 0.315 m/s².
    let roll = PointVibration::new().with(ComfortAxis::SeatRoll, 0.5);
    assert!((roll.vibration_total_value_m_s2() - 0.315).abs() < 1e-15);
    // sqrt(0.3² + 0.4²) with k = 1, and nothing measured is 0.
    let p = PointVibration::new()
        .with(ComfortAxis::SeatZ, 0.3)
        .with(ComfortAxis::SeatY, 0.4);
    assert!((p.vibration_total_value_m_s2() - 0.5).abs() < 1e-15);
    assert_eq!(PointVibration::new().vibration_total_value_m_s2(), 0.0);
    // Large values do not overflow the squares.
    let big = PointVibration::new()
        .with(ComfortAxis::SeatZ, 1e200)
        .with(ComfortAxis::SeatX, 1e200);
    assert!(big.vibration_total_value_m_s2().is_finite());
}
