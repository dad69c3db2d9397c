//! Multigrid: n-independent V(2,1) reduction, the traced cycle, full
//! multigrid at discretisation error, rapid solvers against multigrid.

use super::*;

/// The asymptotic residual reduction per cycle: cycles on Delta u = 0 from
/// a random error (the power method on the cycle's iteration matrix).
fn cycle_factor(mesh: Mesh, config: Config) -> f64 {
    let mut mg = Multigrid::new(mesh, config).expect("hierarchy");
    let zero = Field::zeros(mesh);
    let mut u = random_field(mesh, 3);
    let mut w = Work::default();
    let mut res = vec![residual_norm(&u, &zero, &mut w)];
    for _ in 0..14 {
        mg.cycle(&mut u, &zero, &mut w);
        res.push(residual_norm(&u, &zero, &mut w));
    }
    measured_factor(&res, 6).expect("positive residuals")
}

#[test]
fn multigrid_v21_reduces_the_residual_independently_of_n() {
    for (label, meshes) in [
        (
            "dirichlet",
            [31, 63, 127, 255, 511, 1023].map(Mesh::dirichlet_unit_square),
        ),
        (
            "periodic",
            [32, 64, 128, 256, 512, 1024].map(|n| Mesh::periodic_box(n, 1.0)),
        ),
    ] {
        let factors: Vec<f64> = meshes
            .iter()
            .map(|&m| cycle_factor(m, Config::default()))
            .collect();
        let (lo, hi) = factors
            .iter()
            .fold((f64::MAX, 0.0_f64), |(a, b), &f| (a.min(f), b.max(f)));
        println!(
            "{label} V(2,1) red-black factors {factors:.4?} spread {:.1}%",
            100.0 * (hi - lo) / lo
        );
        assert!(hi <= 0.08, "{label}: V(2,1) factor {hi}");
        assert!((hi - lo) / lo < 0.10, "{label}: spread {lo}..{hi}");
    }
    // The cycle drawn level by level: down through every level after its
    // pre-smoothing, the coarsest solve, and up again.
    let m = Mesh::dirichlet_unit_square(63);
    let mut mg = Multigrid::new(m, Config::default()).expect("hierarchy");
    let mut u = random_field(m, 1);
    let mut levels = Vec::new();
    mg.cycle_traced(
        &mut u,
        &Field::zeros(m),
        &mut Work::default(),
        &mut |l, f| levels.push((l, f.mesh.n)),
    );
    let meshes = mg.meshes();
    let depth = meshes.len() - 1;
    let expected: Vec<usize> = (0..depth).chain([depth]).chain((0..depth).rev()).collect();
    assert_eq!(levels.iter().map(|v| v.0).collect::<Vec<_>>(), expected);
    assert!(levels.iter().all(|&(l, n)| meshes[l].n == n));
    // W(2,1) is no worse than V(2,1); lexicographic Gauss-Seidel smooths
    // less than red-black.
    let m = Mesh::dirichlet_unit_square(255);
    let v = cycle_factor(m, Config::default());
    let w = cycle_factor(
        m,
        Config {
            cycle: Cycle::W,
            ..Config::default()
        },
    );
    let lex = cycle_factor(
        m,
        Config {
            smoother: Relaxation::gauss_seidel(),
            ..Config::default()
        },
    );
    let jac = cycle_factor(
        m,
        Config {
            smoother: Relaxation::damped_jacobi(),
            ..Config::default()
        },
    );
    println!("n 255: V {v:.4} W {w:.4} lexicographic V {lex:.4} damped Jacobi V {jac:.4}");
    assert!(w <= v * 1.05 && lex < 0.2 && jac < 0.35);
}

/// Solve to a residual 1e-12 of the right-hand side's with V(2,1) cycles.
fn multigrid_solution(p: &Manufactured) -> Field {
    let solver = build(SolverKind::VCycle, p.mesh, &Options::default()).expect("builds");
    let mut it = Iteration::new(solver, Field::zeros(p.mesh), p.f.clone(), None);
    let target = 1e-12 * p.f.l2();
    while it.history.last().map(|r| r.residual).unwrap_or(0.0) > target && it.history.len() < 40 {
        it.step().expect("finite");
    }
    it.u
}

