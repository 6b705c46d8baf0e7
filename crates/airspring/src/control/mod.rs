//! Orifice control laws, behind the [`ControlLaw`] trait (MODEL.md "Terrain and control").
//!
//! A law sets the orifice diameter from the state *at every evaluation of the
//! derivative*, on that evaluation's (stage) state, as the thesis program does.

use serde::{Deserialize, Serialize};

/// What a control law may look at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlInput {
    /// Time (s).
    pub t_s: f64,
    /// Sprung-mass displacement from equilibrium x_s (m, up +).
    pub sprung_displacement_m: f64,
    /// Sprung-mass velocity v_s (m/s).
    pub sprung_velocity_m_s: f64,
    /// Tire-mass displacement x_t (m).
    pub tire_displacement_m: f64,
    /// Tire-mass velocity v_t (m/s).
    pub tire_velocity_m_s: f64,
}

/// The most switching functions a law may declare.
pub const MAX_SWITCHING_FUNCTIONS: usize = 4;

impl ControlInput {
    /// The input of a quarter-car state `[x_s, v_s, x_t, v_t, m]` at time `t_s`.
    #[inline]
    pub fn of_state(t_s: f64, y: &[f64; 5]) -> Self {
        Self {
            t_s,
            sprung_displacement_m: y[0],
            sprung_velocity_m_s: y[1],
            tire_displacement_m: y[2],
            tire_velocity_m_s: y[3],
        }
    }
}

/// An orifice control law. One required method.
///
/// A law that also declares its switching functions gets exact switching from the
/// adaptive integrator: the diameter it returns must stay constant while no
/// declared `g` changes side (`g > 0` against `g ≤ 0`); the integrator then locates
/// each sign change on the dense output and switches the orifice there, instead of
/// letting the law flip from stage to stage inside a step.
pub trait ControlLaw {
    /// The orifice diameter (m) for this state; 0 closes it.
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64;

    /// Writes the law's switching functions at this state into `g` and returns how
    /// many there are. The default declares none (a law whose diameter never jumps).
    fn switching_functions(
        &self,
        _s: &ControlInput,
        _g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        0
    }
}

/// The thesis's laws by name, as `--law` and the config's `control.law` give them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LawKind {
    /// Fixed at the open diameter (0 = the non-accumulated spring).
    #[default]
    Passive,
    /// Law 1: closed when `x_s > 0`, open when `x_s ≤ 0`.
    Position,
    /// Law 2: closed when `x_s v_s > 0` (moving away: stiff), open otherwise (coming back: soft).
    Approach,
    /// Law 2 below a driving-frequency cut-off, passive (open) above it.
    ApproachCutoff,
}

impl LawKind {
    /// All laws, in the order the thesis introduces them.
    pub const ALL: [LawKind; 4] = [
        LawKind::Passive,
        LawKind::Position,
        LawKind::Approach,
        LawKind::ApproachCutoff,
    ];

    /// The name used on the command line and in configs.
    pub fn name(self) -> &'static str {
        match self {
            LawKind::Passive => "passive",
            LawKind::Position => "position",
            LawKind::Approach => "approach",
            LawKind::ApproachCutoff => "approach-cutoff",
        }
    }

    /// Parses a name as [`Self::name`] gives it.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|l| l.name() == name)
    }
}

/// Passive: the orifice stays at one diameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Passive {
    /// The fixed diameter (m).
    pub diameter_m: f64,
}

impl ControlLaw for Passive {
    #[inline]
    fn orifice_diameter_m(&self, _s: &ControlInput) -> f64 {
        self.diameter_m
    }
}

/// Law 1 (earlier research at the same lab): closed when `x_s > 0`, open when `x_s ≤ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Position {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Position {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.sprung_displacement_m > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g = x_s`.
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_displacement_m;
        1
    }
}

/// Law 2 (the thesis's own): closed when `x_s · v_s > 0`, open otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Approach {
    /// Diameter when open (m).
    pub open_diameter_m: f64,
}

impl ControlLaw for Approach {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        if s.sprung_displacement_m * s.sprung_velocity_m_s > 0.0 {
            0.0
        } else {
            self.open_diameter_m
        }
    }

    /// `g₁ = x_s`, `g₂ = v_s` (the law switches on the sign of their product).
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        g[0] = s.sprung_displacement_m;
        g[1] = s.sprung_velocity_m_s;
        2
    }
}

