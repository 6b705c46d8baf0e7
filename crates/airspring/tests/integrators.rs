//! The integrator harness (issue 20, after diffsol's): every integrator — the
//! thesis's predictor–corrector, RK4, Dormand–Prince 5(4) — through one function
//! ([`solve`]) on analytic references, with its observed order of convergence
//! checked and its counters pinned; then each on the car models it drives
//! ([`car`]: stagewise under the fixed-step ones, hybrid and network under
//! Dormand–Prince), against MODEL.md's linearised natural frequency.
//!
//! The physics assertions are the orders and the analytic errors; the pinned
//! counters are regressions (a silent change in a scheme, its start or its step
//! control shows), printed by
//! `cargo test --release -p airspring --test integrators -- --nocapture`.

mod common;

use airspring::control::AnyLaw;
use airspring::error::SimError;
use airspring::excitation::{AnyTerrain, Terrain};
use airspring::integrators::{
    Dopri5, Integrator, OdeSystem, Rk4, SolverStats, StepControl, ThesisIntegrator,
};
use airspring::params::{IntegratorKind, LawKind};
use airspring::physics::{AnyFlow, LinearSpring, State};
use airspring::run::{
    hybrid_system, network_system, stagewise_system, AdaptiveRun, AdaptiveSettings, FixedStepRun,
    NoRecording,
};
use airspring::Parameters;
use common::rel;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Method {
    Thesis,
    Rk4,
    Dopri5,
}

const METHODS: [Method; 3] = [Method::Thesis, Method::Rk4, Method::Dopri5];

/// An ODE with its exact solution.
trait Reference<const N: usize>: OdeSystem<N> {
    const NAME: &'static str;
    fn y0(&self) -> [f64; N];
    fn exact(&self, t: f64) -> [f64; N];
}

/// `y' = −r y`: `y = e^(−r t)`.
struct Decay {
    rate_per_s: f64,
}

impl OdeSystem<1> for Decay {
    fn rhs(&mut self, _t: f64, y: &[f64; 1], d: &mut [f64; 1]) -> Result<(), SimError> {
        d[0] = -self.rate_per_s * y[0];
        Ok(())
    }
}

impl Reference<1> for Decay {
    const NAME: &'static str = "decay";
    fn y0(&self) -> [f64; 1] {
        [1.0]
    }
    fn exact(&self, t: f64) -> [f64; 1] {
        [(-self.rate_per_s * t).exp()]
    }
}

/// `x'' = −ω² x` from `(1, 0)`: `x = cos ωt`, `v = −ω sin ωt`.
struct Oscillator {
    omega_rad_s: f64,
}

impl OdeSystem<2> for Oscillator {
    fn rhs(&mut self, _t: f64, y: &[f64; 2], d: &mut [f64; 2]) -> Result<(), SimError> {
        d[0] = y[1];
        d[1] = -self.omega_rad_s * self.omega_rad_s * y[0];
        Ok(())
    }
}

impl Reference<2> for Oscillator {
    const NAME: &'static str = "oscillator";
    fn y0(&self) -> [f64; 2] {
        [1.0, 0.0]
    }
    fn exact(&self, t: f64) -> [f64; 2] {
        let w = self.omega_rad_s;
        [(w * t).cos(), -w * (w * t).sin()]
    }
}

/// `y' = −y + sin ωt` from 1, time-dependent (so each scheme's stage times count):
/// `y = (1 + ω/(1+ω²)) e^(−t) + (sin ωt − ω cos ωt)/(1+ω²)`.
struct Driven {
    omega_rad_s: f64,
}

impl OdeSystem<1> for Driven {
    fn rhs(&mut self, t: f64, y: &[f64; 1], d: &mut [f64; 1]) -> Result<(), SimError> {
        d[0] = -y[0] + (self.omega_rad_s * t).sin();
        Ok(())
    }
}

impl Reference<1> for Driven {
    const NAME: &'static str = "driven decay";
    fn y0(&self) -> [f64; 1] {
        [1.0]
    }
    fn exact(&self, t: f64) -> [f64; 1] {
        let w = self.omega_rad_s;
        let q = 1.0 + w * w;
        [(1.0 + w / q) * (-t).exp() + ((w * t).sin() - w * (w * t).cos()) / q]
    }
}

