//! The isentropic air spring and its accumulator (MODEL.md "Air spring").
//!
//! - Volume linear in height, clamped to the stroke (listing `bagvol`):
//!   `V(h) = slope · clamp(h, h_min, h_max) + intercept`.
//! - Isentropic gas from the atmospheric reference state:
//!   `p = p0 (ρ/ρ0)^γ`, written as the listing does, `p = ρ^γ · (p0/ρ0^γ)`;
//!   with `gas.polytropic_exponent` set, `p = p0 (ρ/ρ0)^n`, 1 ≤ n ≤ γ
//!   (MODEL.md "Gas and heat").
//! - Force on the masses: gauge pressure × piston area, `(p − p0) A_p`.
//! - Accumulator: a fixed volume holding the rest of the total air mass.

use crate::params::Parameters;

/// Precomputed constants of the spring and accumulator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirSpring {
    /// Volume-law slope (m²).
    pub slope_m2: f64,
    /// Volume-law intercept (m³).
    pub intercept_m3: f64,
    /// Stroke limits of the volume law (m).
    pub stroke_min_m: f64,
    /// Upper stroke limit (m).
    pub stroke_max_m: f64,
    /// Design height (m).
    pub design_height_m: f64,
    /// Piston area `π d_p²/4` (m²).
    pub piston_area_m2: f64,
    /// Accumulator volume (m³).
    pub accumulator_volume_m3: f64,
    /// γ (of the flow laws).
    pub gamma: f64,
    /// The gas law's exponent n (γ unless `gas.polytropic_exponent` is set).
    pub exponent: f64,
    /// Reference (atmospheric) pressure p0 (Pa).
    pub ambient_pressure_pa: f64,
    /// Reference density ρ0 (kg/m³).
    pub ambient_density_kg_m3: f64,
    /// `p0 / ρ0^n`, the listing's `poden` (n = γ there).
    pub isentropic_constant: f64,
}

impl AirSpring {
    /// Constants from a parameter set.
    pub fn new(p: &Parameters) -> Self {
        let a = &p.air_spring;
        Self {
            slope_m2: a.volume_slope_m2,
            intercept_m3: a.volume_intercept_m3,
            stroke_min_m: a.stroke_min_m,
            stroke_max_m: a.stroke_max_m,
            design_height_m: a.design_height_m,
            piston_area_m2: p.piston_area_m2(),
            accumulator_volume_m3: a.accumulator_volume_m3,
            gamma: a.heat_capacity_ratio,
            exponent: p.polytropic_exponent(),
            ambient_pressure_pa: a.ambient_pressure_pa,
            ambient_density_kg_m3: a.ambient_density_kg_m3,
            isentropic_constant: a.ambient_pressure_pa
                / a.ambient_density_kg_m3.powf(p.polytropic_exponent()),
        }
    }

    /// Spring height `h = h_d + x_s − x_t` (MODEL.md "Air spring").
    #[inline]
    pub fn height_m(&self, x_s_m: f64, x_t_m: f64) -> f64 {
        self.design_height_m + x_s_m - x_t_m
    }

    /// Whether a height lies outside the stroke, where the volume law clamps.
    #[inline]
    pub fn outside_stroke(&self, height_m: f64) -> bool {
        height_m < self.stroke_min_m || height_m > self.stroke_max_m
    }

    /// `V(h) = slope · clamp(h, h_min, h_max) + intercept` (listing `bagvol`).
    #[inline]
    pub fn volume_m3(&self, height_m: f64) -> f64 {
        // Written as bagvol's branches, so NaN heights fall through to the top clamp
        // exactly as the Fortran does instead of panicking in `clamp`.
        let h = if height_m < self.stroke_min_m {
            self.stroke_min_m
        } else if height_m < self.stroke_max_m {
            height_m
        } else {
            self.stroke_max_m
        };
        self.slope_m2 * h + self.intercept_m3
    }

    /// Absolute pressure of air at density ρ: `p = ρ^n · p0/ρ0^n` (n = γ: the listing's).
    #[inline]
    pub fn pressure_pa(&self, density_kg_m3: f64) -> f64 {
        density_kg_m3.powf(self.exponent) * self.isentropic_constant
    }

    /// Density at absolute pressure p (inverse of [`Self::pressure_pa`]).
    #[inline]
    pub fn density_kg_m3(&self, pressure_pa: f64) -> f64 {
        (pressure_pa / self.isentropic_constant).powf(1.0 / self.exponent)
    }

