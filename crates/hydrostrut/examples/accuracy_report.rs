//! Prints hydrostrut's measured accuracy against the committed reference data (CoolProp for
//! nitrogen, SciPy for the interpolants): the figures quoted in the README. The checks and their
//! limits are those the tests assert (`tests/harness`), so the two cannot drift apart.
//!
//! Run: `cargo run --release -p hydrostrut --example accuracy_report`

#[path = "../tests/harness/mod.rs"]
mod harness;

fn main() {
    let checks = harness::all();
    for c in &checks {
        println!("{}", c.line());
    }
    let failed = checks.iter().filter(|c| !c.passes()).count();
    println!(
        "{} checks within their limits, {failed} outside",
        checks.len() - failed
    );
    if failed > 0 {
        std::process::exit(1);
    }
}