/// Any of the thesis laws, chosen at run time; enum dispatch keeps the inner loop direct.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ThesisLaw {
    /// See [`Passive`].
    Passive(Passive),
    /// See [`Position`].
    Position(Position),
    /// See [`Approach`].
    Approach(Approach),
}

impl ThesisLaw {
    /// The law `kind` with orifice open at `open_diameter_m`, for a run driven at
    /// `driving_rad_s`. The cut-off law is resolved here, once: law 2 at or below
    /// `cutoff_rad_s`, passive-open above it (the conclusions: "terminate the control
    /// above about 1.5 Hz").
    pub fn new(
        kind: LawKind,
        open_diameter_m: f64,
        cutoff_rad_s: f64,
        driving_rad_s: Option<f64>,
    ) -> Self {
        match kind {
            LawKind::Passive => ThesisLaw::Passive(Passive {
                diameter_m: open_diameter_m,
            }),
            LawKind::Position => ThesisLaw::Position(Position { open_diameter_m }),
            LawKind::Approach => ThesisLaw::Approach(Approach { open_diameter_m }),
            LawKind::ApproachCutoff => match driving_rad_s {
                Some(w) if w > cutoff_rad_s => ThesisLaw::Passive(Passive {
                    diameter_m: open_diameter_m,
                }),
                _ => ThesisLaw::Approach(Approach { open_diameter_m }),
            },
        }
    }
}

impl ControlLaw for ThesisLaw {
    #[inline]
    fn orifice_diameter_m(&self, s: &ControlInput) -> f64 {
        match self {
            ThesisLaw::Passive(l) => l.orifice_diameter_m(s),
            ThesisLaw::Position(l) => l.orifice_diameter_m(s),
            ThesisLaw::Approach(l) => l.orifice_diameter_m(s),
        }
    }

    #[inline]
    fn switching_functions(
        &self,
        s: &ControlInput,
        g: &mut [f64; MAX_SWITCHING_FUNCTIONS],
    ) -> usize {
        match self {
            ThesisLaw::Passive(l) => l.switching_functions(s, g),
            ThesisLaw::Position(l) => l.switching_functions(s, g),
            ThesisLaw::Approach(l) => l.switching_functions(s, g),
        }
    }
}

/// The cut-off of law 2 proposed in the thesis's conclusions: 1.5 Hz, "about 9.5 rad/s".
pub const THESIS_CUTOFF_RAD_S: f64 = 9.5;

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, v: f64) -> ControlInput {
        ControlInput {
            t_s: 0.0,
            sprung_displacement_m: x,
            sprung_velocity_m_s: v,
            tire_displacement_m: 0.0,
            tire_velocity_m_s: 0.0,
        }
    }

    #[test]
    fn laws_switch_where_the_thesis_says() {
        let d = 0.0127;
        let l1 = Position { open_diameter_m: d };
        assert_eq!(l1.orifice_diameter_m(&at(0.01, 0.0)), 0.0);
        assert_eq!(l1.orifice_diameter_m(&at(0.0, 0.0)), d);
        assert_eq!(l1.orifice_diameter_m(&at(-0.01, 0.0)), d);
        let l2 = Approach { open_diameter_m: d };
        assert_eq!(l2.orifice_diameter_m(&at(0.01, 0.1)), 0.0);
        assert_eq!(l2.orifice_diameter_m(&at(-0.01, -0.1)), 0.0);
        assert_eq!(l2.orifice_diameter_m(&at(0.01, -0.1)), d);
        assert_eq!(l2.orifice_diameter_m(&at(-0.01, 0.1)), d);
    }

    #[test]
    fn cutoff_is_passive_open_above_the_cutoff() {
        let d = 0.0127;
        let above = ThesisLaw::new(LawKind::ApproachCutoff, d, 9.5, Some(12.0));
        assert_eq!(above.orifice_diameter_m(&at(0.01, 0.1)), d);
        let below = ThesisLaw::new(LawKind::ApproachCutoff, d, 9.5, Some(6.0));
        assert_eq!(below.orifice_diameter_m(&at(0.01, 0.1)), 0.0);
    }

    #[test]
    fn names_round_trip() {
        for l in LawKind::ALL {
            assert_eq!(LawKind::from_name(l.name()), Some(l));
        }
    }
}
