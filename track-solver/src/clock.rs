//! The communication clock every track model runs on: the start time and the whole picoseconds since, t = t0 +
//! k/10¹² s (k an integer, the division correctly rounded), so every communication point is hit exactly whatever the
//! sequence of steps h; and the split of an interval into the smallest number of equal substeps under a limit.

use crate::error::TrackError;

/// Communication-point resolution: ticks per second (1 ps).
pub const TICKS_PER_SECOND: f64 = 1e12;

/// The largest number of substeps one call may take (a guard against an h that would run for hours by mistake).
pub const MAX_SUBSTEPS: u64 = 100_000_000;

/// The start time and the picoseconds since.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Clock {
    /// Start time t0, as its bits (so the clock is `Eq`).
    start_bits: u64,
    /// Picoseconds since t0.
    ticks: u64,
}

/// One communication interval, resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Start time [s].
    pub start: f64,
    /// End time, the next communication point [s].
    pub end: f64,
    /// Substeps.
    pub substeps: u64,
    /// Their length Δt = h/n [s].
    pub dt: f64,
    /// The clock's ticks at the end.
    end_ticks: u64,
}

impl Clock {
    /// A clock at `start` [s].
    pub fn at(start: f64) -> Self {
        Self { start_bits: start.to_bits(), ticks: 0 }
    }

    fn time_at(&self, ticks: u64) -> f64 {
        f64::from_bits(self.start_bits) + ticks as f64 / TICKS_PER_SECOND
    }

    /// Time of the current communication point [s].
    pub fn time(&self) -> f64 {
        self.time_at(self.ticks)
    }

    /// The interval `h` [s] from now in equal substeps no longer than `max_substep` [s]: the smallest such n (an h
    /// within 1e-12 of a whole multiple of the limit takes that multiple, so h = k × the limit is k substeps, not
    /// k + 1 by rounding). h is resolved to the picosecond (1/3 ms runs as 333 333 333 ps).
    pub fn interval(&self, h: f64, max_substep: f64) -> Result<Interval, TrackError> {
        let ticks = ticks_of(h)?;
        let n = substeps_of(ticks, max_substep);
        if n > MAX_SUBSTEPS {
            return Err(TrackError::InvalidParameter {
                name: "communication step h [s] (substeps)",
                value: h,
                range: "at most 1e8 substeps per call",
            });
        }
        let end_ticks = self.ticks.checked_add(ticks).ok_or(TrackError::InvalidParameter {
            name: "communication step h [s] (time beyond the clock's range)",
            value: h,
            range: "an end time within 1.8e7 s of the start",
        })?;
        Ok(Interval {
            start: self.time(),
            end: self.time_at(end_ticks),
            substeps: n,
            dt: ticks as f64 / TICKS_PER_SECOND / n as f64,
            end_ticks,
        })
    }

    /// Move to the end of `interval` (one this clock resolved).
    pub fn finish(&mut self, interval: &Interval) {
        self.ticks = interval.end_ticks;
    }
}

/// The substeps an interval of `ticks` picoseconds takes under `max_substep` [s].
fn substeps_of(ticks: u64, max_substep: f64) -> u64 {
    let h = ticks as f64 / TICKS_PER_SECOND;
    ((h / max_substep) * (1.0 - 1e-12)).ceil().max(1.0) as u64
}

/// The substeps an interval `h` [s] takes under `max_substep` [s].
pub fn substeps(h: f64, max_substep: f64) -> Result<u64, TrackError> {
    Ok(substeps_of(ticks_of(h)?, max_substep))
}

/// `h` in whole picoseconds, refused unless finite and at least 1 ps.
fn ticks_of(h: f64) -> Result<u64, TrackError> {
    let ticks = (h * TICKS_PER_SECOND).round();
    if !(h.is_finite() && ticks >= 1.0 && ticks < u64::MAX as f64) {
        return Err(TrackError::InvalidParameter {
            name: "communication step h [s]",
            value: h,
            range: "finite, ≥ 1e-12 (the clock's resolution) and below 1.8e7",
        });
    }
    Ok(ticks as u64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_long_interval_and_ten_short_ones_end_at_the_same_time() {
        let (mut a, mut b) = (Clock::at(0.3), Clock::at(0.3));
        let i = a.interval(1e-4, 1e-5).unwrap();
        assert_eq!((i.substeps, i.start), (10, 0.3));
        a.finish(&i);
        for _ in 0..10 {
            let i = b.interval(1e-5, 1e-5).unwrap();
            assert_eq!(i.substeps, 1);
            b.finish(&i);
        }
        assert_eq!(a.time().to_bits(), b.time().to_bits());
        assert_eq!(Clock::at(0.0).interval(1e-4, 3e-5).unwrap().substeps, 4);
        assert!(Clock::at(0.0).interval(f64::NAN, 1e-5).is_err());
        assert!(Clock::at(0.0).interval(1.0, 1e-9).is_err());
    }
}
