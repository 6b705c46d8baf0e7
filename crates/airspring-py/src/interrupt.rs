//! Long calls: the work on a worker thread with the GIL released, Ctrl-C and
//! progress checked from the calling thread.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use pyo3::prelude::*;

use crate::errors::{InputError, InternalError};

/// What a long call's worker shares with the thread that waits for it.
#[derive(Default)]
pub(crate) struct Control {
    /// Set when the caller was interrupted: the work skips what it has not begun.
    pub(crate) stop: AtomicBool,
    /// Units of work done (runs, cases, evaluations), for progress.
    pub(crate) done: AtomicUsize,
    /// Evaluations a search began ([`Control::stop_next`]): after a stop, what ran
    /// in all (a search counts the designs it then skips as evaluations).
    begun: AtomicUsize,
}

impl Control {
    pub(crate) fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    pub(crate) fn tick(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }

    /// A search's count of evaluations, kept until it is stopped (after that it
    /// counts the evaluations it skips).
    pub(crate) fn evaluations(&self, n: usize) {
        if !self.stopped() {
            self.done.store(n, Ordering::Relaxed);
        }
    }

    /// Whether a search stops before its next evaluation; counts those begun.
    pub(crate) fn stop_next(&self) -> bool {
        let stop = self.stopped();
        if !stop {
            self.begun.fetch_add(1, Ordering::Relaxed);
        }
        stop
    }
}

/// Runs `work` on a worker thread with the GIL released (in a rayon pool of
/// `threads`, or the global one), checking for signals every 100 ms and calling
/// `progress(done)` as it goes. On Ctrl-C the work is told to stop, waited for (it
/// stops at its next run), `progress` given the final count, and the
/// `KeyboardInterrupt` raised.
pub(crate) fn interruptible<T: Send>(
    py: Python<'_>,
    threads: Option<usize>,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Control) -> T + Send,
) -> PyResult<T> {
    let pool = match threads {
        Some(0) => {
            return Err(InputError::new_err(
                "threads = 0: give at least 1 (or None for every core)",
            ))
        }
        Some(n) => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| InternalError::new_err(format!("cannot start {n} threads: {e}")))?,
        ),
        None => None,
    };
    let control = Control::default();
    let slot: (Mutex<Option<T>>, Condvar) = (Mutex::new(None), Condvar::new());
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let v = match &pool {
                Some(pool) => pool.install(|| work(&control)),
                None => work(&control),
            };
            *slot.0.lock().unwrap_or_else(|e| e.into_inner()) = Some(v);
            slot.1.notify_all();
        });
        let mut reported = usize::MAX;
        let outcome: PyResult<()> = loop {
            py.detach(|| {
                let guard = slot.0.lock().unwrap_or_else(|e| e.into_inner());
                let _ = slot
                    .1
                    .wait_timeout_while(guard, Duration::from_millis(100), |v| v.is_none());
            });
            let finished = worker.is_finished();
            if let Some(cb) = progress {
                let done = control.done.load(Ordering::Relaxed);
                if done != reported {
                    reported = done;
                    if let Err(e) = cb.call1((done,)) {
                        break Err(e);
                    }
                }
            }
            if finished {
                break Ok(());
            }
            if let Err(e) = py.check_signals() {
                break Err(e);
            }
        };
        if outcome.is_err() {
            control.stop.store(true, Ordering::Relaxed);
        }
        let joined = py.detach(|| worker.join());
        // After a stop, what ran in all (the runs in flight finished): the bar's
        // last count, and what a test counts instead of timing the stop. The
        // stop's error (Ctrl-C, raised here or inside the callback) is raised
        // whatever the callback does now.
        if let (true, Some(cb)) = (outcome.is_err(), progress) {
            let done = control
                .done
                .load(Ordering::Relaxed)
                .max(control.begun.load(Ordering::Relaxed));
            if done != reported {
                let _ = cb.call1((done,));
            }
        }
        outcome?;
        joined.map_err(|_| {
            InternalError::new_err(
                "airspring: the computation panicked (a bug: please report it with its parameters)",
            )
        })?;
        slot.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
            .ok_or_else(|| InternalError::new_err("airspring: the computation returned nothing"))
    })
}

/// A study stopped without the interrupt being raised (cannot happen: the stop is
/// only ever asked for by Ctrl-C, which raises).
pub(crate) fn stopped() -> PyErr {
    InternalError::new_err("airspring: the study was stopped")
}
