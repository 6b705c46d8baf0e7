//! The air network (MODEL.md "The air network"): spring and accumulator joined
//! by an air path, with the gas law and heat exchange chosen once at
//! construction. It carries the elements with states of their own — the gas
//! temperatures, a pipe's flow — that the thesis's two-volume model
//! ([`crate::physics::TwoVolume`]) has not; with none of them it is the same
//! physics (tested equal to round-off), so the studies that drive the spring
//! alone (dynamic stiffness) use it for every element.
//!
//! Per volume (spring: V(h), moving; accumulator: V_a), mass m, temperature T:
//!
//! ```text
//! dm_s/dt = q,   m_a = m_tot − m_s                       (air conserved by construction)
//! polytropic:  p = p0 (ρ/ρ0)^n                           (no temperature states)
//! thermal:     p = ρ R T,
//!   m_s c_v dT_s/dt = q (c_p T_up − c_v T_s) − p_s dV/dt + Q_s
//!   m_a c_v dT_a/dt = −q (c_p T_up − c_v T_a)            + Q_a
//! ```
//!
//! with T_up the upstream volume's temperature (the enthalpy the flow carries)
//! and Q the heat from the wall ([`HeatExchange`]). The flow q is the
//! restriction's algebraic law, or a [`Column`]'s momentum state.

use super::air_path::Column;
use super::air_spring::AirSpring;
use super::flow::{FlowModel, OrificeState};
use super::geometry::{Geometry, SpringGeometry};
use super::heat::{HeatExchange, Volume};
use super::quarter_car::EvalError;
use super::state::{LayoutFull, State, StateLayout, AIR};
use crate::params::Parameters;

/// The gas law of the two volumes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NetworkGas {
    /// `p = p0 (ρ/ρ0)^n` ([`AirSpring::pressure_pa`]); no temperature states.
    Polytropic,
    /// The ideal gas with an energy balance per volume and Newton cooling.
    Thermal(ThermalGas),
}

/// The ideal gas with its heat exchange.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermalGas {
    /// R (J/(kg·K)).
    pub r: f64,
    /// c_v = R/(γ − 1).
    pub cv: f64,
    /// c_p = γ R/(γ − 1).
    pub cp: f64,
    /// Newton cooling.
    pub heat: HeatExchange,
    /// The wall's temperature (K).
    pub wall_k: f64,
}

/// How air goes between the volumes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NetworkPath<F> {
    /// An algebraic restriction (thesis, compressible, ISO 6358).
    Restriction(F),
    /// A pipe's air column, its flow a state.
    Column(Column),
}

/// What one evaluation of the network found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirRates {
    /// Absolute spring pressure (Pa).
    pub spring_pressure_pa: f64,
    /// Absolute accumulator pressure (Pa).
    pub accumulator_pressure_pa: f64,
    /// Mass flow into the spring (kg/s).
    pub mass_flow_kg_s: f64,
    /// Heat into the spring's gas (W).
    pub spring_heat_w: f64,
    /// Heat into the accumulator's gas (W).
    pub accumulator_heat_w: f64,
    /// The spring's effective area at this height (m²): force = gauge pressure × it.
    pub area_m2: f64,
    /// On a shared thermal accumulator, the energy the flow brings its gas beyond
    /// what it takes away at the gas's temperature, `−q (c_p T_up − c_v T_a)` (W): the
    /// corner's term of the assembly's energy balance. 0 on its own accumulator.
    pub accumulator_energy_w: f64,
}

