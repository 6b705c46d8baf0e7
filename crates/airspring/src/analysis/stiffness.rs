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
use crate::model::rig::SpringRig;
use crate::params::Parameters;
use crate::physics::{AnyFlow, Banded, DeadBand, SpringGeometry, State, STATE_CAPACITY};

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
            max_cycles: 20_000,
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
    if !(frequency_hz.is_finite() && frequency_hz > 0.0) {
        return Err(StiffnessError::BadFrequency(frequency_hz).into());
    }
    let h0 = check_setup(p, s)?;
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
    let m = 4 * (s.samples_per_cycle.max(8) / 4);
    // The thesis's dead band switches the flow on and off at its edges, where the
    // motion slides: a discontinuous right-hand side that error control can only
    // chase with ever smaller steps. There the rig steps through the switches at a
    // fixed step, as the thesis program does (RK4, ≥ 2048 steps a cycle, ≤ 0.2 ms);
    // the switching at step ends scatters each cycle's harmonic by a few 0.1%, so it
    // averages cycles 9–24 (the sliding response settles within a few cycles).
    let banded = p.orifice.dead_band > 0.0 && !p.uses_air_network();
    let per_sample = if banded {
        ((period / 2e-4 / m as f64).ceil() as usize).max(2048 / m)
    } else {
        1
    };
    let mut rk4 = Rk4::new(period / (m * per_sample) as f64);
    let mut dydt = State::default();
    const BANDED_WARMUP: u32 = 8;
    const BANDED_AVERAGED: u32 = 16;
    let mut banded_sum = [0.0; 5];
    let (mut prev, mut prev_delta): (Option<(f64, f64)>, f64) = (None, f64::INFINITY);
    let mut scratch = State::default();
    let mut cycles = 0;
    loop {
        cycles += 1;
        let t_start = t;
        let t_end = cycles as f64 * period;
        let e_start = rig.air.stored_energy_j(&y, rig.motion(t).1);
        let (mut a, mut b, mut mean, mut work) = (0.0, 0.0, 0.0, 0.0);
        let mut take = |rig: &SpringRig<_>, tj: f64, yj: &State| -> Result<(), Error> {
            let (r, force) = rig.evaluate(tj, yj, &mut scratch)?;
            let (sn, cs) = (omega * tj).sin_cos();
            a += force * sn;
            b += force * cs;
            mean += force;
            let (_, hj, rate) = rig.motion(tj);
            work -= r.spring_pressure_pa * rig.air.geometry.shape(hj).volume_slope_m2 * rate;
            Ok(())
        };
        let mut j = 1;
        for quarter in 0..4 {
            // The law for this quarter, from its middle.
            let (x, _, rate) = rig.motion(t_start + (quarter as f64 + 0.5) * period / 4.0);
            let d = law.orifice_diameter_m(&ControlInput {
                t_s: t,
                sprung_displacement_m: -x,
                sprung_velocity_m_s: rate,
                tire_displacement_m: 0.0,
                tire_velocity_m_s: 0.0,
            });
            if d != rig.diameter_m || (cycles == 1 && quarter == 0) {
                if d == 0.0 {
                    rig.air.close(&mut y);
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
                let mut y1 = State::default();
                let h = dopri.step_from(&mut rig, t, &y.0, q_end - t, &mut y1.0)?;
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
        let e_end = rig.air.stored_energy_j(&y, rig.motion(t).1);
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
                return Ok(pt);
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
                return Ok(point(true));
            }
            prev_delta = delta;
        }
        if cycles >= s.max_cycles {
            return Ok(point(false));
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
