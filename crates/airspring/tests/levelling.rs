//! The levelling loop and the load step (issue 11 §2 and its check; MODEL.md
//! "Levelling"): the height comes back after the delay plus the fill time the supply
//! restriction's flow law predicts, the air balance closes to 1e-9, levelling off is
//! today's model bit for bit, and a car at rest stays at rest. Each run is a
//! fraction of a second.

use airspring::io::config;
use airspring::params::{IntegratorKind, LawKind, TerrainKind};
use airspring::physics::{AirLedger, LinearSpring, ValvePosition};
use airspring::run::{simulate, NoRecording, RunReport, Sample};
use airspring::units::M_PER_IN;
use airspring::Parameters;

/// The thesis vehicle on a flat road, levelling on, a load step of `fraction` of the
/// sprung mass at 1 s; 1 ms output rows.
fn load_step(fraction: f64, duration_s: f64) -> Parameters {
    let mut p = Parameters::thesis();
    p.solver.integrator = IntegratorKind::Adaptive;
    p.terrain.kind = TerrainKind::Flat;
    p.run.duration_s = duration_s;
    p.run.output_interval_s = 0.001;
    p.vehicle.load_step_kg = fraction * p.vehicle.sprung_mass_kg;
    p.vehicle.load_step_time_s = 1.0;
    p.levelling.enabled = true;
    p
}

fn run(p: &Parameters) -> (RunReport, Vec<Sample>) {
    let mut rec = Vec::new();
    let r = simulate(p, &mut rec).unwrap_or_else(|e| panic!("run failed: {e}"));
    (r, rec)
}

/// The deflection x_s − x_t of a sample (the height error, unfiltered).
fn error(s: &Sample) -> f64 {
    s.state.deflection_m()
}

/// The first sample time at or after `from` where the valve is in `position`.
fn first(rec: &[Sample], from: f64, position: ValvePosition) -> f64 {
    rec.iter()
        .find(|s| s.t_s >= from && s.levelling.valve == position)
        .map(|s| s.t_s)
        .unwrap_or_else(|| panic!("the valve is never {position:?} after {from} s"))
}

/// The balance (1e-9 relative) and the error back inside the band at the end.
fn balanced_and_level(p: &Parameters, r: &RunReport, rec: &[Sample]) -> AirLedger {
    let ledger = r.air_ledger.expect("levelling reports its air");
    assert!(ledger.air_balance_relative <= 1e-9, "{ledger:?}");
    let e = error(rec.last().unwrap());
    assert!(e.abs() <= p.levelling.dead_band_m, "e = {e} m at the end");
    ledger
}