/// Spring, accumulator and the air path between them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirNetwork<F> {
    /// Polytropic constants, accumulator, reference state (and the linear law).
    pub spring: AirSpring,
    /// The spring's volume and effective area against height.
    pub geometry: Geometry,
    /// The gas law.
    pub gas: NetworkGas,
    /// The air path.
    pub path: NetworkPath<F>,
    /// The slots: the core five, then the temperatures and the column's flow.
    pub layout: StateLayout,
    temperature_slot: Option<usize>,
    column_slot: Option<usize>,
    /// The slot of the spring's air: the core's, or one allocated for a corner of
    /// several ([`Self::allocate`]).
    air_slot: usize,
    /// A corner of several on one accumulator: a thermal gas has the spring's
    /// temperature slot only (the accumulator's is the assembly's).
    shared: bool,
    /// Air in spring and accumulator together (kg).
    pub total_air_kg: f64,
    /// Static absolute pressure (Pa).
    pub static_pressure_pa: f64,
    static_spring_air_kg: f64,
}

impl<F: FlowModel> AirNetwork<F> {
    /// The network a parameter set names, charged to carry `sprung_weight_n` at the
    /// design height; `flow` is its restriction if the path is algebraic.
    pub fn new(p: &Parameters, flow: F, sprung_weight_n: f64) -> Result<Self, LayoutFull> {
        Self::build(p, flow, sprung_weight_n, StateLayout::core(), AIR, false)
    }

    /// [`Self::new`] with its slots (the spring's air first) allocated from `layout`,
    /// for one corner of several; the network's layout is then `layout` after them.
    pub fn allocate(
        p: &Parameters,
        flow: F,
        sprung_weight_n: f64,
        layout: &mut StateLayout,
    ) -> Result<Self, LayoutFull> {
        let air_slot = layout.allocate(&["spring air mass (kg)"])?;
        let network = Self::build(p, flow, sprung_weight_n, *layout, air_slot, true)?;
        *layout = network.layout;
        Ok(network)
    }

    fn build(
        p: &Parameters,
        flow: F,
        sprung_weight_n: f64,
        mut layout: StateLayout,
        air_slot: usize,
        shared: bool,
    ) -> Result<Self, LayoutFull> {
        let spring = AirSpring::new(p);
        let geometry = Geometry::of(p);
        let gas = match HeatExchange::of(p) {
            None => NetworkGas::Polytropic,
            Some(heat) => {
                let g = p.air_spring.heat_capacity_ratio;
                let r = p.gas.gas_constant_j_kg_k;
                NetworkGas::Thermal(ThermalGas {
                    r,
                    cv: r / (g - 1.0),
                    cp: g * r / (g - 1.0),
                    heat,
                    wall_k: p.gas.wall_temperature_k,
                })
            }
        };
        let temperature_slot = match gas {
            NetworkGas::Polytropic => None,
            NetworkGas::Thermal(_) if shared => {
                Some(layout.allocate(&["spring gas temperature (K)"])?)
            }
            NetworkGas::Thermal(_) => Some(layout.allocate(&[
                "spring gas temperature (K)",
                "accumulator gas temperature (K)",
            ])?),
        };
        let path = match Column::of(p) {
            Some(c) => NetworkPath::Column(c),
            None => NetworkPath::Restriction(flow),
        };
        let column_slot = match path {
            NetworkPath::Column(_) => Some(layout.allocate(&["pipe mass flow (kg/s)"])?),
            NetworkPath::Restriction(_) => None,
        };
        let design = geometry.shape(spring.design_height_m);
        let pressure = sprung_weight_n / design.area_m2 + spring.ambient_pressure_pa;
        let density = match gas {
            NetworkGas::Polytropic => spring.density_kg_m3(pressure),
            NetworkGas::Thermal(t) => pressure / (t.r * t.wall_k),
        };
        let static_spring_air_kg = density * design.volume_m3;
        Ok(Self {
            spring,
            geometry,
            gas,
            path,
            layout,
            temperature_slot,
            column_slot,
            air_slot,
            shared,
            total_air_kg: static_spring_air_kg + density * spring.accumulator_volume_m3,
            static_pressure_pa: pressure,
            static_spring_air_kg,
        })
    }

