//! `hydrostrut.vehicle.full_*`: the full vehicle of `hydrostrut_vehicle::full` from Python. The
//! vehicle is a dict (as `default_full_vehicle()` gives), a TOML path or None (the Defender
//! 110); the strut a strut configuration as `hydrostrut.Strut` takes it (default: the full
//! layout), at every corner. Runs release the GIL and return NumPy arrays and a metrics dict.

use crate::{err, strut_config, warn_all};
use hydrostrut::config::Layout;
use hydrostrut_vehicle::full::config::{self as fconfig, FullConfig};
use hydrostrut_vehicle::full::history::{column_count, column_names, values_into};
use hydrostrut_vehicle::full::modes::strut_modes;
use hydrostrut_vehicle::full::scenario::FullScenario;
use hydrostrut_vehicle::road::spec::split_track_events;
use hydrostrut_vehicle::scenario::Course;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

fn full_config(obj: Option<&Bound<'_, PyAny>>, controller: Option<&str>) -> PyResult<FullConfig> {
    let mut cfg = crate::vehicle::config_arg(obj, fconfig::parse)?;
    if let Some(k) = controller {
        cfg.controller.kind =
            hydrostrut_vehicle::control::ControllerKind::from_name(k).map_err(err)?;
    }
    cfg.validate().map_err(err)?;
    Ok(cfg)
}

/// The default full vehicle (a Land Rover Defender 110) as a dict.
#[pyfunction]
fn default_full_vehicle(py: Python<'_>) -> PyResult<Py<PyAny>> {
    Ok(pythonize::pythonize(py, &FullConfig::default())
        .map_err(err)?
        .unbind())
}

/// `full_vehicle_modes(vehicle=None, strut=None, *, reference_velocity=0.1)` -> dict with
/// `modes` (name, frequency_hz, damping_ratio, energy_share), `linearised_struts` and `static`
/// (each corner's levelled state).
#[pyfunction]
#[pyo3(signature = (vehicle = None, strut = None, *, reference_velocity = 0.1))]
fn full_vehicle_modes<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    strut: Option<&Bound<'py, PyAny>>,
    reference_velocity: f64,
) -> PyResult<Bound<'py, PyDict>> {
    if !(reference_velocity.is_finite() && reference_velocity > 0.0) {
        return Err(err(format!(
            "reference_velocity = {reference_velocity} m/s must be finite and positive"
        )));
    }
    let v = full_config(vehicle, None)?;
    let (cfg, dir) = strut_config(strut, Layout::Full)?;
    let params = cfg.strut_params_from(&dir).map_err(err)?;
    let (car, level) = hydrostrut_vehicle::full::level::level_struts(
        &params,
        v.data(),
        v.run.leveling,
        v.run.dt_s,
    )
    .map_err(err)?;
    warn_all(py, car.elements[0].warnings())?;
    let (modes, rates) = strut_modes(&car, &v.controller, reference_velocity).map_err(err)?;
    let d = PyDict::new(py);
    d.set_item("modes", pythonize::pythonize(py, &modes).map_err(err)?)?;
    let rates: Vec<(f64, f64)> = rates.to_vec();
    d.set_item("linearised_struts", rates)?;
    d.set_item("static", pythonize::pythonize(py, &level).map_err(err)?)?;
    Ok(d)
}

