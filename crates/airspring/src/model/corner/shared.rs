//! One accumulator several corners share (MODEL.md "The air network", shared
//! accumulator): its air is the rest of the assembly's fixed total, so air is
//! conserved by construction; with a thermal gas its temperature is the assembly's
//! one slot, fed by each corner's flow with the enthalpy it carries:
//!
//! ```text
//! m_a = M − Σ m_i,   ρ_a = m_a / V_a,   p_a = ρ_a R T_a  (thermal)  or  p0 (ρ_a/ρ0)^n
//! m_a c_v dT_a/dt = Σ_i −q_i (c_p T_up,i − c_v T_a) + Q_a
//! ```

use super::{Corner, CornerInput, CornerOutput, SharedAccumulatorError};
use crate::physics::heat::Volume;
use crate::physics::quarter_car::EvalError;
use crate::physics::{
    AccumulatorGas, AirSpring, FlowModel, NetworkGas, SpringGeometry, State, StateLayout,
};

/// The accumulator the corners of an assembly share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SharedAccumulator {
    /// Its volume V_a (m³).
    pub volume_m3: f64,
    /// The air of the corners' springs and the accumulator together (kg).
    pub total_air_kg: f64,
    /// The polytropic law `p(ρ)` (of the first corner's spring).
    spring: AirSpring,
    /// The corners' gas law (the first's): its heat exchange is the accumulator's wall.
    gas: NetworkGas,
    /// The slot of its gas temperature (thermal).
    temperature_slot: Option<usize>,
}

impl SharedAccumulator {
    /// The accumulator of `volume_m3` that `corners` (made by
    /// [`Corner::on_shared_accumulator`]) share, charged at the first corner's static
    /// pressure (a thermal gas at the wall's temperature, its slot from `layout`).
    pub fn new<F: FlowModel>(
        corners: &[Corner<F>],
        volume_m3: f64,
        layout: &mut StateLayout,
    ) -> Result<Self, SharedAccumulatorError> {
        let first = &corners
            .first()
            .ok_or(SharedAccumulatorError::NoCorners)?
            .air;
        let (density, temperature_slot) = match first.gas {
            NetworkGas::Polytropic => (first.spring.density_kg_m3(first.static_pressure_pa), None),
            NetworkGas::Thermal(t) => (
                first.static_pressure_pa / (t.r * t.wall_k),
                Some(
                    layout
                        .allocate(&["shared accumulator gas temperature (K)"])
                        .map_err(SharedAccumulatorError::Layout)?,
                ),
            ),
        };
        let springs_kg = corners
            .iter()
            .map(|c| c.air.static_spring_air_kg())
            .sum::<f64>();
        Ok(Self {
            volume_m3,
            total_air_kg: springs_kg + density * volume_m3,
            spring: first.spring,
            gas: first.gas,
            temperature_slot,
        })
    }

    /// Puts its static state in `y` (a thermal gas at the wall's temperature).
    pub fn set_static_air(&self, y: &mut State) {
        if let (Some(i), NetworkGas::Thermal(t)) = (self.temperature_slot, self.gas) {
            y.set_slot(i, t.wall_k);
        }
    }

    /// The slot of its gas temperature, if thermal.
    pub fn temperature_slot(&self) -> Option<usize> {
        self.temperature_slot
    }

    /// Its gas at `y`: the air the corners' springs do not hold, its pressure,
    /// density and temperature (NaN for a polytropic gas).
    #[inline]
    pub fn gas<F: FlowModel>(&self, corners: &[Corner<F>], y: &State) -> AccumulatorGas {
        let springs_kg = corners
            .iter()
            .map(|c| y.slot(c.air.air_slot()))
            .sum::<f64>();
        let air_kg = self.total_air_kg - springs_kg;
        let density_kg_m3 = air_kg / self.volume_m3;
        let (pressure_pa, temperature_k) = match (self.gas, self.temperature_slot) {
            (NetworkGas::Thermal(t), Some(i)) => {
                let temperature_k = y.slot(i);
                (density_kg_m3 * t.r * temperature_k, temperature_k)
            }
            _ => (self.spring.pressure_pa(density_kg_m3), f64::NAN),
        };
        AccumulatorGas {
            air_kg,
            pressure_pa,
            density_kg_m3,
            temperature_k,
        }
    }

    /// The assembly's air at `y`: each corner at its `inputs` (into `outputs`, its
    /// slots' rates into `out`) and, thermal, the accumulator's temperature rate.
    /// Returns the accumulator's gas. Allocates nothing.
    pub fn evaluate<F: FlowModel>(
        &self,
        corners: &[Corner<F>],
        inputs: &[CornerInput],
        y: &State,
        out: &mut State,
        outputs: &mut [CornerOutput],
    ) -> Result<AccumulatorGas, EvalError> {
        let gas = self.gas(corners, y);
        let mut energy_w = 0.0;
        for ((c, input), output) in corners.iter().zip(inputs).zip(outputs.iter_mut()) {
            *output = c.evaluate_on_shared(y, input, &gas, out)?;
            energy_w += output.air.accumulator_energy_w;
        }
        if let (NetworkGas::Thermal(t), Some(i)) = (self.gas, self.temperature_slot) {
            let (m_a, ta) = (gas.air_kg, gas.temperature_k);
            let qa = t
                .heat
                .heat_in_w(Volume::Accumulator, m_a, t.cv, ta, t.wall_k);
            let rate = (energy_w + qa) / (m_a * t.cv);
            if !rate.is_finite() {
                return Err(EvalError::NonFinite {
                    quantity: "shared accumulator temperature rate (K/s)",
                    value: rate,
                });
            }
            out.0[i] = rate;
        }
        Ok(gas)
    }

    /// The assembly's total air recomputed from the pressures (and temperatures)
    /// through the gas law, the corners' springs at `heights_m`: an independent
    /// check of conservation.
    pub fn air_mass_from_pressures<F: FlowModel>(
        &self,
        corners: &[Corner<F>],
        heights_m: &[f64],
        y: &State,
    ) -> f64 {
        let gas = self.gas(corners, y);
        let density = |p: f64, t_k: f64| match self.gas {
            NetworkGas::Thermal(t) => p / (t.r * t_k),
            NetworkGas::Polytropic => self.spring.density_kg_m3(p),
        };
        let mut m = density(gas.pressure_pa, gas.temperature_k) * self.volume_m3;
        for (c, &h) in corners.iter().zip(heights_m) {
            let v = c.air.geometry.shape(h).volume_m3;
            let rho_s = y.slot(c.air.air_slot()) / v;
            let (ps, ts) = match (c.air.gas, c.air.temperature_slot()) {
                (NetworkGas::Thermal(t), Some(i)) => (rho_s * t.r * y.slot(i), y.slot(i)),
                _ => (c.air.spring.pressure_pa(rho_s), f64::NAN),
            };
            m += density(ps, ts) * v;
        }
        m
    }
}
