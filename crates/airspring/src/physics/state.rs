//! The model's state, by name (MODEL.md "State").
//!
//! The integrators see a plain array ([`StateVector`]); everything above the
//! physics reads and writes it through [`State`]'s named accessors. The first
//! [`CORE_DIM`] variables are the thesis's `var(1, 1..5)`: the two masses'
//! displacements and velocities and the spring's air. Optional model elements
//! (a pipe's air column, gas temperatures, filter and valve states) take the
//! slots after them, as a [`StateLayout`] assigns; a model without them has
//! `dimension() == CORE_DIM` and its integrators touch no other slot.

/// Slots in a state vector: the core five and room for optional elements.
pub const STATE_CAPACITY: usize = 16;

/// The variables of the thesis model (`var(1, 1..5)`).
pub const CORE_DIM: usize = 5;

/// What an integrator advances: the state's slots, the unused ones 0.
pub type StateVector = [f64; STATE_CAPACITY];

/// The slots of the core variables, by name, for reading one component of an
/// integrator's dense output.
pub mod slot {
    /// x_s (m).
    pub const SPRUNG_DISPLACEMENT: usize = 0;
    /// v_s (m/s).
    pub const SPRUNG_VELOCITY: usize = 1;
    /// x_t (m).
    pub const TIRE_DISPLACEMENT: usize = 2;
    /// v_t (m/s).
    pub const TIRE_VELOCITY: usize = 3;
    /// The spring's air (kg).
    pub const SPRING_AIR: usize = 4;
}

// Short names inside the physics.
pub(crate) const XS: usize = slot::SPRUNG_DISPLACEMENT;
pub(crate) const VS: usize = slot::SPRUNG_VELOCITY;
pub(crate) const XT: usize = slot::TIRE_DISPLACEMENT;
pub(crate) const VT: usize = slot::TIRE_VELOCITY;
pub(crate) const AIR: usize = slot::SPRING_AIR;

/// The names of the core variables with their units, for messages.
pub const CORE_NAMES: [&str; CORE_DIM] = [
    "sprung displacement (m)",
    "sprung velocity (m/s)",
    "tire displacement (m)",
    "tire velocity (m/s)",
    "spring air mass (kg)",
];

/// A state of the quarter car, or its time derivative.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(transparent)]
pub struct State(pub StateVector);

impl Default for State {
    fn default() -> Self {
        Self([0.0; STATE_CAPACITY])
    }
}

impl State {
    /// An integrator's vector seen as a state, without a copy.
    #[inline]
    pub fn view(v: &StateVector) -> &State {
        // SAFETY: `State` is `repr(transparent)` over `StateVector`: same layout and
        // alignment, so the reference cast is sound.
        unsafe { &*(v as *const StateVector as *const State) }
    }

    /// An integrator's vector seen as a state to write, without a copy.
    #[inline]
    pub fn view_mut(v: &mut StateVector) -> &mut State {
        // SAFETY: as in `view`.
        unsafe { &mut *(v as *mut StateVector as *mut State) }
    }

    /// The state with these core values (other slots 0).
    pub fn new(
        sprung_displacement_m: f64,
        sprung_velocity_m_s: f64,
        tire_displacement_m: f64,
        tire_velocity_m_s: f64,
        spring_air_kg: f64,
    ) -> Self {
        let mut v = [0.0; STATE_CAPACITY];
        v[..CORE_DIM].copy_from_slice(&[
            sprung_displacement_m,
            sprung_velocity_m_s,
            tire_displacement_m,
            tire_velocity_m_s,
            spring_air_kg,
        ]);
        Self(v)
    }

    /// Sprung-mass displacement from equilibrium x_s (m, up +); in a derivative, v_s.
    #[inline]
    pub fn sprung_displacement_m(&self) -> f64 {
        self.0[XS]
    }

    /// Sprung-mass velocity v_s (m/s); in a derivative, the acceleration a_s (m/s²).
    #[inline]
    pub fn sprung_velocity_m_s(&self) -> f64 {
        self.0[VS]
    }

    /// Tire-mass displacement x_t (m); in a derivative, v_t.
    #[inline]
    pub fn tire_displacement_m(&self) -> f64 {
        self.0[XT]
    }

    /// Tire-mass velocity v_t (m/s); in a derivative, the acceleration a_t (m/s²).
    #[inline]
    pub fn tire_velocity_m_s(&self) -> f64 {
        self.0[VT]
    }

    /// Air mass inside the spring m (kg); in a derivative, the flow into it (kg/s).
    #[inline]
    pub fn spring_air_kg(&self) -> f64 {
        self.0[AIR]
    }

