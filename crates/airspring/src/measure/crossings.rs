//! Upward zero crossings of one mass, for its response frequency: the inverse of
//! the time between its last two crossings, a crossing counting only when it lies
//! more than the minimum interval after the previous one (the listing's `compt`
//! rule, on located crossing times).

/// The crossings seen so far.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Crossings {
    last_s: Option<f64>,
    hz: Option<f64>,
}

impl Crossings {
    /// Takes an upward crossing at `t` (s).
    pub fn at(&mut self, t: f64, min_interval_s: f64) {
        if let Some(t0) = self.last_s {
            if t - t0 > min_interval_s {
                self.hz = Some(1.0 / (t - t0));
            }
        }
        self.last_s = Some(t);
    }

    /// The response frequency from the last two qualifying crossings (Hz).
    pub fn frequency_hz(&self) -> Option<f64> {
        self.hz
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossings_closer_than_the_interval_do_not_count() {
        let mut c = Crossings::default();
        c.at(1.0, 0.05);
        assert_eq!(c.frequency_hz(), None);
        c.at(1.02, 0.05);
        assert_eq!(c.frequency_hz(), None, "0.02 s is chatter, not a period");
        c.at(1.52, 0.05);
        assert!((c.frequency_hz().unwrap() - 2.0).abs() < 1e-12);
    }
}
