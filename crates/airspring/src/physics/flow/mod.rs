//! Flow between spring and accumulator (MODEL.md "Orifice flow", thesis
//! Eqs. 20–25), behind the [`FlowModel`] trait: one file per law.
//!
//! - [`thesis`]: the thesis program's formula, with all its choices;
//! - [`compressible`]: the isentropic nozzle on absolute pressures, choked.
//!
//! A law gives the flow through an open restriction; the dead band that stops it
//! for small pressure ratios is a separate component ([`crate::physics::DeadBand`]),
//! used alike by every law and both drivers.
//!
//! Sign convention: positive mass flow goes *into the spring*.

mod compressible;
mod thesis;

pub use compressible::CompressibleFlow;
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

/// Either flow law, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyFlow {
    /// See [`ThesisFlow`].
    Thesis(ThesisFlow),
    /// See [`CompressibleFlow`].
    Compressible(CompressibleFlow),
}

impl AnyFlow {
    /// The flow law a parameter set names.
    pub fn new(p: &Parameters) -> Self {
        match p.solver.flow_model {
            FlowModelKind::Thesis => AnyFlow::Thesis(ThesisFlow::new(p)),
            FlowModelKind::Compressible => AnyFlow::Compressible(CompressibleFlow::new(p)),
        }
    }
}

impl FlowModel for AnyFlow {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match self {
            AnyFlow::Thesis(f) => f.mass_flow_kg_s(s),
            AnyFlow::Compressible(f) => f.mass_flow_kg_s(s),
        }
    }

    #[inline]
    fn mass_flow_fast_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        match self {
            AnyFlow::Thesis(f) => f.mass_flow_fast_kg_s(s),
            AnyFlow::Compressible(f) => f.mass_flow_fast_kg_s(s),
        }
    }
}
