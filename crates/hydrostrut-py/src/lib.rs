//! Python bindings of hydrostrut: the configuration as a dict or TOML file, the nitrogen
//! functions, and the strut both as a stepper for co-simulation and as a whole-run simulation
//! on NumPy arrays that releases the GIL. Errors are `hydrostrut.HydrostrutError` with the
//! library's messages. No physics here: every call goes to the `hydrostrut` crate.

use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::gas::{Nitrogen, Volume};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate_values;
use hydrostrut::strut::{
    output_columns, output_indices, StepOutput, StrutInput, StrutModel, StrutState,
};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike1};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

mod full;
mod sweep;
mod vehicle;

create_exception!(_hydrostrut, HydrostrutError, PyException, "An error of the hydrostrut library (bad configuration, bad input, or a state the model does not cover).");

pub(crate) fn err(e: impl std::fmt::Display) -> PyErr {
    HydrostrutError::new_err(e.to_string())
}

fn layout(name: &str) -> PyResult<Layout> {
    Layout::parse(name).map_err(err)
}

/// The default configuration of a layout (`"single"`, `"full"`, `"4s4"`, `"passive"` or
/// `"circuit"`) as a dict.
#[pyfunction]
#[pyo3(signature = (layout_name = "single"))]
fn default_config(py: Python<'_>, layout_name: &str) -> PyResult<Py<PyAny>> {
    let cfg = StrutConfig::default_for(layout(layout_name)?);
    Ok(pythonize::pythonize(py, &cfg).map_err(err)?.unbind())
}

/// Nitrogen properties at temperature `temperature_k` and density or specific volume.
#[pyfunction]
#[pyo3(signature = (temperature_k, density_kg_m3 = None, specific_volume_m3_kg = None))]
fn gas(
    py: Python<'_>,
    temperature_k: f64,
    density_kg_m3: Option<f64>,
    specific_volume_m3_kg: Option<f64>,
) -> PyResult<Py<PyDict>> {
    let volume = match (density_kg_m3, specific_volume_m3_kg) {
        (Some(rho), None) => Volume::Density(rho),
        (None, Some(v)) => Volume::SpecificVolume(v),
        _ => {
            return Err(err(
                "give exactly one of density_kg_m3 and specific_volume_m3_kg",
            ))
        }
    };
    let g = Nitrogen::default().at(temperature_k, volume).map_err(err)?;
    let v = g.specific_volume_m3_kg;
    let d = PyDict::new(py);
    d.set_item("temperature_k", temperature_k)?;
    d.set_item("specific_volume_m3_kg", v)?;
    d.set_item("pressure_pa", g.pressure_pa)?;
    d.set_item("cv_j_kg_k", g.cv_j_kg_k)?;
    d.set_item("cv0_j_kg_k", g.cv0_j_kg_k)?;
    d.set_item("dp_dt_pa_k", g.dp_dt_pa_k)?;
    d.set_item("dp_dv_pa_kg_m3", g.dp_dv_pa_kg_m3)?;
    Ok(d.unbind())
}

/// The one parameter table: every configuration parameter's section, key, unit, kind, default
/// (as declared), bounds, meaning and source, in file order.
#[pyfunction]
fn parameter_table(py: Python<'_>) -> PyResult<Vec<Py<PyDict>>> {
    use hydrostrut::params::Kind;
    hydrostrut::config::parameters()
        .map(|p| {
            let s = p.spec;
            let d = PyDict::new(py);
            d.set_item("section", p.section)?;
            d.set_item("key", s.key)?;
            d.set_item("unit", s.unit)?;
            let kind = match s.kind {
                Kind::Real => "real".to_string(),
                Kind::Integer => "integer".to_string(),
                Kind::Text => "text".to_string(),
                Kind::Table => "table of reals".to_string(),
                Kind::Choice(names) => format!("one of {}", names.join(", ")),
            };
            d.set_item("kind", kind)?;
            d.set_item("default", s.default)?;
            d.set_item("min", s.bound.min())?;
            d.set_item("max", s.bound.max())?;
            d.set_item("meaning", s.meaning)?;
            d.set_item("source", s.source)?;
            Ok(d.unbind())
        })
        .collect()
}

