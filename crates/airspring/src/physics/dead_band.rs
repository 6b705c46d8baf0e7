//! The dead band of the thesis's "modified simulation" (MODEL.md "Orifice flow"):
//! no flow while the pressure ratio is near 1,
//!
//! ```text
//! u = 1 − p_s/p_a,      no flow while |u| < band      (listing: band = 0.015)
//! ```
//!
//! One component for both drivers. The fixed-step drivers ask, at every
//! evaluation, whether it [`blocks`](DeadBand::blocks) the flow (the listing's
//! test, bit for bit); the adaptive driver uses the same band as switching
//! functions `u ∓ band` and slides on its edges ([`DeadBand::regime`],
//! [`DeadBand::edge_ratio`]). A band of 0 turns it off: the flow law's own
//! continuous flow through Δp = 0.

use super::flow::{FlowError, FlowModel, OrificeState};

/// The dead band on `|1 − p_s/p_a|`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeadBand {
    /// Half-width of the band on `u` (0 = no band).
    pub band: f64,
}

/// Where an open orifice's pressure offset `u` lies against the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandSide {
    /// No band at all: the flow law's own flow, continuous through `u = 0`.
    NoBand,
    /// `|u| < band`: no flow.
    Inside,
    /// `u ≥ band`: flow from the accumulator into the spring.
    Inflow,
    /// `u ≤ −band`: flow out of the spring.
    Outflow,
}

impl DeadBand {
    /// A band of this half-width.
    pub fn new(band: f64) -> Self {
        Self { band }
    }

    /// The pressure offset `u = 1 − p_s/p_a`.
    #[inline]
    pub fn offset(spring_pressure_pa: f64, accumulator_pressure_pa: f64) -> f64 {
        1.0 - spring_pressure_pa / accumulator_pressure_pa
    }

    /// Whether the band stops the flow at these pressures (the listing's test).
    #[inline]
    pub fn blocks(&self, spring_pressure_pa: f64, accumulator_pressure_pa: f64) -> bool {
        Self::offset(spring_pressure_pa, accumulator_pressure_pa).abs() < self.band
    }

    /// Whether there is a band at all.
    #[inline]
    pub fn is_active(&self) -> bool {
        self.band > 0.0
    }

    /// Which side of the band an offset `u` is on.
    #[inline]
    pub fn regime(&self, u: f64) -> BandSide {
        if !self.is_active() {
            BandSide::NoBand
        } else if u.abs() < self.band {
            BandSide::Inside
        } else if u > 0.0 {
            BandSide::Inflow
        } else {
            BandSide::Outflow
        }
    }

    /// The switching function of the band's edge σ (σ = +1 the inflow edge `u = band`,
    /// σ = −1 the outflow edge `u = −band`): `u − σ·band`.
    #[inline]
    pub fn edge_function(&self, sigma: f64, u: f64) -> f64 {
        u - sigma * self.band
    }

    /// The pressure ratio `p_s/p_a = 1 − σ·band` on the edge σ.
    #[inline]
    pub fn edge_ratio(&self, sigma: f64) -> f64 {
        1.0 - sigma * self.band
    }

    /// A flow law with this band in front of it.
    pub fn in_front_of<F: FlowModel>(self, flow: F) -> Banded<F> {
        Banded { band: self, flow }
    }
}

/// A flow law behind a dead band: no flow while the band blocks, else the law's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Banded<F> {
    /// The band.
    pub band: DeadBand,
    /// The law.
    pub flow: F,
}

impl<F: FlowModel> FlowModel for Banded<F> {
    #[inline]
    fn mass_flow_kg_s(&self, s: &OrificeState) -> Result<f64, FlowError> {
        if self
            .band
            .blocks(s.spring_pressure_pa, s.accumulator_pressure_pa)
        {
            return Ok(0.0);
        }
        self.flow.mass_flow_kg_s(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Parameters;
    use crate::physics::flow::ThesisFlow;

    fn state(ps: f64, pa: f64) -> OrificeState {
        OrificeState {
            spring_pressure_pa: ps,
            accumulator_pressure_pa: pa,
            spring_density_kg_m3: 2.0,
            accumulator_density_kg_m3: 2.0,
            diameter_m: 0.0127,
        }
    }

    #[test]
    fn the_band_stops_small_ratios_and_passes_large_ones() {
        let f = DeadBand::new(0.015).in_front_of(ThesisFlow::new(&Parameters::thesis()));
        // |u| = 0.0099 < 0.015: inside.
        assert_eq!(f.mass_flow_kg_s(&state(2.0e5, 2.02e5)).unwrap(), 0.0);
        // u = 0.2: inflow.
        assert!(f.mass_flow_kg_s(&state(2.0e5, 2.5e5)).unwrap() > 0.0);
    }

    #[test]
    fn regimes_and_edges_agree_with_the_test() {
        let b = DeadBand::new(0.015);
        assert_eq!(b.regime(0.0), BandSide::Inside);
        assert_eq!(b.regime(0.02), BandSide::Inflow);
        assert_eq!(b.regime(-0.02), BandSide::Outflow);
        assert_eq!(DeadBand::new(0.0).regime(0.0), BandSide::NoBand);
        // On the inflow edge the ratio is 1 − band, and u there is the band.
        let u = 1.0 - b.edge_ratio(1.0);
        assert!(b.edge_function(1.0, u).abs() < 1e-15);
        assert!(b.edge_function(-1.0, -u).abs() < 1e-15);
    }
}
