//! The thesis's two volumes (MODEL.md "Quarter vehicle", Eqs. 20–25): the spring
//! and its accumulator on one polytropic law, the orifice's flow law between them,
//! the accumulator holding the rest of a fixed total air. It is the air of the
//! two-volume cars' corner ([`crate::model::corner::TwoVolumeCorner`]), as the
//! [`AirNetwork`](super::AirNetwork) is the network car's.
//!
//! ```text
//! ρ_s = m / V(h),   ρ_a = (m_tot − m) / V_a,   p = p0 (ρ/ρ0)^n,   dm/dt = ṁ(p_s, p_a, ρ_s, ρ_a, d)
//! ```

use std::cell::Cell;

use super::air_spring::AirSpring;
use super::flow::{FlowModel, OrificeState};
use super::network::AirRates;
use super::quarter_car::{EvalError, QuarterCar};
use super::state::{State, AIR};

/// A one-entry memo of the accumulator pressure `p_a(ρ_a)`: the accumulator's air
/// changes only while air flows, so on a closed orifice (or inside the dead band)
/// `ρ_a^γ` is computed once instead of at every evaluation. Same bits either way.
#[derive(Debug, Clone)]
pub struct AccumulatorMemo(Cell<(f64, f64)>);

impl AccumulatorMemo {
    /// An empty memo.
    pub fn new() -> Self {
        Self(Cell::new((f64::NAN, f64::NAN)))
    }

    #[inline]
    fn pressure_pa(&self, density_kg_m3: f64, f: impl FnOnce(f64) -> f64) -> f64 {
        let (rho, p) = self.0.get();
        if rho == density_kg_m3 {
            p
        } else {
            let p = f(density_kg_m3);
            self.0.set((density_kg_m3, p));
            p
        }
    }
}

impl Default for AccumulatorMemo {
    fn default() -> Self {
        Self::new()
    }
}

/// Spring and accumulator of the thesis, the flow law `F` between them.
#[derive(Debug, Clone)]
pub struct TwoVolume<F> {
    /// Polytropic constants, volume law, accumulator, piston area.
    pub spring: AirSpring,
    /// Air in spring and accumulator together (kg).
    pub total_air_kg: f64,
    /// The orifice's flow law (with the stage-wise car, behind its dead band).
    pub flow: F,
    /// The accumulator pressure of the last evaluation.
    memo: AccumulatorMemo,
}

impl<F> TwoVolume<F> {
    /// The two volumes holding `total_air_kg`, `flow` between them.
    pub fn new(spring: AirSpring, total_air_kg: f64, flow: F) -> Self {
        Self {
            spring,
            total_air_kg,
            flow,
            memo: AccumulatorMemo::new(),
        }
    }

    /// The two volumes of `car` (its spring, its total air) with `flow` between them.
    pub fn of_car(car: &QuarterCar, flow: F) -> Self {
        Self::new(car.spring, car.total_air_kg, flow)
    }

    /// These volumes with `extra_air_kg` more air in total (levelling's added less
    /// vented), without their flow law (an evaluation passes its own).
    pub fn with_extra_air(&self, extra_air_kg: f64) -> TwoVolume<()> {
        TwoVolume::new(self.spring, self.total_air_kg + extra_air_kg, ())
    }

    /// Densities `(ρ_s, ρ_a)` at spring height `height_m` (m).
    #[inline]
    fn densities(&self, y: &State, height_m: f64) -> (f64, f64) {
        let m = y.0[AIR];
        (
            m / self.spring.volume_m3(height_m),
            (self.total_air_kg - m) / self.spring.accumulator_volume_m3,
        )
    }

    /// Absolute pressures and densities `(p_s, p_a, ρ_s, ρ_a)` at spring height `height_m`.
    #[inline]
    pub fn pressures(&self, y: &State, height_m: f64) -> (f64, f64, f64, f64) {
        let (rho_s, rho_a) = self.densities(y, height_m);
        (
            self.spring.pressure_pa(rho_s),
            self.spring.pressure_pa(rho_a),
            rho_s,
            rho_a,
        )
    }

