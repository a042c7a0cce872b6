//! `hydrostrut.vehicle`: the quarter car of `hydrostrut-vehicle` from Python. The vehicle is a
//! dict (as `default_vehicle()` gives), a TOML path or None (the Defender corner); the strut a
//! strut configuration as `hydrostrut.Strut` takes it (default: the full layout). Runs release
//! the GIL and return NumPy arrays and a metrics dict.

use crate::{array_arg, err, refuse_booleans, strut_config, warn_all};
use hydrostrut::config::Layout;
use hydrostrut::strut::StrutParams;
use hydrostrut_vehicle::config::{self as vconfig, VehicleConfig};
use hydrostrut_vehicle::history::{values, HISTORY_COLUMNS};
use hydrostrut_vehicle::road::spec::{parse_event, Base};
use hydrostrut_vehicle::run::Signal;
use hydrostrut_vehicle::scenario::{Course, Scenario, Setup};
use hydrostrut_vehicle::transmissibility::{sweep, SweepOptions};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// A configuration from Python: `None` (the default), a dict (its fields checked by serde,
/// booleans refused) or a path to a TOML file (read by `parse`).
pub(crate) fn config_arg<T, E: std::fmt::Display>(
    obj: Option<&Bound<'_, PyAny>>,
    parse: fn(&str, &str) -> Result<T, E>,
) -> PyResult<T>
where
    T: serde::de::DeserializeOwned + Default,
{
    match obj {
        None => Ok(T::default()),
        Some(o) if o.is_instance_of::<PyDict>() => {
            refuse_booleans(o, "")?;
            pythonize::depythonize::<T>(o).map_err(|e| err(format!("vehicle: {e}")))
        }
        Some(o) => {
            let path: PathBuf = o
                .extract()
                .map_err(|_| err("vehicle must be a dict, a path to a TOML file, or None"))?;
            let text = std::fs::read_to_string(&path)
                .map_err(|e| err(format!("{}: cannot read: {e}", path.display())))?;
            parse(&text, &path.display().to_string()).map_err(err)
        }
    }
}

fn vehicle_config(obj: Option<&Bound<'_, PyAny>>) -> PyResult<VehicleConfig> {
    let cfg = config_arg(obj, vconfig::parse)?;
    cfg.validate().map_err(err)?;
    Ok(cfg)
}

/// The vehicle and strut of a run (the controller named, if given) and the strut's parameters.
fn prepare(
    vehicle: Option<&Bound<'_, PyAny>>,
    strut: Option<&Bound<'_, PyAny>>,
    controller: Option<&str>,
) -> PyResult<(Setup, StrutParams)> {
    let mut v = vehicle_config(vehicle)?;
    if let Some(k) = controller {
        v.controller.kind =
            hydrostrut_vehicle::control::ControllerKind::from_name(k).map_err(err)?;
    }
    let (cfg, dir) = strut_config(strut, Layout::Full)?;
    let params = cfg.strut_params_from(&dir).map_err(err)?;
    Ok((
        Setup {
            vehicle: v,
            strut: cfg,
        },
        params,
    ))
}

/// The default vehicle (a Land Rover Defender 110 corner) as a dict.
#[pyfunction]
fn default_vehicle(py: Python<'_>) -> PyResult<Py<PyAny>> {
    Ok(pythonize::pythonize(py, &VehicleConfig::default())
        .map_err(err)?
        .unbind())
}

/// Name, unit and meaning of each column of a run's history.
#[pyfunction]
fn history_table() -> Vec<(&'static str, &'static str, &'static str)> {
    HISTORY_COLUMNS.to_vec()
}