/// Counts the right-hand-side evaluations as the system sees them, whatever the
/// integrator's own accounting says.
struct Counted<'a, S> {
    sys: &'a mut S,
    calls: u64,
}

impl<const N: usize, S: OdeSystem<N>> OdeSystem<N> for Counted<'_, S> {
    fn rhs(&mut self, t: f64, y: &[f64; N], d: &mut [f64; N]) -> Result<(), SimError> {
        self.calls += 1;
        self.sys.rhs(t, y, d)
    }
}

/// What [`solve`] hands back: the state at the end and the counters.
struct Solution<const N: usize> {
    y: [f64; N],
    stats: SolverStats,
}

/// The one driver: `sys` from `y0` at t = 0 to `end_s` by `method` at `resolution`
/// — the fixed step (s, dividing the span) or Dormand–Prince's tolerance (rtol =
/// atol). The evaluations are counted here and must be those the integrator
/// accounts for.
fn solve<const N: usize, S: OdeSystem<N>>(
    method: Method,
    sys: &mut S,
    y0: [f64; N],
    end_s: f64,
    resolution: f64,
) -> Solution<N> {
    let mut sys = Counted { sys, calls: 0 };
    let (mut t, mut y, mut f) = (0.0, y0, [0.0; N]);
    let stats = match method {
        Method::Thesis | Method::Rk4 => {
            let steps = (end_s / resolution).round() as u64;
            assert!(
                rel(steps as f64 * resolution, end_s, 1e-12),
                "the step {resolution} s divides {end_s} s"
            );
            let claimed = if method == Method::Thesis {
                fixed(
                    &mut ThesisIntegrator::new(resolution),
                    &mut sys,
                    &mut t,
                    &mut y,
                    &mut f,
                    steps,
                )
            } else {
                fixed(
                    &mut Rk4::new(resolution),
                    &mut sys,
                    &mut t,
                    &mut y,
                    &mut f,
                    steps,
                )
            };
            assert_eq!(claimed, sys.calls, "{method:?}: evaluations per step");
            assert!(
                rel(t, end_s, 1e-12),
                "{method:?} ends at {t} s, not {end_s} s"
            );
            SolverStats {
                accepted_steps: steps,
                rejected_steps: 0,
                rhs_evaluations: sys.calls,
            }
        }
        Method::Dopri5 => {
            let mut d = Dopri5::<N>::new(StepControl {
                rtol: resolution,
                atol: resolution,
                max_step_s: end_s,
                ..StepControl::default()
            });
            d.start(&mut sys, t, &y, &mut f).unwrap();
            while end_s - t > 1e-12 * end_s {
                let mut y1 = [0.0; N];
                t += d.step_from(&mut sys, t, &y, end_s - t, &mut y1).unwrap();
                y = y1;
            }
            assert_eq!(
                d.stats.rhs_evaluations, sys.calls,
                "Dopri5's evaluation count"
            );
            d.stats
        }
    };
    Solution { y, stats }
}

/// `steps` steps of a fixed-step integrator; returns the evaluations it says it made.
fn fixed<const N: usize, S: OdeSystem<N>, I: Integrator<N>>(
    integrator: &mut I,
    sys: &mut S,
    t: &mut f64,
    y: &mut [f64; N],
    f: &mut [f64; N],
    steps: u64,
) -> u64 {
    integrator.start(sys, *t, y, f).unwrap();
    let mut claimed = 1;
    for _ in 0..steps {
        integrator.step(sys, t, y, f).unwrap();
        claimed += integrator.evaluations_per_step() as u64;
    }
    claimed
}

/// Largest error of a solution of `r` at `end_s` over its components.
fn error_at<const N: usize, R: Reference<N>>(r: &R, y: &[f64; N], end_s: f64) -> f64 {
    let exact = r.exact(end_s);
    (0..N).map(|i| (y[i] - exact[i]).abs()).fold(0.0, f64::max)
}

