//! Progress on the terminal for a run that takes a while: a bar of simulated time
//! that appears only after a few seconds, and only when stderr is a terminal.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use airspring::run::{Recorder, Sample};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A run shorter than this shows no bar.
const QUIET_FOR: Duration = Duration::from_secs(2);

/// Passes samples on to `inner` and shows the run's progress in simulated time.
pub struct RunProgress<'a> {
    inner: &'a mut dyn Recorder,
    bar: ProgressBar,
    start_s: f64,
    span_s: f64,
    since: Instant,
    shown: bool,
    terminal: bool,
}

impl<'a> RunProgress<'a> {
    /// Progress of a run over `[start_s, start_s + span_s]`.
    pub fn new(inner: &'a mut dyn Recorder, start_s: f64, span_s: f64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("simulating [{bar:40}] {msg} ({elapsed}, eta {eta})")
                .expect("a valid template")
                .progress_chars("=> "),
        );
        Self {
            inner,
            bar,
            start_s,
            span_s,
            since: Instant::now(),
            shown: false,
            terminal: std::io::stderr().is_terminal(),
        }
    }
}

impl Recorder for RunProgress<'_> {
    fn record(&mut self, sample: &Sample) {
        self.inner.record(sample);
        if !self.terminal {
            return;
        }
        if !self.shown && self.since.elapsed() > QUIET_FOR {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        if self.shown {
            let done = ((sample.t_s - self.start_s) / self.span_s).clamp(0.0, 1.0);
            self.bar.set_position((1000.0 * done) as u64);
            self.bar.set_message(format!("t = {:.2} s", sample.t_s));
        }
    }
}

impl Drop for RunProgress<'_> {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
