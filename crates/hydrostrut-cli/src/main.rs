//! `hydrostrut`: simulate, characterise and inspect the 4S4CVD hydropneumatic strut.
//!
//! The binary only parses arguments and wires the `hydrostrut` library together; it holds no
//! physics.

#[macro_use]
mod say;
mod cmd_bench;
mod cmd_characterise;
mod cmd_compare;
mod cmd_demo;
mod cmd_fit;
mod cmd_fmu;
mod cmd_gas;
mod cmd_input;
mod cmd_simulate;
mod cmd_study;
mod cmd_sweep;
mod cmd_vehicle;
mod config_file;
mod number;
mod output;
mod plot;
mod progress;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Simulate the 4S4CVD hydropneumatic semi-active suspension strut (Vosloo & Els).
///
/// SI units everywhere; compression and the force resisting it are negative.
#[derive(Parser, Debug)]
#[command(name = "hydrostrut", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Print the default configuration as commented TOML (every parameter with its unit).
    Config(cmd_simulate::ConfigArgs),
    /// Nitrogen properties from the BWR equation of state.
    Gas(cmd_gas::GasArgs),
    /// Write a displacement and current profile as CSV.
    #[command(subcommand)]
    Input(cmd_input::InputCommand),
    /// Simulate the strut on an input CSV and write every internal quantity per step.
    Simulate(cmd_simulate::SimulateArgs),
    /// Spring and damping characteristics (the paper's Figures 21 and 22).
    #[command(subcommand)]
    Characterise(cmd_characterise::CharacteriseCommand),
    /// Studies: `successor`, the 4S4CVD against the 4S4 and a passive baseline on ride and
    /// handling.
    #[command(subcommand)]
    Study(cmd_study::StudyCommand),
    /// Fit the valve map, the friction table, the spring parameters or the valve response to test-bench recordings.
    #[command(subcommand)]
    Fit(cmd_fit::FitCommand),
    /// Run the model on a measured recording and compare force and pressures.
    Compare(cmd_compare::CompareArgs),
    /// Nanoseconds per step: the single and full strut (every flow-split method), end to end through CSV, and the quarter car.
    Bench(cmd_bench::BenchArgs),
    /// Package an FMI 2.0 co-simulation FMU of the strut.
    Fmu(cmd_fmu::FmuArgs),
    /// Run the paper's validation scenarios on the embedded default data; write CSVs and plots.
    Demo(cmd_demo::DemoArgs),
    /// The strut in a quarter car: configuration, road runs with metrics, transmissibility.
    #[command(subcommand)]
    Vehicle(cmd_vehicle::VehicleCommand),
    /// A design study: many quarter-car or full-vehicle runs over a design of parameters, on every core.
    Sweep(cmd_sweep::SweepArgs),
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Config(a) => cmd_simulate::config(a),
        Command::Gas(a) => cmd_gas::run(a),
        Command::Input(c) => cmd_input::run(c),
        Command::Simulate(a) => cmd_simulate::run(a),
        Command::Characterise(c) => cmd_characterise::run(c),
        Command::Study(c) => cmd_study::run(c),
        Command::Fit(c) => cmd_fit::run(c),
        Command::Compare(a) => cmd_compare::run(a),
        Command::Bench(a) => cmd_bench::run(a),
        Command::Fmu(a) => cmd_fmu::run(a),
        Command::Demo(a) => cmd_demo::run(a),
        Command::Vehicle(c) => cmd_vehicle::run(c),
        Command::Sweep(a) => cmd_sweep::run(a),
    }
}

/// Every command and subcommand takes negative numbers as values (`--dt -0.001` is then a
/// value to validate, not an unknown flag).
fn allow_negative_numbers(cmd: clap::Command) -> clap::Command {
    cmd.allow_negative_numbers(true)
        .mut_subcommands(allow_negative_numbers)
}

fn main() -> ExitCode {
    use clap::{CommandFactory, FromArgMatches};
    let matches = allow_negative_numbers(Cli::command()).get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(e) => e.exit(),
    };
    output::install_signal_cleanup();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        // the reader of a pipe stopped (`... --output - | head`): not an error of ours
        Err(e) if closed_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Whether `e` comes from writing into a pipe whose reader has gone.
fn closed_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// An output path option shared by several commands.
pub(crate) fn default_out_dir() -> PathBuf {
    PathBuf::from("hydrostrut-demo")
}
