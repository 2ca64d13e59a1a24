//! `bearing`: simulate the bearing model and analyse vibration signals.

use bearing_fmu::cli::{self, CliResult};
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "bearing",
    version,
    about = "Rolling-element bearing vibration: simulate and analyse"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate the bearing rig and write its outputs as CSV
    Simulate(cli::simulate::Args),
}

fn run(command: Command) -> CliResult {
    match command {
        Command::Simulate(a) => cli::simulate::run(a),
    }
}

fn main() {
    let cli = Cli::parse();
    if let Err(e) = run(cli.command) {
        eprintln!("bearing: {e}");
        std::process::exit(2);
    }
}