    /// Puts the static air state in `y`'s air slots: the spring's air, the wall's
    /// temperature, a column at rest.
    pub fn set_static_air(&self, y: &mut State) {
        y.set_slot(self.air_slot, self.static_spring_air_kg);
        if let (Some(i), NetworkGas::Thermal(t)) = (self.temperature_slot, self.gas) {
            y.set_slot(i, t.wall_k);
            if !self.shared {
                y.set_slot(i + 1, t.wall_k);
            }
        }
        if let Some(i) = self.column_slot {
            y.set_slot(i, 0.0);
        }
    }

    /// The slot of the spring's air.
    pub fn air_slot(&self) -> usize {
        self.air_slot
    }

    /// The spring's static air (kg).
    pub fn static_spring_air_kg(&self) -> f64 {
        self.static_spring_air_kg
    }

    /// The slot of the column's flow, if the path has one.
    pub fn column_slot(&self) -> Option<usize> {
        self.column_slot
    }

    /// The slot of the spring's gas temperature (on its own accumulator the
    /// accumulator's is next), if thermal.
    pub fn temperature_slot(&self) -> Option<usize> {
        self.temperature_slot
    }

    /// A closed path holds no moving column: its flow stops (at the closing event).
    pub fn close(&self, y: &mut State) {
        if let Some(i) = self.column_slot {
            y.set_slot(i, 0.0);
        }
    }

    /// Gas temperatures `(T_s, T_a)` (K): the states, or `p/(ρR)` of the polytropic law.
    pub fn temperatures_k(&self, y: &State, height_m: f64, r: f64) -> (f64, f64) {
        match (self.gas, self.temperature_slot) {
            (NetworkGas::Thermal(_), Some(i)) => (y.slot(i), y.slot(i + 1)),
            _ => {
                let (ps, pa, rho_s, rho_a) = self.pressures(y, height_m);
                (ps / (rho_s * r), pa / (rho_a * r))
            }
        }
    }

    /// Absolute pressures and densities `(p_s, p_a, ρ_s, ρ_a)` at spring height `height_m`.
    #[inline]
    pub fn pressures(&self, y: &State, height_m: f64) -> (f64, f64, f64, f64) {
        let s = &self.spring;
        let rho_s = y.0[self.air_slot] / self.geometry.shape(height_m).volume_m3;
        let rho_a = (self.total_air_kg - y.0[self.air_slot]) / s.accumulator_volume_m3;
        match (self.gas, self.temperature_slot) {
            (NetworkGas::Thermal(t), Some(i)) => {
                (rho_s * t.r * y.0[i], rho_a * t.r * y.0[i + 1], rho_s, rho_a)
            }
            _ => (s.pressure_pa(rho_s), s.pressure_pa(rho_a), rho_s, rho_a),
        }
    }

    /// The air's rates of change at spring height `height_m` moving at
    /// `height_rate_m_s`, the law's opening `diameter_m` (0 = closed): writes the air
    /// slots of `out`. Pure; allocates nothing.
    #[inline]
    pub fn rates(
        &self,
        y: &State,
        height_m: f64,
        height_rate_m_s: f64,
        diameter_m: f64,
        out: &mut State,
    ) -> Result<AirRates, EvalError> {
        let m_s = y.0[self.air_slot];
        let m_a = self.total_air_kg - m_s;
        check_air(m_s, m_a)?;
        let (ps, pa, rho_s, rho_a) = self.pressures(y, height_m);
        let sides = Sides {
            m_s,
            m_a,
            ps,
            pa,
            rho_s,
            rho_a,
            shared_temperature_k: None,
        };
        self.rates_between(y, height_m, height_rate_m_s, diameter_m, sides, out)
    }

