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

use std::path::Path;

use crate::cli::{Cli, Command};
use crate::input::bad;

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

/// Fails early (before a long run) if an output file's folder does not exist.
pub fn check_output_path(flag: &str, path: &Path) -> anyhow::Result<()> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(bad(format!(
            "{flag} {}: the folder {} does not exist",
            path.display(),
            dir.display()
        )));
    }
    if path.is_dir() {
        return Err(bad(format!(
            "{flag} {}: is a folder, not a file",
            path.display()
        )));
    }
    Ok(())
}

/// Whether two output paths name the same file (their folders resolved).
pub fn same_target(a: &Path, b: &Path) -> bool {
    let resolve = |p: &Path| {
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        dir.canonicalize()
            .ok()
            .map(|d| d.join(p.file_name().unwrap_or_default()))
    };
    a == b || matches!((resolve(a), resolve(b)), (Some(x), Some(y)) if x == y)
}
