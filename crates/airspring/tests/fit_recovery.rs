//! Synthetic recovery (issue 4): data from the model itself at known parameters
//! (c_s = 14 lbf·s/ft, accumulator 0.05 ft³, dead band 0.02), closed and open
//! configurations, 15 driving frequencies each, 1% multiplicative noise from a
//! fixed seed; starting from the thesis defaults, the fit recovers each
//! parameter within its own standard error ([`assert_recovered`]).
//!
//! The data-generating and the fitting model are the same (thesis mode, thesis
//! step); the runs are shortened to 7 s with the amplitudes measured after 4 s
//! to keep the test fast, in both.

use std::time::Instant;

use airspring::analysis::fit::{
    fit, transmissibility_curve, FitOptions, FitParameter, FitProblem, FitResult,
};
use airspring::io::fit_data::{Configuration, DataPoint, FitData, Observation};
use airspring::params::LawKind;
use airspring::units::{M3_PER_FT3, M_PER_IN, NS_M_PER_LBFS_FT};
use airspring::Parameters;

/// 1% multiplicative noise, standard normal from a seeded ChaCha8 (reproducible
/// on every platform).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    use rand::SeedableRng;
    use rand_distr::Distribution;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    move || rand_distr::StandardNormal.sample(&mut rng)
}

/// How many standard errors a recovered value may lie from the truth: the
/// linearised estimate is normal with the standard error as its deviation, so
/// 3 covers 99.7% of noise draws; a fixed seed makes the draw the same each run,
/// and 3 rather than 2 leaves room for the linearisation and the optimiser's
/// tolerance without letting a real bias through.
const K_STD_ERRORS: f64 = 3.0;

/// The recovered values lie within [`K_STD_ERRORS`] standard errors of the truth,
/// and each standard error means something: below `max_rel` of its value (a
/// multiple of the noise level, which sets the standard errors' scale).
fn assert_recovered(result: &FitResult, truth: &[(FitParameter, f64)], max_rel: f64) {
    for (i, (p, v)) in truth.iter().enumerate() {
        let got = result.fitted[i];
        let se = result.std_error[i].unwrap_or_else(|| {
            panic!(
                "{}: no standard error: {:?}",
                p.name(),
                result.std_error_unavailable
            )
        });
        assert!(
            se > 0.0 && se < max_rel * v,
            "{}: standard error {se:e} against a bound of {:e}",
            p.name(),
            max_rel * v
        );
        assert!(
            (got - v).abs() <= K_STD_ERRORS * se,
            "{}: fitted {got:e}, true {v:e}: {:.2} standard errors off",
            p.name(),
            (got - v).abs() / se
        );
    }
}

fn base() -> Parameters {
    let mut p = Parameters::thesis();
    p.run.duration_s = 7.0;
    p.run.settle_time_s = 4.0;
    p
}

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "hundreds of simulations: run with --release"
)]
fn recovers_damping_accumulator_and_dead_band_within_their_standard_errors() {
    let truth = [
        (
            FitParameter::from_name("cs").unwrap(),
            14.0 * NS_M_PER_LBFS_FT,
        ),
        (
            FitParameter::from_name("accumulator_volume").unwrap(),
            0.05 * M3_PER_FT3,
        ),
        (FitParameter::from_name("dead_band").unwrap(), 0.02),
    ];
    let mut true_params = base();
    for (p, v) in truth {
        p.set(&mut true_params, v);
    }
    let configs = [
        Configuration {
            law: LawKind::Passive,
            orifice_diameter_m: 0.0,
        },
        Configuration {
            law: LawKind::Passive,
            orifice_diameter_m: 0.5 * M_PER_IN,
        },
    ];
    let omegas: Vec<f64> = (0..15).map(|i| 3.0 + i as f64 * 1.0).collect();
    const NOISE_REL: f64 = 0.01;
    let mut normal = noise(0x5EED_0004);
    let mut points = Vec::new();
    for config in &configs {
        for (w, t) in omegas
            .iter()
            .zip(transmissibility_curve(&true_params, config, &omegas))
        {
            let t = t.unwrap() * (1.0 + NOISE_REL * normal());
            points.push(DataPoint {
                row: points.len() + 1,
                line: points.len() + 2,
                config: *config,
                observation: Observation::Transmissibility {
                    omega_rad_s: *w,
                    value: t,
                },
            });
        }
    }
    let problem = FitProblem::new(
        base(),
        FitData { points },
        truth.iter().map(|(p, _)| *p).collect(),
        &[],
        FitOptions::default(),
    )
    .unwrap();
    let clock = Instant::now();
    let result = fit(&problem, &mut |_| {}).unwrap();
    let elapsed = clock.elapsed();
    eprintln!(
        "fit: {} iterations, {} evaluations, {:.1} s, rms {:.4} -> {:.4}, {}",
        result.iterations,
        result.evaluations,
        elapsed.as_secs_f64(),
        result.start_residual_rms,
        result.residual_rms,
        result.termination
    );
    for (i, (p, v)) in truth.iter().enumerate() {
        let got = result.fitted[i];
        let err = (got - v) / v;
        eprintln!(
            "{:>20}: true {:.6} {}, start {:.6}, fitted {:.6} ± {:?} ({:+.2}%)",
            p.name(),
            p.to_thesis(*v),
            p.thesis_unit(),
            p.to_thesis(result.start[i]),
            p.to_thesis(got),
            result.std_error[i].map(|s| p.to_thesis(s)),
            100.0 * err
        );
    }
    eprintln!("correlation {:?}", result.correlation);
    // The residuals are the noise: their RMS near its 1%, so the standard errors
    // (scaled by it) are the noise's.
    assert!(
        (0.5 * NOISE_REL..1.5 * NOISE_REL).contains(&result.residual_rms),
        "residual RMS {}",
        result.residual_rms
    );
    // 1% noise on 30 points: a parameter the curves determine is known to a few
    // percent at most; 10 × the noise level is the bound.
    assert_recovered(&result, &truth, 10.0 * NOISE_REL);
}

