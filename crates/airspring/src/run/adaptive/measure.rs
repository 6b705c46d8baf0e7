//! What an adaptive run measures on its dense output: the extremes at the roots
//! of the velocities, the upward zero crossings, the period ends of the
//! steady-state detector, and the output rows (with the air balance check).

use super::{core_state, AdaptiveRun, AIR_CHECK_INTERVAL_S};
use crate::error::SimError;
use crate::integrators::events::locate_sign_change;
use crate::measure::{Measurement, SteadyState, Window};
use crate::model::HybridSystem;
use crate::physics::state::slot;
use crate::physics::{Evaluation, LevellingReading, State};
use crate::run::record::{Needs, Recorder, Sample};

impl<S: HybridSystem> AdaptiveRun<S> {
    /// Feeds `[t0, t1]` of the last step's dense output to the measurement and the
    /// recorder: extremes at the roots of the velocities, upward zero crossings,
    /// period ends, output times.
    pub(super) fn measure(
        &mut self,
        t0: f64,
        t1: f64,
        y1: &State,
        recorder: &mut dyn Recorder,
    ) -> Result<(), SimError> {
        use slot::{SPRUNG_DISPLACEMENT as XS, TIRE_DISPLACEMENT as XT};
        const SUB: usize = 4;
        let dt = (t1 - t0) / SUB as f64;
        // Without a driving period nothing is measured (the measurement is `None`):
        // only the output rows below.
        let periodic = self.detector.is_some();
        for k in (0..SUB).filter(|_| periodic) {
            let mut a = t0 + k as f64 * dt;
            let b = if k + 1 == SUB { t1 } else { a + dt };
            // A period end inside [a, b] closes the detector's window there.
            while let Some(tp) = self
                .detector
                .as_ref()
                .map(|d| d.period_end_s())
                .filter(|tp| *tp > a && *tp <= b)
            {
                self.segment(a, tp);
                let mut y = State::default();
                self.integrator.interpolate(tp, &mut y.0);
                let (xs, xt) = (y.0[XS], y.0[XT]);
                self.period_state = Some((tp, y));
                if let Some(d) = &mut self.detector {
                    if d.tests_state() {
                        d.close_period_state(core_state(&y));
                    } else {
                        d.close_period(xs, xt);
                    }
                }
                a = tp;
            }
            self.segment(a, b);
        }
        if let Some(d) = &mut self.detector {
            d.observe(y1.sprung_displacement_m(), y1.tire_displacement_m());
        }
        // Output rows at start + k · interval (the right-hand side evaluated only for a
        // recorder that reads it).
        let needs = recorder.needs();
        loop {
            let to = self.start_s + self.next_output as f64 * self.output_interval_s;
            if to > t1 + 1e-12 {
                break;
            }
            let check_air = to >= self.next_air_check_s;
            if needs == Needs::Nothing && !check_air {
                self.next_output += 1;
                continue;
            }
            let mut y = State::default();
            self.integrator.interpolate(to.min(t1), &mut y.0);
            self.system.project(&mut y);
            let mut d = State::default();
            let evaluation = if needs == Needs::Everything {
                self.system.evaluate(to, &y, &mut d)?
            } else {
                Evaluation::default()
            };
            // The air balance through the gas law costs four powers: looked at
            // every AIR_CHECK_INTERVAL_S, not at every row of a fine output.
            if check_air {
                self.air.observe_drift(self.system.air_mass_drift_rel(&y));
                self.next_air_check_s = to + AIR_CHECK_INTERVAL_S - 1e-12;
            }
            if needs != Needs::Nothing {
                recorder.record(&Sample {
                    t_s: to,
                    state: y,
                    derivative: d,
                    evaluation,
                    transmissibility_so_far: if needs == Needs::Everything {
                        self.transmissibility()
                    } else {
                        0.0
                    },
                    levelling: if needs == Needs::Everything {
                        self.system.levelling_reading(&y).unwrap_or_default()
                    } else {
                        LevellingReading::default()
                    },
                });
            }
            self.next_output += 1;
        }
        Ok(())
    }

