//! The model-problem trajectories are what the schemes compute.

use particle_lab::numerics::Complex;
use particle_lab::scenes::{find, Params, Run, Status};
use particle_lab::stability::model_problem::{exact, Trajectory};
use particle_lab::stability::{characteristic, Scheme};

#[test]
fn one_step_trajectories_are_powers_of_r() {
    let z = Complex::new(-0.3, 0.8);
    for s in [
        Scheme::ExplicitEuler,
        Scheme::Rk4,
        Scheme::Trapezoidal,
        Scheme::ImplicitEuler,
    ] {
        let cp = characteristic(s).unwrap();
        // R(z) = -c0 / c1 for a one-step scheme.
        let c = cp.in_zeta(z);
        let rz = -c[0] / c[1];
        let mut t = Trajectory::new(&cp, z);
        for n in 1..=200u32 {
            let x = t.step().unwrap();
            let want = rz.powi(n);
            assert!(
                (x - want).abs() <= 1e-12 * want.abs(),
                "{} step {n}: {x:?} vs {want:?}",
                s.name()
            );
        }
    }
}

#[test]
fn ab2_trajectory_equals_the_scheme_written_out() {
    // x^{n+2} = x^{n+1} + dt/2 (3 f^{n+1} - f^n), f = alpha x, notes Example 1.2.
    let (alpha, dt) = (Complex::new(-1.0, 2.0), 0.1);
    let z = alpha.scale(dt);
    let mut t = Trajectory::new(&characteristic(Scheme::Ab2).unwrap(), z);
    let (mut prev, mut cur) = (exact(z, 0), exact(z, 1));
    assert_eq!(t.current(), prev);
    assert_eq!(t.step().unwrap(), cur);
    for n in 2..300 {
        let next = cur + (alpha * cur).scale(1.5 * dt) - (alpha * prev).scale(0.5 * dt);
        let got = t.step().unwrap();
        assert!((got - next).abs() < 1e-13, "step {n}: {got:?} vs {next:?}");
        (prev, cur) = (cur, next);
    }
}

#[test]
fn an_unstable_z_diverges_at_the_step_the_growth_factor_predicts() {
    // Explicit Euler at z = -0.5 + 1i: |R| = |0.5 + i|; blow-up past 1e100.
    let spec = find("stability").unwrap();
    let mut p = Params::defaults(spec.params);
    p.set_raw("scheme", "euler").unwrap();
    let mut run = Run::new(spec, p);
    run.advance(100_000);
    let growth = Complex::new(0.5, 1.0).abs();
    let predicted = (100.0 * std::f64::consts::LN_10 / growth.ln()).ceil() as u64;
    match run.status() {
        Status::Diverged { step, reason } => {
            assert!(
                step.abs_diff(predicted) <= 1,
                "diverged at {step}, predicted {predicted}"
            );
            assert!(reason.contains("explicit Euler"), "{reason}");
        }
        Status::Ok => panic!("explicit Euler outside its region did not diverge"),
    }
    let before = run.steps();
    assert!(
        !run.step() && run.steps() == before,
        "a diverged run must not move"
    );
}

#[test]
fn a_stable_z_decays_with_the_exact_solution() {
    let spec = find("stability").unwrap();
    let mut p = Params::defaults(spec.params);
    p.set_raw("scheme", "rk4,trapezoidal,implicit_euler")
        .unwrap();
    let mut run = Run::new(spec, p);
    run.advance(2000);
    assert_eq!(run.status(), &Status::Ok);
    let traj = run
        .series()
        .into_iter()
        .find(|s| s.name == "trajectory")
        .unwrap();
    let last = traj.rows.last().unwrap();
    for pair in last[4..].chunks(2) {
        let m = Complex::new(pair[0], pair[1]).abs();
        assert!(m < 1e-100, "a stable scheme should decay: |x| = {m}");
    }
}

#[test]
fn trajectories_stay_aligned_when_one_scheme_diverges() {
    // Explicit Euler blows up at dt = 2 while AB3 (listed after it) must
    // still have stepped: every trajectory row has all its columns.
    let spec = find("stability").unwrap();
    let mut p = Params::defaults(spec.params);
    p.set_raw("scheme", "euler,rk4").unwrap();
    p.set_raw("dt", "2").unwrap();
    let mut run = Run::new(spec, p);
    run.advance(10_000);
    assert!(matches!(run.status(), Status::Diverged { .. }));
    let traj = run
        .series()
        .into_iter()
        .find(|s| s.name == "trajectory")
        .unwrap();
    assert_eq!(traj.rows.last().unwrap()[0] as u64, run.steps());
    assert!(traj.rows.iter().all(|r| r.len() == traj.columns.len()));
}
