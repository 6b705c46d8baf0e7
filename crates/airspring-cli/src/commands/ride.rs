//! `airspring ride`: configurations on the same road, their comfort, travel and
//! tire load, as a table, JSON, CSV and plots; `--speeds` sweeps the speed.

use airspring::analysis::road_ride::{
    response_undefined, ride, ride_response, ride_speeds, ride_table, speed_grid, Ride, RideError,
    RideResponse, RideSpec, RIDE_OUTPUT_INTERVAL_S,
};
use airspring::analysis::sweep::{SweepCurve, DEFAULT_OPEN_DIAMETER_M};
use airspring::params::{Configuration, TerrainKind, TireContact};
use airspring::table::{Cell, ResultTable};
use serde_json::{json, Value};
use std::io::{self, Write};

use crate::cli::{RideArgs, ScenarioArgs};
use crate::finite;
use crate::input::{self, bad};
use crate::output::{self, note, Files};
use crate::road_args;

use airspring::io::ride_csv::RESPONSE_COLUMNS;

/// `FROM:TO:N` speeds, evenly spaced, both ends included.
fn parse_speeds(text: &str) -> anyhow::Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(':').collect();
    let err = |why: &str| {
        bad(format!(
            "--speeds {text}: {why} (FROM:TO:N in m/s, e.g. 5:30:6)"
        ))
    };
    let [a, b, n] = parts.as_slice() else {
        return Err(err("give three numbers"));
    };
    let num = |s: &str| s.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let (Some(a), Some(b)) = (num(a), num(b)) else {
        return Err(err("FROM and TO must be numbers"));
    };
    let Ok(n) = n.trim().parse::<usize>() else {
        return Err(err("N must be a whole number"));
    };
    // The library checks N against its limit before it allocates the grid.
    speed_grid(a, b, n).map_err(|e| err(&e.to_string()))
}

