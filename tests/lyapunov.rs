//! Example 1.5 at full size (1,000 atoms, rho = 0.8442, T = 0.72, rc = 2.5
//! shifted): the exponential growth of the twins' separation, the stability
//! of the fitted exponent, bit-identical twins, round-off as the only
//! perturbation, and the reversal experiment.

use particle_lab::integrators::Scheme;
use particle_lab::lyapunov::exponent::{auto_window, fit_exponent, Fit};
use particle_lab::lyapunov::liquid::{prepare, Liquid};
use particle_lab::lyapunov::reversal::Reversal;
use particle_lab::lyapunov::twins::{Precision, Twins};
use particle_lab::md::System;

fn liquid(dt: f64) -> (Liquid, System) {
    let l = Liquid {
        dt,
        ..Liquid::example_1_5()
    };
    let s = prepare(&l).expect("the lattice melts");
    (l, s)
}

/// Runs the twins to time t.
fn twins(eps: f64, dt: f64, precision: Precision, t: f64) -> Twins {
    let (l, s) = liquid(dt);
    let mut tw = Twins::new(&s, l.lj, Scheme::VelocityVerlet, dt, precision, eps).unwrap();
    for _ in 0..(t / dt).round() as usize {
        tw.step().unwrap();
    }
    tw
}

fn auto_fit(tw: &Twins) -> Fit {
    let window = auto_window(&tw.history, 1000).expect("a window");
    fit_exponent(&tw.history, window).expect("a fit")
}

#[test]
fn the_separation_grows_exponentially_for_several_time_units_then_saturates() {
    let tw = twins(1e-10, 0.005, Precision::Double, 16.0);
    let fit = auto_fit(&tw);
    let (from, to) = fit.window;
    assert!(fit.lambda > 1.0, "lambda {}", fit.lambda);
    assert!(to - from > 4.0, "window {from}..{to}");
    // Exponential: ln D stays within a factor e^2 of the line in the window.
    let worst = tw
        .history
        .iter()
        .filter(|(t, _)| *t >= from && *t <= to)
        .map(|&(t, d)| (d.ln() - fit.at(t).ln()).abs())
        .fold(0.0, f64::max);
    assert!(worst < 2.0, "ln D leaves the line by {worst}");
    // Saturated: over the last 4 time units D grows at under a tenth of the rate.
    let late = fit_exponent(&tw.history, (12.0, 16.0)).unwrap();
    assert!(
        late.lambda < 0.1 * fit.lambda,
        "late rate {} against {}",
        late.lambda,
        fit.lambda
    );
    // And it stays below the box scale N L^2 / 4.
    let saturation = particle_lab::lyapunov::exponent::saturation(1000, tw.geometry.edge[0]);
    assert!(tw.separation() < saturation && tw.separation() > 1e-3 * saturation);
}

#[test]
fn the_exponent_is_stable_to_15_percent_across_four_decades_of_eps_and_half_the_dt() {
    let reference = auto_fit(&twins(1e-10, 0.005, Precision::Double, 12.0)).lambda;
    let others = [
        (
            "eps = 1e-14",
            auto_fit(&twins(1e-14, 0.005, Precision::Double, 14.0)).lambda,
        ),
        (
            "eps = 1e-6",
            auto_fit(&twins(1e-6, 0.005, Precision::Double, 8.0)).lambda,
        ),
        (
            "dt = 0.0025",
            auto_fit(&twins(1e-10, 0.0025, Precision::Double, 12.0)).lambda,
        ),
    ];
    assert!(reference > 0.0);
    for (what, lambda) in others {
        let change = (lambda / reference - 1.0).abs();
        assert!(
            change < 0.15,
            "{what}: lambda {lambda} against {reference} ({:.1}%)",
            100.0 * change
        );
    }
}

