//! Dynamic stiffness of the spring with its accumulator and air path, as a
//! servo-hydraulic rig measures it (MODEL.md "Dynamic stiffness"): the spring
//! compressed by `x(t) = X sin(2πft)` about its static height, no masses, the
//! force the air's (gauge pressure × piston area; the car's viscous c_s is not
//! in it), and per frequency the first harmonic of force against displacement
//! over the steady cycle:
//!
//! ```text
//! F(t) ≈ F̄ + a sin(ωt) + b cos(ωt),   K = (a + i b)/X,   |K|,  loss angle φ = atan2(b, a)
//! energy per cycle  E = ∮ F dx = π X b = π X² |K| sin φ
//! ```
//!
//! The control law opens and closes the path as on the car, seeing the spring's
//! extension as x_s (= −x) and its rate as v_s, the tire still: the thesis's laws
//! switch where x or ẋ is zero, at quarter cycles, so the rig decides the law once
//! per quarter cycle (exactly where it would switch) and restarts the integrator
//! when it does.

use std::f64::consts::{PI, TAU};

use rayon::prelude::*;

use crate::control::{AnyLaw, ControlInput, ControlLaw};
use crate::error::{Error, StiffnessError};
use crate::integrators::{Dopri5, Integrator, Rk4, StepControl};
use crate::limits::{
    MAX_ADAPTIVE_STEPS, MAX_FIXED_STEPS, MAX_RIG_CYCLES, MAX_STIFFNESS_POINTS, MAX_TIME_S,
    MIN_RIG_CYCLES,
};
use crate::model::rig::SpringRig;
use crate::params::Parameters;
use crate::physics::time_scales::fastest_rate;
use crate::physics::{AnyFlow, Banded, DeadBand, SpringGeometry, State, STATE_CAPACITY};
use crate::run::adaptive::{check_step_budget, name_the_cause};

/// The dead band's fixed-step rig runs this many cycles: it averages cycles 9–24.
const BANDED_WARMUP: u32 = 8;
const BANDED_AVERAGED: u32 = 16;

/// The rig's harmonic is resolved to 1/RESOLUTION (0.1%) of itself.
const RESOLUTION: f64 = 1e3;

/// How a stiffness test runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessSettings {
    /// Compression amplitude X (m).
    pub amplitude_m: f64,
    /// Static height H (m); `None`: the design height.
    pub static_height_m: Option<f64>,
    /// A cycle is steady when its first harmonic changes less than this (relative),
    /// with the geometric tail of the changes still to come included.
    pub steady_tolerance: f64,
    /// At most this many cycles per frequency.
    pub max_cycles: u32,
    /// Samples per cycle for the harmonic (the rectangle rule, exact for a periodic
    /// band-limited force).
    pub samples_per_cycle: usize,
    /// Relative tolerance of the integration.
    pub rtol: f64,
}

impl StiffnessSettings {
    /// The defaults at amplitude X.
    pub fn new(amplitude_m: f64) -> Self {
        Self {
            amplitude_m,
            static_height_m: None,
            steady_tolerance: 1e-6,
            max_cycles: MAX_RIG_CYCLES,
            samples_per_cycle: 128,
            rtol: 1e-9,
        }
    }
}

/// One frequency of a stiffness test.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StiffnessPoint {
    /// f (Hz).
    pub frequency_hz: f64,
    /// X (m).
    pub amplitude_m: f64,
    /// |K| (N/m).
    pub stiffness_n_m: f64,
    /// φ, the force's lead over the displacement (degrees).
    pub loss_angle_deg: f64,
    /// π X² |K| sin φ: what the rig puts in per cycle (J).
    pub energy_per_cycle_j: f64,
    /// The work done on the gas over the last cycle, −∮ p_s dV (J).
    pub gas_work_per_cycle_j: f64,
    /// The gas's stored energy at the cycle's end less at its start (J; 0 isothermal).
    pub stored_energy_change_j: f64,
    /// F̄, the mean force (N).
    pub mean_force_n: f64,
    /// Cycles run.
    pub cycles: u32,
    /// Whether the response became steady within the cycle cap.
    pub steady: bool,
}

/// The smallest amplitude whose first harmonic the rig resolves at the static
/// height H (m): `1e3 · rtol · H`, 1e-6 H at the default rtol of 1e-9. The rig
/// integrates the air to `rtol` of its static state, and a stroke X moves that
/// state by about X/H of it, so a harmonic resolved to 0.1% needs X/H ≥ 1e3 rtol.
/// The rounding of `h = H − x` and of the force about its mean F̄ is ε ≈ 2.2e-16
/// of the static values, 1e7 times below that (and at X ≤ ε H, `h` does not move
/// at all: |K| and the loss angle would be rounding noise).
pub fn min_amplitude_m(static_height_m: f64, s: &StiffnessSettings) -> f64 {
    static_height_m * RESOLUTION * s.rtol.max(f64::EPSILON)
}