/// Least-squares slope of `ln b` against `ln a`.
fn log_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().map(|(a, b)| (a.ln(), b.ln())).unzip();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// The observed order of a fixed-step method on `r` over `steps` (each count of
/// steps over `end_s`): the slope of the end-point error against h.
fn fixed_order<const N: usize, R: Reference<N>>(
    method: Method,
    r: &mut R,
    end_s: f64,
    steps: &[u32],
) -> f64 {
    let points: Vec<(f64, f64)> = steps
        .iter()
        .map(|&n| {
            let h = end_s / f64::from(n);
            let y0 = r.y0();
            let s = solve(method, r, y0, end_s, h);
            let e = error_at(r, &s.y, end_s);
            eprintln!(
                "{method:?} on the {}: h = {h:.4e} s, error {e:.3e}",
                R::NAME
            );
            (h, e)
        })
        .collect();
    log_slope(&points)
}

/// MODEL.md "Integration (thesis code)": Gill's Runge–Kutta start and the
/// Adams–Moulton 4 corrector make the thesis scheme fourth order, and RK4 is fourth
/// order. The slopes are observed over an 8-fold range of h, above round-off and
/// the floors of the listing's 8-digit literals (the corrector's weights sum to
/// 1 + 3.7e-8, the predictor's first-order condition is off by 1.5e-7); the thesis
/// scheme's h⁴ term is small on these references, so its h⁵ terms still steepen the
/// slope there (4.2 to 4.9). RK4's lies within 0.3 of 4.
#[test]
fn fixed_step_integrators_converge_at_their_order() {
    let tau = std::f64::consts::TAU;
    let mut all = Vec::new();
    for method in [Method::Thesis, Method::Rk4] {
        let orders = [
            fixed_order(
                method,
                &mut Decay { rate_per_s: 4.0 },
                2.0,
                &[20, 40, 80, 160],
            ),
            fixed_order(
                method,
                &mut Oscillator { omega_rad_s: tau },
                1.25,
                &[25, 50, 100, 200],
            ),
            fixed_order(
                method,
                &mut Driven { omega_rad_s: 5.0 },
                2.0,
                &[20, 40, 80, 160],
            ),
        ];
        eprintln!("{method:?}: observed orders {orders:.3?}");
        all.push((method, orders));
    }
    for (method, orders) in all {
        let (low, high) = match method {
            Method::Thesis => (3.9, 5.0),
            _ => (3.7, 4.3),
        };
        for p in orders {
            assert!((low..=high).contains(&p), "{method:?}: observed order {p}");
        }
    }
}

/// Dormand–Prince on its step-size-controlled path: the error estimate is the
/// fourth-order solution's local error, O(h⁵), so the steps grow as tol^(1/5) and
/// the number of steps N as tol^(−1/5); the propagated fifth-order solution's
/// global error then falls as N^(−5), and stays within a small factor of the
/// tolerance (tolerance proportionality).
#[test]
fn dopri5_converges_at_order_5_on_its_controlled_path() {
    fn check<const N: usize, R: Reference<N>>(r: &mut R, end_s: f64) {
        // The asymptotic range: at looser tolerances the first steps' growth from
        // StepControl::initial_step_s is a visible part of the count.
        let tols = [1e-8, 1e-9, 1e-10, 1e-11];
        let runs: Vec<(f64, f64, f64)> = tols
            .iter()
            .map(|&tol| {
                let y0 = r.y0();
                let s = solve(Method::Dopri5, r, y0, end_s, tol);
                let e = error_at(r, &s.y, end_s);
                let n = s.stats.accepted_steps as f64;
                eprintln!(
                    "Dopri5 on the {}: tol {tol:e}, {n} steps ({} rejected), error {e:.3e}",
                    R::NAME,
                    s.stats.rejected_steps
                );
                (tol, n, e)
            })
            .collect();
        let order = -log_slope(&runs.iter().map(|&(_, n, e)| (n, e)).collect::<Vec<_>>());
        let steps_per_tol = log_slope(&runs.iter().map(|&(t, n, _)| (t, n)).collect::<Vec<_>>());
        eprintln!(
            "Dopri5 on the {}: observed order {order:.3}, steps ∝ tol^{steps_per_tol:.3}",
            R::NAME
        );
        assert!((order - 5.0).abs() < 0.5, "{}: order {order}", R::NAME);
        assert!(
            (steps_per_tol + 0.2).abs() < 0.03,
            "{}: steps ∝ tol^{steps_per_tol}",
            R::NAME
        );
        for (tol, _, e) in runs {
            assert!(e < 20.0 * tol, "{}: tol {tol:e}, error {e:e}", R::NAME);
        }
    }
    check(&mut Decay { rate_per_s: 4.0 }, 2.0);
    check(
        &mut Oscillator {
            omega_rad_s: std::f64::consts::TAU,
        },
        10.0,
    );
    check(&mut Driven { omega_rad_s: 5.0 }, 20.0);
}

