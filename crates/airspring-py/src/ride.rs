//! Rides over a road (`airspring ride`).

use airspring::analysis::road_ride::{self, RideError, RideSpec};
use airspring::analysis::sweep::SweepCurve;
use airspring::params::{Configuration, IntegratorKind};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::{named, table_dict};
use crate::errors::{invalid_parameters, invalid_parameters_with, InputError, SimulationError};
use crate::interrupt::interruptible;
use crate::parameters::NativeParameters;
use crate::run::profile_of;
use crate::sweep::{curves, open_diameter};

/// Configurations driven over the road of `params` (`airspring ride`): a row per
/// speed and configuration, `{column: values}` in the columns of `ride --out`.
#[pyfunction]
#[pyo3(signature = (params, configurations=None, speeds_m_s=None, distance_m=None, open_diameter_m=None, settle_s=None, integrator=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn ride<'py>(
    py: Python<'py>,
    params: &NativeParameters,
    configurations: Option<Vec<String>>,
    speeds_m_s: Option<Vec<f64>>,
    distance_m: Option<f64>,
    open_diameter_m: Option<f64>,
    settle_s: Option<f64>,
    integrator: Option<&str>,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut p = params.p;
    // A ride runs adaptive unless told otherwise (`ride --integrator`).
    p.solver.integrator = match integrator {
        Some(i) => named::<IntegratorKind>(i, "integrator")?,
        None => IntegratorKind::Adaptive,
    };
    p.solver.pressure_lag = None;
    for (what, v) in [("distance_m", distance_m), ("settle_s", settle_s)] {
        if let Some(x) = v {
            let ok = x.is_finite()
                && if what == "distance_m" {
                    x > 0.0
                } else {
                    x >= 0.0
                };
            if !ok {
                return Err(InputError::new_err(format!(
                    "{what} = {x}: must be a number {} ({})",
                    if what == "distance_m" { "> 0" } else { "≥ 0" },
                    if what == "distance_m" { "m" } else { "s" }
                )));
            }
        }
    }
    if let Some(d) = distance_m {
        p.terrain.length_m = d;
    }
    let speeds = match speeds_m_s {
        Some(v) => {
            if v.is_empty() {
                return Err(InputError::new_err("speeds_m_s is empty"));
            }
            if let Some(s) = v.iter().find(|s| !(s.is_finite() && **s > 0.0)) {
                return Err(InputError::new_err(format!(
                    "speeds_m_s: {s}: every speed must be a number > 0 (m/s)"
                )));
            }
            p.terrain.speed_m_s = v[0];
            v
        }
        None => vec![p.terrain.speed_m_s],
    };
    if distance_m.is_none() && p.terrain.kind.needs_distance() {
        return Err(InputError::new_err(format!(
            "terrain.kind = {:?}: give distance_m (m): how far to drive",
            p.terrain.kind.name()
        )));
    }
    p.validate().map_err(invalid_parameters)?;
    let configurations = curves(configurations)?;
    if configurations.contains(&SweepCurve::Named(Configuration::Mechanical)) {
        return Err(InputError::new_err(
            "configurations: \"mechanical\" is an analytic frequency response, not a vehicle to ride",
        ));
    }
    let open = open_diameter(&p, open_diameter_m)?;
    let profile = profile_of(&p)?;
    // All speeds' samples together within the library's limit, before any ride.
    road_ride::check_study(
        &RideSpec {
            base: &p,
            profile: profile.as_ref(),
            distance_m,
            open_diameter_m: open,
            settle_s,
        },
        &configurations,
        &speeds,
    )
    .map_err(|e| InputError::new_err(format!("speeds_m_s: {e}")))?;
    let rides = interruptible(py, None, progress.as_ref(), |c| {
        let mut out = Vec::new();
        for &v in &speeds {
            if c.stopped() {
                break;
            }
            let mut base = p;
            base.terrain.speed_m_s = v;
            let spec = RideSpec {
                base: &base,
                profile: profile.as_ref(),
                distance_m,
                open_diameter_m: open,
                settle_s,
            };
            let r = road_ride::ride(&spec, &configurations);
            let failed = r.is_err();
            out.push(r);
            c.tick();
            if failed {
                break;
            }
        }
        out
    })?;
    let mut rows = Vec::new();
    for r in rides {
        rows.extend(r.map_err(|e| match e {
            RideError::Run { .. } => SimulationError::new_err(e.to_string()),
            RideError::Parameters { ref source, .. } => match source.as_ref() {
                airspring::Error::InvalidParameters(invalid) => {
                    invalid_parameters_with(e.to_string(), invalid)
                }
                _ => InputError::new_err(e.to_string()),
            },
            e => InputError::new_err(e.to_string()),
        })?);
    }
    // The columns are the library's ride table (`road_ride::RIDE_COLUMNS`, the
    // CLI's CSV): a new metric reaches Python with no edit here.
    let refs: Vec<&road_ride::Ride> = rows.iter().collect();
    table_dict(py, &road_ride::ride_table(&refs, p.run.start_time_s))
}
