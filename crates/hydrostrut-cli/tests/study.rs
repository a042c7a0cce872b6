//! `hydrostrut study successor`: the characteristics hold the ratios the seed states for the
//! assumed 4S4 and baseline data, and the study writes its specs, table and plots; its specs
//! rerun through `hydrostrut sweep`.

mod common;
use common::Dir;

/// The value of the row of `characteristics.md`'s ratio table whose statement starts `what`.
fn ratio(md: &str, what: &str) -> f64 {
    md.lines()
        .find(|l| l.starts_with(&format!("| {what}")))
        .and_then(|l| l.trim_end_matches('|').rsplit('|').next())
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("no ratio `{what}` in\n{md}"))
}

#[test]
fn the_successor_study_holds_the_seeds_ratios_and_writes_its_answer() {
    let d = Dir::new();
    d.ok(&["study", "successor", "--quick", "--out", "s"]);
    let dir = d.path().join("s");
    let md = std::fs::read_to_string(dir.join("characteristics.md")).unwrap();
    println!("{md}");
    // "the 4S4CVD soft spring is capable of producing around four times less damping than the
    // soft 4S4"
    let four = ratio(&md, "soft 4S4 damping / soft 4S4CVD");
    assert!((3.0..=5.5).contains(&four), "four times: {four}");
    // "reduced the lower damping limit by up to 50 % compared to the 4S4"
    let lower = ratio(&md, "4S4CVD lower limit");
    assert!((0.35..=0.65).contains(&lower), "50 % lower: {lower}");
    // Els (2006): the 4S4's damping 50 % less than the baseline's
    let base = ratio(&md, "4S4 ride damping");
    assert!((0.4..=0.6).contains(&base), "half the baseline: {base}");
    // Figure 21: the soft springs similar; the 4S4CVD's 0.11 l alone stiffer than the 4S4's
    // hard spring
    let soft = ratio(&md, "4S4 soft spring rate");
    assert!((0.9..=1.1).contains(&soft), "soft springs: {soft}");
    assert!(ratio(&md, "4S4CVD stiff spring rate") > 1.0);
    // the table: a row per system and setting, every ride and handling figure a number
    let table = std::fs::read_to_string(dir.join("successor.md")).unwrap();
    let rows: Vec<&str> = table
        .lines()
        .filter(|l| l.starts_with("| 4S4") || l.starts_with("| passive baseline,"))
        .filter(|l| {
            l.contains("setting")
                || l.contains("switch")
                || l.contains("skyhook")
                || l.contains("coil")
        })
        .collect();
    assert_eq!(rows.len(), 8, "{table}");
    for r in &rows {
        let cells: Vec<&str> = r
            .split('|')
            .map(str::trim)
            .filter(|c| !c.is_empty())
            .collect();
        // class C ride, the 70 km/h lane change (the quick study runs those)
        for k in [1, 3, 4, 6, 7, 8] {
            let v: f64 = cells[k].parse().unwrap_or(f64::NAN);
            assert!(v.is_finite() && v >= 0.0, "{r}: column {k}");
        }
    }
    for f in [
        "spring.png",
        "damping.png",
        "ride_vs_handling.png",
        "results.csv",
    ] {
        assert!(dir.join(f).metadata().unwrap().len() > 1000, "{f}");
    }
    // every spec reruns through the sweep engine on its own
    d.ok(&[
        "sweep",
        "--spec",
        "s/specs/4s4_switch_ride.toml",
        "--out",
        "rerun.csv",
        "--no-pareto",
    ]);
    let rerun = std::fs::read_to_string(d.path().join("rerun.csv")).unwrap();
    assert!(
        rerun.lines().filter(|l| !l.starts_with('#')).count() == 2,
        "{rerun}"
    );
}

/// The README's successor table quotes the committed study (`docs/successor/successor.md`,
/// written by `hydrostrut study successor`): every figure of each row, system by system.
#[test]
fn the_readmes_successor_table_is_the_committed_study() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let study = std::fs::read_to_string(root.join("docs/successor/successor.md")).unwrap();
    let cells = |l: &str| -> Vec<String> {
        l.split('|')
            .map(|c| c.trim().to_string())
            .filter(|c| !c.is_empty())
            .collect()
    };
    let study_rows: Vec<Vec<String>> = study
        .lines()
        .filter(|l| l.starts_with("| 4S4") || l.starts_with("| passive baseline,"))
        .map(cells)
        .collect();
    let mut checked = 0;
    for l in readme
        .lines()
        .filter(|l| l.starts_with("| 4S4") || l.starts_with("| passive baseline |"))
    {
        let c = cells(l);
        if c.len() != 5 {
            continue;
        }
        // the README names a setting by its table name's start
        let key = c[0]
            .split(" (")
            .next()
            .unwrap()
            .replace("passive baseline", "passive baseline, coil");
        let key = key
            .replace(", ride setting", ", passive, ride setting")
            .replace(", handling setting", ", passive, handling setting");
        let row = study_rows
            .iter()
            .find(|r| r[0].starts_with(&key))
            .unwrap_or_else(|| panic!("README row `{}` not in the study", c[0]));
        // W_k class C / D, front tyre load ratio, peak roll and roll rate at 70 km/h
        let (wk_c, wk_d) = c[1].split_once(" / ").unwrap();
        assert_eq!(
            [wk_c, wk_d, &c[2], &c[3], &c[4]],
            [&row[1][..], &row[2], &row[4], &row[6], &row[7]],
            "README row `{}`",
            c[0]
        );
        checked += 1;
    }
    assert_eq!(checked, 8, "every system and setting quoted");
}