    /// [`Self::rates`] of a spring on an accumulator that is not its own (a corner of
    /// several on one accumulator): its air `accumulator_air_kg` at `(p_a, ρ_a)` comes
    /// from the assembly (a thermal gas's temperature then from `p_a/(ρ_a R)`; see
    /// [`Self::rates_on_shared`] for the assembly's own temperature).
    #[inline]
    #[allow(clippy::too_many_arguments)] // those of `rates` and the accumulator's three
    pub fn rates_on_accumulator(
        &self,
        y: &State,
        height_m: f64,
        height_rate_m_s: f64,
        diameter_m: f64,
        (accumulator_air_kg, pa, rho_a): (f64, f64, f64),
        out: &mut State,
    ) -> Result<AirRates, EvalError> {
        let temperature_k = match self.gas {
            NetworkGas::Thermal(t) => pa / (rho_a * t.r),
            NetworkGas::Polytropic => f64::NAN,
        };
        let gas = AccumulatorGas {
            air_kg: accumulator_air_kg,
            pressure_pa: pa,
            density_kg_m3: rho_a,
            temperature_k,
        };
        self.rates_on_shared(y, height_m, height_rate_m_s, diameter_m, &gas, out)
    }

    /// [`Self::rates`] of a spring on a shared accumulator whose state `gas` the
    /// assembly holds: writes the spring's slots only; with a thermal gas the flow's
    /// energy for the accumulator's balance is [`AirRates::accumulator_energy_w`]
    /// (the assembly adds the accumulator's heat).
    #[inline]
    pub fn rates_on_shared(
        &self,
        y: &State,
        height_m: f64,
        height_rate_m_s: f64,
        diameter_m: f64,
        gas: &AccumulatorGas,
        out: &mut State,
    ) -> Result<AirRates, EvalError> {
        let m_s = y.0[self.air_slot];
        check_air(m_s, gas.air_kg)?;
        let rho_s = m_s / self.geometry.shape(height_m).volume_m3;
        let ps = match (self.gas, self.temperature_slot) {
            (NetworkGas::Thermal(t), Some(i)) => rho_s * t.r * y.0[i],
            _ => self.spring.pressure_pa(rho_s),
        };
        let sides = Sides {
            m_s,
            m_a: gas.air_kg,
            ps,
            pa: gas.pressure_pa,
            rho_s,
            rho_a: gas.density_kg_m3,
            shared_temperature_k: Some(gas.temperature_k),
        };
        self.rates_between(y, height_m, height_rate_m_s, diameter_m, sides, out)
    }

    /// The path's flow, the temperatures' rates and the checks, given both sides.
    #[inline(always)]
    fn rates_between(
        &self,
        y: &State,
        height_m: f64,
        height_rate_m_s: f64,
        diameter_m: f64,
        Sides {
            m_s,
            m_a,
            ps,
            pa,
            rho_s,
            rho_a,
            shared_temperature_k,
        }: Sides,
        out: &mut State,
    ) -> Result<AirRates, EvalError> {
        let q = match self.path {
            NetworkPath::Restriction(ref f) => f
                .mass_flow_kg_s(&OrificeState {
                    spring_pressure_pa: ps,
                    accumulator_pressure_pa: pa,
                    spring_density_kg_m3: rho_s,
                    accumulator_density_kg_m3: rho_a,
                    diameter_m,
                })
                .map_err(EvalError::Flow)?,
            NetworkPath::Column(ref c) => {
                let i = self.column_slot.unwrap_or(self.air_slot);
                if diameter_m > 0.0 {
                    let q = y.0[i];
                    out.0[i] = c.flow_rate_kg_s2(pa - ps, q, 0.5 * (rho_s + rho_a), diameter_m);
                    q
                } else {
                    out.0[i] = 0.0;
                    0.0
                }
            }
        };
        out.0[self.air_slot] = q;
        let mut rates = AirRates {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            mass_flow_kg_s: q,
            ..AirRates::default()
        };
        let shape = self.geometry.shape(height_m);
        rates.area_m2 = shape.area_m2;
        if let (NetworkGas::Thermal(t), Some(i)) = (self.gas, self.temperature_slot) {
            let ts = y.0[i];
            let ta = shared_temperature_k.unwrap_or_else(|| y.0[i + 1]);
            let dv_dt = shape.volume_slope_m2 * height_rate_m_s;
            let t_up = if q > 0.0 { ta } else { ts };
            let qs = t.heat.heat_in_w(Volume::Spring, m_s, t.cv, ts, t.wall_k);
            out.0[i] = (q * (t.cp * t_up - t.cv * ts) - ps * dv_dt + qs) / (m_s * t.cv);
            let into_accumulator_w = -q * (t.cp * t_up - t.cv * ta);
            if shared_temperature_k.is_some() {
                rates.accumulator_energy_w = into_accumulator_w;
            } else {
                let qa = t
                    .heat
                    .heat_in_w(Volume::Accumulator, m_a, t.cv, ta, t.wall_k);
                out.0[i + 1] = (into_accumulator_w + qa) / (m_a * t.cv);
                rates.accumulator_heat_w = qa;
            }
            rates.spring_heat_w = qs;
        }
        for (quantity, value) in [("spring pressure (Pa)", ps), ("air mass flow (kg/s)", q)] {
            if !value.is_finite() {
                return Err(EvalError::NonFinite { quantity, value });
            }
        }
        Ok(rates)
    }

