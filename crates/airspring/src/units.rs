//! Unit conversions at the edges: the thesis works in US customary units
//! (ft, slug, lbf, psf, inches for diameters), airspring works in SI.
//!
//! The factors are the exact definitions given in the project brief
//! (issue #2): 1 ft = 0.3048 m, 1 slug = 14.593902937 kg,
//! 1 lbf = 4.4482216152605 N.

/// Metres per foot (exact, international foot).
pub const M_PER_FT: f64 = 0.3048;
/// Metres per inch (exact).
pub const M_PER_IN: f64 = 0.0254;
/// Kilograms per slug.
pub const KG_PER_SLUG: f64 = 14.593902937;
/// Newtons per pound-force.
pub const N_PER_LBF: f64 = 4.4482216152605;
/// Square metres per square foot.
pub const M2_PER_FT2: f64 = M_PER_FT * M_PER_FT;
/// Cubic metres per cubic foot.
pub const M3_PER_FT3: f64 = M_PER_FT * M_PER_FT * M_PER_FT;
/// Pascals per pound-force per square foot (psf).
pub const PA_PER_PSF: f64 = N_PER_LBF / M2_PER_FT2;
/// Pascals per psi.
pub const PA_PER_PSI: f64 = N_PER_LBF / (M_PER_IN * M_PER_IN);
/// kg/m³ per slug/ft³.
pub const KG_M3_PER_SLUG_FT3: f64 = KG_PER_SLUG / M3_PER_FT3;
/// N·s/m per lbf·s/ft (viscous damping).
pub const NS_M_PER_LBFS_FT: f64 = N_PER_LBF / M_PER_FT;

/// Feet to metres.
pub fn ft_to_m(ft: f64) -> f64 {
    ft * M_PER_FT
}
/// Metres to feet.
pub fn m_to_ft(m: f64) -> f64 {
    m / M_PER_FT
}
/// Inches to metres.
pub fn in_to_m(inches: f64) -> f64 {
    inches * M_PER_IN
}
/// Metres to inches.
pub fn m_to_in(m: f64) -> f64 {
    m / M_PER_IN
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_factors_follow_from_the_definitions() {
        // 1 in = 1/12 ft, so the two length factors must agree to round-off.
        assert!((M_PER_IN * 12.0 - M_PER_FT).abs() < 1e-16);
        // NIST SP 811 Appendix B: 1 lbf/ft² = 47.88026 Pa.
        assert!((PA_PER_PSF - 47.88026).abs() < 1e-5);
        // 1 slug/ft³ = 515.3788 kg/m³ (NIST SP 811).
        assert!((KG_M3_PER_SLUG_FT3 - 515.3788).abs() < 1e-3);
    }
}
