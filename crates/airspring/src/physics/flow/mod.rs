//! Flow between spring and accumulator (MODEL.md "Orifice flow", thesis
//! Eqs. 20–25), behind the [`FlowModel`] trait: one file per law.
//!
//! - [`ThesisFlow`]: the thesis program's formula, with all its choices;
//! - [`CompressibleFlow`]: the isentropic nozzle on absolute pressures, choked;
//! - [`iso6358`]: ISO 6358-3's sonic conductance, critical ratio and subsonic index.
//!
//! The `pipe` and `orifice+pipe` elements carry the air column's momentum as a
//! state and live in [`crate::physics::air_path`].
//!
//! A law gives the flow through an open restriction; the dead band that stops it
//! for small pressure ratios is a separate component ([`crate::physics::DeadBand`]),
//! used alike by every law and both drivers.
//!
//! Sign convention: positive mass flow goes *into the spring*.

mod compressible;
pub mod iso6358;
mod thesis;

pub use compressible::CompressibleFlow;
pub use iso6358::Iso6358Flow;
pub use thesis::ThesisFlow;

use crate::params::{FlowModelKind, Parameters};

/// The two sides of the orifice at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrificeState {
    /// Absolute spring pressure `p_s` (Pa).
    pub spring_pressure_pa: f64,
    /// Absolute accumulator pressure `p_a` (Pa).
    pub accumulator_pressure_pa: f64,
    /// Spring air density `ρ_s` (kg/m³).
    pub spring_density_kg_m3: f64,
    /// Accumulator air density `ρ_a` (kg/m³).
    pub accumulator_density_kg_m3: f64,
    /// Orifice diameter set by the control law (m); 0 = closed.
    pub diameter_m: f64,
}

/// Why a flow model could not give a flow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FlowError {
    /// The thesis formula's gauge-pressure ratio `r` left its domain (`r < 0`).
    RatioOutOfDomain(f64),
}

/// A mass-flow law for the orifice. One required method.
pub trait FlowModel {
    /// Mass flow into the spring (kg/s), negative out of it; 0 through a closed
    /// orifice (`diameter_m == 0`).
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError>;

    /// The same flow computed the cheapest way, equal to [`Self::mass_flow_kg_s`] to
    /// round-off but not necessarily bit for bit; the drivers that are not bound to
    /// the thesis program's bits use it. Defaults to the exact one.
    #[inline]
    fn mass_flow_fast_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        self.mass_flow_kg_s(s)
    }
}

/// Any algebraic flow law, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyFlow {
    /// See [`ThesisFlow`].
    Thesis(ThesisFlow),
    /// See [`CompressibleFlow`].
    Compressible(CompressibleFlow),
    /// See [`Iso6358Flow`].
    Iso6358(Iso6358Flow),
}

impl AnyFlow {
    /// The flow law a parameter set names. The pipe elements are no algebraic law
    /// ([`crate::physics::air_path`] holds them); for them this is the compressible
    /// nozzle, which the air network does not use.
    pub fn new(p: &Parameters) -> Self {
        match p.solver.flow_model {
            FlowModelKind::Thesis => AnyFlow::Thesis(ThesisFlow::new(p)),
            FlowModelKind::Compressible | FlowModelKind::Pipe | FlowModelKind::OrificePipe => {
                AnyFlow::Compressible(CompressibleFlow::new(p))
            }
            FlowModelKind::Iso6358 => AnyFlow::Iso6358(Iso6358Flow::new(p)),
        }
    }
}

impl FlowModel for AnyFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match self {
            AnyFlow::Thesis(f) => f.mass_flow_kg_s(s),
            AnyFlow::Compressible(f) => f.mass_flow_kg_s(s),
            AnyFlow::Iso6358(f) => f.mass_flow_kg_s(s),
        }
    }

    #[inline]
    fn mass_flow_fast_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match self {
            AnyFlow::Thesis(f) => f.mass_flow_fast_kg_s(s),
            AnyFlow::Compressible(f) => f.mass_flow_fast_kg_s(s),
            AnyFlow::Iso6358(f) => f.mass_flow_fast_kg_s(s),
        }
    }
}
