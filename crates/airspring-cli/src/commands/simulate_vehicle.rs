//! `airspring simulate` on a half or full car (`vehicle.kind` ≠ "quarter"): the
//! vehicle's run on its two-track road, reported per corner and for the body.

use airspring::control::AnyLaw;
use airspring::excitation::TwoTrackTerrain;
use airspring::model::vehicle::check_layout;
use airspring::physics::AnyFlow;
use airspring::run::vehicle::{
    simulate_vehicle_with, CornerReport, VehicleRecorder, VehicleReport, VehicleRow,
};
use serde_json::json;
use std::io::{self, Write};

use crate::cli::SimulateArgs;
use crate::input::{bad, Scenario};
use crate::output::Files;
use crate::road_args;

/// The body's CSV columns, before the corners'.
const BODY_COLUMNS: [&str; 7] = [
    "time_s",
    "heave_m",
    "pitch_rad",
    "roll_rad",
    "heave_acceleration_m_s2",
    "pitch_acceleration_rad_s2",
    "roll_acceleration_rad_s2",
];

/// Each corner's CSV columns, after its name.
const CORNER_COLUMNS: [&str; 8] = [
    "body_displacement_m",
    "wheel_displacement_m",
    "travel_m",
    "tire_force_n",
    "spring_pressure_pa",
    "accumulator_pressure_pa",
    "mass_flow_kg_s",
    "opening_m",
];

pub fn run(a: &SimulateArgs, scenario: &Scenario) -> anyhow::Result<()> {
    let p = &scenario.params;
    let kind = p.vehicle.kind;
    let source = scenario.source.to_string();
    // The quarter car's own outputs: refused before anything runs or is written.
    for (flag, given, what) in [
        (
            "--thesis-out",
            a.thesis_out.is_some(),
            "the thesis program's output.dat is a quarter car's",
        ),
        (
            "--plot",
            a.plot.is_some(),
            "the time-history plot is drawn for a quarter car only",
        ),
    ] {
        if given {
            return Err(bad(format!(
                "{flag}: {what}, and {source} sets vehicle.kind = \"{}\": leave {flag} off (use --out for the vehicle's CSV), or set vehicle.kind = \"quarter\"",
                kind.name()
            )));
        }
    }
    let layout = p
        .vehicle_layout()
        .and_then(|l| check_layout(&l).map(|()| l))
        .map_err(|e| bad(format!("{source}: {}", scenario.explain(&e))))?;
    let terrain = road_args::two_track(p, layout.body.track_front_m)?;
    let driving = terrain.driving_frequency_rad_s();
    let mut files = Files::new();
    files.input_opt("PATH", a.scenario.path.as_ref())?;
    road_args::register_profile(&mut files, p)?;
    let csv = files.output_opt("--out", a.out.as_ref())?;
    let mut csv_file = csv.as_ref().map(|o| o.begin()).transpose()?;
    let mut rows = CsvRows {
        out: csv_file.as_mut().map(|f| f.writer() as &mut dyn Write),
        rows: 0,
        failed: None,
    };
    rows.header(
        &layout
            .kind
            .corners()
            .iter()
            .map(|c| c.name())
            .collect::<Vec<_>>(),
    );
    let report = simulate_vehicle_with(
        &layout,
        terrain,
        |q| AnyLaw::of(q, driving),
        AnyFlow::new,
        &mut rows,
    )
    .map_err(|e| {
        if e.is_bad_input() {
            bad(format!("{source}: {e}"))
        } else {
            anyhow::anyhow!("{source}: {e}")
        }
    })?;
    let n = rows.rows;
    if let Some(e) = rows.failed.take() {
        return Err(anyhow::anyhow!("--out: cannot write it: {e}"));
    }
    drop(rows);
    if let Some(f) = csv_file {
        f.commit(&format!("CSV, {n} rows"))?;
    }
    let json = to_json(scenario, &report);
    crate::output::print_report(&json, OPTIONAL_FIELDS, a.json, |w| {
        print_table(w, scenario, &report)
    })
}

/// Streams the rows to `--out` as they come; the first write error is kept (the
/// recorder cannot return it) and reported after the run.
struct CsvRows<'a> {
    out: Option<&'a mut dyn Write>,
    rows: u64,
    failed: Option<io::Error>,
}

impl CsvRows<'_> {
    fn write(&mut self, fill: impl FnOnce(&mut dyn Write) -> io::Result<()>) {
        if self.failed.is_some() {
            return;
        }
        if let Some(w) = self.out.as_deref_mut() {
            if let Err(e) = fill(w) {
                self.failed = Some(e);
            }
        }
    }

    fn header(&mut self, corners: &[&str]) {
        let mut names: Vec<String> = BODY_COLUMNS.iter().map(|c| c.to_string()).collect();
        for c in corners {
            names.extend(CORNER_COLUMNS.iter().map(|col| format!("{c}_{col}")));
        }
        self.write(|w| writeln!(w, "{}", names.join(",")));
    }
}

impl VehicleRecorder for CsvRows<'_> {
    fn record(&mut self, r: &VehicleRow) {
        self.rows += 1;
        self.write(|w| {
            let body = [
                r.t_s,
                r.heave_m,
                r.pitch_rad,
                r.roll_rad,
                r.heave_acceleration_m_s2,
                r.pitch_acceleration_rad_s2,
                r.roll_acceleration_rad_s2,
            ];
            let corners = r.corners().iter().flat_map(|c| {
                [
                    c.body_displacement_m,
                    c.wheel_displacement_m,
                    c.travel_m,
                    c.tire_force_n,
                    c.spring_pressure_pa,
                    c.accumulator_pressure_pa,
                    c.mass_flow_kg_s,
                    c.opening_m,
                ]
            });
            for (i, v) in body.into_iter().chain(corners).enumerate() {
                if i > 0 {
                    w.write_all(b",")?;
                }
                // + 0.0: no "-0" cell.
                write!(w, "{}", v + 0.0)?;
            }
            w.write_all(b"\n")
        });
    }
}