pub fn run(a: &RideArgs) -> anyhow::Result<()> {
    let scenario = input::load(&ScenarioArgs {
        path: a.path.clone(),
        law: a.law,
        orifice: a.orifice,
        omega: None,
        integrator: a.integrator,
    })?;
    let mut p = scenario.params;
    let mut changes = road_args::apply(&mut p, &a.road)?;
    road_args::adaptive_unless(&mut p, a.integrator);
    let speeds = match &a.speeds {
        Some(s) => {
            let v = parse_speeds(s)?;
            p.terrain.speed_m_s = v[0];
            changes.push(format!("--speeds {s}"));
            Some(v)
        }
        None => None,
    };
    if let Some(s) = a.settle {
        if !s.is_finite() || s < 0.0 {
            return Err(bad(format!("--settle {s}: must be a number ≥ 0 (s)")));
        }
    }
    let distance = a.road.settings.distance;
    if distance.is_none() && p.terrain.kind.needs_distance() {
        return Err(bad(format!(
            "--road {}: give --distance (m): how far to drive",
            p.terrain.kind
        )));
    }
    let source = scenario.source.to_string();
    road_args::validate(&p, &source, &changes)?;
    let configurations: Vec<SweepCurve> = if a.configs.is_empty() {
        vec![SweepCurve::Scenario]
    } else {
        if a.configs.contains(&Configuration::Mechanical) {
            return Err(bad(
                "--config mechanical: the mechanical reference is an analytic frequency response, not a vehicle to ride",
            ));
        }
        a.configs.iter().map(|&c| c.into()).collect()
    };
    let open_diameter_m = match a.orifice.open_diameter_m()? {
        Some(d_m) => d_m,
        None if p.orifice.open_diameter_m > 0.0 => p.orifice.open_diameter_m,
        None => DEFAULT_OPEN_DIAMETER_M,
    };
    if a.samples.is_some() && (configurations.len() > 1 || speeds.is_some()) {
        return Err(bad(
            "--samples writes one ride's time histories: give one configuration and one speed",
        ));
    }
    let mut files = Files::new();
    files.input_opt("PATH", a.path.as_ref())?;
    road_args::register_profile(&mut files, &p)?;
    let out = files.output_opt("--out", a.out.as_ref())?;
    let samples_out = files.output_opt("--samples", a.samples.as_ref())?;
    let response_out = files.output_opt("--response", a.response.as_ref())?;
    let plots = a
        .plot
        .as_ref()
        .map(|dir| {
            let names = super::ride_plot::file_names(
                speeds.as_ref().is_some_and(|v| v.len() > 1),
                a.response.is_some(),
            );
            files.folder("--plot", dir, &names)
        })
        .transpose()?;
    let profile = road_args::profile(&p)?;
    if a.response.is_some() {
        if let Some(why) = response_undefined(&p, profile.as_ref()) {
            let road = a
                .road
                .road
                .as_ref()
                .map_or(source.clone(), |r| format!("--road {r}"));
            return Err(bad(format!(
                "--response with {road}: {why}, so there is no frequency response to estimate (H1 = body/road needs a road with height content)"
            )));
        }
    }
    let spec = RideSpec {
        base: &p,
        profile: profile.as_ref(),
        distance_m: distance,
        open_diameter_m,
        settle_s: a.settle,
    };
    let to_err = |e: RideError| match e {
        RideError::Run { .. } => anyhow::anyhow!("{source}: {e}"),
        RideError::TooLarge { .. } | RideError::Speeds(_) => {
            let flags = match (&a.speeds, distance) {
                (Some(s), Some(d)) => format!("--speeds {s} --distance {d}"),
                (Some(s), None) => format!("--speeds {s}"),
                (None, Some(d)) => format!("--distance {d}"),
                (None, None) => source.clone(),
            };
            bad(format!("{flags}: {e}"))
        }
        _ => bad(format!("{source}: {e}")),
    };
    let rides: Vec<Vec<Ride>> = match &speeds {
        Some(v) => ride_speeds(&spec, &configurations, v).map_err(to_err)?,
        None => vec![ride(&spec, &configurations).map_err(to_err)?],
    };
    let all: Vec<&Ride> = rides.iter().flatten().collect();
    // The responses before anything is written: a ride too short for one is bad input.
    let responses: Vec<(&Ride, RideResponse)> = if a.response.is_some() {
        all.iter()
            .map(|&r| {
                ride_response(r).map(|h| (r, h)).ok_or_else(|| {
                    bad(format!(
                        "--response: {} has {:.3} s of samples after its settle time ({:.3} s); a frequency response needs at least {:.3} s (8 Welch segments of 256 samples)",
                        r.label,
                        duration_s(r, &p) - r.metrics.settle_time_s,
                        r.metrics.settle_time_s,
                        8.0 * 256.0 * RIDE_OUTPUT_INTERVAL_S
                    ))
                })
            })
            .collect::<anyhow::Result<_>>()?
    } else {
        Vec::new()
    };
    // Every number of the reports finite before any of them is written.
    let table = ride_table(&all, p.run.start_time_s);
    for (i, r) in all.iter().enumerate() {
        finite::all(
            &format!("{} at {} m/s", r.label, r.speed_m_s),
            report_numbers(&table, i, r),
        )?;
    }
    if samples_out.is_some() {
        if let Some(r) = all.first() {
            for s in &r.samples {
                finite::all(&format!("--samples at t = {} s", s.t_s), sample_numbers(s))?;
            }
        }
    }
    for (r, h) in &responses {
        for (road, tire) in h.body_road.iter().zip(&h.body_tire) {
            let at = format!("--response of {} at {} Hz", r.label, road.frequency_hz);
            finite::all(
                &at,
                [
                    ("frequency_hz", road.frequency_hz),
                    ("body_road gain", road.h1.norm()),
                    ("body_road coherence", road.coherence),
                    ("body_tire gain", tire.h1.norm()),
                    ("body_tire coherence", tire.coherence),
                ],
            )?;
        }
    }
    if let Some(o) = &out {
        o.write(&format!("CSV, {} rows", all.len()), |w| table.write_csv(w))?;
    }
    if let (Some(o), Some(r)) = (&samples_out, all.first()) {
        o.write(
            &format!("time histories at 1 kHz, {} rows", r.samples.len()),
            |w| write_samples(r, w),
        )?;
    }
    for (r, _) in responses.iter().filter(|(_, h)| h.body_road.is_empty()) {
        note!(
            "warning: --response: {} at {} m/s has no frequency where the road and the tire both have power: its table is empty and it is not plotted",
            r.label,
            r.speed_m_s
        );
    }
    if let Some(o) = &response_out {
        let rows: usize = responses.iter().map(|(_, h)| h.body_road.len()).sum();
        o.write(&format!("frequency responses, CSV, {rows} rows"), |w| {
            write_responses(&responses, w)
        })?;
    }
    if let Some(dir) = &plots {
        dir.create()?;
        super::ride_plot::plots(dir, &p, &rides)?;
        super::ride_plot::responses(dir, &responses)?;
    }
    let road = a
        .road
        .road
        .clone()
        .unwrap_or_else(|| p.terrain.kind.name().to_string());
    if a.json {
        let objects: Vec<Value> = all
            .iter()
            .enumerate()
            .map(|(i, r)| to_json(&table, i, r, &road, distance, &p))
            .collect();
        let v = if objects.len() == 1 {
            objects.into_iter().next().unwrap_or(Value::Null)
        } else {
            Value::Array(objects)
        };
        finite::json(
            &v,
            &[
                "distance_m",
                "air_added_kg",
                "air_vented_kg",
                "air_balance_relative",
            ],
        )?;
        let text = serde_json::to_string_pretty(&v)?;
        output::stdout(|w| writeln!(w, "{text}"))?;
    } else {
        output::stdout(|w| print_table(w, &source, &road, &table, &all, bilateral(&p)))?;
    }
    if bilateral(&p) {
        for r in all.iter().filter(|r| r.metrics.liftoff_fraction > 0.0) {
            note!(
                "warning: {}: the bilateral tire pulls on the road {:.1}% of the time (liftoff_fraction: where a real tire would leave the road, this one holds the wheel down); --tire-contact unilateral lets it lift",
                r.label,
                100.0 * r.metrics.liftoff_fraction
            );
        }
    }
    let hits: u64 = all.iter().map(|r| r.metrics.stroke_limit_contacts).sum();
    if hits > 0 {
        note!(
            "warning: the spring left the volume law's stroke {hits} time(s) (stroke_limit_contacts); the thesis clamps the volume there, so those stretches are the clamped model's"
        );
    }
    Ok(())
}

