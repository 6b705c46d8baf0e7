//! Air paths with a state of their own: the air column of a pipe, whose mass
//! flow obeys a momentum balance (MODEL.md "Pipe"):
//!
//! ```text
//! (L/A) dq/dt = (p_a − p_s) − Δp_loss(q)        q: mass flow into the spring (kg/s)
//! ```
//!
//! The column stores no air (its volume is neglected beside the spring's and the
//! accumulator's), so air stays conserved as in the thesis model: the spring gains
//! what the accumulator loses. What opposes the flow is a [`ColumnLoss`]: the
//! pipe's friction and minor losses ([`pipe`]), and an orifice in series
//! ([`orifice_pipe`]). The algebraic restrictions (thesis, compressible, ISO 6358)
//! are the [`crate::physics::flow`] laws.

pub mod orifice_pipe;
pub mod pipe;

pub use orifice_pipe::OrificePipe;
pub use pipe::Pipe;

use crate::params::{FlowModelKind, Parameters};

/// What resists the column's flow. One required method.
pub trait ColumnLoss {
    /// The pressure it takes to push mass flow `q_kg_s` (signed, into the spring) at
    /// mean density `density_kg_m3` with the law's opening `diameter_m` (Pa, same sign as q).
    fn pressure_drop_pa(&self, q_kg_s: f64, density_kg_m3: f64, diameter_m: f64) -> f64;
}

/// The column of a pipe with its losses: inertance and resistance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Column {
    /// The pipe alone.
    Pipe(Pipe),
    /// An orifice in series with the pipe.
    OrificePipe(OrificePipe),
}

impl Column {
    /// The column a parameter set names, if its flow model has one.
    pub fn of(p: &Parameters) -> Option<Self> {
        match p.solver.flow_model {
            FlowModelKind::Pipe => Some(Column::Pipe(Pipe::new(p))),
            FlowModelKind::OrificePipe => Some(Column::OrificePipe(OrificePipe::new(p))),
            _ => None,
        }
    }

    /// The pipe.
    pub fn pipe(&self) -> &Pipe {
        match self {
            Column::Pipe(p) => p,
            Column::OrificePipe(o) => &o.pipe,
        }
    }

    /// `dq/dt = (Δp − Δp_loss(q)) / (L/A)`, with `Δp = p_a − p_s`.
    #[inline]
    pub fn flow_rate_kg_s2(&self, dp_pa: f64, q_kg_s: f64, density_kg_m3: f64, d_m: f64) -> f64 {
        (dp_pa - self.pressure_drop_pa(q_kg_s, density_kg_m3, d_m)) / self.pipe().inertance_1_m()
    }
}

impl ColumnLoss for Column {
    #[inline]
    fn pressure_drop_pa(&self, q: f64, rho: f64, d: f64) -> f64 {
        match self {
            Column::Pipe(p) => p.pressure_drop_pa(q, rho, d),
            Column::OrificePipe(o) => o.pressure_drop_pa(q, rho, d),
        }
    }
}
