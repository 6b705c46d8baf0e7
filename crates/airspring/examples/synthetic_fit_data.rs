//! Writes synthetic fit data to stdout: the model's own transmissibility at
//! c_s = 14 lbf·s/ft, accumulator 0.05 ft³, dead band 0.02, closed and with a
//! 0.5 in orifice, 15 driving frequencies each (3–17 rad/s), with 1%
//! multiplicative noise from a fixed seed (a seeded ChaCha8), as the
//! recovery test does but with the full 12 s thesis runs.
//!
//! ```text
//! cargo run --release --example synthetic_fit_data > data.csv
//! airspring fit data.csv --params cs,accumulator_volume,dead_band --out fitted.toml --plot fit.png
//! ```

use airspring::analysis::fit::{transmissibility_curve, FitParameter};
use airspring::io::fit_data::Configuration;
use airspring::params::LawKind;
use airspring::units::{M3_PER_FT3, M_PER_IN, NS_M_PER_LBFS_FT};
use airspring::Parameters;

/// 1% multiplicative noise, standard normal from a seeded ChaCha8 (reproducible
/// on every platform).
fn noise(seed: u64) -> impl FnMut() -> f64 {
    use rand::SeedableRng;
    use rand_distr::Distribution;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    move || rand_distr::StandardNormal.sample(&mut rng)
}

fn main() -> Result<(), airspring::Error> {
    let mut p = Parameters::thesis();
    FitParameter::from_name("cs")
        .unwrap()
        .set(&mut p, 14.0 * NS_M_PER_LBFS_FT);
    FitParameter::from_name("accumulator_volume")
        .unwrap()
        .set(&mut p, 0.05 * M3_PER_FT3);
    FitParameter::from_name("dead_band")
        .unwrap()
        .set(&mut p, 0.02);
    let omegas: Vec<f64> = (0..15).map(|i| 3.0 + i as f64).collect();
    let mut normal = noise(0x5EED_0004);
    println!("law,orifice_in,omega_rad_s,transmissibility");
    for orifice_in in [0.0, 0.5] {
        let config = Configuration {
            law: LawKind::Passive,
            orifice_diameter_m: orifice_in * M_PER_IN,
        };
        for (w, t) in omegas
            .iter()
            .zip(transmissibility_curve(&p, &config, &omegas))
        {
            let t = t? * (1.0 + 0.01 * normal());
            println!("passive,{orifice_in},{w},{t:.6}");
        }
    }
    Ok(())
}
