//! The corner's discrete elements beside its law, assembled once for every car
//! model: the law's memory (hysteresis, dwell), the valve between the law and the
//! orifice, and the levelling loop with the load step. The stage-by-stage car and
//! the switched car drive them differently (sampled at step ends, or switched at
//! located events); what they are, how they start and what they report is here.

use crate::control::{ControlInput, ControlLaw, LawMemory, SwitchingOptions};
use crate::params::Parameters;
use crate::physics::{
    AirLedger, AirSpring, Levelling, LevellingReading, LevellingState, QuarterCar, State,
    StateLayout, TwoVolume, Valve, ValveState,
};

/// Memory, valve and levelling of one corner, with their discrete states.
#[derive(Debug, Clone, Default)]
pub struct CornerElements {
    /// Hysteresis and dwell of the law.
    pub(crate) switching_options: SwitchingOptions,
    /// The law's memory, when it runs with one (set at [`Self::start`]).
    pub(crate) memory: Option<LawMemory>,
    /// The valve's constants.
    pub(crate) valve_spec: Option<Valve>,
    /// The valve, when there is one (set at [`Self::start`]).
    pub(crate) valve: Option<ValveState>,
    /// The levelling loop and the load step.
    pub(crate) levelling: Option<Levelling>,
    /// Their discrete state.
    pub(crate) levelling_state: LevellingState,
}

impl CornerElements {
    /// The elements `params` names (none: the thesis's corner); the levelling slots
    /// are allocated from `layout`.
    pub fn of(params: &Parameters, layout: &mut StateLayout) -> Self {
        Self {
            switching_options: SwitchingOptions::of(params),
            valve_spec: Valve::of(&params.valve),
            levelling: Levelling::of(params, layout),
            ..Self::default()
        }
    }

    /// The levelling loop and load step `params` names, its slots from `layout`.
    pub fn set_levelling(&mut self, params: &Parameters, layout: &mut StateLayout) {
        self.levelling = Levelling::of(params, layout);
    }

    /// Starts the law's memory, the valve (at rest at the law's command) and the
    /// levelling loop at `(t, y)`; returns the law's command (m).
    pub fn start<C: ControlLaw>(
        &mut self,
        control: &C,
        input: &ControlInput,
        t: f64,
        y: &State,
    ) -> f64 {
        if let Some(l) = &self.levelling {
            self.levelling_state = l.start(t, y);
        }
        self.memory = LawMemory::start(control, self.switching_options, input);
        let d = match &self.memory {
            Some(m) => m.diameter_m(),
            None => control.orifice_diameter_m(input),
        };
        self.valve = self.valve_spec.map(|v| ValveState::start(v, t, d));
        d
    }

    /// The valve, if there is one.
    pub fn valve(&self) -> Option<&ValveState> {
        self.valve.as_ref()
    }

    /// The law's memory, if it runs with one.
    pub fn law_memory(&self) -> Option<&LawMemory> {
        self.memory.as_ref()
    }

    /// The levelling loop's discrete state.
    pub fn levelling_state(&self) -> &LevellingState {
        &self.levelling_state
    }

    /// The levelling loop, when it has a valve with slots (a load step alone has none).
    #[inline]
    fn levelling_valve(&self) -> Option<&Levelling> {
        self.levelling.as_ref().filter(|l| l.slots.is_some())
    }

    /// Puts the height filter at rest on `y`.
    pub fn init_filter(&self, y: &mut State) {
        if let Some(l) = &self.levelling {
            l.init_filter(y);
        }
    }

    /// The levelling valve's row at `y`, the spring at height `height_m` holding
    /// `spring_air_kg` (with levelling).
    pub fn levelling_reading(
        &self,
        spring: &AirSpring,
        height_m: f64,
        spring_air_kg: f64,
        y: &State,
    ) -> Option<LevellingReading> {
        let l = self.levelling_valve()?;
        let rho_s = spring_air_kg / spring.volume_m3(height_m);
        let ps = spring.pressure_pa(rho_s);
        Some(l.reading(&self.levelling_state, y, ps, rho_s))
    }

    /// The air a levelling valve added and vented by `y` and the balance
    /// `|m − m₀ − added + vented| / m₀`, `m` recomputed from the two pressures of
    /// `air` at height `height_m` through the gas law and `m₀` its static air
    /// (MODEL.md "Levelling").
    pub fn air_ledger<F>(&self, air: &TwoVolume<F>, height_m: f64, y: &State) -> Option<AirLedger> {
        let l = self.levelling_valve()?;
        let (added, vented) = l.ledger_kg(y);
        let (_, extra_air_kg) = l.adjustments(self.levelling_state.loaded, y);
        let m = air
            .with_extra_air(extra_air_kg)
            .air_mass_from_pressures(y, height_m);
        let m0 = air.total_air_kg;
        Some(AirLedger {
            air_added_kg: added,
            air_vented_kg: vented,
            air_balance_relative: (m - m0 - added + vented).abs() / m0,
        })
    }
}

/// What every quarter car of a parameter set is made of, chosen once for both car
/// models (the stage-by-stage and the switched): the model's constants, its law,
/// road, flow law and dead band.
pub(crate) struct CarParts {
    pub(crate) car: QuarterCar,
    pub(crate) law: crate::control::AnyLaw,
    pub(crate) terrain: crate::excitation::AnyTerrain,
    pub(crate) flow: crate::physics::AnyFlow,
    pub(crate) dead_band: crate::physics::DeadBand,
}

impl CarParts {
    /// The parts `params` names; the law sees the road's driving frequency.
    pub(crate) fn of(params: &Parameters) -> Result<Self, crate::error::TerrainError> {
        use crate::excitation::Terrain as _;
        let terrain = crate::excitation::AnyTerrain::of(params)?;
        Ok(Self {
            car: QuarterCar::new(params),
            law: crate::control::AnyLaw::of(params, terrain.driving_frequency_rad_s()),
            terrain,
            flow: crate::physics::AnyFlow::new(params),
            dead_band: crate::physics::DeadBand::new(params.orifice.dead_band),
        })
    }
}