    /// Extremes (at the roots of the velocities) and upward zero crossings in `[a, b]`.
    fn segment(&mut self, a: f64, b: f64) {
        use slot::{
            SPRUNG_DISPLACEMENT as XS, SPRUNG_VELOCITY as VS, TIRE_DISPLACEMENT as XT,
            TIRE_VELOCITY as VT,
        };
        let dense = &self.integrator;
        let at = |t: f64, i: usize| dense.interpolate_component(t, i);
        let from = self.settled.from_s;
        if a < from && from <= b {
            self.settled.observe(from, at(from, XS), at(from, XT));
        }
        for (mass, (x, v)) in [(XS, VS), (XT, VT)].into_iter().enumerate() {
            let (va, vb) = (at(a, v), at(b, v));
            if (va > 0.0) != (vb > 0.0) {
                let br = locate_sign_change(|t| at(t, v), a, va, b, vb, 1e-10);
                let (tx, xs, xt) = (br.after_s, at(br.after_s, XS), at(br.after_s, XT));
                if let Some(d) = &mut self.detector {
                    d.observe(xs, xt);
                }
                self.settled.observe(tx, xs, xt);
            }
            let (xa, xb) = (at(a, x), at(b, x));
            if xa < 0.0 && xb >= 0.0 {
                let br = locate_sign_change(|t| at(t, x), a, xa, b, xb, 1e-10);
                self.crossings[mass].at(br.after_s, self.min_crossing_interval_s);
            }
        }
        let (xs, xt) = (at(b, XS), at(b, XT));
        if let Some(d) = &mut self.detector {
            d.observe(xs, xt);
            if d.tests_state() {
                d.observe_air(at(b, slot::SPRING_AIR));
            }
        }
        self.settled.observe(b, xs, xt);
    }

    /// The ranges `(x_s, x_t)` the measurement takes and over which window: the
    /// steady cycle when the response became periodic; else from the settle time to
    /// the end, as `run.settle_time_s` says; else (the run ended before it) the last
    /// driving periods.
    fn ranges(&self) -> Option<((f64, f64), Window)> {
        let d = self.detector.as_ref()?;
        Some(if d.converged() {
            (d.ranges_m(), Window::SteadyCycle)
        } else if let Some(r) = self.settled.ranges_m() {
            (r, Window::SettleToEnd)
        } else {
            (d.ranges_m(), Window::LastPeriods)
        })
    }

    fn transmissibility(&self) -> f64 {
        match self.ranges() {
            Some(((rs, rt), _)) if rt > 0.0 => rs / rt,
            _ => 0.0,
        }
    }

    /// The measurement so far: the range ratio `(max x_s − min x_s)/(max x_t − min x_t)`
    /// over the window of its ranges, from extremes located on the dense output
    /// (not the thesis's step-sampled max/min and its zero-crossing snapshots;
    /// `tran1`, `tran2` and the max/min ratio all equal it). Response frequencies come
    /// from located upward zero crossings. `None` for a non-periodic input.
    pub fn measurement(&self) -> Option<Measurement> {
        let ((rs, rt), window) = self.ranges()?;
        let t = self.transmissibility();
        Some(Measurement {
            transmissibility: t,
            transmissibility_maxmin: t,
            tran1: t,
            tran2: t,
            sprung_response_hz: self.crossings[0].frequency_hz(),
            tire_response_hz: self.crossings[1].frequency_hz(),
            sprung_amplitude_m: rs / 2.0,
            tire_amplitude_m: rt / 2.0,
            window,
        })
    }

    /// The steady-state detector's report, for a periodic input.
    pub fn steady_state(&self) -> Option<SteadyState> {
        self.detector.as_ref().map(|d| d.result())
    }

    /// The time and state at the last driving-period end (start + k · 2π/ω), for a
    /// periodic input once a period is complete: the drive's phase is 0 there, as at
    /// the start, so a run at another frequency can start from it (a warm start).
    pub fn period_state(&self) -> Option<(f64, State)> {
        self.period_state
    }
}
