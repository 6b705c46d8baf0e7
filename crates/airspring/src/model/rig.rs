//! The spring alone on a displacement-driven test rig (MODEL.md "Dynamic
//! stiffness"): no masses; the rig compresses the spring by `x(t) = X sin(ωt)`
//! from its static height H, `h(t) = H − x(t)`, and the air network responds.
//! The force on the rig is the air's, gauge pressure × effective area, plus the
//! stops' where they touch; the viscous c_s of the car is not part of it (it
//! belongs to the masses' equations). The rig is one [`Corner`] driven in
//! displacement.

use crate::error::SimError;
use crate::integrators::OdeSystem;
use crate::model::corner::{Corner, CornerInput};
use crate::params::Parameters;
use crate::physics::state::{LayoutFull, AIR};
use crate::physics::{AirRates, FlowModel, State, StateVector, STATE_CAPACITY};

/// The rig: the corner, the motion it imposes and the path's opening.
#[derive(Debug, Clone)]
pub struct SpringRig<F> {
    /// Spring, accumulator, path and stops, charged at the static height.
    pub corner: Corner<F>,
    /// Static height H (m).
    pub static_height_m: f64,
    /// Amplitude X of the compression (m).
    pub amplitude_m: f64,
    /// ω (rad/s).
    pub omega_rad_s: f64,
    /// The path's opening (m; 0 = closed).
    pub diameter_m: f64,
    /// Right-hand-side evaluations so far.
    pub evaluations: u64,
}

impl<F: FlowModel> SpringRig<F> {
    /// The spring of `p` charged to carry its sprung weight at `static_height_m`
    /// (both volumes at that pressure), driven at amplitude X and ω, open to `diameter_m`.
    pub fn new(
        p: &Parameters,
        flow: F,
        static_height_m: f64,
        amplitude_m: f64,
        omega_rad_s: f64,
        diameter_m: f64,
    ) -> Result<Self, LayoutFull> {
        let mut q = *p;
        q.air_spring.design_height_m = static_height_m;
        let weight = p.vehicle.sprung_mass_kg * p.vehicle.gravity_m_s2;
        Ok(Self {
            corner: Corner::new(&q, flow, weight)?,
            static_height_m,
            amplitude_m,
            omega_rad_s,
            diameter_m,
            evaluations: 0,
        })
    }

    /// The static air state.
    pub fn initial_state(&self) -> State {
        let mut y = State::default();
        self.corner.air.set_static_air(&mut y);
        y
    }

    /// Compression x (m) and spring height h (m) at `t`, and dh/dt (m/s).
    #[inline]
    pub fn motion(&self, t: f64) -> (f64, f64, f64) {
        let (s, c) = (self.omega_rad_s * t).sin_cos();
        let x = self.amplitude_m * s;
        (
            x,
            self.static_height_m - x,
            -self.amplitude_m * self.omega_rad_s * c,
        )
    }

    /// The air's rates at `(t, y)` (into `out`) and the force on the rig (N).
    #[inline]
    pub fn evaluate(
        &self,
        t: f64,
        y: &State,
        out: &mut State,
    ) -> Result<(AirRates, f64), SimError> {
        let (_, h, rate) = self.motion(t);
        out.0[..AIR].fill(0.0);
        let input = CornerInput {
            height_m: h,
            height_rate_m_s: rate,
            diameter_m: self.diameter_m,
            stops: self.corner.stops_at(h),
        };
        let c = self.corner.evaluate(y, &input, out).map_err(|e| e.at(t))?;
        Ok((c.air, c.force_n))
    }
}

impl<F: FlowModel> OdeSystem<STATE_CAPACITY> for SpringRig<F> {
    #[inline]
    fn rhs(&mut self, t: f64, y: &StateVector, dydt: &mut StateVector) -> Result<(), SimError> {
        self.evaluations += 1;
        self.evaluate(t, State::view(y), State::view_mut(dydt))
            .map(|_| ())
    }

    #[inline]
    fn dimension(&self) -> usize {
        self.corner.air.layout.dimension()
    }
}