    /// Total air recomputed from pressures (and temperatures) through the gas law:
    /// an independent check of conservation.
    pub fn air_mass_from_pressures(&self, y: &State, height_m: f64) -> f64 {
        let s = &self.spring;
        let (ps, pa, _, _) = self.pressures(y, height_m);
        let (v, va) = (
            self.geometry.shape(height_m).volume_m3,
            s.accumulator_volume_m3,
        );
        match (self.gas, self.temperature_slot) {
            (NetworkGas::Thermal(t), Some(i)) => {
                ps * v / (t.r * y.0[i]) + pa * va / (t.r * y.0[i + 1])
            }
            _ => s.density_kg_m3(ps) * v + s.density_kg_m3(pa) * va,
        }
    }

    /// The energy the gas stores (J), the potential whose change the work −∫p dV and
    /// the heat feed: `Σ m c_v T` (thermal), `Σ p V/(n − 1)` (polytropic, n > 1; for
    /// n = γ the internal energy). `None` for the isothermal law, which stores none.
    pub fn stored_energy_j(&self, y: &State, height_m: f64) -> Option<f64> {
        let s = &self.spring;
        let (ps, pa, _, _) = self.pressures(y, height_m);
        let (v, va) = (
            self.geometry.shape(height_m).volume_m3,
            s.accumulator_volume_m3,
        );
        match self.gas {
            NetworkGas::Thermal(t) => Some((ps * v + pa * va) * t.cv / t.r),
            NetworkGas::Polytropic if s.exponent > 1.0 => {
                Some((ps * v + pa * va) / (s.exponent - 1.0))
            }
            NetworkGas::Polytropic => None,
        }
    }
}

/// Both volumes' air, pressures and densities in one evaluation.
#[derive(Clone, Copy)]
struct Sides {
    m_s: f64,
    m_a: f64,
    ps: f64,
    pa: f64,
    rho_s: f64,
    rho_a: f64,
    /// A shared accumulator's gas temperature (the assembly's); `None`: its own slot.
    shared_temperature_k: Option<f64>,
}

/// A shared accumulator's gas at one evaluation: the assembly's state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccumulatorGas {
    /// Its air (kg).
    pub air_kg: f64,
    /// Absolute pressure (Pa).
    pub pressure_pa: f64,
    /// Density (kg/m³).
    pub density_kg_m3: f64,
    /// Gas temperature (K; a polytropic gas has none and ignores it).
    pub temperature_k: f64,
}

/// Both air masses positive and not NaN.
#[inline(always)]
fn check_air(m_s: f64, m_a: f64) -> Result<(), EvalError> {
    for (quantity, value) in [
        ("spring air mass (kg)", m_s),
        ("accumulator air mass (kg)", m_a),
    ] {
        if value.is_nan() {
            return Err(EvalError::NonFinite { quantity, value });
        }
        if value <= 0.0 {
            return Err(EvalError::NonPositiveAir { quantity, value });
        }
    }
    Ok(())
}