/// `full_vehicle_run(vehicle=None, strut=None, *, road="iso:C", events=(), speed_kmh=50,
/// duration_s=20, controller=None, manoeuvre="none", steer_deg=None, steer_rate_deg_s=None,
/// steer=None, tir=None, driven=False, speed=None, radius_m=None, speed_ramp_m_s2=None)` ->
/// `(history, metrics)`.
#[pyfunction]
#[pyo3(signature = (vehicle = None, strut = None, *, road = "iso:C", events = Vec::new(), speed_kmh = 50.0, duration_s = 20.0, controller = None, manoeuvre = "none", steer_deg = None, steer_rate_deg_s = None, steer = None, tir = None, driven = false, speed = None, radius_m = None, speed_ramp_m_s2 = None))]
#[allow(clippy::too_many_arguments)]
fn full_vehicle_run<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    strut: Option<&Bound<'py, PyAny>>,
    road: &str,
    events: Vec<String>,
    speed_kmh: f64,
    duration_s: f64,
    controller: Option<&str>,
    manoeuvre: &str,
    steer_deg: Option<f64>,
    steer_rate_deg_s: Option<f64>,
    steer: Option<(Vec<f64>, Vec<f64>)>,
    tir: Option<std::path::PathBuf>,
    driven: bool,
    speed: Option<(Vec<f64>, Vec<f64>)>,
    radius_m: Option<f64>,
    speed_ramp_m_s2: Option<f64>,
) -> PyResult<(Bound<'py, PyDict>, Py<PyAny>)> {
    use hydrostrut_vehicle::full::longitudinal::SpeedPlan;
    let speed = match speed {
        Some((t, u)) => {
            if t.len() != u.len() {
                return Err(err(format!(
                    "speed: {} times and {} speeds",
                    t.len(),
                    u.len()
                )));
            }
            Some(SpeedPlan::new(t.into_iter().zip(u).collect(), "speed").map_err(err)?)
        }
        None if driven => Some(SpeedPlan::constant(speed_kmh / 3.6).map_err(err)?),
        None => None,
    };
    let mut v = full_config(vehicle, controller)?;
    if let Some(path) = &tir {
        let (t, _) = hydrostrut_vehicle::magic_formula::read_tir(path).map_err(err)?;
        warn_all(py, t.warnings.clone())?;
        v.magic_formula = t.params;
    }
    let series = match steer {
        Some((t, a)) => {
            if t.len() != a.len() {
                return Err(err(format!(
                    "steer: {} times and {} angles",
                    t.len(),
                    a.len()
                )));
            }
            Some(t.into_iter().zip(a).collect())
        }
        None => None,
    };
    let spec = hydrostrut_vehicle::full::manoeuvre::steer::ManoeuvreSpec {
        name: manoeuvre.to_string(),
        steer_deg,
        steer_rate_deg_s,
        radius_m,
        speed_ramp_m_s2,
        series,
        series_source: "steer".into(),
    };
    let manoeuvre = spec.build(v.body.width_m, speed_kmh / 3.6).map_err(err)?;
    let (cfg, dir) = strut_config(strut, Layout::Full)?;
    let params = cfg.strut_params_from(&dir).map_err(err)?;
    let base = hydrostrut_vehicle::road::profile_file::base(road, std::path::Path::new("."))
        .map_err(err)?
        .0;
    let (events, track_events) = split_track_events(&events).map_err(err)?;
    let scenario = FullScenario {
        vehicle: v,
        strut: cfg,
        course: Course {
            base,
            events,
            speed_m_s: speed_kmh / 3.6,
            duration_s,
        },
        manoeuvre,
        track_events,
        speed,
    };
    let built = scenario.build(&params).map_err(err)?;
    warn_all(py, built.warnings.clone())?;
    let steps = built.steps().min(10_000_000) + 1;
    let (columns, summary) = py
        .detach(|| {
            let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(steps); column_count()];
            let mut row = Vec::with_capacity(column_count());
            let s = built.run(|o| {
                values_into(o, &mut row);
                for (c, x) in columns.iter_mut().zip(&row) {
                    c.push(*x);
                }
                true
            })?;
            Ok::<_, hydrostrut_vehicle::VehicleError>((columns, s))
        })
        .map_err(err)?;
    let history = PyDict::new(py);
    for (name, col) in column_names().into_iter().zip(columns) {
        history.set_item(name, col.into_pyarray(py))?;
    }
    let metrics = PyDict::new(py);
    metrics.set_item("metrics", pythonize::pythonize(py, &summary).map_err(err)?)?;
    warn_all(py, summary.energy.warning(v.run.dt_s).into_iter().collect())?;
    metrics.set_item("energy_relative_gap", summary.energy.relative_gap())?;
    metrics.set_item(
        "static",
        pythonize::pythonize(py, &built.level).map_err(err)?,
    )?;
    Ok((history, metrics.into_any().unbind()))
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(default_full_vehicle, m)?)?;
    m.add_function(wrap_pyfunction!(full_vehicle_modes, m)?)?;
    m.add_function(wrap_pyfunction!(full_vehicle_run, m)?)?;
    Ok(())
}
