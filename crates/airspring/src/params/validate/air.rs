//! The rules between the keys of the air path: the valve, the load step and the
//! levelling valve, the gas, pipe, ISO 6358 characteristics, spring table and
//! stops, and what the air network needs of the rest.

use crate::params::{
    FlowModelKind, HeatTransferKind, IntegratorKind, LawKind, Parameters, TireContact,
};

impl Parameters {
    /// The valve (MODEL.md "The valve").
    pub(super) fn check_valve(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let va = &self.valve;
        if va.area_rate_limit_m2_s > 0.0
            && (va.opening_time_constant_s > 0.0 || va.closing_time_constant_s > 0.0)
        {
            bad(
                "valve.area_rate_limit_m2_s",
                va.area_rate_limit_m2_s,
                "give the area's time constants or its rate limit, not both (set the time constants to 0)",
            );
        }
        if va.active() && self.uses_air_network() {
            // The air network (pipe, heat, spring table, stops) switches its path
            // whole; the valve sits in the two-volume orifice model only.
            bad(
                "valve.delay_s",
                va.delay_s,
                "the [valve] runs on the two-volume orifice model only, not on the air network (a pipe flow model, gas.heat_transfer, a [spring_table] or [stops]): leave the [valve] keys at 0 there",
            );
        }
    }

    /// The load step and the levelling valve (MODEL.md "Levelling").
    pub(super) fn check_levelling(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let (v, l) = (&self.vehicle, &self.levelling);
        let loaded = v.loaded_mass_kg();
        if v.load_step_kg.is_finite() && v.sprung_mass_kg > 0.0 && loaded <= 0.0 {
            bad(
                "vehicle.load_step_kg",
                v.load_step_kg,
                &format!(
                    "leaves a sprung mass vehicle.sprung_mass_kg + load_step_kg = {loaded} kg; it must stay > 0"
                ),
            );
        }
        let p_static = |m: f64| {
            m * v.gravity_m_s2 / self.piston_area_m2() + self.air_spring.ambient_pressure_pa
        };
        if l.enabled && l.dead_band_m == 0.0 {
            // With no band the supply and exhaust take turns for ever (each overshoots
            // the other's threshold): an on-off limit cycle, not levelling.
            bad(
                "levelling.dead_band_m",
                l.dead_band_m,
                "must be > 0 with levelling on: with no band the supply and the exhaust take turns for ever",
            );
        }
        // A filter faster than the run's own step is the deflection itself, and makes
        // the ODE stiff: explicit fixed steps go unstable below ~step/2.8 (RK4), the
        // adaptive one crawls and sees its noise as crossings.
        let floor_s = self.run.step_s.max(1e-3);
        if l.enabled && l.height_filter_s > 0.0 && l.height_filter_s < floor_s {
            bad(
                "levelling.height_filter_s",
                l.height_filter_s,
                &format!(
                    "must be 0 (no filter) or ≥ {floor_s} s (1 ms, and at least run.step_s): a faster filter is the deflection itself and makes the run stiff"
                ),
            );
        }
        let heaviest = v.sprung_mass_kg.max(loaded);
        let needed = p_static(heaviest);
        if l.enabled && l.supply_pressure_pa.is_finite() && l.supply_pressure_pa <= needed {
            bad(
                "levelling.supply_pressure_pa",
                l.supply_pressure_pa,
                &format!(
                    "must exceed the spring's static pressure at the largest load ({heaviest} kg): m g / A_p + p0 = {needed:.6e} Pa absolute, or the supply cannot lift it"
                ),
            );
        }
        if self.uses_air_network() {
            let why = "the levelling valve and the load step run on the two-volume orifice model only, not on the air network (a pipe flow model, gas.heat_transfer, a [spring_table] or [stops])";
            if l.enabled {
                bad(
                    "levelling.enabled",
                    1.0,
                    &format!("{why}: set it false there"),
                );
            }
            if v.has_load_step() {
                bad(
                    "vehicle.load_step_kg",
                    v.load_step_kg,
                    &format!("{why}: leave it 0 there"),
                );
            }
        }
    }

