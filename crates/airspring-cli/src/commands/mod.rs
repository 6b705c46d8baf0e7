//! One module per subcommand; each turns parsed arguments into library calls.

mod converge;
mod figures;
mod init;
mod simulate;
mod stiffness;
mod study;
mod sweep;

mod fit;
mod fit_plot;
mod impulse;
mod measure;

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
        Command::Stiffness(a) => stiffness::run(&a),
        Command::Study(crate::cli::StudyCommand::Accumulator(a)) => study::accumulator(&a),
    }
}

/// A progress bar of `total` runs on stderr when stderr is a terminal (hidden otherwise).
pub fn progress_bar(total: u64, message: &'static str) -> indicatif::ProgressBar {
    use indicatif::{ProgressBar, ProgressStyle};
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let b = ProgressBar::new(total);
    b.set_style(
        ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} runs, {elapsed} (eta {eta})")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    b.set_message(message);
    b
}
