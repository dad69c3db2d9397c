//! The `diffusion` scene through the same Run the page and the CLI drive:
//! the step limit it reports brackets the step where it diverges, the
//! overlap slider moves PSE's error from accurate to tens of percent, the
//! same seed gives the same walk, PSE conserves mass, and values the scene
//! must correct are corrected with a note.

use particle_lab::scenes::{find, Params, Run, Status};

fn run_with(pairs: &[(&str, &str)]) -> Run {
    let spec = find("diffusion").expect("registered");
    let mut p = Params::defaults(spec.params);
    for (k, v) in pairs {
        p.set_raw(k, v).expect("a valid value");
    }
    Run::new(spec, p)
}

fn reading(run: &Run, name: &str) -> Option<f64> {
    run.observables()
        .into_iter()
        .find(|o| o.name == name)
        .and_then(|o| o.reading.value())
}

fn clock() -> impl Fn() -> f64 {
    let origin = std::time::Instant::now();
    move || origin.elapsed().as_secs_f64() * 1e3
}

/// Steps until the run stops (Some(step)) or `max` steps pass (None).
fn diverges_within(run: &mut Run, max: u64) -> Option<u64> {
    for _ in 0..max {
        if !run.step() {
            return match run.status() {
                Status::Diverged { step, .. } => Some(*step),
                _ => None,
            };
        }
    }
    None
}

#[test]
fn the_reported_step_limit_brackets_the_divergence_for_each_scheme() {
    for (scheme, limit_ratio) in [("euler", 2.0), ("rk2", 2.0), ("rk4", 2.785)] {
        let mut probe = run_with(&[("scheme", scheme)]);
        probe.finish_work(&clock());
        let limit = reading(&probe, "courant_limit").expect("estimated");
        // PSE's |lambda|max eps^2 = 3.886 on the lattice at eps = h
        // (BENCHMARKS.md): the limit is the scheme's intercept over it.
        assert!(
            (limit * 3.886 / limit_ratio - 1.0).abs() < 5e-3,
            "{scheme}: limit {limit}"
        );
        let below = format!("{}", 0.95 * limit);
        let mut stable = run_with(&[("scheme", scheme), ("courant", &below)]);
        assert_eq!(
            diverges_within(&mut stable, 600),
            None,
            "{scheme} at 0.95 x limit"
        );
        let above = format!("{}", 1.05 * limit);
        let mut unstable = run_with(&[("scheme", scheme), ("courant", &above)]);
        let at = diverges_within(&mut unstable, 2000);
        assert!(at.is_some(), "{scheme} at 1.05 x limit did not diverge");
        let message = unstable.divergence_message().expect("a reason");
        assert!(
            message.contains("pse") && message.contains("limit is ν Δt / ε² = "),
            "{message}"
        );
    }
}

#[test]
fn overlap_below_one_breaks_pse_and_sph_in_the_scene() {
    // To the core-doubling time t = 0.25 (31 steps of nu dt / eps^2 = 0.2
    // at eps = 0.2; 125 at eps = 0.1).
    let error_at = |overlap: &str, steps: u64| {
        let mut run = run_with(&[("overlap", overlap)]);
        run.advance(steps);
        (reading(&run, "pse_error"), reading(&run, "sph_error"))
    };
    let (pse, sph) = error_at("1", 31);
    let (pse, sph) = (pse.expect("pse"), sph.expect("sph"));
    assert!(pse < 1e-2 && sph < 0.1, "eps/h = 1: {pse} {sph}");
    let (pse_half, sph_half) = error_at("0.5", 125);
    let (pse_half, sph_half) = (pse_half.expect("pse"), sph_half.expect("sph"));
    assert!(pse_half > 0.1, "PSE at eps/h = 0.5: {pse_half}");
    assert!(sph_half > 0.5, "SPH at eps/h = 0.5: {sph_half}");
}

#[test]
fn the_same_seed_gives_the_same_walk_and_pse_keeps_its_mass() {
    let history = |seed: &str| {
        let mut run = run_with(&[("method", "random_walk"), ("seed", seed)]);
        run.advance(10);
        run.series()
            .into_iter()
            .find(|s| s.name == "history")
            .expect("history")
            .rows
    };
    assert_eq!(history("7"), history("7"));
    assert_ne!(history("7"), history("8"));
    let mut pse = run_with(&[]);
    pse.advance(31);
    let change = reading(&pse, "mass_change").expect("mass");
    assert!(change.abs() < 1e-12, "PSE mass change {change}");
    let nu = reading(&pse, "effective_viscosity").expect("measured");
    assert!((nu - 1.0).abs() < 5e-3, "PSE effective viscosity {nu}");
}

#[test]
fn values_the_scene_cannot_take_are_corrected_with_a_note() {
    let run = run_with(&[("dimension", "1")]);
    assert!(run.notes().iter().any(|n| n.contains("two-dimensional")));
    let run = run_with(&[("h", "0.01"), ("overlap", "4")]);
    assert!(
        run.notes().iter().any(|n| n.contains("h set to")),
        "{:?}",
        run.notes()
    );
    // A 1-D spacing that fine fits.
    let run = run_with(&[("problem", "gaussian"), ("dimension", "1"), ("h", "0.01")]);
    assert!(run.notes().is_empty(), "{:?}", run.notes());
    // A point source has no exact values at t = 0: said, not NaN.
    let run = run_with(&[("problem", "point")]);
    let o = run
        .observables()
        .into_iter()
        .find(|o| o.name == "pse_error")
        .expect("listed");
    assert!(o.reading.missing().is_some_and(|w| w.contains("t = 0")));
}

#[test]
fn the_spectrum_view_puts_the_leftmost_eigenvalue_on_the_scheme_limit_at_the_step_limit() {
    let mut probe = run_with(&[]);
    probe.finish_work(&clock());
    let limit = reading(&probe, "courant_limit").expect("estimated");
    let z_at = |courant: f64| {
        let mut run = run_with(&[("view", "spectrum"), ("courant", &format!("{courant}"))]);
        run.finish_work(&clock());
        let ritz = reading(&run, "ritz_values").expect("counted");
        assert!(ritz >= 100.0, "{ritz} Ritz values");
        (
            reading(&run, "nu_dt_lambda_max").expect("estimated"),
            reading(&run, "stable").expect("said"),
        )
    };
    let (z, stable) = z_at(limit);
    assert!(
        (z / 2.7853 - 1.0).abs() < 1e-3,
        "nu dt |lambda|max {z} at the limit"
    );
    assert_eq!(stable, 1.0);
    assert_eq!(z_at(1.01 * limit).1, 0.0);
}
