//! The mesh solvers of `poisson` at full size (issue 14's "numbers that
//! must hold"): relaxation rates against the iteration-matrix theory,
//! multigrid's n-independent reduction, full multigrid at discretisation
//! error, rapid solvers against multigrid, second order everywhere, the
//! free-space solve and the two paths of eqs. 62-63.

use particle_lab::numerics::fit::log_log_slope;
use particle_lab::poisson::convergence::relaxation_rate;
use particle_lab::poisson::iteration::measured_factor;
use particle_lab::poisson::multigrid::{Config, Cycle, Multigrid};
use particle_lab::poisson::operator::residual_norm;
use particle_lab::poisson::paths::compare_paths;
use particle_lab::poisson::problems::{
    dirichlet_manufactured, error_norm, periodic_manufactured, random_field, Manufactured,
};
use particle_lab::poisson::spectral::{FftBackend, PeriodicFft, Symbol};
use particle_lab::poisson::theory::{omega_optimal, rate, rho_sor};
use particle_lab::poisson::{build, Field, Iteration, Mesh, Options, Relaxation, SolverKind, Work};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn jacobi_and_gauss_seidel_rates_match_the_iteration_matrix() {
    let mut notes_gap = Vec::new();
    for n in [16, 32, 64, 128] {
        for (relaxation, sweeps) in [
            (Relaxation::jacobi(), 2 * n * n),
            (Relaxation::gauss_seidel(), n * n),
            (Relaxation::red_black(), n * n),
        ] {
            let m = relaxation_rate(relaxation, n, sweeps, sweeps / 2, 7);
            let theory = m.theory.expect("a formula");
            let notes = m.notes.expect("the notes' estimate");
            println!(
                "n {n:4} {:13} rate {:.6e} theory {:.6e} ({:+.3}%) notes {:.6e} ({:+.3}%)",
                relaxation.name(),
                m.rate,
                theory,
                100.0 * (m.rate / theory - 1.0),
                notes,
                100.0 * (notes / theory - 1.0)
            );
            assert!(
                rel(m.rate, theory) < 0.02,
                "{} n {n}: rate {} against {theory}",
                relaxation.name(),
                m.rate
            );
            if relaxation == Relaxation::jacobi() {
                notes_gap.push(rel(notes, theory));
            }
        }
    }
    // The notes' 1 - pi^2/(2 n^2) is cos(pi h) to leading order with n for
    // n + 1: its gap shrinks as n grows.
    assert!(
        notes_gap.windows(2).all(|w| w[1] < w[0]),
        "notes' gaps {notes_gap:?}"
    );
}

#[test]
fn the_sweeps_are_the_splittings_m_equals_i_minus_b_inverse_a() {
    use particle_lab::poisson::iteration_matrix::{
        iteration_matrix, laplacian_matrix, spectral_radius, splitting_matrix,
    };
    use particle_lab::poisson::theory::rho_of;
    for mesh in [Mesh::dirichlet_unit_square(10), Mesh::periodic_box(10, 1.0)] {
        for r in [
            Relaxation::jacobi(),
            Relaxation::damped_jacobi(),
            Relaxation::gauss_seidel(),
            Relaxation::red_black(),
            Relaxation::sor(1.7),
        ] {
            // B (I - M) = A, entry by entry.
            let m = iteration_matrix(&r, &mesh);
            let b = splitting_matrix(&r, &mesh);
            let a = laplacian_matrix(&mesh);
            let size = a.size;
            let mut i_minus_m = m.clone();
            for (k, v) in i_minus_m.values.iter_mut().enumerate() {
                *v = if k / size == k % size { 1.0 } else { 0.0 } - *v;
            }
            let bm = b.product(&i_minus_m);
            let worst = bm
                .values
                .iter()
                .zip(&a.values)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-12,
                "{} {:?}: |B(I - M) - A| = {worst}",
                r.name(),
                mesh.boundary
            );
            if mesh.boundary == particle_lab::poisson::Boundary::Dirichlet {
                if let Some(theory) = rho_of(&r, mesh.h) {
                    let rho = spectral_radius(&m, 3000);
                    println!(
                        "n 10 {:13} rho(M) power method {rho:.5} theory {theory:.5}",
                        r.name()
                    );
                    assert!(rel(rho, theory) < 0.02, "{}: {rho} {theory}", r.name());
                }
            }
        }
    }
}