/// Name, unit and meaning of the output columns of a strut with 1 or 2 accumulators.
#[pyfunction]
fn output_table(accumulators: usize) -> Vec<(String, String, String)> {
    output_columns(accumulators)
        .iter()
        .map(|(n, u, d)| (n.to_string(), u.to_string(), d.to_string()))
        .collect()
}

/// The values of the array-like argument `name` as float64, converted once: a NumPy array of any
/// dtype, shape (n,) and any strides, a list or a tuple; with `broadcast = Some(n)` also a
/// scalar, repeated n times. Anything else is a `HydrostrutError` naming the argument.
pub(crate) fn array_arg(
    name: &str,
    obj: &Bound<'_, PyAny>,
    broadcast: Option<usize>,
) -> PyResult<Vec<f64>> {
    let py = obj.py();
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(err(format!("{name}: a boolean is not a number")));
    }
    if obj.is_instance_of::<pyo3::types::PyComplex>() {
        return Err(err(format!(
            "{name}: a complex number is not a real one (take .real if that is meant)"
        )));
    }
    if let Some(n) = broadcast {
        // a number: a Python or NumPy scalar, or a 0-d array
        let scalar = match obj.getattr("ndim") {
            Ok(nd) => nd.extract::<usize>().map(|d| d == 0).unwrap_or(false),
            Err(_) => obj.len().is_err(),
        };
        if scalar && obj.getattr("dtype").is_err() {
            if let Ok(x) = obj
                .extract::<f64>()
                .or_else(|_| obj.call_method0("__float__")?.extract::<f64>())
            {
                return Ok(vec![x; n]);
            }
        }
    }
    // what NumPy makes of it, checked before any conversion drops information
    let np = py.import("numpy")?;
    let ma = np.getattr("ma")?;
    if ma
        .call_method1("isMaskedArray", (obj,))?
        .extract::<bool>()?
    {
        let masked: bool = ma
            .call_method1("getmaskarray", (obj,))?
            .call_method0("any")?
            .extract()?;
        if masked {
            return Err(err(format!(
                "{name}: masked values have no number to simulate with: fill them \
                 (`.filled(value)`) or leave them out (`.compressed()`)"
            )));
        }
    }
    let arr = np
        .call_method1("asarray", (obj,))
        .map_err(|e| err(format!("{name}: not an array of numbers ({e})")))?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    match kind.as_str() {
        "c" => {
            return Err(err(format!(
                "{name}: complex values are not real ones (take .real if that is meant)"
            )))
        }
        "b" => return Err(err(format!("{name}: booleans are not numbers"))),
        "f" | "i" | "u" | "O" => {}
        other => {
            return Err(err(format!(
                "{name}: an array of dtype kind `{other}` is not an array of numbers"
            )))
        }
    }
    let ndim: usize = arr.getattr("ndim")?.extract()?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    if let Some(n) = broadcast {
        // NumPy's broadcasting: a 0-d or length-1 array stands for every sample
        if ndim == 0 || (ndim == 1 && shape[0] == 1) {
            let x: f64 = arr
                .call_method1("reshape", (-1,))?
                .get_item(0)?
                .call_method0("__float__")
                .and_then(|f| f.extract())
                .map_err(|e| err(format!("{name}: not a number ({e})")))?;
            return Ok(vec![x; n]);
        }
    }
    if ndim != 1 {
        // the shape as Python writes it: (2, 501), (3,), ()
        let shape = match shape.as_slice() {
            [n] => format!("({n},)"),
            dims => format!(
                "({})",
                dims.iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        };
        return Err(err(format!(
            "{name}: expected a one-dimensional array{}, got one of shape {shape}",
            if broadcast.is_some() {
                " or a number"
            } else {
                ""
            }
        )));
    }
    let a: PyArrayLike1<'_, f64, AllowTypeChange> = arr.extract().map_err(|e: PyErr| {
        let e = e.to_string().replace('\n', " ");
        err(format!(
            "{name}: expected a one-dimensional array of numbers ({e})"
        ))
    })?;
    Ok(match a.as_slice() {
        Ok(contiguous) => contiguous.to_vec(),
        Err(_) => a.as_array().iter().copied().collect(),
    })
}