    /// Suspension deflection x_s − x_t (m), positive when the spring is extended.
    #[inline]
    pub fn deflection_m(&self) -> f64 {
        self.0[XS] - self.0[XT]
    }

    /// Sets x_s (m).
    #[inline]
    pub fn set_sprung_displacement_m(&mut self, v: f64) {
        self.0[XS] = v;
    }

    /// Sets v_s (m/s).
    #[inline]
    pub fn set_sprung_velocity_m_s(&mut self, v: f64) {
        self.0[VS] = v;
    }

    /// Sets x_t (m).
    #[inline]
    pub fn set_tire_displacement_m(&mut self, v: f64) {
        self.0[XT] = v;
    }

    /// Sets v_t (m/s).
    #[inline]
    pub fn set_tire_velocity_m_s(&mut self, v: f64) {
        self.0[VT] = v;
    }

    /// Sets the spring's air mass (kg).
    #[inline]
    pub fn set_spring_air_kg(&mut self, v: f64) {
        self.0[AIR] = v;
    }

    /// The variable in slot `i` of a [`StateLayout`].
    #[inline]
    pub fn slot(&self, i: usize) -> f64 {
        self.0[i]
    }

    /// Sets slot `i`.
    #[inline]
    pub fn set_slot(&mut self, i: usize, v: f64) {
        self.0[i] = v;
    }
}

/// Which slots a model uses and what they are called.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateLayout {
    dimension: usize,
    names: [&'static str; STATE_CAPACITY],
}

impl Default for StateLayout {
    fn default() -> Self {
        Self::core()
    }
}

/// A layout with no slot left for another element.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LayoutFull {
    /// The element that did not fit.
    pub element: &'static str,
}

impl StateLayout {
    /// The thesis model's five variables.
    pub fn core() -> Self {
        let mut names = [""; STATE_CAPACITY];
        names[..CORE_DIM].copy_from_slice(&CORE_NAMES);
        Self {
            dimension: CORE_DIM,
            names,
        }
    }

    /// No slot in use: for an assembly with no masses (a rig of several corners).
    pub fn empty() -> Self {
        Self {
            dimension: 0,
            names: [""; STATE_CAPACITY],
        }
    }

    /// Slots in use.
    #[inline]
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// Reserves the next slots for an element's variables (names with units);
    /// returns the first slot.
    pub fn allocate(&mut self, names: &[&'static str]) -> Result<usize, LayoutFull> {
        let first = self.dimension;
        if first + names.len() > STATE_CAPACITY {
            return Err(LayoutFull {
                element: names.first().copied().unwrap_or("?"),
            });
        }
        self.names[first..first + names.len()].copy_from_slice(names);
        self.dimension += names.len();
        Ok(first)
    }

    /// The name (with unit) of slot `i`.
    pub fn name(&self, i: usize) -> &'static str {
        self.names[i]
    }

    /// The first slot in use that is not finite, with its name and value.
    #[inline]
    pub fn first_non_finite(&self, s: &State) -> Option<(&'static str, f64)> {
        let used = &s.0[..self.dimension];
        if used.iter().all(|v| v.is_finite()) {
            return None;
        }
        (0..self.dimension)
            .find(|&i| !s.0[i].is_finite())
            .map(|i| (self.names[i], s.0[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn named_accessors_read_the_thesis_slots() {
        let s = State::new(1.0, 2.0, 3.0, 4.0, 5.0);
        assert_eq!(
            [
                s.sprung_displacement_m(),
                s.sprung_velocity_m_s(),
                s.tire_displacement_m(),
                s.tire_velocity_m_s(),
                s.spring_air_kg()
            ],
            [1.0, 2.0, 3.0, 4.0, 5.0]
        );
        assert_eq!(s.deflection_m(), -2.0);
    }

    #[test]
    fn a_layout_hands_out_slots_after_the_core_until_full() {
        let mut l = StateLayout::core();
        assert_eq!(l.allocate(&["pipe flow (kg/s)"]), Ok(CORE_DIM));
        assert_eq!(l.dimension(), CORE_DIM + 1);
        assert_eq!(l.name(CORE_DIM), "pipe flow (kg/s)");
        let many = ["x"; STATE_CAPACITY];
        assert!(l.allocate(&many).is_err());
        let mut s = State::default();
        s.set_slot(CORE_DIM, f64::NAN);
        assert_eq!(
            l.first_non_finite(&s).map(|(n, _)| n),
            Some("pipe flow (kg/s)")
        );
    }
}