#[test]
fn after_a_20_percent_load_step_the_height_returns_after_the_delay_plus_the_fill_time() {
    // The valve on the deflection itself (no filter): the prediction below is then
    // the whole story. 20 s: the fill ends near 10.5 s, and a second opening would
    // come a delay (6 s) after the body left the band again.
    let mut p = load_step(0.2, 20.0);
    p.levelling.height_filter_s = 0.0;
    let (r, rec) = run(&p);
    let l = &p.levelling;
    let b = l.dead_band_m;
    let t_open = first(&rec, 0.0, ValvePosition::Supply);
    let t_back = first(&rec, t_open, ValvePosition::Closed);
    // The delay runs from the error's last exit through −b before the valve opened.
    let t_out = rec
        .windows(2)
        .rev()
        .find(|w| w[1].t_s < t_open && error(&w[0]) >= -b && error(&w[1]) < -b)
        .map(|w| w[1].t_s)
        .expect("the error left the band");
    // The sag swings back into the band once or twice (the closed spring is lightly
    // damped), each time restarting the delay; within a second it stays outside.
    assert!(
        t_out - p.vehicle.load_step_time_s < 1.0,
        "the sag stays outside the band within a second of the step: {t_out} s"
    );
    // Rows are 1 ms apart: each located time is known to a row.
    assert!(
        (t_open - (t_out + l.delay_s)).abs() <= 2e-3,
        "opened at {t_open} s, left the band at {t_out} s, delay {} s",
        l.delay_s
    );

    // The fill time, predicted from the supply's flow law. The spring's force
    // (p − p0) A_p carries the new load at any height, so quasi-statically the fill
    // runs at the pressure p₁ = p0 + (m_s + Δm) g / A_p and ends where the valve
    // closes, at the design height (e = 0), i.e. at the volume V(h_d). The spring then
    // holds m₁ = ρ(p₁) V(h_d) with the gas law ρ = ρ0 (p/p0)^(1/γ) (the polytropic law
    // of the model, n = γ): Δm = m₁ − m₀, m₀ its static air at the initial load. The
    // supply (p_sup = 10 bar, at the wall temperature: ρ_sup = p_sup/(R T)) into
    // p₁ ≈ 3.8 bar is choked (p₁/p_sup < 0.528), so the nozzle's flow does not
    // depend on p₁ at all: ṁ* = C_d A sqrt(γ ρ_sup p_sup (2/(γ+1))^((γ+1)/(γ−1)))
    // (Saint-Venant–Wantzel; STANDARDS.md "Ideal-gas nozzle").
    let (v, a) = (&p.vehicle, &p.air_spring);
    let g = v.gravity_m_s2;
    let area_p = std::f64::consts::PI * a.piston_diameter_m.powi(2) / 4.0;
    let gamma = a.heat_capacity_ratio;
    let rho =
        |p_abs: f64| a.ambient_density_kg_m3 * (p_abs / a.ambient_pressure_pa).powf(1.0 / gamma);
    let volume = |h: f64| a.volume_slope_m2 * h + a.volume_intercept_m3;
    let p0_static = a.ambient_pressure_pa + v.sprung_mass_kg * g / area_p;
    let p1 = a.ambient_pressure_pa + (v.sprung_mass_kg + v.load_step_kg) * g / area_p;
    let m0 = rho(p0_static) * volume(a.design_height_m);
    let m1 = rho(p1) * volume(a.design_height_m);
    let dm = m1 - m0;
    let rho_sup = l.supply_pressure_pa / (p.gas.gas_constant_j_kg_k * p.gas.wall_temperature_k);
    assert!(p1 / l.supply_pressure_pa < 0.528, "choked");
    let choke = (2.0 / (gamma + 1.0)).powf((gamma + 1.0) / (gamma - 1.0));
    let mdot = p.orifice.discharge_coefficient * std::f64::consts::PI * l.supply_diameter_m.powi(2)
        / 4.0
        * (gamma * rho_sup * l.supply_pressure_pa * choke).sqrt();
    let t_fill = dm / mdot;

    // What the prediction neglects, and so the tolerance: (1) the body's residual
    // oscillation from the step, of amplitude A at the opening (measured over the
    // second before it), shifts the instant e reaches −b by up to A / ė, with
    // ė = ṁ*/(dm/dh) = ṁ* / (ρ(p₁) · slope) the quasi-static rise; (2) the body lags
    // a ramp by about c_s/k (a spring–dashpot's lag, k the closed spring's stiffness);
    // (3) the rows' 1 ms.
    let before: Vec<f64> = rec
        .iter()
        .filter(|s| s.t_s > t_open - 1.0 && s.t_s < t_open)
        .map(error)
        .collect();
    let amplitude = (before.iter().cloned().fold(f64::MIN, f64::max)
        - before.iter().cloned().fold(f64::MAX, f64::min))
        / 2.0;
    let rise_m_s = mdot / (rho(p1) * a.volume_slope_m2);
    let k = LinearSpring::of(&p).closed_stiffness_n_m;
    let tol = amplitude / rise_m_s + v.spring_damping_n_s_m / k + 2e-3;
    let t_fill_run = t_back - t_open;
    println!(
        "left the band {t_out:.3} s, opened {t_open:.3} s, closed {t_back:.3} s: fill {t_fill_run:.4} s, predicted {t_fill:.4} s ± {tol:.4} s"
    );
    assert!(
        (t_fill_run - t_fill).abs() <= tol,
        "fill {t_fill_run:.4} s, predicted {t_fill:.4} s (Δm = {dm:.4e} kg at {mdot:.4e} kg/s), tolerance {tol:.4} s"
    );
    assert!(
        t_fill > 1.0 && tol < 0.1 * t_fill,
        "a prediction worth the name: fill {t_fill} s, tolerance {tol} s"
    );
    // The valve closed at the design height, so the body rests there: the fill's end
    // leaves an oscillation of at most ė/ω_n (an undamped oscillator whose ramp
    // stops), ω_n the closed spring's under the new load (stiffness ∝ p₁, mass
    // m_s + Δm), around a rest point the body's lag ė c_s/k short of it — well inside
    // the band, and the valve never opens again.
    let lin = LinearSpring::of(&p);
    let omega = lin.closed_natural_frequency_rad_s
        * (p1 / p0_static * v.sprung_mass_kg / (v.sprung_mass_kg + v.load_step_kg)).sqrt();
    let swing = rise_m_s / omega + rise_m_s * v.spring_damping_n_s_m / k;
    assert!(
        swing < 0.5 * b,
        "the rest band {swing} m is inside the dead band"
    );
    let after = rec.iter().filter(|s| s.t_s >= t_back);
    for s in after {
        let e = error(s);
        assert!(
            e.abs() <= swing,
            "e = {e} m at {} s: outside ±{swing:.2e} m of the design height",
            s.t_s
        );
        assert_eq!(s.levelling.valve, ValvePosition::Closed, "at {} s", s.t_s);
    }
    // The air added is what the fill passed: Δm to the same share as the fill time.
    let end = rec.last().unwrap();
    let ledger = r.air_ledger.expect("levelling reports its air");
    assert!(
        (ledger.air_added_kg / dm - 1.0).abs() <= tol / t_fill,
        "added {:.4e} kg, Δm {dm:.4e} kg",
        ledger.air_added_kg
    );
    assert_eq!(ledger.air_vented_kg, 0.0);
    // The balance.
    assert!(
        ledger.air_balance_relative <= 1e-9,
        "{}",
        ledger.air_balance_relative
    );
    // The accumulator is closed off (the thesis's closed spring): the air added went
    // into the spring only, its pressure unchanged (to the round-off of its air,
    // m₀ + added − vented − m).
    let (pa_end, pa_0) = (
        end.evaluation.accumulator_pressure_pa,
        rec[0].evaluation.accumulator_pressure_pa,
    );
    assert!((pa_end / pa_0 - 1.0).abs() < 1e-12, "{pa_end} vs {pa_0}");
}

