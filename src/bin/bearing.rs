//! `bearing`: simulate the bearing model and analyse vibration signals.

use bearing_fmu::cli::CliResult;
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
    // One variant per subcommand module in src/cli/.
}

fn run(command: Command) -> CliResult {
    match command {}
}

fn main() {
    let cli = Cli::parse();
    if let Err(e) = run(cli.command) {
        eprintln!("bearing: {e}");
        std::process::exit(2);
    }
}