    /// The gas, the pipe and the ISO 6358 characteristics (MODEL.md "Gas and heat",
    /// "Pipe", "ISO 6358"), and what the air network needs of the solver.
    pub(super) fn check_air_path(&self, bad: &mut impl FnMut(&'static str, f64, &str)) {
        let (g, pipe) = (&self.gas, &self.pipe);
        let gamma = self.air_spring.heat_capacity_ratio;
        // Roughness is the height of the wall's bumps: at half the bore they meet in
        // the middle and there is no pipe left (the friction law's ε/d means nothing).
        if pipe.roughness_m.is_finite()
            && pipe.inner_diameter_m.is_finite()
            && pipe.inner_diameter_m > 0.0
            && pipe.roughness_m >= 0.5 * pipe.inner_diameter_m
        {
            bad(
                "pipe.roughness_m",
                pipe.roughness_m,
                &format!(
                    "must be below half the bore, pipe.inner_diameter_m / 2 = {} m (relative roughness ε/d = {:.3}; drawn tubing is 1.5e-6 m)",
                    0.5 * pipe.inner_diameter_m,
                    pipe.roughness_m / pipe.inner_diameter_m
                ),
            );
        }
        if let Some(n) = g.polytropic_exponent {
            if !(n >= 1.0 && n <= gamma) {
                bad(
                    "gas.polytropic_exponent",
                    n,
                    &format!("must lie in [1, γ] = [1, {gamma}] (isothermal … isentropic)"),
                );
            }
            if g.heat_transfer != HeatTransferKind::None {
                bad(
                    "gas.polytropic_exponent",
                    n,
                    &format!(
                        "is the gas law without heat states; with gas.heat_transfer = \"{}\" the temperatures are states (leave it unset)",
                        g.heat_transfer.name()
                    ),
                );
            }
        }
        if self.solver.flow_model == FlowModelKind::OrificePipe
            && self.orifice.open_diameter_m >= pipe.inner_diameter_m
        {
            bad(
                "orifice.open_diameter_m",
                self.orifice.open_diameter_m,
                &format!(
                    "must be smaller than pipe.inner_diameter_m = {} m with flow_model = \"orifice+pipe\" (β = d/d_pipe < 1)",
                    pipe.inner_diameter_m
                ),
            );
        }
        let t = &self.spring_table;
        if !t.is_empty() {
            if let Some((column, row, value, requirement)) = t.problem() {
                let key = match column {
                    "height_m" => "spring_table.height_m",
                    "volume_m3" => "spring_table.volume_m3",
                    _ => "spring_table.effective_area_m2",
                };
                bad(key, value, &format!("row {}: {requirement}", row + 1));
            } else {
                let (lo, hi) = (t.heights()[0], t.heights()[t.len() - 1]);
                let h = self.air_spring.design_height_m;
                if !(h >= lo && h <= hi) {
                    bad(
                        "air_spring.design_height_m",
                        h,
                        &format!("must lie within the spring table's heights [{lo}, {hi}] m"),
                    );
                }
            }
        }
        let st = &self.stops;
        if st.active() && st.bump_height_m >= st.rebound_height_m {
            bad(
                "stops.rebound_height_m",
                st.rebound_height_m,
                &format!(
                    "must lie above stops.bump_height_m = {} m",
                    st.bump_height_m
                ),
            );
        }
        if self.uses_air_network() {
            let why = if g.heat_transfer != HeatTransferKind::None {
                format!("gas.heat_transfer = \"{}\"", g.heat_transfer.name())
            } else if !t.is_empty() {
                "a spring_table".to_string()
            } else if st.active() {
                "stops".to_string()
            } else {
                format!("solver.flow_model = \"{}\"", self.solver.flow_model.name())
            };
            if self.solver.integrator != IntegratorKind::Adaptive {
                bad(
                    "solver.integrator",
                    f64::NAN,
                    &format!(
                        "cannot run {why}: its element states need the adaptive integrator (solver.integrator = \"adaptive\")"
                    ),
                );
            }
            if self.vehicle.tire_contact != TireContact::Bilateral {
                bad(
                    "vehicle.tire_contact",
                    f64::NAN,
                    &format!("must be \"bilateral\" with {why}: the air network's car keeps the tire on the road"),
                );
            }
            if self.orifice.dead_band != 0.0 {
                bad(
                    "orifice.dead_band",
                    self.orifice.dead_band,
                    &format!("must be 0 with {why}: the thesis's dead band belongs to its two-volume orifice model (MODEL.md \"The air network\")"),
                );
            }
            if self.control.law == LawKind::ApproachAccel {
                // The network's layout has no slots for the accelerometer's filter: its
                // estimates would read 0 and the law would never close the orifice.
                bad(
                    "control.law",
                    f64::NAN,
                    &format!("cannot run {why}: its accelerometer filter runs on the two-volume orifice model only (choose another law, or leave the air network)"),
                );
            }
        }
    }
}