/// Checks every value of the current argument `name` (valve `k`, 0-based) against the valve's
/// range `0..=max_current_a`, naming the argument and the index of the first one outside.
fn check_currents(
    strut: &hydrostrut::strut::Strut,
    k: usize,
    name: &str,
    values: &[f64],
) -> PyResult<()> {
    let max = strut.max_current_a(k);
    match values.iter().position(|&i| !(i >= 0.0 && i <= max)) {
        None => Ok(()),
        Some(j) => Err(err(format!(
            "{name}[{j}] = {} A is outside the valve's range 0 to {max} A (valve_{}.max_current_a)",
            values[j],
            k + 1
        ))),
    }
}

/// Refuses booleans anywhere in a configuration dict: no parameter is one, and Python would
/// take `True` for 1.
pub(crate) fn refuse_booleans(obj: &Bound<'_, PyAny>, path: &str) -> PyResult<()> {
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(err(format!(
            "configuration: `{path}` is a boolean, not a number or a name"
        )));
    }
    if let Ok(d) = obj.cast::<PyDict>() {
        for (k, v) in d.iter() {
            let key: String = k.str()?.to_string();
            let inner = if path.is_empty() {
                key
            } else {
                format!("{path}.{key}")
            };
            refuse_booleans(&v, &inner)?;
        }
    }
    Ok(())
}

/// A strut configuration from a dict, a TOML path, or None (the default of `layout`), and the
/// folder its relative data paths are taken from.
pub(crate) fn strut_config(
    config: Option<&Bound<'_, PyAny>>,
    layout: Layout,
) -> PyResult<(StrutConfig, PathBuf)> {
    Ok(match config {
        None => (StrutConfig::default_for(layout), PathBuf::from(".")),
        Some(obj) if obj.is_instance_of::<PyDict>() => {
            refuse_booleans(obj, "")?;
            (
                pythonize::depythonize::<StrutConfig>(obj)
                    .map_err(|e| err(format!("configuration: {e}")))?,
                PathBuf::from("."),
            )
        }
        Some(obj) => {
            let path: PathBuf = obj
                .extract()
                .map_err(|_| err("config must be a dict, a path to a TOML file, or None"))?;
            hydrostrut::io::load_config(Some(&path)).map_err(err)?
        }
    })
}

/// What is doubtful but usable about the data, as Python warnings (UserWarning).
pub(crate) fn warn_all(py: Python<'_>, warnings: Vec<String>) -> PyResult<()> {
    for w in warnings {
        PyErr::warn(
            py,
            &py.get_type::<pyo3::exceptions::PyUserWarning>(),
            &std::ffi::CString::new(w).unwrap_or_default(),
            1,
        )?;
    }
    Ok(())
}

/// A strut built from a configuration.
#[pyclass(module = "hydrostrut._hydrostrut")]
struct Strut {
    strut: hydrostrut::strut::Strut,
    state: Option<StrutState>,
}

fn out_dict<'py>(
    py: Python<'py>,
    strut: &hydrostrut::strut::Strut,
    state: &StrutState,
    o: &StepOutput,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = strut.accumulators();
    let values = strut.values(state, o);
    for ((name, _, _), k) in output_columns(n).iter().zip(output_indices(n)) {
        d.set_item(*name, values[*k])?;
    }
    Ok(d)
}

#[pymethods]
impl Strut {
    /// `Strut(config=None, *, layout="single", base_dir=None)`: `config` is a dict (as
    /// `default_config()` returns), a path to a TOML file, or None for the layout's default.
    /// Relative data-file paths are taken from `base_dir` (default: the TOML file's folder, or
    /// the working directory).
    #[new]
    #[pyo3(signature = (config = None, *, layout = "single", base_dir = None))]
    fn new(
        py: Python<'_>,
        config: Option<&Bound<'_, PyAny>>,
        layout: &str,
        base_dir: Option<PathBuf>,
    ) -> PyResult<Self> {
        let (cfg, dir) = strut_config(config, self::layout(layout)?)?;
        let dir = base_dir.unwrap_or(dir);
        let strut = cfg.build(&dir).map_err(err)?;
        warn_all(py, strut.warnings())?;
        Ok(Self { strut, state: None })
    }

    /// Number of accumulators (1 or 2; a circuit's branches, 1 to 4).
    #[getter]
    fn accumulators(&self) -> usize {
        self.strut.accumulators()
    }

