//! Shared harness: analytic references and small run helpers for the physics tests.
#![allow(dead_code)] // each test binary uses a different subset

use airspring::params::IntegratorKind;
use airspring::params::LawKind;
use airspring::physics::LinearSpring;
use airspring::run::{simulate, NoRecording, RunReport};
use airspring::units::M_PER_IN;
use airspring::Parameters;

/// The thesis vehicle with a law, an open diameter (inches) and a driving frequency.
pub fn thesis_with(law: LawKind, orifice_in: f64, omega_rad_s: f64) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = law;
    p.orifice.open_diameter_m = orifice_in * M_PER_IN;
    p.terrain.omega_rad_s = omega_rad_s;
    p
}

/// Runs to the end and returns the report (panics with the error on failure).
pub fn run(p: &Parameters) -> RunReport {
    simulate(p, &mut NoRecording).unwrap_or_else(|e| panic!("run failed: {e}"))
}

/// Same parameters, other integrator (and the lag that goes with it).
pub fn with_integrator(p: &Parameters, i: IntegratorKind) -> Parameters {
    let mut q = *p;
    q.solver.integrator = i;
    q.solver.pressure_lag = None;
    q
}

/// Transmissibility of a one-mass linear spring–dashpot to its base motion:
/// `|(k + iωc) / (k − mω² + iωc)|` (e.g. Thomson, *Theory of Vibration*, §3.5).
pub fn linear_transmissibility(k_n_m: f64, c_n_s_m: f64, m_kg: f64, omega_rad_s: f64) -> f64 {
    let (re_n, im_n) = (k_n_m, omega_rad_s * c_n_s_m);
    let (re_d, im_d) = (
        k_n_m - m_kg * omega_rad_s * omega_rad_s,
        omega_rad_s * c_n_s_m,
    );
    ((re_n * re_n + im_n * im_n) / (re_d * re_d + im_d * im_d)).sqrt()
}

/// The closed spring's linear transmissibility for a parameter set (MODEL.md's k).
pub fn closed_linear_transmissibility(p: &Parameters, omega_rad_s: f64) -> f64 {
    let lin = LinearSpring::of(p);
    linear_transmissibility(
        lin.closed_stiffness_n_m,
        p.vehicle.spring_damping_n_s_m,
        p.vehicle.sprung_mass_kg,
        omega_rad_s,
    )
}

/// Whether `a` and `b` agree to the relative tolerance `tol`: approx's
/// `relative_eq` with no absolute floor, `|a − b| ≤ tol · max(|a|, |b|)` (NaN agrees
/// with nothing; the tests' one tolerance helper).
pub fn rel(a: f64, b: f64, tol: f64) -> bool {
    approx::relative_eq!(a, b, epsilon = 0.0, max_relative = tol)
}

/// A sampled road's variance octave by octave against `∫ Gd dn` of `spec`, from
/// the band's bottom up: `(lo, hi, measured, expected)` for each octave, the
/// measured one a Welch PSD (`welch::psd`, segments of `segment_m`) of heights
/// `z` every `dx_m` summed over the octave's bins.
pub fn octaves_against_gd(
    z: &[f64],
    dx_m: f64,
    segment_m: f64,
    spec: &airspring::excitation::Iso8608Spec,
) -> Vec<(f64, f64, f64, f64)> {
    let (n, g) = airspring::measure::welch::psd(z, 1.0 / dx_m, (segment_m / dx_m) as usize)
        .expect("enough samples");
    let dn = n[1] - n[0];
    let (mut lo, top) = spec.band_cycles_m;
    let mut out = Vec::new();
    while lo * 2.0 <= top + 1e-9 {
        let hi = lo * 2.0;
        let measured: f64 = n
            .iter()
            .zip(&g)
            .filter(|(f, _)| **f >= lo && **f < hi)
            .map(|(_, p)| p * dn)
            .sum();
        out.push((lo, hi, measured, spec.band_variance_m2(lo, hi)));
        lo = hi;
    }
    out
}
