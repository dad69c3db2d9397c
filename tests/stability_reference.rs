//! The stability numerics against docs/REFERENCE.md ("Linear
//! stability" and "Velocity Verlet / leapfrog" sections).

use particle_lab::integrators::tableau::{LowStorage, WILLIAMSON_RK3};
use particle_lab::numerics::Complex;
use particle_lab::stability::axes::{imaginary_axis_extent, real_axis_intercept};
use particle_lab::stability::locus::{boundary_locus, distance_to_locus};
use particle_lab::stability::oscillator::{frequency_ratio, spectral_radius};
use particle_lab::stability::region::{is_stable, stable_runs, Window};
use particle_lab::stability::runge_kutta::low_storage_stability_polynomial;
use particle_lab::stability::{characteristic, Scheme, SCHEMES};

/// (scheme, real-axis intercept, imaginary-axis extent); None = unbounded.
/// docs/REFERENCE.md, table "Linear stability".
const TABLE: [(Scheme, Option<f64>, Option<f64>); 10] = [
    (Scheme::ExplicitEuler, Some(-2.0), Some(0.0)),
    (Scheme::ImplicitEuler, None, None),
    (Scheme::Trapezoidal, None, None),
    (Scheme::Rk2, Some(-2.0), Some(0.0)),
    (Scheme::Rk3, Some(-2.51274532662), Some(1.73205080757)),
    (
        Scheme::WilliamsonRk3,
        Some(-2.51274532662),
        Some(1.73205080757),
    ),
    (Scheme::Rk4, Some(-2.78529356341), Some(2.82842712475)),
    (Scheme::Ab2, Some(-1.0), Some(0.0)),
    (Scheme::Ab3, Some(-6.0 / 11.0), Some(0.72362722699)),
    (Scheme::TwoStepLeapfrog, Some(0.0), Some(1.0)),
];

fn close(got: Option<f64>, want: Option<f64>, tol: f64) -> bool {
    match (got, want) {
        (Some(g), Some(w)) => (g - w).abs() <= tol,
        (None, None) => true,
        _ => false,
    }
}

#[test]
fn axis_intercepts_and_extents_match_the_reference_to_1e_6() {
    for (scheme, real, imag) in TABLE {
        let cp = characteristic(scheme).unwrap();
        let locus = boundary_locus(&cp, 1440);
        let r = real_axis_intercept(&cp, &locus);
        let i = imaginary_axis_extent(&cp, &locus);
        assert!(
            close(r, real, 1e-6),
            "{}: real intercept {r:?}, reference {real:?}",
            scheme.name()
        );
        assert!(
            close(i, imag, 1e-6),
            "{}: imaginary extent {i:?}, reference {imag:?}",
            scheme.name()
        );
    }
}

#[test]
fn the_computed_boundary_passes_through_the_intercepts() {
    for (scheme, real, imag) in TABLE {
        let cp = characteristic(scheme).unwrap();
        let locus = boundary_locus(&cp, 1440);
        for z in [real.map(Complex::real), imag.map(|y| Complex::new(0.0, y))]
            .into_iter()
            .flatten()
        {
            let d = distance_to_locus(&locus, z);
            assert!(d < 1e-4, "{}: the locus misses {z:?} by {d}", scheme.name());
        }
    }
}

#[test]
fn every_locus_point_has_a_root_on_the_unit_circle() {
    for scheme in SCHEMES {
        let cp = characteristic(scheme).unwrap();
        for branch in boundary_locus(&cp, 360) {
            for (theta, z) in branch.into_iter().flatten() {
                let pi =
                    particle_lab::numerics::poly::eval_complex(&cp.in_zeta(z), Complex::cis(theta));
                let scale: f64 = cp.in_zeta(z).iter().map(|c| c.abs()).sum();
                assert!(
                    pi.abs() <= 1e-10 * scale.max(1.0),
                    "{}: Pi(e^(i{theta}), {z:?}) = {pi:?}",
                    scheme.name()
                );
            }
        }
    }
}

