//! The `airspring` command: a thin front end over the `airspring` library.

mod cli;
mod commands;
mod input;
mod output;
mod plot;

use std::process::ExitCode;

use clap::Parser;

/// Exit code for bad input (a value, a file, a flag): the user can fix it.
const EXIT_BAD_INPUT: u8 = 2;
/// Exit code for a run that failed on its own (non-finite state, …).
const EXIT_FAILURE: u8 = 1;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match commands::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("Error: {e:#}");
            if e.downcast_ref::<input::BadInput>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::from(EXIT_FAILURE)
            }
        }
    }
}