#[test]
fn impulse_results_alone_determine_the_damping() {
    // An impulse row (damped frequency and damping ratio of the closed spring's
    // free response) simulated at c_s = 14 lbf·s/ft; the fit from the thesis's
    // 11 lbf·s/ft finds it again. The data are exact and leave one degree of
    // freedom, so there is no noise to set a standard error by: the tolerance is
    // the optimiser's, a fixed 1%.
    use airspring::analysis::impulse::{simulate_impulse, ImpulseOptions};
    let cs = 14.0 * NS_M_PER_LBFS_FT;
    let mut truth = Parameters::thesis();
    truth.vehicle.spring_damping_n_s_m = cs;
    let r = simulate_impulse(&truth, &ImpulseOptions::default())
        .unwrap()
        .response;
    let data = FitData::parse(&format!(
        "law,orifice_in,omega_rad_s,transmissibility,damped_frequency_rad_s,damping_ratio,impulse_velocity_m_s\n\
         passive,0,,,{},{},0.1\n",
        r.damped_frequency_rad_s, r.damping_ratio
    ))
    .unwrap();
    let problem = FitProblem::new(
        Parameters::thesis(),
        data,
        vec![FitParameter::from_name("cs").unwrap()],
        &[],
        FitOptions::default(),
    )
    .unwrap();
    let result = fit(&problem, &mut |_| {}).unwrap();
    let err = (result.fitted[0] - cs) / cs;
    eprintln!(
        "impulse-only fit: cs = {:.4} lbf·s/ft ({:+.3}%), rms {:.2e}",
        FitParameter::from_name("cs")
            .unwrap()
            .to_thesis(result.fitted[0]),
        100.0 * err,
        result.residual_rms
    );
    assert!(err.abs() < 0.01, "{:+.3}% off", 100.0 * err);
    assert_eq!(result.residuals.len(), 2);
    // Deterministic: the same input gives the same fit, bit for bit.
    let again = fit(&problem, &mut |_| {}).unwrap();
    assert_eq!(again, result);
}

#[test]
#[cfg_attr(debug_assertions, ignore = "many rig runs: run with --release")]
fn recovers_a_pipe_diameter_and_polytropic_exponent_from_dynamic_stiffness() {
    // Synthetic rig data from the pipe model at d = 4 mm, n = 1.2 (|K| and loss angle at
    // 8 frequencies, 0.5% noise on |K|, 0.1° on the angle); from the defaults
    // (12.7 mm, γ) the fit recovers both within their standard errors.
    use airspring::analysis::stiffness::{stiffness_at, StiffnessSettings};
    use airspring::params::{FlowModelKind, IntegratorKind};
    let mut base = Parameters::thesis();
    base.solver.integrator = IntegratorKind::Adaptive;
    base.solver.flow_model = FlowModelKind::Pipe;
    base.orifice.dead_band = 0.0;
    base.orifice.open_diameter_m = 0.5 * M_PER_IN;
    let mut truth = base;
    FitParameter::from_name("pipe_diameter")
        .unwrap()
        .set(&mut truth, 0.004);
    FitParameter::from_name("polytropic_exponent")
        .unwrap()
        .set(&mut truth, 1.2);
    let settings = StiffnessSettings::new(0.001);
    let mut n = noise(7);
    let points: Vec<DataPoint> = [0.05, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0]
        .iter()
        .enumerate()
        .map(|(i, &f)| {
            let k = stiffness_at(&truth, &settings, f).unwrap();
            DataPoint {
                row: i + 1,
                line: i + 2,
                config: Configuration {
                    law: LawKind::Passive,
                    orifice_diameter_m: f64::NAN,
                },
                observation: Observation::Stiffness {
                    frequency_hz: f,
                    amplitude_m: 0.001,
                    stiffness_n_m: k.stiffness_n_m * (1.0 + 0.005 * n()),
                    loss_angle_deg: Some(k.loss_angle_deg + 0.1 * n()),
                },
            }
        })
        .collect();
    let problem = FitProblem::new(
        base,
        FitData { points },
        vec![
            FitParameter::from_name("pipe_diameter").unwrap(),
            FitParameter::from_name("polytropic_exponent").unwrap(),
        ],
        &[],
        // From the defaults alone Nelder–Mead settles in a second basin (d ≈ 22 mm,
        // n ≈ 1.29, residual RMS 0.68): the bore's misfit has two over 1–50 mm.
        FitOptions {
            global_samples: 30,
            ..FitOptions::default()
        },
    )
    .unwrap();
    let t0 = Instant::now();
    let r = fit(&problem, &mut |_| {}).unwrap();
    eprintln!(
        "fitted {:?} in {:.1} s, rms {:.2e} -> {:.2e}",
        r.fitted,
        t0.elapsed().as_secs_f64(),
        r.start_residual_rms,
        r.residual_rms
    );
    eprintln!("standard errors {:?}", r.std_error);
    // The relative residuals are of order 0.5% (|K|) and 0.1°/max(|φ|, 1°): a
    // standard error below 10 × 0.5% of the value means the rig determines both.
    assert_recovered(
        &r,
        &[
            (FitParameter::from_name("pipe_diameter").unwrap(), 0.004),
            (FitParameter::from_name("polytropic_exponent").unwrap(), 1.2),
        ],
        10.0 * 0.005,
    );
}