#[test]
fn an_unperturbed_twin_stays_identical_bit_for_bit_over_10000_steps() {
    let (l, s) = liquid(0.005);
    let mut tw = Twins::new(
        &s,
        l.lj,
        Scheme::VelocityVerlet,
        0.005,
        Precision::Double,
        0.0,
    )
    .unwrap();
    for _ in 0..10_000 {
        tw.step().unwrap();
    }
    assert!(tw.identical());
    assert!(tw.history.iter().all(|h| h.1 == 0.0));
    // The twin never rebuilt its Verlet list after the first: it copied the
    // reference's each time (and the bits did not notice).
    let (own, lent) = (tw.twin.list(), tw.reference.list());
    assert_eq!(
        own.rebuilds, 1,
        "adopted {} lent {}",
        own.adopted, lent.rebuilds
    );
    assert!(lent.rebuilds > 100, "{}", lent.rebuilds);
    assert_eq!(own.adopted, lent.rebuilds - 1);
    // The state was really moving: the atoms diffused from their start.
    let msd = (0..s.x.len())
        .map(|i| (tw.reference.position(i) - s.x[i]).powi(2))
        .sum::<f64>()
        / 1000.0;
    assert!(msd > 1.0, "mean squared displacement {msd}");
}

#[test]
fn in_single_precision_round_off_alone_separates_the_twins_and_a_tiny_eps_is_lost() {
    // f64 reference, f32 twin, no perturbation: the twin starts rounded.
    let tw = twins(0.0, 0.005, Precision::SingleTwin, 4.0);
    let d0 = tw.history[0].1;
    assert!(d0 > 0.0 && d0 < 1e-9, "D(0) = {d0}");
    assert!(tw.separation() > 1e4 * d0, "D(4) = {}", tw.separation());
    // Both in f32: 1e-10 is below half the spacing of f32 velocities near 1,
    // so the kick rounds away and the twins are identical.
    let lost = twins(1e-10, 0.005, Precision::Single, 0.5);
    assert!(lost.identical());
    let kept = twins(1e-4, 0.005, Precision::Single, 0.5);
    assert!(!kept.identical() && kept.separation() > 0.0);
}

fn reversal(scheme: Scheme, t_max: f64) -> Vec<(f64, f64)> {
    let (l, s) = liquid(0.005);
    let tw = Twins::new(&s, l.lj, scheme, 0.005, Precision::Double, 0.0).unwrap();
    let mut r = Reversal::new(tw.reference.as_ref(), tw.geometry, 0.005, t_max);
    while particle_lab::work::slice(&mut r, &|| 0.0, 1e9).is_some() {}
    assert!(r.failed.is_none(), "{:?}", r.failed);
    r.results
}

#[test]
fn the_reversal_misses_the_start_by_round_off_that_grows_with_t() {
    let vv = reversal(Scheme::VelocityVerlet, 4.0);
    // T = 0.125 sqrt(2)^k up to 4.
    assert_eq!(vv.len(), 11, "{vv:?}");
    let (first, last) = (vv[0], vv[vv.len() - 1]);
    // T = 0.125: positions return to round-off (|dr| ~ 1e-14 per coordinate).
    assert!(
        first.1 > 0.0 && first.1 < 1e-22,
        "D at T = {}: {}",
        first.0,
        first.1
    );
    assert!(last.1 > 1e6 * first.1, "D at T = {}: {}", last.0, last.1);
    // Growing with T, up to the scatter of single measurements.
    for w in vv.windows(2) {
        assert!(w[1].1 > 0.1 * w[0].1, "{w:?}");
    }
    // The amplification is the chaos of the twins: D(T) ~ e^{2 lambda T}
    // with the twins' lambda (3.7 here), within 20%.
    let late: Vec<(f64, f64)> = vv
        .iter()
        .filter(|p| p.0 >= 1.0)
        .map(|&(t, d)| (t, d.ln()))
        .collect();
    let rate = 0.5 * particle_lab::numerics::fit::line(&late).0;
    let twins_lambda = auto_fit(&twins(1e-10, 0.005, Precision::Double, 12.0)).lambda;
    assert!(
        (rate / twins_lambda - 1.0).abs() < 0.2,
        "reversal growth {rate} against the twins' lambda {twins_lambda}"
    );
    // RK4 is not time-reversible: it misses by truncation error at once.
    let rk4 = reversal(Scheme::Rk4, 0.125);
    assert!(rk4[0].1 > 1e3 * first.1, "rk4 {} vv {}", rk4[0].1, first.1);
}
