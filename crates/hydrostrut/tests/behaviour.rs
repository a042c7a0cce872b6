//! The behaviour check: fixed scenarios (single and full layout; sine, slow lock-up triangles
//! and an ISO 8608 road; the Brent and the paper's flow split) run through the library and
//! compared, column by column, with the outputs committed in `tests/data/behaviour/`.
//!
//! The references were made by `scripts/behaviour/make_reference.sh` with the `hydrostrut`
//! binary of the commit whose behaviour is kept; a restructuring must reproduce them to
//! 1e-12 relative. A deliberate change of physics regenerates them in the same commit, and its
//! message says why.

mod harness;

use hydrostrut::config::{Layout, StrutConfig};
use hydrostrut::input::InputSeries;
use hydrostrut::simulate::simulate_collect;
use hydrostrut::strut::{output_columns, output_indices, SplitMethod};

const RELATIVE: f64 = 1e-12;

fn check(scenario: &str, layout: Layout, method: SplitMethod) {
    let mut cfg = StrutConfig::default_for(layout);
    cfg.flow_split.method = method;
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
    for (c, name) in names.iter().enumerate() {
        let want = reference.column(name).unwrap();
        for (k, row) in rows.iter().enumerate() {
            let (got, want) = (row.values()[index[c]], want[k]);
            assert!(
                (got - want).abs() <= RELATIVE * want.abs(),
                "{scenario}: row {k} (t = {} s), {name}: {got:e} against the reference {want:e}",
                row.time_s
            );
        }
    }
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