/// `vehicle_run(vehicle=None, strut=None, *, road="iso:C", events=(), speed_kmh=72,
/// duration_s=20, controller=None, profile=None, handling=None)` -> `(history, metrics)`.
#[pyfunction]
#[pyo3(signature = (vehicle = None, strut = None, *, road = "iso:C", events = Vec::new(), speed_kmh = 72.0, duration_s = 20.0, controller = None, profile = None, handling = None))]
#[pyo3(
    text_signature = "(vehicle=None, strut=None, *, road='iso:C', events=(), speed_kmh=72.0, duration_s=20.0, controller=None, profile=None, handling=None)"
)]
#[allow(clippy::too_many_arguments)]
fn vehicle_run<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    strut: Option<&Bound<'py, PyAny>>,
    road: &str,
    events: Vec<String>,
    speed_kmh: f64,
    duration_s: f64,
    controller: Option<&str>,
    profile: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    handling: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
) -> PyResult<(Bound<'py, PyDict>, Py<PyAny>)> {
    let (setup, params) = prepare(vehicle, strut, controller)?;
    let base = match &profile {
        Some((s, z)) => Base::Recorded(
            array_arg("profile distance_m", s, None)?,
            array_arg("profile elevation_m", z, None)?,
            "profile".into(),
        ),
        None => {
            hydrostrut_vehicle::road::profile_file::base(road, std::path::Path::new("."))
                .map_err(err)?
                .0
        }
    };
    let events = events
        .iter()
        .map(|e| parse_event(e))
        .collect::<Result<Vec<_>, _>>()
        .map_err(err)?;
    let handling = match &handling {
        Some((t, x)) => Some(
            Signal::new(
                array_arg("handling time_s", t, None)?,
                array_arg("handling value", x, None)?,
                "handling",
            )
            .map_err(err)?,
        ),
        None => None,
    };
    let scenario = Scenario {
        setup,
        course: Course {
            base,
            events,
            speed_m_s: speed_kmh / 3.6,
            duration_s,
        },
        handling,
    };
    let built = scenario.build(&params).map_err(err)?;
    warn_all(py, built.corner.warnings.clone())?;
    let report = pythonize::pythonize(py, &built.corner.level)
        .map_err(err)?
        .unbind();
    let steps = built.steps().min(100_000_000) + 1;
    let (columns, summary) = py
        .detach(|| {
            let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(steps); HISTORY_COLUMNS.len()];
            let s = built.run(|r| {
                for (c, x) in columns.iter_mut().zip(values(r)) {
                    c.push(x);
                }
                true
            })?;
            Ok::<_, hydrostrut_vehicle::VehicleError>((columns, s))
        })
        .map_err(err)?;
    let history = PyDict::new(py);
    for ((name, _, _), col) in HISTORY_COLUMNS.iter().zip(columns) {
        history.set_item(*name, col.into_pyarray(py))?;
    }
    let metrics = PyDict::new(py);
    metrics.set_item(
        "metrics",
        pythonize::pythonize(py, &summary.metrics).map_err(err)?,
    )?;
    metrics.set_item(
        "energy",
        pythonize::pythonize(py, &summary.energy).map_err(err)?,
    )?;
    warn_all(
        py,
        summary
            .energy
            .warning(built.corner.car.dt_s)
            .into_iter()
            .collect(),
    )?;
    metrics.set_item("energy_relative_gap", summary.energy.relative_gap())?;
    metrics.set_item(
        "controller_gains",
        pythonize::pythonize(py, &summary.gains).map_err(err)?,
    )?;
    metrics.set_item("static", report)?;
    Ok((history, metrics.into_any().unbind()))
}

/// `vehicle_transmissibility(vehicle=None, strut=None, *, frequencies_hz, amplitude_m=0.005,
/// controller=None)` -> dict of arrays (frequency_hz, body_gain, body_phase_deg, wheel_gain,
/// wheel_phase_deg).
#[pyfunction]
#[pyo3(signature = (vehicle = None, strut = None, *, frequencies_hz, amplitude_m = 0.005, controller = None))]
fn vehicle_transmissibility<'py>(
    py: Python<'py>,
    vehicle: Option<&Bound<'py, PyAny>>,
    strut: Option<&Bound<'py, PyAny>>,
    frequencies_hz: &Bound<'py, PyAny>,
    amplitude_m: f64,
    controller: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    let frequencies_hz = array_arg("frequencies_hz", frequencies_hz, None)?;
    if frequencies_hz.is_empty() {
        return Err(err(
            "frequencies_hz: no frequency to sweep (give at least one, in Hz)",
        ));
    }
    if let Some(f) = frequencies_hz
        .iter()
        .find(|f| !(f.is_finite() && **f > 0.0))
    {
        return Err(err(format!(
            "frequencies_hz: {f} Hz must be finite and positive"
        )));
    }
    if !(amplitude_m.is_finite() && amplitude_m > 0.0) {
        return Err(err(format!(
            "amplitude_m = {amplitude_m} m must be finite and positive"
        )));
    }
    let (setup, params) = prepare(vehicle, strut, controller)?;
    setup.validate().map_err(err)?;
    let corner = setup.corner(&params).map_err(err)?;
    warn_all(py, corner.warnings.clone())?;
    let (car, v) = (corner.car, setup.vehicle);
    let opt = SweepOptions {
        amplitude_m,
        frequencies_hz,
        ..SweepOptions::default()
    };
    let points = py.detach(|| sweep(&car, v.controller, &opt)).map_err(err)?;
    let d = PyDict::new(py);
    let col = |f: fn(&hydrostrut_vehicle::transmissibility::Point) -> f64| -> Vec<f64> {
        points.iter().map(f).collect()
    };
    d.set_item("frequency_hz", col(|p| p.frequency_hz).into_pyarray(py))?;
    d.set_item("body_gain", col(|p| p.body_gain).into_pyarray(py))?;
    d.set_item("body_phase_deg", col(|p| p.body_phase_deg).into_pyarray(py))?;
    d.set_item("wheel_gain", col(|p| p.wheel_gain).into_pyarray(py))?;
    d.set_item(
        "wheel_phase_deg",
        col(|p| p.wheel_phase_deg).into_pyarray(py),
    )?;
    Ok(d)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(default_vehicle, m)?)?;
    m.add_function(wrap_pyfunction!(history_table, m)?)?;
    m.add_function(wrap_pyfunction!(vehicle_run, m)?)?;
    m.add_function(wrap_pyfunction!(vehicle_transmissibility, m)?)?;
    Ok(())
}