#[test]
fn unloading_opens_the_exhaust_and_the_balance_closes() {
    let p = load_step(-0.2, 14.0);
    let (r, rec) = run(&p);
    let t_open = first(&rec, 0.0, ValvePosition::Exhaust);
    assert!(t_open > p.vehicle.load_step_time_s + p.levelling.delay_s);
    assert!(rec
        .iter()
        .all(|s| s.levelling.valve != ValvePosition::Supply));
    let ledger = balanced_and_level(&p, &r, &rec);
    assert!(ledger.air_vented_kg > 0.0 && ledger.air_added_kg == 0.0);
}

#[test]
fn with_the_accumulator_open_the_balance_closes_through_sliding_on_the_dead_band() {
    // The passive 0.5 in orifice: the spring and accumulator exchange air and slide on
    // the dead band's edges while the supply fills both (MODEL.md "Levelling": the
    // orifice carries the spring's share of the valve's flow on an edge).
    let mut p = load_step(0.2, 16.0);
    p.control.law = LawKind::Passive;
    p.orifice.open_diameter_m = 0.5 * M_PER_IN;
    let (r, rec) = run(&p);
    let events = r.events.unwrap();
    assert!(events.sliding_entries > 0, "{events:?}");
    assert!(balanced_and_level(&p, &r, &rec).air_added_kg > 0.0);
}

#[test]
fn the_fixed_step_drivers_level_as_the_adaptive_one_to_their_step() {
    // RK4 decides the valve at each step's end: its fill ends within a few steps of
    // the located one (the fill is a ramp; a step of 0.2 ms moves e by 0.4 µm).
    let p = load_step(0.2, 13.0);
    let (_, located) = run(&p);
    let mut q = p;
    q.solver.integrator = IntegratorKind::Rk4;
    let (r, sampled) = run(&q);
    let close = |rec: &[Sample]| {
        first(
            rec,
            first(rec, 0.0, ValvePosition::Supply),
            ValvePosition::Closed,
        )
    };
    let (a, b) = (close(&located), close(&sampled));
    // To two 1 ms rows: one for the row that first shows the change, one for RK4's
    // step-end decision (0.2 ms) and its own integration error (µm, so µs on a ramp
    // of mm/s).
    assert!((a - b).abs() <= 2e-3, "adaptive {a} s, rk4 {b} s");
    let ledger = r.air_ledger.unwrap();
    assert!(ledger.air_balance_relative <= 1e-9, "{ledger:?}");
}