/// Checks a test's amplitude and static height against the stroke of `p`.
pub fn check_setup(p: &Parameters, s: &StiffnessSettings) -> Result<f64, StiffnessError> {
    let a = &p.air_spring;
    let x = s.amplitude_m;
    if !(x.is_finite() && x > 0.0) {
        return Err(StiffnessError::BadAmplitude(x));
    }
    let h = s.static_height_m.unwrap_or(a.design_height_m);
    let (min_m, max_m) = (a.stroke_min_m, a.stroke_max_m);
    if !(h >= min_m && h <= max_m) {
        return Err(StiffnessError::StaticHeightOutsideStroke {
            height_m: h,
            min_m,
            max_m,
        });
    }
    let min_x = min_amplitude_m(h, s);
    if x < min_x {
        return Err(StiffnessError::AmplitudeTooSmall {
            amplitude_m: x,
            min_m: min_x,
            relative: min_x / h,
            height_m: h,
        });
    }
    if h - x < min_m || h + x > max_m {
        return Err(StiffnessError::AmplitudeBeyondStroke {
            amplitude_m: x,
            height_m: h,
            low_m: h - x,
            high_m: h + x,
            min_m,
            max_m,
        });
    }
    Ok(h)
}

/// Whether the rig steps through the thesis's dead band at a fixed step (see
/// [`stiffness_at`]).
fn banded(p: &Parameters) -> bool {
    p.orifice.dead_band > 0.0 && !p.uses_air_network()
}

/// Samples a cycle for the harmonic (a multiple of 4: the law decides per quarter).
fn samples_a_cycle(s: &StiffnessSettings) -> usize {
    4 * (s.samples_per_cycle.max(8) / 4)
}

/// RK4 steps per harmonic sample of the dead band's fixed-step rig: ≥ 2048 steps a
/// cycle, each ≤ 0.2 ms.
fn banded_steps_per_sample(period_s: f64, m: usize) -> f64 {
    (period_s / 2e-4 / m as f64).ceil().max((2048 / m) as f64)
}

/// Checks one frequency against the rig's caps before it runs: a finite number > 0
/// whose [`MIN_RIG_CYCLES`] cycles end by [`MAX_TIME_S`], and, with the thesis's
/// dead band, whose fixed-step cycles take at most [`MAX_FIXED_STEPS`] steps.
pub fn check_frequency(
    p: &Parameters,
    s: &StiffnessSettings,
    frequency_hz: f64,
) -> Result<(), StiffnessError> {
    if !(frequency_hz.is_finite() && frequency_hz > 0.0) {
        return Err(StiffnessError::BadFrequency(frequency_hz));
    }
    let period = 1.0 / frequency_hz;
    let min_cycles = f64::from(MIN_RIG_CYCLES);
    if min_cycles * period > MAX_TIME_S {
        return Err(StiffnessError::FrequencyTooLow {
            frequency_hz,
            min_hz: min_cycles / MAX_TIME_S,
            reason: format!(
                "a period of {period:.3e} s, and the steady test's {MIN_RIG_CYCLES} cycles must end by t = {MAX_TIME_S:e} s"
            ),
        });
    }
    if banded(p) {
        let m = samples_a_cycle(s);
        let cycles = f64::from(BANDED_WARMUP + BANDED_AVERAGED);
        let steps = cycles * m as f64 * banded_steps_per_sample(period, m);
        if steps > MAX_FIXED_STEPS {
            return Err(StiffnessError::FrequencyTooLow {
                frequency_hz,
                // 0.2 ms steps over the cycles within the cap.
                min_hz: cycles / (MAX_FIXED_STEPS * 2e-4),
                reason: format!(
                    "with the dead band (orifice.dead_band = {}) the rig steps through {cycles} cycles at a fixed step of at most 0.2 ms, {steps:.3e} steps, more than the cap of {MAX_FIXED_STEPS:e}",
                    p.orifice.dead_band
                ),
            });
        }
    }
    Ok(())
}