#[test]
fn sor_rates_match_young() {
    for n in [16, 32, 64, 128] {
        let h = 1.0 / (n + 1) as f64;
        let w = omega_optimal(h);
        // At the optimum M has Jordan blocks (|e_k| ~ k rho^k): fit late.
        let sweeps = 40 * n;
        let m = relaxation_rate(Relaxation::sor(w), n, sweeps, sweeps / 2, 11);
        let theory = rate(rho_sor(h, w));
        println!(
            "n {n:4} sor omega {w:.5} rate {:.5e} theory {theory:.5e} ({:+.2}%)",
            m.rate,
            100.0 * (m.rate / theory - 1.0)
        );
        assert!(
            rel(m.rate, theory) < 0.05,
            "optimal SOR n {n}: {} against {theory}",
            m.rate
        );
        // Below the optimum, Young's formula for a sub-optimal omega.
        let m = relaxation_rate(Relaxation::sor(1.5), n, 4 * n * n / 3, 2 * n * n / 3, 13);
        let theory = rate(rho_sor(h, 1.5));
        println!(
            "n {n:4} sor omega 1.5 rate {:.5e} theory {theory:.5e} ({:+.2}%)",
            m.rate,
            100.0 * (m.rate / theory - 1.0)
        );
        assert!(
            rel(m.rate, theory) < 0.05,
            "SOR 1.5 n {n}: {} against {theory}",
            m.rate
        );
    }
}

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

/// Solves to a relative residual 1e-11 with `kind` (capped) and returns
/// the error against the exact solution.
fn converged_error(kind: SolverKind, p: &Manufactured) -> f64 {
    let solver = build(kind, p.mesh, &Options::default()).expect("builds");
    let mut it = Iteration::new(
        solver,
        Field::zeros(p.mesh),
        p.f.clone(),
        Some(p.exact.clone()),
    );
    let target = 1e-11 * p.f.l2();
    let cap = if it.solver.is_direct() {
        2
    } else {
        20 * p.mesh.n * p.mesh.n + 50
    };
    while it.history.last().map(|r| r.residual).unwrap_or(0.0) > target && it.history.len() < cap {
        it.step().expect("finite");
    }
    it.history
        .last()
        .and_then(|r| r.error)
        .expect("exact known")
}

#[test]
fn every_mesh_solver_is_second_order() {
    for kind in SolverKind::ALL {
        let sizes: &[usize] = match kind {
            SolverKind::Jacobi
            | SolverKind::GaussSeidel
            | SolverKind::Sor
            | SolverKind::RedBlack => &[15, 31, 63],
            _ => &[31, 63, 127, 255],
        };
        for (label, make) in [
            (
                "dirichlet",
                dirichlet_manufactured as fn(usize) -> Manufactured,
            ),
            (
                "periodic",
                periodic_manufactured as fn(usize) -> Manufactured,
            ),
        ] {
            let pts: Vec<(f64, f64)> = sizes
                .iter()
                .map(|&n| {
                    // Periodic Jacobi needs n odd (n even puts the checkerboard
                    // at eigenvalue -1 of M); red-black and multigrid need n even.
                    let even = matches!(kind, SolverKind::RedBlack)
                        || n > 100
                        || !matches!(
                            kind,
                            SolverKind::Jacobi | SolverKind::GaussSeidel | SolverKind::Sor
                        );
                    let n = if label == "periodic" && even {
                        n + 1
                    } else {
                        n
                    };
                    let p = make(n);
                    (p.mesh.h, converged_error(kind, &p))
                })
                .collect();
            let order = log_log_slope(&pts);
            println!(
                "{:13} {label:9} errors {:?} order {order:.3}",
                kind.name(),
                pts.iter().map(|p| p.1).collect::<Vec<_>>()
            );
            assert!(
                (order - 2.0).abs() < 0.1,
                "{} {label}: order {order}",
                kind.name()
            );
        }
    }
}