/// The fields that are `null` on purpose: no driving frequency (a road), no
/// qualifying crossing, never out of the stroke.
const OPTIONAL_FIELDS: &[&str] = &[
    "transmissibility",
    "transmissibility_body_road",
    "sprung_response_hz",
    "tire_response_hz",
    "sprung_amplitude_m",
    "tire_amplitude_m",
    "stroke_exceeded_at_s",
];

fn corner_json(c: &CornerReport) -> serde_json::Value {
    let m = c.measurement;
    json!({
        "corner": c.position.name(),
        "transmissibility": m.map(|m| m.transmissibility),
        "transmissibility_body_road": c.body_over_road,
        "sprung_response_hz": m.and_then(|m| m.sprung_response_hz),
        "tire_response_hz": m.and_then(|m| m.tire_response_hz),
        "sprung_amplitude_m": m.map(|m| m.sprung_amplitude_m),
        "tire_amplitude_m": m.map(|m| m.tire_amplitude_m),
        "travel_min_m": c.travel_min_m,
        "travel_max_m": c.travel_max_m,
        "tire_force_min_n": c.tire_force_min_n,
        "tire_force_max_n": c.tire_force_max_n,
        "lift_off": c.lift_off,
        "air_mass_drift_rel": c.air_mass_drift_rel,
        "stroke_exceeded": c.stroke_exceeded_at_s.is_some(),
        "stroke_exceeded_at_s": c.stroke_exceeded_at_s,
        "law_switches": c.law_switches,
        "stop_events": c.stop_events,
        "events": c.law_switches + c.stop_events,
    })
}

fn to_json(s: &Scenario, r: &VehicleReport) -> serde_json::Value {
    let b = &r.body;
    let p = &s.params;
    json!({
        "vehicle": r.kind.name(),
        "terrain": p.terrain.kind.name(),
        "body": {
            "heave_min_m": b.heave_range_m.0,
            "heave_max_m": b.heave_range_m.1,
            "pitch_min_rad": b.pitch_range_rad.0,
            "pitch_max_rad": b.pitch_range_rad.1,
            "roll_min_rad": b.roll_range_rad.0,
            "roll_max_rad": b.roll_range_rad.1,
            "heave_acceleration_rms_m_s2": b.heave_acceleration_rms_m_s2,
            "pitch_acceleration_rms_rad_s2": b.pitch_acceleration_rms_rad_s2,
            "roll_acceleration_rms_rad_s2": b.roll_acceleration_rms_rad_s2,
        },
        "corners": r.corners.iter().map(corner_json).collect::<Vec<_>>(),
        "steps": r.steps,
        "rhs_evaluations": r.rhs_evaluations,
        "end_time_s": r.end_time_s,
        "source": s.source.to_string(),
        "integrator": p.solver.integrator.name(),
        "parameters": p,
    })
}

fn print_table(w: &mut dyn Write, s: &Scenario, r: &VehicleReport) -> io::Result<()> {
    let p = &s.params;
    writeln!(
        w,
        "{}: {} car, {}, rtol {:e}, atol {:e}",
        s.source,
        r.kind.name(),
        road_args::describe_input(p),
        p.solver.rtol,
        p.solver.atol
    )?;
    let b = &r.body;
    writeln!(
        w,
        "  body heave {:.4e} .. {:.4e} m, pitch {:.4e} .. {:.4e} rad, roll {:.4e} .. {:.4e} rad",
        b.heave_range_m.0,
        b.heave_range_m.1,
        b.pitch_range_rad.0,
        b.pitch_range_rad.1,
        b.roll_range_rad.0,
        b.roll_range_rad.1
    )?;
    writeln!(
        w,
        "  body rms acceleration: heave {:.4e} m/s², pitch {:.4e} rad/s², roll {:.4e} rad/s²",
        b.heave_acceleration_rms_m_s2,
        b.pitch_acceleration_rms_rad_s2,
        b.roll_acceleration_rms_rad_s2
    )?;
    let opt = |v: Option<f64>, f: &dyn Fn(f64) -> String| v.map_or("—".to_string(), f);
    let heads: Vec<String> = [
        "corner",
        "T",
        "T body/road",
        "sprung Hz",
        "travel min/max (mm)",
        "tire load min/max (N)",
        "lift-off",
        "air drift",
        "events (law/stop)",
    ]
    .iter()
    .map(|h| h.to_string())
    .collect();
    let rows: Vec<Vec<String>> = r
        .corners
        .iter()
        .map(|c| {
            let m = c.measurement;
            vec![
                c.position.name().to_string(),
                opt(m.map(|m| m.transmissibility), &|t| format!("{t:.6}")),
                opt(c.body_over_road, &|t| format!("{t:.6}")),
                opt(m.and_then(|m| m.sprung_response_hz), &|f| format!("{f:.4}")),
                format!("{:.3} / {:.3}", 1e3 * c.travel_min_m, 1e3 * c.travel_max_m),
                format!("{:.1} / {:.1}", c.tire_force_min_n, c.tire_force_max_n),
                if c.lift_off { "yes" } else { "no" }.to_string(),
                format!("{:.2e}", c.air_mass_drift_rel),
                format!("{} / {}", c.law_switches, c.stop_events),
            ]
        })
        .collect();
    write!(w, "{}", super::text_table(&heads, &rows))?;
    writeln!(
        w,
        "  steps / rhs evaluations  {} / {}",
        r.steps, r.rhs_evaluations
    )
}