    /// Piston area, m2.
    #[getter]
    fn area_m2(&self) -> f64 {
        self.strut.area_m2()
    }

    /// Names of the output columns.
    #[getter]
    fn columns(&self) -> Vec<&'static str> {
        output_columns(self.strut.accumulators())
            .iter()
            .map(|c| c.0)
            .collect()
    }

    /// Starts the stepper in equilibrium at the given inputs; returns the outputs there.
    #[pyo3(signature = (displacement_m = 0.0, velocity_m_s = 0.0, current_1_a = 0.0, current_2_a = 0.0, time_s = 0.0))]
    fn start<'py>(
        &mut self,
        py: Python<'py>,
        displacement_m: f64,
        velocity_m_s: f64,
        current_1_a: f64,
        current_2_a: f64,
        time_s: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let input = StrutInput {
            displacement_m,
            velocity_m_s,
            current_1_a,
            current_2_a,
        };
        let (state, out) = self.strut.start(time_s, &input).map_err(err)?;
        self.state = Some(state);
        out_dict(py, &self.strut, &state, &out)
    }

    /// Advances the stepper by `dt` (s) to the given displacement and velocity with the currents
    /// held over the step; returns the outputs at the end of the step.
    #[pyo3(signature = (dt, displacement_m, velocity_m_s, current_1_a = 0.0, current_2_a = 0.0))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        dt: f64,
        displacement_m: f64,
        velocity_m_s: f64,
        current_1_a: f64,
        current_2_a: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        let state = self
            .state
            .as_mut()
            .ok_or_else(|| err("call start() before step()"))?;
        let input = StrutInput {
            displacement_m,
            velocity_m_s,
            current_1_a,
            current_2_a,
        };
        let out = self.strut.step(state, dt, &input).map_err(err)?;
        out_dict(py, &self.strut, state, &out)
    }

    /// Runs the strut over whole arrays (time_s strictly increasing; velocity from the
    /// displacement by central differences when not given) with the GIL released; returns a
    /// dict of NumPy arrays, one per output column.
    #[pyo3(signature = (time_s, displacement_m, current_1_a, velocity_m_s = None, current_2_a = None))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        time_s: &Bound<'py, PyAny>,
        displacement_m: &Bound<'py, PyAny>,
        current_1_a: &Bound<'py, PyAny>,
        velocity_m_s: Option<&Bound<'py, PyAny>>,
        current_2_a: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let t = array_arg("time_s", time_s, None)?;
        let n = t.len();
        let i1 = array_arg("current_1_a", current_1_a, Some(n))?;
        let i2 = current_2_a
            .map(|a| array_arg("current_2_a", a, Some(n)))
            .transpose()?;
        check_currents(&self.strut, 0, "current_1_a", &i1)?;
        if let (Some(i2), true) = (&i2, self.strut.accumulators() >= 2) {
            check_currents(&self.strut, 1, "current_2_a", i2)?;
        }
        let series = InputSeries::new(
            t,
            array_arg("displacement_m", displacement_m, None)?,
            i1,
            velocity_m_s
                .map(|a| array_arg("velocity_m_s", a, None))
                .transpose()?,
            i2,
        )
        .map_err(err)?;
        let strut = &self.strut;
        let rows = py.detach(|| simulate_values(strut, &series)).map_err(err)?;
        let cols = output_columns(strut.accumulators());
        let d = PyDict::new(py);
        let index = output_indices(strut.accumulators());
        for ((name, _, _), k) in cols.iter().zip(index) {
            let col: Vec<f64> = rows.iter().map(|v| v[*k]).collect();
            d.set_item(*name, col.into_pyarray(py))?;
        }
        Ok(d)
    }
}

#[pymodule]
fn _hydrostrut(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("HydrostrutError", m.py().get_type::<HydrostrutError>())?;
    m.add_function(wrap_pyfunction!(default_config, m)?)?;
    m.add_function(wrap_pyfunction!(gas, m)?)?;
    m.add_function(wrap_pyfunction!(output_table, m)?)?;
    m.add_function(wrap_pyfunction!(parameter_table, m)?)?;
    m.add_class::<Strut>()?;
    vehicle::register(m)?;
    full::register(m)?;
    sweep::register(m)?;
    Ok(())
}
