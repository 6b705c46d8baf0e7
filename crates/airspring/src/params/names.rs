//! The one list of names: control laws, integrators, flow models, sweep
//! configurations, road inputs and their options, tire contact, and study
//! metrics, as TOML configs and the command line spell them.
//!
//! Each list is an enum declared once through `named!`, which gives it its
//! config spelling (serde), its command-line name, a one-line description and
//! the list of all variants ([`Named::ALL`]). The CLI builds its parsers and its
//! `--help` from these lists, so a variant added here is on the command line at
//! once and cannot be forgotten there.

/// A closed list of named choices.
pub trait Named: Copy + Eq + Sized + 'static {
    /// Every variant, in the order help texts list them.
    const ALL: &'static [Self];
    /// What the list is of (`control law`, `integrator`, …), for messages.
    const WHAT: &'static str;

    /// The name in configs and on the command line.
    fn name(self) -> &'static str;

    /// A one-line description for help texts.
    fn description(self) -> &'static str;

    /// The variant with this name.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|v| v.name() == name)
    }

    /// All names, comma-separated, for messages.
    fn names() -> String {
        Self::ALL
            .iter()
            .map(|v| v.name())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Declares a [`Named`] enum: each variant with its name and description, and the
/// serde spelling equal to the name.
macro_rules! named {
    (
        $(#[$meta:meta])*
        pub enum $ty:ident: $what:literal {
            $( $(#[doc = $doc:literal])+ $variant:ident = $name:literal, )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        pub enum $ty {
            $( $(#[doc = $doc])+ #[serde(rename = $name)] $variant, )+
        }

        impl Named for $ty {
            const ALL: &'static [Self] = &[$($ty::$variant),+];
            const WHAT: &'static str = $what;

            fn name(self) -> &'static str {
                match self { $($ty::$variant => $name,)+ }
            }

            fn description(self) -> &'static str {
                match self { $($ty::$variant => concat!($($doc),+).trim_ascii(),)+ }
            }
        }

        impl $ty {
            /// Every variant ([`Named::ALL`]).
            pub const ALL: &'static [Self] = <Self as Named>::ALL;

            /// The name in configs and on the command line ([`Named::name`]).
            pub fn name(self) -> &'static str {
                Named::name(self)
            }

            /// The variant with this name ([`Named::from_name`]).
            pub fn from_name(name: &str) -> Option<Self> {
                <Self as Named>::from_name(name)
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

named! {
    /// The orifice control laws (MODEL.md "Terrain and control"; `control.law`, `--law`).
    pub enum LawKind: "control law" {
        /// Orifice fixed at its open diameter (0 = the non-accumulated spring).
        Passive = "passive",
        /// Law 1: closed above equilibrium (x_s > 0), open below.
        Position = "position",
        /// Law 2: closed moving away from equilibrium (x_s v_s > 0), open coming back.
        Approach = "approach",
        /// Law 2 below the cut-off frequency (control.cutoff_rad_s, 9.5 rad/s), passive-open above; on a road the body's frequency, estimated from its zero crossings, decides.
        ApproachCutoff = "approach-cutoff",
        /// Law 2 on the height sensor: closed when (x_s - x_t)(v_s - v_t) > 0, the spring moving away from its design height.
        ApproachRelative = "approach-relative",
        /// On-off skyhook (Karnopp 1974): closed (stiff) when v_s (v_s - v_t) > 0, open otherwise.
        Skyhook = "skyhook",
        /// On-off groundhook: closed when v_t (v_s - v_t) < 0, open otherwise.
        Groundhook = "groundhook",
        /// Hybrid of skyhook and groundhook: closed when (a v_s - (1 - a) v_t)(v_s - v_t) > 0, a = control.hybrid_weight.
        HybridHook = "hybrid-hook",
        /// Law 2 on an accelerometer: body acceleration integrated through a band-pass filter (control.accel_filter_rad_s) into estimates of x_s and v_s; closed when their product is > 0.
        ApproachAccel = "approach-accel",
    }
}

named! {
    /// What decides the law 2 cut-off (`control.cutoff_source`).
    pub enum CutoffSource: "cut-off frequency source" {
        /// The fixed driving frequency of a periodic input, decided once per run (the thesis's proposal); on a road, the online estimate.
        Fixed = "fixed",
        /// The body's frequency estimated online from its upward zero crossings, on every input.
        Online = "online",
    }
}

named! {
    /// How the equations are integrated (`solver.integrator`, `--integrator`).
    pub enum IntegratorKind: "integrator" {
        /// The thesis program's: Runge-Kutta-Gill start, then its predictor-corrector at a fixed step.
        Thesis = "thesis",
        /// Classic fourth-order Runge-Kutta at the fixed step.
        Rk4 = "rk4",
        /// Dormand-Prince 5(4) with located switching events and exact sliding; stops at steady state.
        Adaptive = "adaptive",
    }
}

named! {
    /// The orifice flow laws (`solver.flow_model`).
    pub enum FlowModelKind: "flow model" {
        /// The thesis formula with its dead band (MODEL.md Eqs. 20-25).
        Thesis = "thesis",
        /// Compressible isentropic nozzle flow on absolute pressures, choked below the critical ratio.
        Compressible = "compressible",
        /// ISO 6358-3:2014 flow: sonic conductance C, critical pressure ratio b, subsonic index m, temperature-corrected.
        Iso6358 = "iso6358",
        /// A pipe (`[pipe]` length, bore, roughness): Reynolds-number friction, minor losses, the air column's inertance as a state.
        Pipe = "pipe",
        /// The orifice (orifice.open_diameter_m, discharge coefficient) in series with the pipe, both in the column's momentum balance.
        OrificePipe = "orifice+pipe",
    }
}

named! {
    /// How the gas exchanges heat with the walls (`gas.heat_transfer`).
    pub enum HeatTransferKind: "heat-transfer model" {
        /// None: each volume follows the polytropic law p = p0 (rho/rho0)^n (n = gas.polytropic_exponent; gamma, isentropic, by default).
        None = "none",
        /// Newton cooling with a time constant: dT/dt gains (T_wall - T)/tau (gas.heat_time_constant_s); gas temperatures are states.
        TimeConstant = "time-constant",
        /// Newton cooling with a film coefficient and wall areas: Q = h A (T_wall - T); gas temperatures are states.
        Film = "film",
    }
}

named! {
    /// The named vehicle set-ups a sweep compares side by side (`--config`).
    pub enum Configuration: "configuration" {
        /// The non-accumulated spring: passive, orifice closed.
        Closed = "closed",
        /// The accumulated spring: passive, orifice open.
        Accumulated = "accumulated",
        /// Law 1: closed above equilibrium, open below.
        Law1 = "law1",
        /// Law 2: closed moving away from equilibrium, open coming back.
        Law2 = "law2",
        /// Law 2 below its cut-off (9.5 rad/s by default), passive-open above.
        Law2Cutoff = "law2-cutoff",
        /// One-mass mechanical spring and dashpot with the closed spring's linearised natural frequency and damping (analytic, thesis Fig. 23).
        Mechanical = "mechanical",
        /// Law 2 on the height sensor: x_s - x_t and its rate.
        Law2Relative = "law2-relative",
        /// Law 2 on the filtered accelerometer: x_s and v_s estimated from the body acceleration.
        Law2Accel = "law2-accel",
    }
}

named! {
    /// The road inputs (`terrain.kind`, the kind of `--road SPEC`).
    pub enum TerrainKind: "terrain kind" {
        /// The bench's offset cam, z = a sin(w t) (the thesis's only input).
        Sine = "sine",
        /// A random road of ISO 8608 class A-H (or an explicit Gd(n0) and waviness) at a speed.
        Iso8608 = "iso8608",
        /// A measured longitudinal profile from a CSV file (distance_m,height_m or _mm) at a speed.
        Profile = "profile",
        /// An isolated half-cosine bump (or, with a negative height, a pothole) at a speed.
        Bump = "bump",
        /// A step up (or down) of the road at a speed.
        Step = "step",
        /// A swept sine from f1 to f2 over a duration, linear or logarithmic.
        Chirp = "chirp",
        /// Level ground, z = 0, for run.duration_s: a free response.
        Flat = "flat",
        /// Opposite sines on the two tracks, z = +a sin(w t) left and -a sin(w t) right: a warp input (a quarter car, on the left track, sees the sine).
        Twist = "twist",
    }
}

named! {
    /// How the two tracks of a random road relate (`terrain.tracks`, `tracks=` of an iso8608 SPEC).
    pub enum TrackLayout: "track layout" {
        /// Two tracks of one isotropic surface, track_m apart: coherent at long wavelengths, independent at short ones (MODEL.md "Two-track roads").
        Correlated = "correlated",
        /// Both tracks the single-track road of the seed: no roll input for a symmetric car.
        Identical = "identical",
    }
}

named! {
    /// Which tracks a bump or a step lies on (`terrain.side`, `side=` of a bump or step SPEC).
    pub enum RoadSide: "road side" {
        /// Across the road: both tracks.
        Both = "both",
        /// The left track only (the right is level).
        Left = "left",
        /// The right track only (the left is level).
        Right = "right",
    }
}

named! {
    /// The road classes of ISO 8608 (`terrain.road_class`), by their centre Gd(n0).
    pub enum RoadClass: "ISO 8608 road class" {
        /// Gd(n0) = 16e-6 m^3 (very good).
        A = "A",
        /// Gd(n0) = 64e-6 m^3 (good).
        B = "B",
        /// Gd(n0) = 256e-6 m^3 (average).
        C = "C",
        /// Gd(n0) = 1024e-6 m^3 (poor).
        D = "D",
        /// Gd(n0) = 4096e-6 m^3 (very poor).
        E = "E",
        /// Gd(n0) = 16384e-6 m^3.
        F = "F",
        /// Gd(n0) = 65536e-6 m^3.
        G = "G",
        /// Gd(n0) = 262144e-6 m^3.
        H = "H",
    }
}

named! {
    /// How a measured profile is interpolated between its points (`terrain.interpolation`).
    pub enum Interpolation: "profile interpolation" {
        /// Straight lines between the points; every point is a kink the adaptive driver meets exactly.
        Linear = "linear",
        /// Fritsch-Carlson monotone cubic: C1, no overshoot between the points.
        MonotoneCubic = "monotone-cubic",
    }
}

named! {
    /// How a chirp's frequency runs from f1 to f2 (`terrain.sweep`).
    pub enum SweepKind: "chirp sweep" {
        /// The frequency rises linearly in time.
        Linear = "linear",
        /// The frequency rises exponentially in time (equal time per octave).
        Log = "log",
    }
}

named! {
    /// How the tire touches the road (`vehicle.tire_contact`).
    pub enum TireContact: "tire contact" {
        /// The tire spring and damper pull as well as push (the thesis's Eq. 19).
        Bilateral = "bilateral",
        /// The tire can only push: it leaves the road when the contact force would turn negative.
        Unilateral = "unilateral",
    }
}

named! {
    /// What a design study measures (`optimize --objective`, `--constraint`, `--pareto`;
    /// `analysis::optimize`). The transmissibility metrics run the sine terrain over a
    /// frequency band; the others need a road input.
    pub enum Metric: "metric" {
        /// Mean of the transmissibility over the frequency band's points.
        MeanTransmissibility = "mean-transmissibility",
        /// Largest transmissibility over the band.
        MaxTransmissibility = "max-transmissibility",
        /// Mean of the transmissibility weighted by ISO 2631-1 Wk at each driving frequency.
        WkTransmissibility = "wk-transmissibility",
        /// Wk-weighted rms body acceleration over a road (m/s^2; needs a road input).
        WkRms = "wk-rms",
        /// Vibration dose value over a road (m/s^1.75; needs a road input).
        Vdv = "vdv",
        /// rms suspension travel x_s - x_t over a road (m; needs a road input).
        TravelRms = "travel_rms_m",
        /// Largest suspension travel over a road (m; needs a road input).
        TravelMax = "travel_max_m",
        /// rms of the dynamic tire load over the static one (needs a road input).
        TireLoadRatioRms = "tire_load_ratio_rms",
    }
}

impl Metric {
    /// Whether the metric is measured over a road (not over the sine band).
    pub fn needs_road(self) -> bool {
        !matches!(
            self,
            Metric::MeanTransmissibility | Metric::MaxTransmissibility | Metric::WkTransmissibility
        )
    }
}

// The thesis's defaults: the passive orifice, its integrator, its flow formula.
// (Written out: the `named!` macro takes no `#[default]`.)
#[allow(clippy::derivable_impls)]
impl Default for LawKind {
    fn default() -> Self {
        LawKind::Passive
    }
}

#[allow(clippy::derivable_impls)]
impl Default for IntegratorKind {
    fn default() -> Self {
        IntegratorKind::Thesis
    }
}

macro_rules! default_variant {
    ($($ty:ident => $v:ident),+ $(,)?) => {
        $(
            #[allow(clippy::derivable_impls)]
            impl Default for $ty {
                fn default() -> Self {
                    $ty::$v
                }
            }
        )+
    };
}

// The thesis's sine, the classification's average road, the thesis's bilateral tire.
default_variant! {
    TerrainKind => Sine,
    RoadClass => C,
    Interpolation => Linear,
    SweepKind => Linear,
    TireContact => Bilateral,
    CutoffSource => Fixed,
    TrackLayout => Correlated,
    RoadSide => Both,
}

impl TerrainKind {
    /// Whether the input is driven along a road at `terrain.speed_m_s` (not the
    /// sine, the chirp or level ground, which are inputs in time).
    pub fn is_road(self) -> bool {
        matches!(
            self,
            TerrainKind::Iso8608 | TerrainKind::Profile | TerrainKind::Bump | TerrainKind::Step
        )
    }

    /// Whether a ride over it needs to be told how far to drive: a profile, a bump
    /// and a step have no length of their own (a random road has its `length_m`).
    pub fn needs_distance(self) -> bool {
        matches!(
            self,
            TerrainKind::Profile | TerrainKind::Bump | TerrainKind::Step
        )
    }

    /// Whether it is a transient: it starts from the static state on level road, so
    /// a ride over it needs no settle time (a bump, a step).
    pub fn is_transient(self) -> bool {
        matches!(self, TerrainKind::Bump | TerrainKind::Step)
    }
}

impl RoadClass {
    /// The class's centre Gd(n0) (m³), the geometric mean of its limits (ISO 8608:2016
    /// Table; docs/STANDARDS.md): 16e-6 m³ for A, ×4 each class up.
    pub fn gd_n0_m3(self) -> f64 {
        let index = RoadClass::ALL.iter().position(|c| *c == self).unwrap_or(0);
        16e-6 * 4f64.powi(index as i32)
    }
}

#[allow(clippy::derivable_impls)]
impl Default for HeatTransferKind {
    fn default() -> Self {
        HeatTransferKind::None
    }
}

#[allow(clippy::derivable_impls)]
impl Default for FlowModelKind {
    fn default() -> Self {
        FlowModelKind::Thesis
    }
}

impl Configuration {
    /// The law and open orifice diameter the configuration runs, given the open
    /// diameter of the orifice-opening ones; `None` for the analytic mechanical
    /// reference.
    pub fn law_and_diameter(self, open_diameter_m: f64) -> Option<(LawKind, f64)> {
        Some(match self {
            Configuration::Closed => (LawKind::Passive, 0.0),
            Configuration::Accumulated => (LawKind::Passive, open_diameter_m),
            Configuration::Law1 => (LawKind::Position, open_diameter_m),
            Configuration::Law2 => (LawKind::Approach, open_diameter_m),
            Configuration::Law2Cutoff => (LawKind::ApproachCutoff, open_diameter_m),
            Configuration::Law2Relative => (LawKind::ApproachRelative, open_diameter_m),
            Configuration::Law2Accel => (LawKind::ApproachAccel, open_diameter_m),
            Configuration::Mechanical => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check<T: Named + serde::Serialize + serde::de::DeserializeOwned + std::fmt::Debug>() {
        for &v in T::ALL {
            assert_eq!(T::from_name(v.name()), Some(v));
            // The config spelling is the command-line name.
            let json = serde_json::to_string(&v).unwrap();
            assert_eq!(json, format!("\"{}\"", v.name()));
            assert_eq!(serde_json::from_str::<T>(&json).unwrap(), v);
            assert!(!v.description().is_empty(), "{v:?} has no description");
        }
        assert_eq!(T::from_name("no such name"), None);
    }

    #[test]
    fn every_name_round_trips_through_its_parser_and_serde() {
        check::<LawKind>();
        check::<IntegratorKind>();
        check::<FlowModelKind>();
        check::<HeatTransferKind>();
        check::<Configuration>();
        check::<TerrainKind>();
        check::<RoadClass>();
        check::<Interpolation>();
        check::<SweepKind>();
        check::<TireContact>();
        check::<Metric>();
        check::<CutoffSource>();
        check::<TrackLayout>();
        check::<RoadSide>();
    }

    #[test]
    fn a_road_kind_knows_its_distance_and_settling() {
        for &k in TerrainKind::ALL {
            // A kind without a length of its own is driven along a road; a transient too.
            assert!(!k.needs_distance() || k.is_road(), "{k}");
            assert!(!k.is_transient() || k.needs_distance(), "{k}");
        }
        let mut t = crate::params::TerrainParams::default();
        assert_eq!(t.ride_duration_s(Some(100.0)), Some(100.0 / t.speed_m_s));
        assert_eq!(t.ride_duration_s(None), None);
        t.kind = TerrainKind::Chirp;
        assert_eq!(t.ride_duration_s(Some(100.0)), Some(t.sweep_duration_s));
        t.kind = TerrainKind::Iso8608;
        assert_eq!(t.ride_duration_s(None), Some(t.length_m / t.speed_m_s));
        assert!(t
            .describe(100.0)
            .starts_with("iso8608 road at 20 m/s for 100 s"));
    }

    #[test]
    fn road_classes_are_the_standards_centres() {
        // ISO 8608 (docs/STANDARDS.md): A 16, ..., H 262144 (1e-6 m³).
        let expected = [
            16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
        ];
        for (c, e) in RoadClass::ALL.iter().zip(expected) {
            assert!((c.gd_n0_m3() / 1e-6 - e).abs() < 1e-9, "{c}");
        }
    }
}