    /// The spring's air when spring and accumulator hold the density ratio
    /// `q = ρ_s/ρ_a` at height `height_m` moving at `height_rate_m_s`, and its rate as
    /// the volume changes (MODEL.md "The dead band makes a sliding mode"; the
    /// Filippov equivalent flow):
    ///
    /// ```text
    /// m = q m_tot V / (V_a + q V),      ṁ = q m_tot V_a / (V_a + q V)² · dV/dt,   dV/dt = slope · dh/dt
    /// ```
    ///
    /// (dV/dt = 0 outside the stroke, where the volume law clamps).
    #[inline]
    pub fn air_at_density_ratio(&self, q: f64, height_m: f64, height_rate_m_s: f64) -> (f64, f64) {
        let s = &self.spring;
        let v = s.volume_m3(height_m);
        let va = s.accumulator_volume_m3;
        let den = va + q * v;
        let m = q * self.total_air_kg * v / den;
        let dv_dt = if s.outside_stroke(height_m) {
            0.0
        } else {
            s.slope_m2 * height_rate_m_s
        };
        (m, q * self.total_air_kg * va / (den * den) * dv_dt)
    }

    /// Total air mass computed back from the two pressures through the gas law,
    /// `ρ(p_s) V(h) + ρ(p_a) V_acc`: an independent check of conservation.
    pub fn air_mass_from_pressures(&self, y: &State, height_m: f64) -> f64 {
        let (ps, pa, ..) = self.pressures(y, height_m);
        self.spring.density_kg_m3(ps) * self.spring.volume_m3(height_m)
            + self.spring.density_kg_m3(pa) * self.spring.accumulator_volume_m3
    }

    /// The relative change of the total air, recomputed from the pressures.
    pub fn air_mass_drift_rel(&self, y: &State, height_m: f64) -> f64 {
        let total = self.total_air_kg;
        (self.air_mass_from_pressures(y, height_m) - total) / total
    }

    /// The air's rates at spring height `height_m` through `flow` opened to
    /// `diameter_m` (a mode may pass another law than the volumes' own, e.g. none):
    /// writes the spring's air slot of `out`. Pure but for the memo; allocates nothing.
    #[inline(always)]
    pub fn rates_through<G: FlowModel>(
        &self,
        flow: &G,
        y: &State,
        height_m: f64,
        diameter_m: f64,
        out: &mut State,
    ) -> Result<AirRates, EvalError> {
        let m = y.0[AIR];
        if m.is_nan() || m <= 0.0 {
            return Err(non_positive_or_nan("spring air mass (kg)", m));
        }
        let air_acc = self.total_air_kg - m;
        if air_acc.is_nan() || air_acc <= 0.0 {
            return Err(non_positive_or_nan("accumulator air mass (kg)", air_acc));
        }
        let (rho_s, rho_a) = self.densities(y, height_m);
        let ps = self.spring.pressure_pa(rho_s);
        let pa = self.memo.pressure_pa(rho_a, |r| self.spring.pressure_pa(r));
        let mass_flow = flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: ps,
                accumulator_pressure_pa: pa,
                spring_density_kg_m3: rho_s,
                accumulator_density_kg_m3: rho_a,
                diameter_m,
            })
            .map_err(EvalError::Flow)?;
        out.0[AIR] = mass_flow;
        for (quantity, value) in [
            ("spring pressure (Pa)", ps),
            ("orifice mass flow (kg/s)", mass_flow),
        ] {
            if !value.is_finite() {
                return Err(EvalError::NonFinite { quantity, value });
            }
        }
        Ok(AirRates {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            mass_flow_kg_s: mass_flow,
            area_m2: self.spring.piston_area_m2,
            ..AirRates::default()
        })
    }
}

fn non_positive_or_nan(quantity: &'static str, value: f64) -> EvalError {
    if value.is_nan() {
        EvalError::NonFinite { quantity, value }
    } else {
        EvalError::NonPositiveAir { quantity, value }
    }
}