/// Checks a test's frequencies before any runs: 1 … [`MAX_STIFFNESS_POINTS`] of
/// them, each by [`check_frequency`].
pub fn check_frequencies(
    p: &Parameters,
    s: &StiffnessSettings,
    frequencies_hz: &[f64],
) -> Result<(), StiffnessError> {
    let n = frequencies_hz.len();
    if n == 0 || n > MAX_STIFFNESS_POINTS {
        return Err(StiffnessError::Points {
            points: n,
            max: MAX_STIFFNESS_POINTS,
        });
    }
    frequencies_hz
        .iter()
        .try_for_each(|&f| check_frequency(p, s, f))
}

/// `n` frequencies from `from` to `to`, log-spaced, `n` checked against
/// [`MAX_STIFFNESS_POINTS`] before the grid is allocated.
pub fn stiffness_frequencies(
    from_hz: f64,
    to_hz: f64,
    n: usize,
) -> Result<Vec<f64>, StiffnessError> {
    if n == 0 || n > MAX_STIFFNESS_POINTS {
        return Err(StiffnessError::Points {
            points: n,
            max: MAX_STIFFNESS_POINTS,
        });
    }
    Ok(log_frequencies(from_hz, to_hz, n))
}

/// The restriction a rig runs: the parameter set's flow law behind its dead band.
pub fn rig_flow(p: &Parameters) -> Banded<AnyFlow> {
    DeadBand::new(p.orifice.dead_band).in_front_of(AnyFlow::new(p))
}

/// The dynamic stiffness of `p`'s spring at one frequency.
pub fn stiffness_at(
    p: &Parameters,
    s: &StiffnessSettings,
    frequency_hz: f64,
) -> Result<StiffnessPoint, Error> {
    Ok(stiffness_at_until(p, s, frequency_hz, &|| false)?
        .expect("a run that is never stopped ends with its point"))
}

