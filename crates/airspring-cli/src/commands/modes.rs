//! `airspring modes`: the vehicle's vibration modes at its static equilibrium.

use airspring::analysis::modes::{mode_table, modes, Mode};
use airspring::control::AnyLaw;
use airspring::excitation::{FlatTerrain, IdenticalTracks};
use airspring::model::vehicle::VehicleCar;
use airspring::params::{Coordinate, FlowModelKind, VehicleKind};
use airspring::physics::AnyFlow;
use airspring::units::M_PER_IN;
use serde_json::json;

use crate::cli::{ModesArgs, OrificeArgs, OrificeState, ScenarioArgs};
use crate::input::{self, bad};
use crate::output::{self, Files};

pub fn run(a: &ModesArgs) -> anyhow::Result<()> {
    let scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: None,
        orifice: OrificeArgs::default(),
        omega: None,
        integrator: None,
    })?;
    let source = &scenario.source;
    let mut layout = scenario
        .params
        .vehicle_layout()
        .map_err(|e| bad(format!("{source}: {}", scenario.explain(&e))))?;
    if layout.kind == VehicleKind::Quarter {
        // The quarter car carries its corner's sprung mass, not the four-corner body.
        layout.body.mass_kg = layout.corners[0].1.vehicle.sprung_mass_kg;
    }
    if a.orifice == OrificeState::Open {
        // A restriction's flow goes as √Δp (thesis, compressible, ISO 6358): its slope at
        // Δp = 0 is unbounded, so the open spring has no small-signal linearisation
        // (its response depends on the amplitude). A pipe's laminar friction has a
        // finite slope there.
        for (position, p) in &layout.corners {
            let kind = p.solver.flow_model;
            if !matches!(kind, FlowModelKind::Pipe | FlowModelKind::OrificePipe) {
                return Err(bad(format!(
                    "--orifice open: {source}: corner {}: solver.flow_model = \"{}\" is a restriction whose flow goes as the square root of the pressure difference, with no finite slope at rest, so the open spring has no linearisation (its modes depend on the amplitude); use --orifice closed, a \"pipe\" or \"orifice+pipe\" flow model, or `sweep`/`simulate` at the amplitude of interest",
                    position.name(),
                    kind.name()
                )));
            }
        }
    }
    for (_, p) in &mut layout.corners {
        // The static equilibrium, whatever the run starts from.
        p.run.initial_sprung_displacement_m = 0.0;
        p.run.initial_sprung_velocity_m_s = 0.0;
        p.run.initial_tire_displacement_m = 0.0;
        p.run.initial_tire_velocity_m_s = 0.0;
        if a.orifice == OrificeState::Open && p.orifice.open_diameter_m == 0.0 {
            p.orifice.open_diameter_m = 0.5 * M_PER_IN;
        }
    }
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    let csv_out = files.output_opt("--out", a.out.as_ref())?;
    let mut car = VehicleCar::new(
        &layout,
        IdenticalTracks(FlatTerrain),
        |p| AnyLaw::of(p, None),
        AnyFlow::new,
    )
    .map_err(|e| bad(format!("{source}: {}", scenario.explain(&e))))?;
    let y0 = car.initial_state();
    car.set_orifices(a.orifice == OrificeState::Open, &y0);
    let (matrix, coordinates) = car
        .state_matrix(&y0)
        .map_err(|e| anyhow::anyhow!("{source}: the state matrix: {e}"))?;
    let found =
        modes(&matrix, &coordinates, &layout.body).map_err(|e| anyhow::anyhow!("{source}: {e}"))?;
    for m in &found {
        crate::finite::all(
            &format!("mode {}", m.name),
            [
                ("frequency_hz", m.frequency_hz),
                ("damping_ratio", m.damping_ratio),
            ]
            .into_iter()
            .chain(m.shape.iter().map(|(_, x)| ("shape", *x))),
        )?;
    }
    let table = mode_table(&found);
    // Files first: a closed stdout (`| head`) must not cost the user a file.
    if let Some(out) = &csv_out {
        out.write(&format!("CSV, {} modes", found.len()), |w| {
            table.write_csv(w)
        })?;
    }
    if a.json {
        let list: Vec<serde_json::Value> = found.iter().map(mode_json).collect();
        let v = json!({ "modes": list });
        crate::finite::json(&v, &[])?;
        let text = serde_json::to_string_pretty(&v)?;
        output::stdout(|w| writeln!(w, "{text}"))
    } else {
        let text = text_report(&found, &coordinates, a.orifice, source);
        output::stdout(|w| write!(w, "{text}"))
    }
}

/// A coordinate's name in reports: `heave`, `pitch`, `roll`, `front_left_wheel`.
fn coordinate_name(c: Coordinate) -> String {
    match c {
        Coordinate::Heave => "heave".to_string(),
        Coordinate::Pitch => "pitch".to_string(),
        Coordinate::Roll => "roll".to_string(),
        Coordinate::Wheel(p) => format!("{}_wheel", p.name()),
    }
}

fn mode_json(m: &Mode) -> serde_json::Value {
    let shape: serde_json::Map<String, serde_json::Value> = m
        .shape
        .iter()
        .map(|&(c, x)| (coordinate_name(c), json!(x)))
        .collect();
    json!({
        "name": m.name,
        "frequency_hz": m.frequency_hz,
        "damping_ratio": m.damping_ratio,
        "shape": shape,
    })
}

/// The modes as an aligned table, units in the heads, a column per coordinate.
fn text_report(
    found: &[Mode],
    coordinates: &[(Coordinate, usize)],
    orifice: OrificeState,
    source: &input::Source,
) -> String {
    let mut heads: Vec<String> = ["mode", "frequency (Hz)", "damping ratio (1)"]
        .map(String::from)
        .to_vec();
    heads.extend(coordinates.iter().map(|&(c, _)| {
        let unit = match c {
            Coordinate::Pitch | Coordinate::Roll => "rad",
            _ => "m",
        };
        format!("{} ({unit})", coordinate_name(c))
    }));
    let rows: Vec<Vec<String>> = found
        .iter()
        .map(|m| {
            let mut r = vec![
                m.name.clone(),
                format!("{:.4}", m.frequency_hz),
                format!("{:.4}", m.damping_ratio),
            ];
            // Round-off reads as 0, not -0.000.
            r.extend(m.shape.iter().map(|(_, x)| {
                let x = if x.abs() < 5e-4 { 0.0 } else { *x };
                format!("{x:.3}")
            }));
            r
        })
        .collect();
    let state = match orifice {
        OrificeState::Closed => "orifices closed",
        OrificeState::Open => "orifices open",
    };
    let mut out = format!(
        "modes: {source}, linearised at the static equilibrium, {state}; shapes: the largest 1\n"
    );
    out.push_str(&super::text_table(&heads, &rows));
    out
}