#[test]
fn full_multigrid_reaches_discretisation_error_in_one_cycle_per_level() {
    for (label, problems) in [
        (
            "dirichlet",
            [31, 63, 127, 255, 511].map(dirichlet_manufactured),
        ),
        (
            "periodic",
            [32, 64, 128, 256, 512].map(periodic_manufactured),
        ),
    ] {
        for p in problems {
            let discrete = error_norm(&multigrid_solution(&p), &p.exact);
            let solver =
                build(SolverKind::FullMultigrid, p.mesh, &Options::default()).expect("builds");
            let mut it = Iteration::new(
                solver,
                Field::zeros(p.mesh),
                p.f.clone(),
                Some(p.exact.clone()),
            );
            let fmg = it.step().expect("finite").error.expect("exact known");
            println!("{label} n {:4}: discretisation error {discrete:.4e}, FMG (1 V(2,1) per level) {fmg:.4e}, ratio {:.4}", p.mesh.n, fmg / discrete);
            assert!(
                fmg <= 1.1 * discrete,
                "{label} n {}: FMG {fmg} against {discrete}",
                p.mesh.n
            );
        }
    }
}

#[test]
fn rapid_solvers_equal_the_multigrid_solution() {
    for p in [
        dirichlet_manufactured(255),
        periodic_manufactured(256),
        dirichlet_manufactured(200),
    ] {
        let reference = if p.mesh.coarser().is_some() {
            Some(multigrid_solution(&p))
        } else {
            None
        };
        let mut fast = build(SolverKind::Fft, p.mesh, &Options::default()).expect("builds");
        let mut u = Field::zeros(p.mesh);
        let mut w = Work::default();
        fast.iterate(&mut u, &p.f, &mut w);
        let res = residual_norm(&u, &p.f, &mut w) / p.f.l2();
        println!(
            "{:?} n {}: fast solve residual {res:.2e}",
            p.mesh.boundary, p.mesh.n
        );
        assert!(res < 1e-10, "residual {res}");
        if let Some(mg) = reference {
            let d = error_norm(&u, &mg) / mg.l2();
            println!("  |fast - multigrid| / |u| = {d:.2e}");
            assert!(d < 1e-11, "fast against multigrid: {d}");
        }
    }
}

#[test]
fn multigrid_and_the_sine_transform_agree_with_boundary_values() {
    // The radial bump's free-space solution on [-1, 1]^2: nonzero
    // Dirichlet values on every edge, n = 127 interior unknowns.
    use particle_lab::poisson::problems::RadialBump;
    let h = 2.0 / 128.0;
    let mesh = Mesh {
        n: 127,
        h,
        origin: [-1.0 + h, -1.0 + h],
        boundary: particle_lab::poisson::Boundary::Dirichlet,
    };
    let exact = |x: f64, y: f64| RadialBump::u(libm::hypot(x, y));
    let f = Field::from_fn(mesh, |x, y| RadialBump::f(libm::hypot(x, y)));
    let mut start = Field::zeros(mesh);
    start.set_boundary(exact);
    let mut solutions = Vec::new();
    for kind in [
        SolverKind::Fft,
        SolverKind::VCycle,
        SolverKind::FullMultigrid,
    ] {
        let solver = build(kind, mesh, &Options::default()).expect("builds");
        let mut it = Iteration::new(solver, start.clone(), f.clone(), None);
        for _ in 0..if kind == SolverKind::Fft { 1 } else { 14 } {
            it.step().expect("finite");
        }
        solutions.push(it.u);
    }
    for (k, u) in solutions.iter().enumerate().skip(1) {
        let d = u.minus(&solutions[0]).max_abs() / solutions[0].max_abs();
        println!("solver {k} against the sine transform, with boundary values: {d:.2e}");
        assert!(d < 1e-11, "{d}");
    }
    let err = solutions[0].minus(&Field::from_fn(mesh, exact)).max_abs();
    assert!(err < 2e-5, "discretisation error {err}");
}