/// [`stiffness_at`], polling `stop` every quarter cycle and every 1024 steps:
/// `Ok(None)` once it says to stop (a caller's Ctrl-C). The run meets the caps of
/// every adaptive run ([`MAX_ADAPTIVE_STEPS`], projected; a collapsed step named
/// by the model's fastest rate) and ends its cycles by [`MAX_TIME_S`].
pub fn stiffness_at_until(
    p: &Parameters,
    s: &StiffnessSettings,
    frequency_hz: f64,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Option<StiffnessPoint>, Error> {
    check_frequency(p, s, frequency_hz)?;
    let h0 = check_setup(p, s)?;
    let fastest = fastest_rate(p);
    let omega = TAU * frequency_hz;
    let law = AnyLaw::of(p, Some(omega));
    let mut rig =
        SpringRig::new(p, rig_flow(p), h0, s.amplitude_m, omega, 0.0).map_err(|full| {
            Error::Data(format!(
                "the air path's states do not fit: {}",
                full.element
            ))
        })?;
    let period = 1.0 / frequency_hz;
    let mut dopri = Dopri5::<STATE_CAPACITY>::new(StepControl {
        rtol: s.rtol,
        atol: 1e-14,
        max_step_s: period / 16.0,
        initial_step_s: period / 1000.0,
        ..StepControl::default()
    });
    let mut y = rig.initial_state();
    let mut t = 0.0;
    let m = samples_a_cycle(s);
    // The cycles end by MAX_TIME_S (check_frequency leaves room for MIN_RIG_CYCLES).
    let max_cycles = s
        .max_cycles
        .clamp(MIN_RIG_CYCLES, MAX_RIG_CYCLES)
        .min((MAX_TIME_S / period).floor().min(f64::from(MAX_RIG_CYCLES)) as u32);
    // The thesis's dead band switches the flow on and off at its edges, where the
    // motion slides: a discontinuous right-hand side that error control can only
    // chase with ever smaller steps. There the rig steps through the switches at a
    // fixed step, as the thesis program does (RK4, ≥ 2048 steps a cycle, ≤ 0.2 ms);
    // the switching at step ends scatters each cycle's harmonic by a few 0.1%, so it
    // averages cycles 9–24 (the sliding response settles within a few cycles).
    let banded = banded(p);
    let per_sample = if banded {
        banded_steps_per_sample(period, m) as usize
    } else {
        1
    };
    let mut rk4 = Rk4::new(period / (m * per_sample) as f64);
    let mut dydt = State::default();
    let mut banded_sum = [0.0; 5];
    let (mut prev, mut prev_delta): (Option<(f64, f64)>, f64) = (None, f64::INFINITY);
    let mut scratch = State::default();
    let mut cycles = 0;
    loop {
        cycles += 1;
        let t_start = t;
        let t_end = cycles as f64 * period;
        let e_start = rig.corner.air.stored_energy_j(&y, rig.motion(t).1);
        let (mut a, mut b, mut mean, mut work) = (0.0, 0.0, 0.0, 0.0);
        let mut take = |rig: &SpringRig<_>, tj: f64, yj: &State| -> Result<(), Error> {
            let (r, force) = rig.evaluate(tj, yj, &mut scratch)?;
            let (sn, cs) = (omega * tj).sin_cos();
            a += force * sn;
            b += force * cs;
            mean += force;
            let (_, hj, rate) = rig.motion(tj);
            work -= r.spring_pressure_pa * rig.corner.air.geometry.shape(hj).volume_slope_m2 * rate;
            Ok(())
        };
        let mut j = 1;
        for quarter in 0..4 {
            if stop() {
                return Ok(None);
            }
            // The law for this quarter, from its middle.
            let (x, _, rate) = rig.motion(t_start + (quarter as f64 + 0.5) * period / 4.0);
            // No body to accelerate on the rig: a law on the accelerometer's
            // estimates sees the exact motion.
            let d = law.orifice_diameter_m(&ControlInput {
                t_s: t,
                sprung_displacement_m: -x,
                sprung_velocity_m_s: rate,
                estimated_displacement_m: -x,
                estimated_velocity_m_s: rate,
                ..ControlInput::default()
            });
            if d != rig.diameter_m || (cycles == 1 && quarter == 0) {
                if d == 0.0 {
                    rig.corner.air.close(&mut y);
                }
                rig.diameter_m = d;
                dopri.restart();
                rk4.start(&mut rig, t, &y.0, &mut dydt.0)?;
            }
            let q_end = if quarter == 3 {
                t_end
            } else {
                t_start + (quarter + 1) as f64 * period / 4.0
            };
            if banded {
                for _ in 0..m / 4 {
                    for _ in 0..per_sample {
                        rk4.step(&mut rig, &mut t, &mut y.0, &mut dydt.0)?;
                    }
                    let tj = t_start + j as f64 * period / m as f64;
                    take(&rig, tj, &y)?;
                    j += 1;
                }
                t = q_end;
                continue;
            }
            while t < q_end {
                let steps = dopri.stats.accepted_steps;
                if steps % 256 == 0 && steps > 0 {
                    if steps % 1024 == 0 && stop() {
                        return Ok(None);
                    }
                    // Projected over the cycles the steady test needs at least.
                    let end_s = f64::from(cycles.max(MIN_RIG_CYCLES)) * period;
                    check_step_budget(
                        steps,
                        t,
                        end_s,
                        dopri.proposed_step_s(),
                        MAX_ADAPTIVE_STEPS,
                        &fastest,
                    )?;
                }
                let mut y1 = State::default();
                let h = dopri
                    .step_from(&mut rig, t, &y.0, q_end - t, &mut y1.0)
                    .map_err(|e| name_the_cause(e, &fastest))?;
                let t1 = if q_end - (t + h) < 1e-12 * period {
                    q_end
                } else {
                    t + h
                };
                while j <= m {
                    let tj = t_start + j as f64 * period / m as f64;
                    if tj > t1 + 1e-12 * period {
                        break;
                    }
                    let mut yj = State::default();
                    dopri.interpolate(tj.min(t1), &mut yj.0);
                    take(&rig, tj, &yj)?;
                    j += 1;
                }
                t = t1;
                y = y1;
            }
        }
        let n = m as f64;
        let (a, b) = (2.0 * a / n, 2.0 * b / n);
        let e_end = rig.corner.air.stored_energy_j(&y, rig.motion(t).1);
        let point = |steady| {
            let k = (a * a + b * b).sqrt() / s.amplitude_m;
            StiffnessPoint {
                frequency_hz,
                amplitude_m: s.amplitude_m,
                stiffness_n_m: k,
                loss_angle_deg: b.atan2(a).to_degrees(),
                energy_per_cycle_j: PI * s.amplitude_m * b,
                gas_work_per_cycle_j: work * period / n,
                stored_energy_change_j: match (e_start, e_end) {
                    (Some(e0), Some(e1)) => e1 - e0,
                    _ => 0.0,
                },
                mean_force_n: mean / n,
                cycles,
                steady,
            }
        };
        if banded {
            if cycles > BANDED_WARMUP {
                let e = match (e_start, e_end) {
                    (Some(e0), Some(e1)) => e1 - e0,
                    _ => 0.0,
                };
                for (acc, v) in banded_sum.iter_mut().zip([a, b, work, mean, e]) {
                    *acc += v / BANDED_AVERAGED as f64;
                }
            }
            if cycles == BANDED_WARMUP + BANDED_AVERAGED {
                let [a, b, w, f, e] = banded_sum;
                let mut pt = point(true);
                pt.stiffness_n_m = (a * a + b * b).sqrt() / s.amplitude_m;
                pt.loss_angle_deg = b.atan2(a).to_degrees();
                pt.energy_per_cycle_j = PI * s.amplitude_m * b;
                pt.gas_work_per_cycle_j = w * period / n;
                pt.mean_force_n = f / n;
                pt.stored_energy_change_j = e;
                return Ok(Some(pt));
            }
            continue;
        }
        if let Some((pa, pb)) = prev {
            let size = (a * a + b * b).sqrt().max(f64::MIN_POSITIVE);
            let delta = ((a - pa).powi(2) + (b - pb).powi(2)).sqrt() / size;
            // Changes that shrink geometrically by r leave r/(1 − r) of the last one to come.
            let r = (delta / prev_delta).min(0.999);
            let tail = if r.is_finite() && r > 0.0 {
                delta * r / (1.0 - r)
            } else {
                delta
            };
            if cycles >= 3 && delta < s.steady_tolerance && tail < s.steady_tolerance {
                return Ok(Some(point(true)));
            }
            prev_delta = delta;
        }
        if cycles >= max_cycles {
            return Ok(Some(point(false)));
        }
        prev = Some((a, b));
    }
}

/// The dynamic stiffness at each frequency, in parallel (same numbers for any
/// number of threads).
pub fn stiffness_curve(
    p: &Parameters,
    s: &StiffnessSettings,
    frequencies_hz: &[f64],
) -> Result<Vec<StiffnessPoint>, Error> {
    stiffness_curve_with(p, s, frequencies_hz, &|| {})
}

/// [`stiffness_curve`], calling `progress` once per finished frequency (from any
/// thread): a slow element (heat exchange at a low frequency) takes seconds a point.
pub fn stiffness_curve_with(
    p: &Parameters,
    s: &StiffnessSettings,
    frequencies_hz: &[f64],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<StiffnessPoint>, Error> {
    check_setup(p, s)?;
    check_frequencies(p, s, frequencies_hz)?;
    frequencies_hz
        .par_iter()
        .map(|&f| {
            let r = stiffness_at(p, s, f);
            progress();
            r
        })
        .collect()
}

/// `n` frequencies from `from` to `to`, log-spaced.
pub fn log_frequencies(from_hz: f64, to_hz: f64, n: usize) -> Vec<f64> {
    if n <= 1 {
        return vec![from_hz];
    }
    (0..n)
        .map(|i| from_hz * (to_hz / from_hz).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The linear two-volume model of spring, pipe and accumulator (MODEL.md
/// "Dynamic stiffness", the small-amplitude limit): compliances `C = ρ̄V/(n p̄)`
/// of spring and accumulator, the laminar resistance `R = 128 μ L/(π d⁴ ρ̄)` and
/// the inertance `I = L/A` in series between them:
///
/// ```text
/// Z = R + iωI + 1/(iωC_a),     K(ω) = iω ρ̄ A_v A_p / (iω C_s + 1/Z)
/// ```
///
/// `K(0) = n p̄ A_p A_v/(V_s + V_a)`, `K(∞) = n p̄ A_p A_v/V_s`. Returns `K` (N/m, complex).
pub fn linear_two_volume(
    p: &Parameters,
    static_height_m: f64,
    frequency_hz: f64,
) -> num_complex::Complex64 {
    use num_complex::Complex64 as C;
    let mut q = *p;
    q.air_spring.design_height_m = static_height_m;
    let spring = crate::physics::AirSpring::new(&q);
    let weight = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
    let st = spring.static_state(weight);
    let n = spring.exponent;
    let (v_s, v_a) = (
        spring.volume_m3(static_height_m),
        spring.accumulator_volume_m3,
    );
    let rho = st.density_kg_m3;
    let c_s = rho * v_s / (n * st.pressure_pa);
    let c_a = rho * v_a / (n * st.pressure_pa);
    let pipe = crate::physics::Pipe::new(p);
    let w = TAU * frequency_hz;
    let i = C::new(0.0, 1.0);
    let z = pipe.laminar_resistance(rho) + i * w * pipe.inertance_1_m() + 1.0 / (i * w * c_a);
    i * w * rho * spring.slope_m2 * spring.piston_area_m2 / (i * w * c_s + 1.0 / z)
}
