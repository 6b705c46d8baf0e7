//! One module per subcommand; each turns parsed arguments into library calls.

mod converge;
mod figures;
mod init;
mod simulate;
mod sweep;

mod fit;
mod fit_plot;
mod impulse;
mod measure;
mod optimize;
mod optimize_plot;

use crate::cli::{Cli, Command};

/// Runs the parsed command.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Simulate(a) => simulate::run(&a),
        Command::Init(a) => init::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Figures(a) => figures::run(&a),
        Command::Measure(a) => measure::run(&a),
        Command::Impulse(a) => impulse::run(&a),
        Command::Fit(a) => fit::run(&a),
        Command::Converge(a) => converge::run(&a),
        Command::Optimize(a) => optimize::run(&a),
    }
}
