//! `hydrostrut.sweep`'s engine: a sweep loaded from its spec, whose runs any process computes
//! from their indices (the Python side hands batches of them to an executor). Rows are Python
//! lists in the column order of `columns` (ints, floats, strings), equal to the command line's.

use crate::err;
use hydrostrut_vehicle::sweep::{Sweep, SweepRow};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A loaded sweep.
#[pyclass(module = "hydrostrut._hydrostrut")]
struct SweepPlan {
    sweep: Sweep,
    id: u64,
}

fn row<'py>(py: Python<'py>, r: &SweepRow) -> PyResult<Bound<'py, pyo3::types::PyList>> {
    use hydrostrut_vehicle::sweep::columns::Cell;
    let l = pyo3::types::PyList::empty(py);
    for c in r.cells() {
        match c {
            Cell::Integer(n) => l.append(n)?,
            Cell::Number(x) => l.append(x)?,
            Cell::Text(t) => l.append(t)?,
        }
    }
    Ok(l)
}

#[pymethods]
impl SweepPlan {
    /// `SweepPlan(spec_path)`: the sweep of a spec (its files relative to it).
    #[new]
    fn new(spec_path: PathBuf) -> PyResult<Self> {
        let (sweep, id) = hydrostrut_vehicle::sweep::load::load(&spec_path).map_err(err)?;
        Ok(Self { sweep, id })
    }

    /// Number of runs.
    #[getter]
    fn runs(&self) -> usize {
        self.sweep.len()
    }

    /// Steps of one run.
    #[getter]
    fn steps_per_run(&self) -> usize {
        self.sweep.steps_per_run()
    }

    /// The sweep's identity (a hash of its spec and the files it names), as hex.
    #[getter]
    fn id(&self) -> String {
        format!("{:016x}", self.id)
    }

    /// Column names of the rows.
    #[getter]
    fn columns(&self) -> Vec<String> {
        self.sweep.columns()
    }

    /// The rows of runs `indices`, computed here one after another with the GIL released.
    fn run_batch<'py>(
        &self,
        py: Python<'py>,
        indices: Vec<usize>,
    ) -> PyResult<Vec<Bound<'py, pyo3::types::PyList>>> {
        if let Some(i) = indices.iter().find(|&&i| i >= self.sweep.len()) {
            return Err(err(format!(
                "run {i}: the sweep has {} runs",
                self.sweep.len()
            )));
        }
        let sweep = &self.sweep;
        let rows: Vec<SweepRow> = py.detach(|| indices.iter().map(|&i| sweep.run(i)).collect());
        rows.iter().map(|r| row(py, r)).collect()
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<SweepPlan>()
}
