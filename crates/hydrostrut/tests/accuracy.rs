//! Every check of the accuracy report (`examples/accuracy_report.rs`), each within its limit:
//! the figures the README quotes and the limits the tests assert are one computation, so a
//! reference file that falls behind the data it was made from fails here.

mod harness;

#[test]
fn every_accuracy_check_is_within_its_limit() {
    let checks = harness::all();
    assert!(checks.len() >= 50, "{} checks", checks.len());
    let failed: Vec<String> = checks
        .iter()
        .filter(|c| !c.passes())
        .map(|c| c.line())
        .collect();
    assert!(
        failed.is_empty(),
        "outside their limits:\n{}",
        failed.join("\n")
    );
}