/// The car models an integrator drives.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Model {
    Stagewise,
    Hybrid,
    Network,
}

/// The thesis vehicle on its closed spring, released 1 mm above equilibrium with
/// the road still, an undamped spring and a stiff tire: a free oscillation at
/// MODEL.md's `ω_n = sqrt(k/m_s)` (linear to 1e-6 at 1 mm). Each integrator as the
/// library runs it (thesis mode with its pressure lag). Network: the same car
/// assembled on the air network.
fn free_oscillation(method: Method, model: Model) -> Parameters {
    let mut p = Parameters::thesis();
    p.control.law = LawKind::Passive;
    p.orifice.open_diameter_m = 0.0;
    p.terrain.amplitude_m = 0.0;
    p.vehicle.spring_damping_n_s_m = 0.0;
    p.vehicle.tire_frequency_rad_s = 5000.0;
    p.run.step_s = 1e-4;
    p.run.duration_s = 4.0;
    p.run.settle_time_s = 1.0;
    p.run.initial_sprung_displacement_m = 1e-3;
    p.solver.pressure_lag = None;
    p.solver.steady_state_tolerance = 0.0;
    p.solver.integrator = match method {
        Method::Thesis => IntegratorKind::Thesis,
        Method::Rk4 => IntegratorKind::Rk4,
        Method::Dopri5 => IntegratorKind::Adaptive,
    };
    if model == Model::Network {
        // A bump stop puts the car on the air network; 8 cm below the design height,
        // a 1 mm oscillation never touches it, so the physics is the closed spring's.
        p.stops.bump_linear_n_m = 1e5;
        // The dead band belongs to the two-volume orifice model only.
        p.orifice.dead_band = 0.0;
    }
    p.validate().unwrap();
    p
}

/// One car run: its counters, the sprung mass's response frequency and the end state.
struct CarRun {
    stats: SolverStats,
    response_rad_s: f64,
    end: State,
    end_s: f64,
}

/// `p` on `model` under `method`, through the library's drivers (the fixed-step run
/// over the stagewise car, the adaptive run with located events over the hybrid or
/// network car), stepped to the end so the rejected steps can be read.
fn car(method: Method, model: Model, p: &Parameters) -> CarRun {
    let tau = std::f64::consts::TAU;
    match (method, model) {
        (Method::Thesis | Method::Rk4, Model::Stagewise) => {
            let sys = stagewise_system(p).unwrap();
            let h = p.run.step_s;
            let r = if method == Method::Thesis {
                FixedStepRun::start(p, sys, ThesisIntegrator::new(h))
                    .unwrap()
                    .run(&mut NoRecording)
            } else {
                FixedStepRun::start(p, sys, Rk4::new(h))
                    .unwrap()
                    .run(&mut NoRecording)
            }
            .unwrap();
            CarRun {
                stats: SolverStats {
                    accepted_steps: r.steps,
                    rejected_steps: 0,
                    rhs_evaluations: r.rhs_evaluations,
                },
                response_rad_s: r.measurement.unwrap().sprung_response_hz.unwrap() * tau,
                end: r.final_state,
                end_s: r.end_time_s,
            }
        }
        (Method::Dopri5, Model::Hybrid) => adaptive(AdaptiveRun::start(
            p,
            hybrid_system(p).unwrap(),
            AdaptiveSettings::of(p),
        )),
        (Method::Dopri5, Model::Network) => {
            let terrain = AnyTerrain::of(p).unwrap();
            let law = AnyLaw::of(p, terrain.driving_frequency_rad_s());
            let sys = network_system(p, law, terrain, AnyFlow::new(p)).unwrap();
            adaptive(AdaptiveRun::start(p, sys, AdaptiveSettings::of(p)))
        }
        other => panic!("{other:?} is not a pairing the library runs"),
    }
}