#[test]
fn levelling_off_is_todays_model_bit_for_bit() {
    // Law 2, 0.5 in, 6 rad/s under both drivers: the [levelling] keys present but off
    // (and no load step) against a config without them.
    for integrator in ["thesis", "adaptive"] {
        let base = format!(
            "[control]\nlaw = \"approach\"\n[orifice]\nopen_diameter_m = 0.0127\n[terrain]\nomega_rad_s = 6.0\n[solver]\nintegrator = \"{integrator}\"\n"
        );
        let with = format!(
            "{base}[levelling]\nenabled = false\ndelay_s = 2.0\ndead_band_m = 0.001\nsupply_pressure_pa = 2e6\nsupply_diameter_m = 0.002\nexhaust_diameter_m = 0.002\n"
        );
        let a = config::parse(&base).unwrap();
        let b = config::parse(&with).unwrap();
        let (ra, sa) = run(&a);
        let (rb, sb) = run(&b);
        assert_eq!(sa, sb, "{integrator}: samples");
        assert_eq!(ra.measurement, rb.measurement);
        assert_eq!(
            (ra.steps, ra.rhs_evaluations),
            (rb.steps, rb.rhs_evaluations)
        );
        assert!(ra.air_ledger.is_none() && rb.air_ledger.is_none());
    }
}

#[test]
fn a_car_at_rest_with_levelling_on_stays_at_rest() {
    // No flow, no levelling event, and the motion is the levelling-off run's bit for
    // bit: the static state's own round-off (x_s of 1e-11 m after 10 s), far inside
    // the band.
    for integrator in [IntegratorKind::Adaptive, IntegratorKind::Rk4] {
        let mut p = load_step(0.0, 10.0);
        p.solver.integrator = integrator;
        let r = simulate(&p, &mut NoRecording).unwrap();
        let ledger = r.air_ledger.unwrap();
        assert_eq!(
            (ledger.air_added_kg, ledger.air_vented_kg),
            (0.0, 0.0),
            "{integrator:?}"
        );
        if integrator == IntegratorKind::Rk4 {
            // (The adaptive driver's error norm counts the two slots, so its steps
            // differ from the levelling-off run's.)
            p.levelling.enabled = false;
            let off = simulate(&p, &mut NoRecording).unwrap();
            assert_eq!(r.final_state.0[..5], off.final_state.0[..5]);
        }
        let y = r.final_state;
        assert!(
            y.deflection_m().abs() < 1e-9 && y.sprung_velocity_m_s().abs() < 1e-8,
            "{integrator:?}: {y:?}"
        );
        if let Some(e) = r.events {
            assert_eq!((e.levelling, e.load_steps), (0, 0));
        }
    }
}

#[test]
fn through_the_height_filter_the_fill_lasts_its_time_constant_longer() {
    // A first-order filter follows a ramp τ_f behind: the valve sees the error reach
    // −b τ_f after the deflection does, so the fill of the unfiltered run lasts τ_f
    // longer (the body rises at a steady rate through the fill; the same tolerance
    // share as there, 4%, covers the filter's own start from the sag's oscillation).
    let mut p = load_step(0.2, 16.0);
    p.levelling.height_filter_s = 0.0;
    let (_, direct) = run(&p);
    p.levelling.height_filter_s = 0.5;
    let (r, filtered) = run(&p);
    let fill = |rec: &[Sample]| {
        let open = first(rec, 0.0, ValvePosition::Supply);
        first(rec, open, ValvePosition::Closed) - open
    };
    let (a, b) = (fill(&direct), fill(&filtered));
    println!("fill {a:.4} s direct, {b:.4} s through a 0.5 s filter");
    assert!(
        (b - a - 0.5).abs() < 0.04 * a,
        "fill {a:.4} s direct, {b:.4} s through the filter"
    );
    assert!(r.air_ledger.unwrap().air_balance_relative <= 1e-9);
}

#[test]
fn on_a_rough_road_the_filtered_error_levels_the_load() {
    // ISO 8608 class B at 20 m/s: the deflection swings through the band many times a
    // second, the filtered error (τ_f = 1 s, the default) holds the sag's mean, and
    // the valve fills once. Afterwards the mean deflection lies within the band.
    let mut p = load_step(0.2, 20.0);
    p.terrain.kind = TerrainKind::Iso8608;
    p.terrain.speed_m_s = 20.0;
    p.terrain.length_m = 400.0;
    let (r, rec) = run(&p);
    let ledger = r.air_ledger.unwrap();
    assert!(ledger.air_added_kg > 0.0, "{ledger:?}");
    assert!(ledger.air_balance_relative <= 1e-9, "{ledger:?}");
    let last: Vec<f64> = rec.iter().filter(|s| s.t_s > 17.0).map(error).collect();
    let mean = last.iter().sum::<f64>() / last.len() as f64;
    println!(
        "class B: added {:.4e} kg, mean deflection after 17 s {mean:.4e} m",
        ledger.air_added_kg
    );
    assert!(
        mean.abs() <= p.levelling.dead_band_m,
        "mean deflection {mean} m"
    );
}