    /// Static equilibrium with both volumes at one pressure (MODEL.md):
    /// `p = m_s g / A_p + p0`, `m = ρ V(h_d)`, `m_tot = m + ρ V_acc`.
    pub fn static_state(&self, sprung_weight_n: f64) -> StaticState {
        let pressure_pa = sprung_weight_n / self.piston_area_m2 + self.ambient_pressure_pa;
        let density = self.density_kg_m3(pressure_pa);
        let spring_air_kg = density * self.volume_m3(self.design_height_m);
        StaticState {
            pressure_pa,
            density_kg_m3: density,
            spring_air_kg,
            total_air_kg: density * self.accumulator_volume_m3 + spring_air_kg,
        }
    }

    /// Linearised stiffness of the closed spring at design height (MODEL.md, Eq. 17
    /// generalised): `k = n p_abs · slope · A_p / V`, with `V` the volume taking part
    /// (`V(h_d)` closed, `V(h_d) + V_acc` with the accumulator fully connected) and
    /// n the gas law's exponent (γ: the thesis's).
    pub fn linear_stiffness_n_m(&self, absolute_pressure_pa: f64, volume_m3: f64) -> f64 {
        self.exponent * absolute_pressure_pa * self.slope_m2 * self.piston_area_m2 / volume_m3
    }
}

/// The static equilibrium state of the spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticState {
    /// Absolute pressure in spring and accumulator (Pa).
    pub pressure_pa: f64,
    /// Air density (kg/m³).
    pub density_kg_m3: f64,
    /// Air mass in the spring (kg).
    pub spring_air_kg: f64,
    /// Air mass in spring and accumulator together (kg).
    pub total_air_kg: f64,
}

/// Linearised natural frequencies of the sprung mass on the air spring (MODEL.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSpring {
    /// Stiffness of the closed spring (N/m).
    pub closed_stiffness_n_m: f64,
    /// Stiffness with the whole accumulator connected (N/m).
    pub accumulated_stiffness_n_m: f64,
    /// `sqrt(k_closed / m_s)` (rad/s).
    pub closed_natural_frequency_rad_s: f64,
    /// `sqrt(k_accumulated / m_s)` (rad/s).
    pub accumulated_natural_frequency_rad_s: f64,
    /// `c_s / (2 sqrt(k_closed m_s))`.
    pub closed_damping_ratio: f64,
}

impl LinearSpring {
    /// The linearisation of a parameter set at its static equilibrium.
    pub fn of(p: &Parameters) -> Self {
        let spring = AirSpring::new(p);
        let m_s = p.vehicle.sprung_mass_kg;
        let st = spring.static_state(m_s * p.vehicle.gravity_m_s2);
        let v = spring.volume_m3(spring.design_height_m);
        let k_closed = spring.linear_stiffness_n_m(st.pressure_pa, v);
        let k_acc = spring.linear_stiffness_n_m(st.pressure_pa, v + spring.accumulator_volume_m3);
        Self {
            closed_stiffness_n_m: k_closed,
            accumulated_stiffness_n_m: k_acc,
            closed_natural_frequency_rad_s: (k_closed / m_s).sqrt(),
            accumulated_natural_frequency_rad_s: (k_acc / m_s).sqrt(),
            closed_damping_ratio: p.vehicle.spring_damping_n_s_m / (2.0 * (k_closed * m_s).sqrt()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_natural_frequencies_match_model_md() {
        // MODEL.md: "about 10 rad/s closed, and about 5.7 rad/s with the whole accumulator".
        let lin = LinearSpring::of(&Parameters::thesis());
        assert!(
            (lin.closed_natural_frequency_rad_s - 10.0).abs() < 0.3,
            "{lin:?}"
        );
        assert!(
            (lin.accumulated_natural_frequency_rad_s - 5.7).abs() < 0.15,
            "{lin:?}"
        );
    }

    #[test]
    fn static_pressure_carries_the_sprung_weight() {
        let p = Parameters::thesis();
        let s = AirSpring::new(&p);
        let w = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
        let st = s.static_state(w);
        let force = (s.pressure_pa(st.spring_air_kg / s.volume_m3(s.design_height_m))
            - s.ambient_pressure_pa)
            * s.piston_area_m2;
        assert!((force - w).abs() < 1e-9 * w);
    }

    #[test]
    fn volume_is_clamped_to_the_stroke() {
        let s = AirSpring::new(&Parameters::thesis());
        assert_eq!(s.volume_m3(0.0), s.volume_m3(s.stroke_min_m));
        assert_eq!(s.volume_m3(10.0), s.volume_m3(s.stroke_max_m));
        assert!(s.volume_m3(s.design_height_m) > s.volume_m3(s.stroke_min_m));
    }
}
