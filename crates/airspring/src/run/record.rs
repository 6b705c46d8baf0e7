//! What a run hands out: its samples at the output times ([`Sample`], to a
//! [`Recorder`]), why a step returned ([`StepOutcome`]) and what the finished
//! run reports ([`RunReport`], with its [`EventCounts`]).

use serde::{Deserialize, Serialize};

use crate::measure::{Measurement, SteadyState};
use crate::model::hybrid::{BandEvent, ContactEvent, DiscreteEvent, Switched};
use crate::physics::{AirLedger, Evaluation, LevellingReading, State};

/// One recorded instant of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time (s).
    pub t_s: f64,
    /// The state.
    pub state: State,
    /// Its derivative (in thesis mode, the last evaluation's, as the listing prints it).
    pub derivative: State,
    /// Pressures, flow, height, orifice and terrain of that evaluation.
    pub evaluation: Evaluation,
    /// The measurement's max/min transmissibility so far (before this step's update, as
    /// the listing prints it).
    pub transmissibility_so_far: f64,
    /// The levelling valve's row (all 0 without levelling).
    pub levelling: LevellingReading,
}

/// What a recorder reads of its samples, so that a driver computes no more.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Needs {
    /// Nothing: no sample is made.
    Nothing,
    /// The time and the state only; the adaptive driver then leaves the
    /// derivative, the evaluation and the running transmissibility at their defaults
    /// (it evaluates no right-hand side for the row).
    State,
    /// Every field.
    Everything,
}

/// Receives the samples of a run at its output times.
pub trait Recorder {
    /// Takes one sample.
    fn record(&mut self, sample: &Sample);

    /// What it reads of a sample ([`Needs::Everything`] unless it says less).
    fn needs(&self) -> Needs {
        Needs::Everything
    }
}

/// Records nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoRecording;

impl Recorder for NoRecording {
    fn record(&mut self, _sample: &Sample) {}

    fn needs(&self) -> Needs {
        Needs::Nothing
    }
}

impl Recorder for Vec<Sample> {
    fn record(&mut self, sample: &Sample) {
        self.push(*sample);
    }
}

/// Both recorders get every sample (a CSV and an `output.dat` from one run).
impl<A: Recorder, B: Recorder> Recorder for (A, B) {
    fn record(&mut self, sample: &Sample) {
        self.0.record(sample);
        self.1.record(sample);
    }

    fn needs(&self) -> Needs {
        self.0.needs().max(self.1.needs())
    }
}

/// An optional recorder: records when there is one.
impl<R: Recorder> Recorder for Option<R> {
    fn record(&mut self, sample: &Sample) {
        if let Some(r) = self {
            r.record(sample);
        }
    }

    fn needs(&self) -> Needs {
        self.as_ref().map_or(Needs::Nothing, |r| r.needs())
    }
}

impl<R: Recorder + ?Sized> Recorder for &mut R {
    fn record(&mut self, sample: &Sample) {
        (**self).record(sample);
    }

    fn needs(&self) -> Needs {
        (**self).needs()
    }
}

/// Why a driver's `step()` returned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepOutcome {
    /// One step was taken; the run goes on.
    Stepped,
    /// The step was cut back to an event and the mode switched there (adaptive).
    Event,
    /// The response is periodic: the run is over (adaptive, periodic input).
    SteadyState,
    /// The step reached the end time: the run is over.
    ReachedEnd,
}

impl StepOutcome {
    /// Whether the run is over.
    pub fn is_final(self) -> bool {
        matches!(self, StepOutcome::SteadyState | StepOutcome::ReachedEnd)
    }
}

/// Located events of an adaptive run, by kind.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct EventCounts {
    /// Sign changes of the control law's switching functions.
    pub control: u64,
    /// Crossings of a dead-band edge (into or out of the band, not sliding).
    pub dead_band: u64,
    /// Entries into sliding on an edge.
    pub sliding_entries: u64,
    /// Exits from sliding.
    pub sliding_exits: u64,
    /// Stops touching or letting go.
    #[serde(default)]
    pub stop_contacts: u64,
    /// Lift-offs of a unilateral tire.
    #[serde(default)]
    pub liftoffs: u64,
    /// Touch-downs of a unilateral tire.
    #[serde(default)]
    pub touchdowns: u64,
    /// Changes of the valve's motion (a delayed command's arrival, a rate-limited
    /// area reaching its target).
    #[serde(default)]
    pub valve: u64,
    /// Levelling events: the height error leaving or re-entering the dead band, the
    /// levelling valve opening or closing.
    #[serde(default)]
    pub levelling: u64,
    /// The load step.
    #[serde(default)]
    pub load_steps: u64,
}

impl EventCounts {
    /// All located events. (An event that is both a band crossing and a sliding
    /// entry counts once, as the entry.)
    pub fn total(&self) -> u64 {
        self.control
            + self.dead_band
            + self.sliding_entries
            + self.sliding_exits
            + self.stop_contacts
            + self.liftoffs
            + self.touchdowns
            + self.valve
            + self.levelling
            + self.load_steps
    }

    /// Counts one switch.
    pub fn tally(&mut self, s: Switched) {
        if s.control {
            self.control += 1;
        }
        if s.stop {
            self.stop_contacts += 1;
        }
        match s.band {
            Some(BandEvent::Crossing) => self.dead_band += 1,
            Some(BandEvent::SlidingEntry) => self.sliding_entries += 1,
            Some(BandEvent::SlidingExit) => self.sliding_exits += 1,
            None => {}
        }
        match s.contact {
            Some(ContactEvent::LiftOff) => self.liftoffs += 1,
            Some(ContactEvent::TouchDown) => self.touchdowns += 1,
            None => {}
        }
        match s.other {
            Some(DiscreteEvent::Valve) => self.valve += 1,
            Some(DiscreteEvent::LevellingBand | DiscreteEvent::LevellingValve) => {
                self.levelling += 1
            }
            Some(DiscreteEvent::LoadStep) => self.load_steps += 1,
            None => {}
        }
    }
}

/// What a finished run reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunReport {
    /// The transmissibility measurement, for a periodic input (`None` on a road
    /// without a driving frequency: ride metrics come from the samples instead).
    pub measurement: Option<Measurement>,
    /// Relative change of the total air mass, recomputed from the two pressures
    /// through the gas law, largest over the output times and the end.
    pub air_mass_drift_rel: f64,
    /// The first step end at which the spring lay outside the volume law's stroke.
    pub stroke_exceeded_at_s: Option<f64>,
    /// Steps taken.
    pub steps: u64,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: u64,
    /// Time at the end (s).
    pub end_time_s: f64,
    /// State at the end.
    pub final_state: State,
    /// Located events, by kind (adaptive integrator only).
    pub events: Option<EventCounts>,
    /// The steady-state detector's report (adaptive integrator, periodic input).
    pub steady_state: Option<SteadyState>,
    /// The state at the last driving-period end, where the drive's phase is 0 as at
    /// the start (adaptive integrator, periodic input): a run at a neighbouring
    /// frequency can start from it ([`crate::run::simulate_from`]).
    pub period_state: Option<State>,
    /// With levelling: the air added and vented and the balance at the end (MODEL.md
    /// "Levelling"); `None` without it, where the air is conserved.
    pub air_ledger: Option<AirLedger>,
}

impl RunReport {
    /// The transmissibility measurement; a run of a periodic input always has one.
    pub fn transmissibility(&self) -> Option<f64> {
        self.measurement.map(|m| m.transmissibility)
    }
}
