//! Background work in slices, and timings that mean something.
//!
//! A sweep (errors against dt, cost against N, a reversal experiment) is
//! cut into pieces small enough that a page can do a few between two
//! frames; [`slice`] does pieces until a budget of milliseconds is spent.
//! The clock is injected (std's Instant does not exist on
//! wasm32-unknown-unknown): Instant natively, performance.now() in the
//! browser, a clock that never moves in the parity digests.

/// Work that can be done a piece at a time.
pub trait Sliced {
    /// Does one piece (a short job, or a chunk of a long one); false when
    /// nothing was left to do.
    fn piece(&mut self, clock: &dyn Fn() -> f64) -> bool;

    /// The fraction done, in [0, 1].
    fn progress(&self) -> f64;
}

/// Pieces of `work` until `budget_ms` have passed: the fraction done while
/// work remains, None once all is done.
pub fn slice(work: &mut dyn Sliced, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
    let begin = clock();
    loop {
        if !work.piece(clock) {
            return None;
        }
        if clock() - begin >= budget_ms {
            return Some(work.progress());
        }
    }
}

/// Milliseconds per run of `f`: runs are grouped in batches of at least
/// `batch_ms` each, and the fastest of `batches` batch means is kept, which
/// discards warm-up (V8 tiers code up while it runs) and outliers, and
/// stays accurate with a coarse browser clock (0.1 ms in Chromium): a run
/// shorter than the clock's step is repeated until the batch is long
/// enough to read. A batch holds at most [`MAX_BATCH`] runs, so a clock
/// that never moves cannot make it endless (such a timing reads 0).
pub fn time_per_run(
    clock: &dyn Fn() -> f64,
    batch_ms: f64,
    batches: u32,
    mut f: impl FnMut(),
) -> f64 {
    let mut batch = |n: u32| {
        let b = clock();
        for _ in 0..n {
            f();
        }
        clock() - b
    };
    // Calibrate: grow the batch until it lasts batch_ms.
    let mut n = 1;
    loop {
        let elapsed = batch(n);
        if elapsed >= batch_ms || n >= MAX_BATCH {
            break;
        }
        n = if elapsed > 0.0 {
            ((n as f64 * batch_ms / elapsed).ceil() as u32).clamp(n + 1, MAX_BATCH)
        } else {
            (2 * n).min(MAX_BATCH)
        };
    }
    (0..batches)
        .map(|_| batch(n) / n as f64)
        .fold(f64::INFINITY, f64::min)
}

/// Runs per timing batch at the most.
pub const MAX_BATCH: u32 = 1 << 16;

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::Cell;

    /// Ten pieces of work, one per call.
    struct Count(u32);

    impl Sliced for Count {
        fn piece(&mut self, _clock: &dyn Fn() -> f64) -> bool {
            if self.0 == 10 {
                return false;
            }
            self.0 += 1;
            true
        }
        fn progress(&self) -> f64 {
            self.0 as f64 / 10.0
        }
    }

    #[test]
    fn a_slice_stops_at_its_budget_and_resumes_where_it_stopped() {
        // A clock that advances 1 ms per reading.
        let now = Cell::new(0.0);
        let clock = || {
            now.set(now.get() + 1.0);
            now.get()
        };
        let mut w = Count(0);
        assert_eq!(slice(&mut w, &clock, 3.0), Some(0.3));
        assert_eq!(slice(&mut w, &clock, 1e9), None);
        assert_eq!(w.0, 10);
        assert_eq!(slice(&mut w, &clock, 1e9), None);
    }

    #[test]
    fn timing_batches_reach_the_batch_length_and_a_still_clock_reads_zero() {
        let now = Cell::new(0.0);
        let runs = Cell::new(0u32);
        // Each run takes 0.01 ms of a clock that reads in 0.1 ms steps.
        let clock = || (now.get() * 10.0_f64).floor() / 10.0;
        let ms = time_per_run(&clock, 5.0, 3, || {
            now.set(now.get() + 0.01);
            runs.set(runs.get() + 1);
        });
        assert!((ms - 0.01).abs() < 0.001, "{ms}");
        assert!(runs.get() > 1000, "{}", runs.get());
        assert_eq!(time_per_run(&|| 0.0, 5.0, 3, || {}), 0.0);
    }
}
