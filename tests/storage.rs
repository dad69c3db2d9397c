//! Storage declarations measured: a counting allocator records the bytes
//! an integrator holds after start-up, and that must be the declared words
//! per degree of freedom (notes sec.6.1: RK4 4N, Williamson 2N).
//! One test in its own binary; allocations are counted per thread.

use particle_lab::integrators::{Problem, Scheme};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts the bytes live on the current thread only: the test harness's
/// own threads allocate while a test runs.
struct Counting;

thread_local! {
    static LIVE: Cell<isize> = const { Cell::new(0) };
}

fn live() -> isize {
    LIVE.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let _ = LIVE.try_with(|c| c.set(c.get() + l.size() as isize));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        let _ = LIVE.try_with(|c| c.set(c.get() - l.size() as isize));
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static A: Counting = Counting;

/// n uncoupled unit oscillators with a diagonal Jacobian.
struct Many(usize);

impl Problem for Many {
    fn dim(&self) -> usize {
        self.0
    }
    fn accumulate(&self, x: &[f64], _v: &[f64], _t: f64, s: f64, out: &mut [f64]) {
        out.iter_mut().zip(x).for_each(|(o, xi)| *o -= s * xi);
    }
    fn jacobian(&self, _x: &[f64], _v: &[f64], _t: f64, da_dx: &mut [f64], da_dv: &mut [f64]) {
        da_dx.fill(0.0);
        da_dv.fill(0.0);
        (0..self.0).for_each(|i| da_dx[i * self.0 + i] = -1.0);
    }
    fn energy(&self, x: &[f64], v: &[f64]) -> f64 {
        0.5 * x.iter().chain(v).map(|y| y * y).sum::<f64>()
    }
}

#[test]
fn every_scheme_holds_the_storage_it_declares() {
    for scheme in Scheme::ALL {
        let info = scheme.info();
        // Implicit schemes hold an N x N Jacobian: keep N small for them.
        let n = if info.jacobian > 0.0 { 40 } else { 20_000 };
        let p = Many(n);
        let (x0, v0) = (vec![1.0; n], vec![0.0; n]);
        let before = live();
        let mut s = scheme.build(4);
        s.start(&p, &x0, &v0, 0.01).unwrap();
        for _ in 0..5 {
            s.step(&p).unwrap();
        }
        let held = (live() - before) as f64 / 8.0;
        let big_n = 2.0 * n as f64;
        let declared = info.storage * big_n + info.jacobian * big_n * big_n;
        // The integrator's own struct adds a few dozen words; nothing else may.
        assert!(
            (held - declared).abs() <= 64.0,
            "{}: holds {held} words, declares {declared}",
            info.name
        );
        drop(s);
    }
}