fn adaptive<S: airspring::model::HybridSystem>(run: Result<AdaptiveRun<S>, SimError>) -> CarRun {
    let mut run = run.unwrap();
    while !run.step(&mut NoRecording).unwrap().is_final() {}
    CarRun {
        stats: run.integrator.stats,
        response_rad_s: run.measurement().unwrap().sprung_response_hz.unwrap()
            * std::f64::consts::TAU,
        end: *run.state(),
        end_s: run.time_s(),
    }
}

const PAIRINGS: [(Method, Model); 4] = [
    (Method::Thesis, Model::Stagewise),
    (Method::Rk4, Model::Stagewise),
    (Method::Dopri5, Model::Hybrid),
    (Method::Dopri5, Model::Network),
];

/// Every integrator on every car model it drives rings at MODEL.md's linearised
/// natural frequency of the closed spring: within 1e-3 (the fixed-step runs time
/// their zero crossings to a step, 1.6e-4 of the period; the adaptive ones locate
/// them).
#[test]
fn the_closed_car_rings_at_model_md_natural_frequency_under_every_integrator() {
    for (method, model) in PAIRINGS {
        let p = free_oscillation(method, model);
        let predicted = LinearSpring::of(&p).closed_natural_frequency_rad_s;
        let r = car(method, model, &p);
        eprintln!(
            "{method:?} on {model:?}: {:.6} rad/s, linearised {predicted:.6} rad/s",
            r.response_rad_s
        );
        assert!(
            rel(r.response_rad_s, predicted, 1e-3),
            "{method:?} on {model:?}: {} rad/s, linearised {predicted} rad/s",
            r.response_rad_s
        );
    }
}

/// On the car (self-convergence of the end state at h, h/2, h/4, where the model's
/// own error cancels): RK4 keeps its order 4, and the thesis's pressure lag
/// (MODEL.md "A lag in the listing": the force uses the pressure of the previous
/// evaluation) makes thesis mode first order, "vanishing as h → 0". Without the lag
/// the thesis scheme's changes are some 1e-5 of the lag's: below its h⁴ range here,
/// where the listing's 8-digit predictor literals (first-order condition off by
/// 1.5e-7) leave an O(h) term of about 1e-8 h.
#[test]
fn on_the_car_rk4_keeps_its_order_and_the_thesis_lag_is_first_order() {
    // Binary steps, so that 2 s is a whole number of them also as the thesis
    // integrator sums its time (t += h): else the end moves by a step, O(h).
    let steps_s = [1.0 / 256.0, 1.0 / 512.0, 1.0 / 1024.0];
    let changes = |method: Method, lag: bool| {
        let x: Vec<f64> = steps_s
            .iter()
            .map(|&h| {
                let mut p = free_oscillation(method, Model::Stagewise);
                p.run.duration_s = 2.0;
                p.run.settle_time_s = 0.5;
                p.run.step_s = h;
                // The thesis tire: the stiff one of the frequency test is unstable here.
                p.vehicle.tire_frequency_rad_s = Parameters::thesis().vehicle.tire_frequency_rad_s;
                p.solver.pressure_lag = Some(lag);
                let r = car(method, Model::Stagewise, &p);
                assert_eq!(r.end_s, 2.0, "h = {h} s");
                r.end.sprung_displacement_m()
            })
            .collect();
        let (d1, d2) = ((x[0] - x[1]).abs(), (x[1] - x[2]).abs());
        eprintln!(
            "{method:?} (lag {lag}) on the car: x_s(2 s) changes {d1:.3e}, {d2:.3e} m (order {:.3})",
            (d1 / d2).log2()
        );
        (d1, d2)
    };
    let (r1, r2) = changes(Method::Rk4, false);
    let (l1, l2) = changes(Method::Thesis, true);
    let (t1, t2) = changes(Method::Thesis, false);
    assert!(((r1 / r2).log2() - 4.0).abs() < 0.3, "RK4: {r1:e}, {r2:e}");
    assert!(((l1 / l2).log2() - 1.0).abs() < 0.2, "lag: {l1:e}, {l2:e}");
    assert!(
        t1 < 1e-4 * l1 && t2 < 1e-4 * l2,
        "thesis without the lag: {t1:e}, {t2:e}"
    );
}

