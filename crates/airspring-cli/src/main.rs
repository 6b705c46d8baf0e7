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
/// Exit code of a run ended by SIGINT, SIGTERM or SIGHUP (128 + SIGINT, as shells
/// report Ctrl-C).
const EXIT_INTERRUPTED: i32 = 130;

fn main() -> ExitCode {
    restore_sigpipe();
    catch_interruption();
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

/// SIGINT, SIGTERM and SIGHUP are taken by one thread, which removes the
/// temporary files of the outputs not yet in place (and the folders the run
/// created, if empty) and exits with 130: an interrupted run leaves no
/// half-written file. Blocked in every other thread (the ones started later
/// inherit the mask), so only that thread's `sigwait` receives them.
fn catch_interruption() {
    #[cfg(unix)]
    {
        // SAFETY: plain libc calls on a local signal set; called first thing in main,
        // before any other thread exists, so every thread started later inherits the
        // blocked mask.
        let set = unsafe {
            let mut set: libc::sigset_t = std::mem::zeroed();
            libc::sigemptyset(&mut set);
            for s in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
                libc::sigaddset(&mut set, s);
            }
            if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
                return;
            }
            set
        };
        let waiter = std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || loop {
                let mut signal = 0;
                // SAFETY: waits on the signal set built above.
                if unsafe { libc::sigwait(&set, &mut signal) } == 0 {
                    // Held until the exit: no new temporary file starts meanwhile.
                    let _held = output::remove_unfinished();
                    std::process::exit(EXIT_INTERRUPTED);
                }
            });
        if waiter.is_err() {
            // No thread to take them: the default action (end at once) it is.
            // SAFETY: unblocks the same set in the only thread.
            unsafe {
                libc::pthread_sigmask(libc::SIG_UNBLOCK, &set, std::ptr::null_mut());
            }
        }
    }
}
