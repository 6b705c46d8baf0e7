//! The `airspring` command: a thin front end over the `airspring` library.

mod bad_input;
mod cli;
mod commands;
mod finite;
mod input;
mod output;
mod plot;
mod progress;
mod road_args;

use std::process::ExitCode;

use clap::Parser;

/// Exit code for bad input (a value, a file, a flag): the user can fix it.
const EXIT_BAD_INPUT: u8 = 2;
/// Exit code for a run that failed on its own (non-finite state, …).
const EXIT_FAILURE: u8 = 1;

fn main() -> ExitCode {
    restore_sigpipe();
    let args = cli::Cli::parse();
    match commands::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            output::note!("Error: {e:#}");
            if e.downcast_ref::<input::BadInput>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::from(EXIT_FAILURE)
            }
        }
    }
}

/// Rust ignores SIGPIPE, so `airspring … | head` would get EPIPE errors; the
/// default action ends the process quietly, as a Unix filter should. Every
/// command writes its files before it prints to stdout (see [`output`]), so a
/// closed pipe never costs a file.
fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread or I/O exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
