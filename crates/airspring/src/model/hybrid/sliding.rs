//! The sliding motion on the dead band's edges (MODEL.md "The dead band makes a
//! sliding mode"): the spring's air on an edge, its rate, the orifice's flow there,
//! and whether the motion slides.

use super::*;

impl<C: ControlLaw, T: Terrain, F: FlowModel> HybridCar<C, T, F> {
    /// `u = 1 − p_s/p_a` of a state.
    #[inline]
    pub fn pressure_offset(&self, y: &State) -> f64 {
        let (ps, pa, ..) = self.corner_at(y).air.pressures(y, self.car.height_m(y));
        DeadBand::offset(ps, pa)
    }

    /// The spring's air on the edge σ at this state's volume, and `dm/dt` there.
    #[inline]
    pub fn edge_air(&self, sigma: f64, y: &State) -> (f64, f64) {
        let (m, mdot, _) = self.edge_rates(sigma, y);
        (m, mdot)
    }

    /// The spring's air on the edge σ, its rate `dm/dt` and the share of it the
    /// orifice carries (kg, kg/s, kg/s). Without levelling the two rates are one; with
    /// it the total `M` changes at the valve's net flow `Ṁ` and, from
    /// `m = q M V/(V_a + q V)`, the spring takes `q V/(V_a + q V) · Ṁ` of it: the
    /// orifice carries `dm/dt − Ṁ` (MODEL.md "Levelling").
    #[inline]
    pub fn edge_rates(&self, sigma: f64, y: &State) -> (f64, f64, f64) {
        let q = if sigma > 0.0 {
            self.q_edge[0]
        } else {
            self.q_edge[1]
        };
        match self
            .elements
            .levelling
            .as_ref()
            .filter(|l| l.slots.is_some())
        {
            None => {
                let (m, mdot) = self.corner_at(y).air.air_at_density_ratio(
                    q,
                    self.car.height_m(y),
                    y.sprung_velocity_m_s() - y.tire_velocity_m_s(),
                );
                (m, mdot, mdot)
            }
            Some(l) => self.edge_rates_levelled(l, q, y),
        }
    }

    /// [`Self::edge_rates`] with the levelling valve's flow (out of the thesis's path).
    #[inline(never)]
    pub(super) fn edge_rates_levelled(&self, l: &Levelling, q: f64, y: &State) -> (f64, f64, f64) {
        let corner = self.corner_at(y);
        let air = &corner.air;
        let h = self.car.height_m(y);
        let (m, mdot) =
            air.air_at_density_ratio(q, h, y.sprung_velocity_m_s() - y.tire_velocity_m_s());
        let v = air.spring.volume_m3(h);
        let rho_s = m / v;
        let net = {
            let (sup, exh) = l.flows_kg_s(
                self.elements.levelling_state.valve,
                air.spring.pressure_pa(rho_s),
                rho_s,
            );
            sup - exh
        };
        let va = air.spring.accumulator_volume_m3;
        let den = va + q * v;
        (m, mdot + q * v / den * net, mdot - va / den * net)
    }

    /// The flow the open orifice passes at the edge σ at `t` (kg/s, signed).
    pub(super) fn edge_flow(&self, sigma: f64, t: f64, y: &State) -> Result<f64, EvalError> {
        let (m, _) = self.edge_air(sigma, y);
        let mut ye = *y;
        ye.set_spring_air_kg(m);
        let (ps, pa, rho_s, rho_a) = self
            .corner_at(&ye)
            .air
            .pressures(&ye, self.car.height_m(&ye));
        self.flow
            .mass_flow_kg_s(&OrificeState {
                spring_pressure_pa: ps,
                accumulator_pressure_pa: pa,
                spring_density_kg_m3: rho_s,
                accumulator_density_kg_m3: rho_a,
                diameter_m: self.opening_m(t),
            })
            .map_err(EvalError::Flow)
    }

    /// Whether the motion at `y` slides on the edge σ: both sides' flows point at it.
    pub(super) fn slides(&self, sigma: f64, t: f64, y: &State) -> Result<bool, SimError> {
        let (_, _, mdot) = self.edge_rates(sigma, y);
        let edge = self.edge_flow(sigma, t, y).map_err(|e| e.at(t))?;
        Ok(sigma * mdot > 0.0 && sigma * mdot < edge.abs())
    }

    /// The regime an open orifice starts in at `y`, from `u` alone.
    pub(super) fn open_regime(&self, y: &State) -> FlowMode {
        match self.dead_band.regime(self.pressure_offset(y)) {
            BandSide::NoBand => FlowMode::Free,
            BandSide::Inside => FlowMode::Band,
            BandSide::Inflow => FlowMode::Inflow,
            BandSide::Outflow => FlowMode::Outflow,
        }
    }
}
