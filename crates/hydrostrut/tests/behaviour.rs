//! The behaviour check: fixed scenarios (single and full layout; sine, slow lock-up triangles
//! and an ISO 8608 road; the Brent and the paper's flow split) run through the library and
//! compared, column by column, with the outputs committed in `tests/data/behaviour/`.
//!
//! The references were made by `scripts/behaviour/make_reference.sh` with the `hydrostrut`
//! binary of the commit whose behaviour is kept; a restructuring must reproduce them to
//! 1e-12 relative. A deliberate change of physics regenerates them in the same commit, and its
//! message says why.
//!
//! The full layout's Brent scenarios hold the flow split converged to [`CONVERGED_PA`], not
//! the point within the default 0.01 Pa at which one solver of the split stops: run at that
//! tolerance, the model reproduces them to 1e-9 relative (of the column's range for a column
//! that passes through zero: the flows reverse) whichever way the split is solved. At the
//! default tolerance, the force, the pressures and the gas states stay within 1e-9 relative
//! of them and every other column within 1e-6 of its range (what a 0.01 Pa residual leaves in
//! the flows), and the equilibrium error within the tolerance.

mod harness;

use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::{output_columns, output_indices, SplitMethod};

const RELATIVE: f64 = 1e-12;

/// The flow split's tolerance of the full layout's Brent references, Pa.
const CONVERGED_PA: f64 = 1e-8;

/// How a scenario's columns are compared with their reference.
#[derive(Clone, Copy)]
enum Compare {
    /// Every column to [`RELATIVE`] (the same computation).
    Same,
    /// The split converged to [`CONVERGED_PA`]: every column to 1e-9 of the larger of its
    /// value and its range.
    Converged,
    /// The split at its default tolerance against the converged reference (and the paper's
    /// split against its own): the force, pressures and gas states to 1e-9 relative, every
    /// other column to 1e-6 of its range.
    Default,
}

/// Columns that follow from the strut's pressures and gas states, not from the split's flows.
const STATE_COLUMNS: [&str; 8] = [
    "force_n",
    "p_strut_pa",
    "p_gas_1_pa",
    "p_gas_2_pa",
    "t_gas_1_k",
    "t_gas_2_k",
    "v_gas_1_m3",
    "v_gas_2_m3",
];

/// The largest difference the comparison allows for a reference value `want` in a column
/// `name` whose values span `range`.
fn allowed(compare: Compare, name: &str, want: f64, range: f64) -> f64 {
    match compare {
        Compare::Same => RELATIVE * want.abs(),
        Compare::Converged => 1e-9 * want.abs().max(range),
        Compare::Default if STATE_COLUMNS.contains(&name) => 1e-9 * want.abs(),
        Compare::Default => 1e-6 * range,
    }
}

fn check(scenario: &str, layout: Layout, method: SplitMethod) {
    match (layout, method) {
        (Layout::Full, SplitMethod::Brent) => {
            let converged = Some(CONVERGED_PA);
            check_with(scenario, layout, method, converged, Compare::Converged);
            check_with(scenario, layout, method, None, Compare::Default);
        }
        // the paper's minimisation stops anywhere within its tolerance: a change of rounding
        // in a residual moves that point as a change of solver does
        (Layout::Full, SplitMethod::Paper) => {
            check_with(scenario, layout, method, None, Compare::Default)
        }
        _ => check_with(scenario, layout, method, None, Compare::Same),
    }
}

fn check_with(
    scenario: &str,
    layout: Layout,
    method: SplitMethod,
    tolerance_pa: Option<f64>,
    compare: Compare,
) {
    let mut cfg = StrutConfig::default_for(layout);
    cfg.flow_split.method = method;
    let tol = tolerance_pa.unwrap_or(cfg.flow_split.tolerance_pa);
    cfg.flow_split.tolerance_pa = tol;
    let strut = cfg.build(std::path::Path::new(".")).unwrap();
    let columns = output_columns(strut.accumulators());
    let names: Vec<&str> = columns.iter().map(|c| c.0).collect();
    let input = harness::reference_with(
        &format!("behaviour/{scenario}_input.csv"),
        &InputSeries::REQUIRED,
        &InputSeries::OPTIONAL,
    );
    let series = InputSeries::from_table(&input).unwrap();
    let reference = harness::reference(&format!("behaviour/{scenario}_output.csv"), &names);
    let rows = simulate_collect(&strut, &series).unwrap();
    assert_eq!(rows.len(), reference.len(), "{scenario}: number of rows");
    let index = output_indices(strut.accumulators());
    let mut worst = (0.0f64, "");
    for (c, name) in names.iter().enumerate() {
        let want = reference.column(name).unwrap();
        let (lo, hi) = want
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        let range = hi - lo;
        for (k, row) in rows.iter().enumerate() {
            let (got, want) = (row.values()[index[c]], want[k]);
            if *name == "equilibrium_error_pa" && !matches!(compare, Compare::Same) {
                // the solver's own residual: within its tolerance, whatever its value
                assert!(
                    got.abs() <= tol && want.abs() <= CONVERGED_PA.max(tol),
                    "{scenario}: row {k}: equilibrium error {got:e} Pa (tolerance {tol:e})"
                );
                continue;
            }
            let bound = allowed(compare, name, want, range);
            assert!(
                (got - want).abs() <= bound,
                "{scenario} (split tolerance {tol:e} Pa): row {k} (t = {} s), {name}: {got:e} \
                 against the reference {want:e}",
                row.time_s
            );
            if bound > 0.0 && (got - want).abs() / bound > worst.0 {
                worst = ((got - want).abs() / bound, name);
            }
        }
    }
    println!(
        "{scenario} (split tolerance {tol:e} Pa): the largest difference is {:.3} of the bound ({})",
        worst.0, worst.1
    );
}

#[test]
fn single_layout_sine_with_current_steps() {
    check("single_sine", Layout::Single, SplitMethod::Brent);
}

#[test]
fn single_layout_through_lock_up() {
    check("single_lockup", Layout::Single, SplitMethod::Brent);
}

#[test]
fn single_layout_on_a_road() {
    check("single_road", Layout::Single, SplitMethod::Brent);
}

#[test]
fn full_layout_sine_with_both_valves_stepping() {
    check("full_sine", Layout::Full, SplitMethod::Brent);
}

#[test]
fn full_layout_through_every_blocking_combination() {
    check("full_lockup", Layout::Full, SplitMethod::Brent);
}

#[test]
fn full_layout_on_a_road() {
    check("full_road", Layout::Full, SplitMethod::Brent);
}

#[test]
fn full_layout_with_the_papers_flow_split() {
    check("full_paper", Layout::Full, SplitMethod::Paper);
}