#[test]
fn williamson_stages_reproduce_the_rk3_polynomial_and_the_sign_slip_does_not() {
    // docs/REFERENCE.md: R(z) = 1 + z + z^2/2 + z^3/6 for every 3-stage third-order scheme.
    let want = [1.0, 1.0, 0.5, 1.0 / 6.0];
    let got = low_storage_stability_polynomial(&WILLIAMSON_RK3);
    assert_eq!(got.degree(), 3);
    for (g, w) in got.0.iter().zip(want) {
        assert!((g - w).abs() < 1e-15, "Williamson R(z) = {:?}", got.0);
    }
    static SLIP: LowStorage = LowStorage {
        a: &[0.0, 5.0 / 9.0, -153.0 / 128.0],
        ..WILLIAMSON_RK3
    };
    let wrong = low_storage_stability_polynomial(&SLIP);
    let err: f64 = wrong.0.iter().zip(want).map(|(g, w)| (g - w).abs()).sum();
    assert!(
        err > 0.1,
        "the +5/9 slip should break the polynomial, got {:?}",
        wrong.0
    );
}

#[test]
fn verlet_spectral_radius_and_numerical_frequency() {
    // docs/REFERENCE.md: spectral radius 1.065286 at Omega dt = 2.001; w/Omega values.
    assert!(
        (spectral_radius(2.001) - 1.065286).abs() < 5e-7,
        "{}",
        spectral_radius(2.001)
    );
    for w in [0.0, 0.5, 1.0, 1.9, 2.0] {
        assert!(
            (spectral_radius(w) - 1.0).abs() < 1e-12,
            "stable Omega dt = {w}: {}",
            spectral_radius(w)
        );
    }
    for (w, want) in [
        (0.1, 1.00041714),
        (1.0, std::f64::consts::PI / 3.0),
        (1.5, 1.13074944),
    ] {
        let got = frequency_ratio(w).unwrap();
        assert!((got - want).abs() < 5e-9, "w/Omega at {w}: {got}");
    }
    assert_eq!(frequency_ratio(2.0001), None);
}

#[test]
fn shading_follows_the_root_condition_not_the_locus() {
    let stable =
        |s: Scheme, re: f64, im: f64| is_stable(&characteristic(s).unwrap(), Complex::new(re, im));
    assert!(stable(Scheme::Ab2, -0.5, 0.0) && !stable(Scheme::Ab2, -1.2, 0.0));
    assert!(stable(Scheme::Ab3, -0.3, 0.3) && !stable(Scheme::Ab3, -0.7, 0.0));
    assert!(stable(Scheme::ImplicitEuler, 2.5, 0.0) && !stable(Scheme::ImplicitEuler, 1.0, 0.5));
    assert!(stable(Scheme::Trapezoidal, -100.0, 50.0) && !stable(Scheme::Trapezoidal, 0.01, 0.0));
    // Leapfrog: the open segment (-i, i); z = i is a double root on the circle.
    assert!(
        stable(Scheme::TwoStepLeapfrog, 0.0, 0.99) && !stable(Scheme::TwoStepLeapfrog, 0.0, 1.0)
    );
    assert!(!stable(Scheme::TwoStepLeapfrog, -0.01, 0.5));
    let w = Window {
        x0: -3.0,
        x1: 1.0,
        y0: -2.0,
        y1: 2.0,
    };
    assert!(stable_runs(
        &characteristic(Scheme::TwoStepLeapfrog).unwrap(),
        w,
        101,
        101
    )
    .is_empty());
    // The shaded area of explicit Euler's disc |1 + z| <= 1 is pi, to the grid's resolution.
    let area: f64 = stable_runs(&characteristic(Scheme::ExplicitEuler).unwrap(), w, 400, 400)
        .iter()
        .map(|r| (r.x1 - r.x0) * (r.y1 - r.y0))
        .sum();
    assert!(
        (area - std::f64::consts::PI).abs() < 0.02,
        "Euler disc area {area}"
    );
}