#[test]
fn exact_symbol_converges_spectrally_on_the_periodic_box() {
    // Invert-then-discretise on the periodic box: the continuous
    // operator's inverse on the sampled data, against the five-point one.
    let mut errors = Vec::new();
    for n in [8, 16, 32] {
        let p = periodic_manufactured(n);
        let mut u = Field::zeros(p.mesh);
        let mut fft =
            PeriodicFft::new(p.mesh, Symbol::Exact, FftBackend::Scalar).expect("periodic");
        fft.solve(&mut u, &p.f, &mut Work::default());
        errors.push(error_norm(&u, &p.exact));
    }
    println!("exact-symbol errors {errors:?}");
    assert!(
        errors[1] < 1e-4 * errors[0] && errors[2] < 1e-12,
        "{errors:?}"
    );
}

#[test]
fn simd_and_scalar_ffts_agree_to_round_off() {
    // The scalar planner (the same algorithm on every target) against
    // rustfft's SIMD planner natively: other butterflies and fused
    // multiply-adds change only the last bits, the size of a cross-target
    // twiddle difference.
    let p = periodic_manufactured(512);
    let mut a = Field::zeros(p.mesh);
    let mut b = Field::zeros(p.mesh);
    let mut w = Work::default();
    PeriodicFft::new(p.mesh, Symbol::FivePoint, FftBackend::Scalar)
        .expect("fft")
        .solve(&mut a, &p.f, &mut w);
    PeriodicFft::new(p.mesh, Symbol::FivePoint, FftBackend::Simd)
        .expect("fft")
        .solve(&mut b, &p.f, &mut w);
    let d = a.minus(&b).max_abs() / a.max_abs();
    println!("scalar against simd: {d:.2e}");
    assert!(d < 1e-13, "{d}");
}

#[test]
fn free_space_solve_is_second_order_and_the_two_paths_differ() {
    let mut a = Vec::new();
    let mut b = Vec::new();
    for nodes in [33, 65, 129, 257, 513] {
        let p = compare_paths(nodes).expect("paths");
        println!(
            "nodes {nodes:4} h {:.5}: discretise-then-invert {:.4e}, invert-then-discretise {:.4e}, difference {:.4e}",
            p.h, p.discretise_then_invert, p.invert_then_discretise, p.difference
        );
        assert!(
            p.difference > 0.1 * p.discretise_then_invert.min(p.invert_then_discretise),
            "the paths coincide"
        );
        a.push((p.h, p.discretise_then_invert));
        b.push((p.h, p.invert_then_discretise));
    }
    let (oa, ob) = (log_log_slope(&a), log_log_slope(&b));
    println!("orders: discretise-then-invert {oa:.3}, invert-then-discretise (free space) {ob:.3}");
    assert!(
        (oa - 2.0).abs() < 0.15 && (ob - 2.0).abs() < 0.15,
        "{oa} {ob}"
    );
}

#[test]
fn bad_combinations_are_refused_with_a_reason() {
    let free = Mesh::free_space(32, 0.1, [0.0, 0.0]);
    for kind in SolverKind::ALL {
        let r = build(kind, free, &Options::default());
        assert_eq!(r.is_ok(), kind == SolverKind::Fft, "{}", kind.name());
    }
    let odd = Mesh::periodic_box(33, 1.0);
    let e = build(SolverKind::VCycle, odd, &Options::default())
        .err()
        .expect("no coarser mesh");
    assert!(e.contains("n = 33"), "{e}");
    assert!(build(SolverKind::RedBlack, odd, &Options::default()).is_err());
    let bad = Options {
        omega: Some(2.5),
        ..Options::default()
    };
    assert!(
        build(SolverKind::Sor, Mesh::dirichlet_unit_square(15), &bad)
            .err()
            .expect("omega")
            .contains("omega")
    );
    assert!(SolverKind::ALL
        .iter()
        .all(|k| SolverKind::from_name(k.name()) == Some(*k)));
}