/// The numbers of a ride's reports (JSON, CSV, table), by their JSON names: its
/// row of the ride table (`row` of `table`), then the report's own.
fn report_numbers(table: &ResultTable, row: usize, r: &Ride) -> Vec<(&'static str, f64)> {
    let m = &r.metrics;
    let c = &m.comfort;
    let mut v: Vec<(&'static str, f64)> = table
        .columns
        .iter()
        .zip(&table.rows[row])
        .filter_map(|(col, cell)| match cell {
            Cell::Real(x) => Some((col.name, *x)),
            _ => None,
        })
        .collect();
    v.extend([
        ("settle_time_s", m.settle_time_s),
        ("metrics_window_s", c.duration_s),
        ("sample_rate_hz", c.sample_rate_hz),
    ]);
    if let Some(l) = r.report.air_ledger {
        v.extend([
            ("air_added_kg", l.air_added_kg),
            ("air_vented_kg", l.air_vented_kg),
            ("air_balance_relative", l.air_balance_relative),
        ]);
    }
    v
}

/// The numbers of one row of `--samples`.
fn sample_numbers(s: &airspring::analysis::ride::RideSample) -> [(&'static str, f64); 7] {
    [
        ("time_s", s.t_s),
        ("road_m", s.road_m),
        ("body_m", s.body_m),
        ("tire_m", s.tire_m),
        ("body_accel_m_s2", s.body_accel_m_s2),
        ("travel_m", s.travel_m),
        ("tire_force_n", s.tire_force_n),
    ]
}

fn duration_s(r: &Ride, p: &airspring::Parameters) -> f64 {
    r.duration_s(p.run.start_time_s)
}

/// A ride's JSON object: its row of the ride table, with what the report adds
/// after the columns it belongs beside.
fn to_json(
    table: &ResultTable,
    row: usize,
    r: &Ride,
    road: &str,
    distance: Option<f64>,
    p: &airspring::Parameters,
) -> Value {
    let m = &r.metrics;
    let c = &m.comfort;
    let mut o = serde_json::Map::new();
    for (col, cell) in table.columns.iter().zip(&table.rows[row]) {
        o.insert(col.name.to_string(), json!(cell));
        let after: Vec<(&str, Value)> = match col.name {
            "configuration" => vec![("road", json!(road))],
            "speed_m_s" => vec![
                // The distance ridden (a chirp and a sine are inputs in time: none).
                (
                    "distance_m",
                    json!(distance.or_else(|| {
                        (!matches!(
                            p.terrain.kind,
                            TerrainKind::Chirp | TerrainKind::Sine | TerrainKind::Twist
                        ))
                        .then(|| r.speed_m_s * duration_s(r, p))
                    })),
                ),
                ("seed", json!(p.terrain.seed)),
                ("tire_contact", json!(p.vehicle.tire_contact.name())),
            ],
            "duration_s" => vec![
                ("settle_time_s", json!(m.settle_time_s)),
                ("metrics_window_s", json!(c.duration_s)),
                ("sample_rate_hz", json!(c.sample_rate_hz)),
            ],
            _ => Vec::new(),
        };
        for (k, v) in after {
            o.insert(k.to_string(), v);
        }
    }
    for (k, v) in [
        ("event_counts", json!(r.report.events)),
        (
            "air_added_kg",
            json!(r.report.air_ledger.map(|l| l.air_added_kg)),
        ),
        (
            "air_vented_kg",
            json!(r.report.air_ledger.map(|l| l.air_vented_kg)),
        ),
        (
            "air_balance_relative",
            json!(r.report.air_ledger.map(|l| l.air_balance_relative)),
        ),
        ("integrator", json!(p.solver.integrator.name())),
    ] {
        o.insert(k.to_string(), v);
    }
    Value::Object(o)
}

/// Whether the tire pulls as well as pushes (Eq. 19 as the thesis has it): its
/// "lift-off" is then the time it pulls on the road, not a lift.
fn bilateral(p: &airspring::Parameters) -> bool {
    p.vehicle.tire_contact == TireContact::Bilateral
}

fn print_table(
    w: &mut dyn Write,
    source: &str,
    road: &str,
    table: &ResultTable,
    rides: &[&Ride],
    bilateral: bool,
) -> io::Result<()> {
    writeln!(w, "{source} on {road}:")?;
    let heads = [
        "configuration",
        "speed (m/s)",
        "Wk rms (m/s²)",
        "VDV (m/s^1.75)",
        "travel rms (mm)",
        "travel max (mm)",
        "tire load rms/static",
        if bilateral { "tire pulls" } else { "lift-off" },
    ];
    let n = |i: usize, name: &str| table.number(i, name).unwrap_or(f64::NAN);
    let rows: Vec<[String; 8]> = (0..table.rows.len())
        .map(|i| {
            [
                table
                    .get(i, "configuration")
                    .map_or(String::new(), Cell::csv),
                format!("{:.1}", n(i, "speed_m_s")),
                format!("{:.4}", n(i, "body_accel_wk_rms_m_s2")),
                format!("{:.4}", n(i, "vdv_wk_m_s1_75")),
                format!("{:.2}", n(i, "travel_rms_m") * 1e3),
                format!(
                    "{:.2}",
                    n(i, "travel_max_m").max(-n(i, "travel_min_m")) * 1e3
                ),
                format!("{:.4}", n(i, "tire_load_ratio_rms")),
                format!("{:.2}%", n(i, "liftoff_fraction") * 100.0),
            ]
        })
        .collect();
    let rows: Vec<Vec<String>> = rows.into_iter().map(|r| r.to_vec()).collect();
    write!(w, "{}", super::text_table(&heads.map(String::from), &rows))?;
    writeln!(
        w,
        "(travel max: the larger of the extension and the compression; metrics after {:.2} s{})",
        rides.first().map_or(0.0, |r| r.metrics.settle_time_s),
        if bilateral {
            "; tire pulls: the share of the time the bilateral tire pulls on the road, where a real tire would lift off"
        } else {
            "; lift-off: the share of the time the tire is off the road"
        }
    )
}

/// Each ride's frequency response, one row a frequency.
fn write_responses(responses: &[(&Ride, RideResponse)], w: &mut dyn Write) -> io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(RESPONSE_COLUMNS)?;
    for (r, h) in responses {
        for (road, tire) in h.body_road.iter().zip(&h.body_tire) {
            out.write_record([
                r.label.clone(),
                r.speed_m_s.to_string(),
                road.frequency_hz.to_string(),
                road.h1.norm().to_string(),
                road.h1.arg().to_degrees().to_string(),
                road.coherence.to_string(),
                tire.h1.norm().to_string(),
                tire.h1.arg().to_degrees().to_string(),
                tire.coherence.to_string(),
            ])?;
        }
    }
    out.flush()
}

/// One ride's samples: the road, the masses, the body's acceleration, the travel
/// and the tire's contact force, units in every column.
fn write_samples(r: &Ride, w: &mut dyn Write) -> io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record([
        "time_s",
        "road_m",
        "body_m",
        "tire_m",
        "body_accel_m_s2",
        "travel_m",
        "tire_force_n",
    ])?;
    for s in &r.samples {
        out.write_record(
            [
                s.t_s,
                s.road_m,
                s.body_m,
                s.tire_m,
                s.body_accel_m_s2,
                s.travel_m,
                s.tire_force_n,
            ]
            .map(|v| v.to_string()),
        )?;
    }
    out.flush()
}