/// Counters of each integrator on one analytic reference and on each car model it
/// drives, pinned (regressions, not physics: update deliberately, from the run in
/// the module's header).
#[test]
fn solver_statistics_are_pinned_per_integrator_and_car_model() {
    let omega = std::f64::consts::TAU;
    let mut got = Vec::new();
    for (method, resolution) in [
        (Method::Thesis, 0.025),
        (Method::Rk4, 0.025),
        (Method::Dopri5, 1e-8),
    ] {
        let mut r = Oscillator { omega_rad_s: omega };
        let y0 = r.y0();
        let s = solve(method, &mut r, y0, 1.25, resolution).stats;
        got.push((format!("{method:?} on the oscillator"), s));
    }
    for (method, model) in PAIRINGS {
        let s = car(method, model, &free_oscillation(method, model)).stats;
        got.push((format!("{method:?} on {model:?}"), s));
    }
    let got: Vec<(String, [u64; 3])> = got
        .into_iter()
        .map(|(name, s)| {
            (
                name,
                [s.accepted_steps, s.rejected_steps, s.rhs_evaluations],
            )
        })
        .collect();
    for (name, s) in &got {
        eprintln!(
            "pinned: {name}: steps {}, rejected {}, rhs evaluations {}",
            s[0], s[1], s[2]
        );
    }
    let pinned: Vec<(String, [u64; 3])> = PINNED
        .iter()
        .map(|(name, s)| (name.to_string(), *s))
        .collect();
    assert_eq!(got, pinned);
}

/// Steps, rejected steps, rhs evaluations. The fixed-step counts are 2n + 7 (three
/// Gill steps of four evaluations, then two a step, and one at the start) and
/// 4n + 1; the network car without elements in the air path takes the hybrid car's
/// steps.
const PINNED: [(&str, [u64; 3]); 7] = [
    ("Thesis on the oscillator", [50, 0, 107]),
    ("Rk4 on the oscillator", [50, 0, 201]),
    ("Dopri5 on the oscillator", [90, 0, 541]),
    ("Thesis on Stagewise", [40000, 0, 80007]),
    ("Rk4 on Stagewise", [40000, 0, 160001]),
    ("Dopri5 on Hybrid", [7277, 1077, 50125]),
    ("Dopri5 on Network", [7277, 1077, 50125]),
];

/// The harness's method for each integrator the library names: exhaustive, so a new
/// one does not compile until it is in the harness.
fn method_of(kind: IntegratorKind) -> Method {
    match kind {
        IntegratorKind::Thesis => Method::Thesis,
        IntegratorKind::Rk4 => Method::Rk4,
        IntegratorKind::Adaptive => Method::Dopri5,
    }
}

#[test]
fn every_integrator_the_library_names_is_in_the_harness_and_drives_a_car() {
    for &kind in IntegratorKind::ALL {
        let m = method_of(kind);
        assert!(METHODS.contains(&m), "{kind:?}");
        assert!(
            PAIRINGS.iter().any(|(p, _)| *p == m),
            "{kind:?} drives no car"
        );
        assert_eq!(
            free_oscillation(m, Model::Stagewise).solver.integrator,
            kind
        );
    }
}
