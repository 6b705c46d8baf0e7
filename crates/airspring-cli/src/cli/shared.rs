//! The argument groups several commands share: the scenario, the road, the
//! orifice, and the parser of the library's name lists.

use std::ffi::OsStr;
use std::marker::PhantomData;
use std::path::PathBuf;

use airspring::params::{IntegratorKind, LawKind, Named, TireContact};
use airspring::units::M_PER_IN;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::Args;

/// The road settings shared by `road`, `ride` and `simulate --road`.
#[derive(Debug, Clone, Args)]
pub struct RoadSettings {
    /// Vehicle speed over the road (m/s).
    #[arg(long, value_name = "M_S", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Distance to drive (m): the run lasts distance/speed, and a generated
    /// iso8608 road is this long.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub distance: Option<f64>,
    /// Seed of an iso8608 road's random phases.
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,
    /// Band of an iso8608 road, N1:N2 in cycles/m (default the standard's 0.011:2.83).
    #[arg(long, value_name = "N1:N2", allow_hyphen_values = true)]
    pub band: Option<String>,
}

/// The road of a scenario (`simulate`, `ride`).
#[derive(Debug, Clone, Args)]
pub struct RoadArgs {
    /// The road input: iso8608:C, profile:road.csv, bump:height=0.05,length=0.5,
    /// step:height=0.02, chirp:f1=0.5,f2=20,duration=60, twist:amplitude=0.01,omega=6
    /// or sine (every option: `airspring road --help`); default the scenario's own
    /// (the thesis's sine). A quarter car runs on the left track of a two-track road.
    #[arg(long, value_name = "SPEC")]
    pub road: Option<String>,
    #[command(flatten)]
    pub settings: RoadSettings,
    /// Tire contact: bilateral (the thesis) or unilateral (can leave the road).
    #[arg(long, value_parser = named::<TireContact>())]
    pub tire_contact: Option<TireContact>,
}

/// Where the vehicle comes from, and what to change on it.
#[derive(Debug, Clone, Args)]
pub struct ScenarioArgs {
    /// A TOML config or a thesis input file; the embedded thesis vehicle if absent.
    pub path: Option<PathBuf>,
    /// Orifice control law.
    #[arg(long, value_parser = named::<LawKind>())]
    pub law: Option<LawKind>,
    #[command(flatten)]
    pub orifice: OrificeArgs,
    /// Driving frequency of the sine terrain (rad/s).
    #[arg(long, value_name = "RAD_S", allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Integrator (default: the config's; thesis input files use the thesis integrator).
    #[arg(long, value_parser = named::<IntegratorKind>())]
    pub integrator: Option<IntegratorKind>,
}

/// A clap parser for one of the library's name lists ([`airspring::params::names`]):
/// the possible values and their help come from the list, so a variant added to
/// the library is on the command line without a change here.
#[derive(Clone)]
pub struct NamedParser<T>(PhantomData<T>);

/// The parser of `T`'s names.
pub fn named<T: Named>() -> NamedParser<T> {
    NamedParser(PhantomData)
}

fn possible<T: Named>() -> impl Iterator<Item = PossibleValue> {
    T::ALL
        .iter()
        .map(|v| PossibleValue::new(v.name()).help(v.description()))
}

impl<T: Named + Send + Sync> TypedValueParser for NamedParser<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &OsStr,
    ) -> Result<T, clap::Error> {
        let name = PossibleValuesParser::new(possible::<T>()).parse_ref(cmd, arg, value)?;
        T::from_name(&name).ok_or_else(|| clap::Error::new(clap::error::ErrorKind::InvalidValue))
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new(possible::<T>()))
    }
}

/// The open orifice diameter, in the thesis's inches or in millimetres (one of
/// the two); every command that sets the orifice flattens this.
#[derive(Debug, Clone, Copy, Default, Args)]
pub struct OrificeArgs {
    /// Open orifice diameter in inches, as the thesis gives it (0 = closed;
    /// default: the scenario's, and where a command needs an open orifice and the
    /// scenario's is closed, 0.5 in).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub orifice_in: Option<f64>,
    /// Open orifice diameter in millimetres: --orifice-in in SI (not with it).
    #[arg(
        long,
        value_name = "MM",
        allow_negative_numbers = true,
        conflicts_with = "orifice_in"
    )]
    pub orifice_mm: Option<f64>,
}

/// Millimetres per metre.
const MM_PER_M: f64 = 1000.0;

impl OrificeArgs {
    /// Whether either flag was given.
    pub fn given(&self) -> bool {
        self.orifice_in.is_some() || self.orifice_mm.is_some()
    }

    /// The flag as the user gave it (`--orifice-mm 12.7`), for a refusal to name.
    pub fn flag(&self) -> Option<String> {
        match (self.orifice_in, self.orifice_mm) {
            (Some(d), _) => Some(format!("--orifice-in {d}")),
            (None, Some(d)) => Some(format!("--orifice-mm {d}")),
            (None, None) => None,
        }
    }

    /// The open diameter given (m), converted once here; `None` without either flag.
    /// A negative or non-finite value is refused naming the flag it came in.
    pub fn open_diameter_m(&self) -> anyhow::Result<Option<f64>> {
        let (d, unit, diameter_m) = match (self.orifice_in, self.orifice_mm) {
            (Some(d), _) => (d, "inches", d * M_PER_IN),
            (None, Some(d)) => (d, "mm", d / MM_PER_M),
            (None, None) => return Ok(None),
        };
        if !d.is_finite() || d < 0.0 {
            return Err(crate::bad_input::bad(format!(
                "{}: the orifice diameter must be a number ≥ 0 ({unit})",
                self.flag().unwrap_or_default()
            )));
        }
        Ok(Some(diameter_m))
    }
}
