//! One module per subcommand; each turns parsed arguments into library calls.

mod converge;
mod figures;
mod init;
mod orbits;
mod simulate;
mod simulate_vehicle;
mod stiffness;
mod study;
mod sweep;

mod comfort;
mod ride;
mod ride_plot;
mod road;

mod fit;
mod fit_plot;
mod impulse;
mod measure;
mod modes;
mod optimize;
mod optimize_plot;
mod optimize_report;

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
        Command::Road(a) => road::run(&a),
        Command::Ride(a) => ride::run(&a),
        Command::Comfort(a) => comfort::run(&a),
        Command::Optimize(a) => optimize::run(&a),
        Command::Orbits(a) => orbits::run(&a),
        Command::Modes(a) => modes::run(&a),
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

/// A plain-text table: the first column left-aligned, the others right-aligned,
/// two spaces apart, one line a row.
pub fn text_table(heads: &[String], rows: &[Vec<String>]) -> String {
    let mut widths: Vec<usize> = heads.iter().map(|h| h.chars().count()).collect();
    for r in rows {
        for (w, c) in widths.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cells: &[String]| {
        let mut s = String::new();
        for (i, (c, w)) in cells.iter().zip(&widths).enumerate() {
            let pad = " ".repeat(w - c.chars().count());
            if i == 0 {
                s.push_str(c);
                s.push_str(&pad);
            } else {
                s.push_str("  ");
                s.push_str(&pad);
                s.push_str(c);
            }
        }
        s.trim_end().to_string() + "\n"
    };
    let mut out = line(heads);
    for r in rows {
        out.push_str(&line(r));
    }
    out
}
