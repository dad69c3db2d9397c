//! A running system on a scheme's stability region (notes ch.1 sec.5.0.1:
//! diagonalised, "the procedure above can be applied to every eigenvalue of
//! A, which will have to fall within the stability region"). The points
//! are z = lambda dt for the eigenvalues lambda of the linearised system
//! (the Jacobian of the first-order right-hand side at the current state,
//! or an operator's spectrum); the margin says how far the stiffest of
//! them is inside the region's boundary along its ray.
//!
//! Points with Re z > 0 are the exact flow's own growth (an accuracy
//! matter, notes sec.5.0.1); no explicit region holds them and they do not
//! count. For the Verlet family, which has no region in the z-plane, the
//! verdict and the edge come from the scheme's step matrix
//! ([`super::verlet`]).

use super::geometry;
use super::region::is_stable;
use super::verlet::{edge_multiple, omega, spurious, SecondOrder};
use super::{characteristic, Scheme};
use crate::numerics::eigen::{eigenvalues, Square};
use crate::numerics::Complex;

/// Re z above this fraction of |z| counts as growth in the exact flow.
const GROWS: f64 = 1e-9;
/// How far (in multiples of dt) an edge is looked for.
const REACH_MULTIPLE: f64 = 1e4;

/// One z = lambda dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    pub z: Complex,
    /// The exact flow grows along it (Re z > 0).
    pub growing: bool,
    /// Inside the region (the root condition at z). For the Verlet family,
    /// whether the whole system is stable at this dt.
    pub inside: bool,
}

/// How many times dt may grow before the limiting point reaches the edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Headroom {
    /// dt may grow by this factor (below 1: the point is already outside).
    Multiple(f64),
    /// The region holds the ray as far as it was looked at.
    Unlimited,
    /// The region meets the ray only at z = 0: outside for every dt > 0.
    Never,
    /// No point that the exact flow does not amplify.
    Nothing,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Overlay {
    pub scheme: Scheme,
    pub points: Vec<Point>,
    /// The stiffest point the flow does not amplify (largest |z|): the
    /// margin is its. A smaller point may be outside too (explicit Euler
    /// never holds an undamped oscillation): `outside` counts those.
    pub limiting: Option<usize>,
    pub headroom: Headroom,
    /// How many points (first-order schemes) or step-matrix eigenvalues
    /// (the Verlet family) are outside where the flow does not grow.
    pub outside: usize,
}

fn point(z: Complex, inside: bool) -> Point {
    Point {
        z,
        growing: z.re > GROWS * z.abs(),
        inside,
    }
}

impl Overlay {
    /// Points z on the region of a scheme of first-order form (any of
    /// `stability::SCHEMES`): the integrators' problems' z = lambda dt, or
    /// an operator's spectrum times dt. Err for the Verlet family.
    pub fn first_order(scheme: Scheme, zs: &[Complex]) -> Result<Overlay, String> {
        let cp = characteristic(scheme).ok_or_else(|| {
            format!(
                "{} acts on x'' = a and has no region in the z-plane",
                scheme.label()
            )
        })?;
        let points: Vec<Point> = zs.iter().map(|&z| point(z, is_stable(&cp, z))).collect();
        let limiting = stiffest(&points, |_| true);
        let headroom = match limiting {
            None => Headroom::Nothing,
            Some(k) => {
                let z = points[k].z;
                match geometry::edge(scheme, &cp, z) {
                    None => Headroom::Unlimited,
                    Some(e) if e > 0.0 => Headroom::Multiple(e / z.abs()),
                    Some(_) => Headroom::Never,
                }
            }
        };
        let outside = points.iter().filter(|p| !p.growing && !p.inside).count();
        Ok(Overlay {
            scheme,
            points,
            limiting,
            headroom,
            outside,
        })
    }

    /// A Verlet-family scheme (r-RESPA with `substeps`) on the linearised
    /// x'' = A x + B v at step dt: the points are the eigenvalues of the
    /// first-order Jacobian [[0, I], [A, B]] times dt; the verdict and the
    /// headroom are the step matrix's.
    pub fn verlet(
        scheme: Scheme,
        sys: &SecondOrder,
        dt: f64,
        substeps: u32,
    ) -> Result<Overlay, String> {
        let zs: Vec<Complex> = first_order_eigenvalues(sys)?
            .into_iter()
            .map(|l| l.scale(dt))
            .collect();
        let spurious_now = spurious(scheme, sys, dt, substeps)?;
        let inside = spurious_now.is_empty();
        let points: Vec<Point> = zs.iter().map(|&z| point(z, inside)).collect();
        // A real z whose mirror -z grows belongs to a saddle of the flow
        // (x'' = +s^2 x), which Verlet follows: it does not limit dt.
        let mirrored = |p: &Point| {
            points
                .iter()
                .any(|q| q.growing && (q.z + p.z).abs() <= 1e-9 * p.z.abs())
        };
        let limiting = stiffest(&points, |p| !mirrored(p));
        let omega = omega(sys)?;
        let headroom = match (limiting, closed_form(scheme, sys, substeps), omega) {
            (None, _, _) => Headroom::Nothing,
            // Without velocity forces every mode obeys eq. 22: Omega dt <= 2
            // (r-RESPA without a split is M velocity Verlet steps of dt/M).
            (Some(_), Some(m), Some(w)) => Headroom::Multiple(2.0 * m / (w * dt)),
            (Some(_), Some(_), None) => Headroom::Unlimited,
            (Some(_), None, _) => {
                let guess = omega.map_or(1.0, |w| 2.0 / (w * dt));
                match edge_multiple(scheme, sys, (dt, substeps), guess, REACH_MULTIPLE)? {
                    Some(k) => Headroom::Multiple(k),
                    None => Headroom::Unlimited,
                }
            }
        };
        Ok(Overlay {
            scheme,
            points,
            limiting,
            headroom,
            outside: spurious_now.len(),
        })
    }

    /// The margin: |z_edge| - |z| of the limiting point, its signed
    /// distance to the region's boundary along its own ray (positive
    /// inside, 0 on the boundary, negative outside; -|z| where the region
    /// meets the ray only at 0). None when there is no such number, with why.
    pub fn margin(&self) -> Result<f64, &'static str> {
        let z = self.limiting.map_or(0.0, |k| self.points[k].z.abs());
        match self.headroom {
            Headroom::Multiple(k) => Ok(z * (k - 1.0)),
            Headroom::Never => Ok(-z),
            Headroom::Unlimited => Err(UNLIMITED),
            Headroom::Nothing => Err(NOTHING),
        }
    }

    /// The limiting z, and where its ray meets the region's edge (for the
    /// Verlet family: where it is when the system reaches its limit).
    pub fn edge_point(&self) -> Option<(Complex, Option<Complex>)> {
        let z = self.points[self.limiting?].z;
        let edge = match self.headroom {
            Headroom::Multiple(k) => Some(z.scale(k)),
            Headroom::Never => Some(Complex::ZERO),
            Headroom::Unlimited | Headroom::Nothing => None,
        };
        Some((z, edge))
    }

    /// The largest stable step for this state, dt times the headroom.
    pub fn edge_dt(&self, dt: f64) -> Option<f64> {
        match self.headroom {
            Headroom::Multiple(k) => Some(k * dt),
            Headroom::Never => Some(0.0),
            Headroom::Unlimited | Headroom::Nothing => None,
        }
    }

    /// |z| / |z_edge| of the limiting point (the margin's history is drawn
    /// as this ratio: above 1 is outside); infinite where the region meets
    /// its ray only at 0, 0 where it holds the whole ray.
    pub fn edge_ratio(&self) -> Option<f64> {
        match self.headroom {
            Headroom::Multiple(k) => Some(1.0 / k),
            Headroom::Unlimited => Some(0.0),
            Headroom::Never => Some(f64::INFINITY),
            Headroom::Nothing => None,
        }
    }
}

/// Why a margin is missing.
pub const UNLIMITED: &str =
    "none: the region holds the stiffest mode's whole ray (looked at up to |z| = 1000), so no step limit applies";
pub const NOTHING: &str =
    "none: every mode grows in the exact flow here (a saddle of the potential), so no step limit applies";

/// The steps per dt of a Verlet-family scheme whose limit is eq. 22's
/// Omega (dt / m) <= 2 on `sys`: 1, or r-RESPA's substeps without a split;
/// None where the step matrix must be asked (velocity forces, a split).
fn closed_form(scheme: Scheme, sys: &SecondOrder, substeps: u32) -> Option<f64> {
    if sys.b.iter().any(|b| *b != 0.0) {
        return None;
    }
    match (scheme, sys.fast) {
        (Scheme::Respa, None) => Some(substeps.max(1) as f64),
        (Scheme::Respa, Some(_)) => None,
        _ => Some(1.0),
    }
}

/// The point of largest |z| among those the flow does not amplify and
/// `counts` admits (zero points are no mode).
fn stiffest(points: &[Point], counts: impl Fn(&Point) -> bool) -> Option<usize> {
    points
        .iter()
        .enumerate()
        .filter(|(_, p)| !p.growing && p.z.abs() > 0.0 && counts(p))
        .max_by(|a, b| a.1.z.abs().total_cmp(&b.1.z.abs()))
        .map(|(k, _)| k)
}

/// The eigenvalues of [[0, I], [A, B]], the Jacobian of y' = (v, a(x, v)).
pub fn first_order_eigenvalues(sys: &SecondOrder) -> Result<Vec<Complex>, String> {
    let n = sys.n;
    let size = 2 * n;
    let mut j = vec![0.0; size * size];
    for i in 0..n {
        j[i * size + n + i] = 1.0;
        for k in 0..n {
            j[(n + i) * size + k] = sys.a[i * n + k];
            j[(n + i) * size + n + k] = sys.b[i * n + k];
        }
    }
    eigenvalues(Square { n: size, a: &j })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn explicit_euler_on_a_decay_and_an_oscillation() {
        // z = -1: inside, edge at -2, margin 1/2.
        let o = Overlay::first_order(Scheme::ExplicitEuler, &[Complex::real(-1.0)]).unwrap();
        assert!(o.points[0].inside);
        assert!((o.margin().unwrap() - 1.0).abs() < 1e-9);
        // +-0.1 i: the region touches the imaginary axis only at 0.
        let o = Overlay::first_order(
            Scheme::ExplicitEuler,
            &[Complex::new(0.0, 0.1), Complex::new(0.0, -0.1)],
        )
        .unwrap();
        assert_eq!(o.headroom, Headroom::Never);
        assert_eq!(o.outside, 2);
        assert!((o.margin().unwrap() + 0.1).abs() < 1e-15);
        // Kepler at perihelion: the saddle's contracting -1 is the stiffest
        // and fits (margin 1); the orbit's +-0.1 i never fit, counted apart.
        let zs = [-1.0, 1.0].map(Complex::real);
        let zs = [
            zs[0],
            zs[1],
            Complex::new(0.0, 0.1),
            Complex::new(0.0, -0.1),
        ];
        let o = Overlay::first_order(Scheme::ExplicitEuler, &zs).unwrap();
        assert_eq!((o.limiting, o.outside), (Some(0), 2));
        assert!((o.margin().unwrap() - 1.0).abs() < 1e-12);
        // Implicit Euler holds the whole negative axis; a growing point does not count.
        let o = Overlay::first_order(
            Scheme::ImplicitEuler,
            &[Complex::real(-50.0), Complex::real(3.0)],
        )
        .unwrap();
        assert_eq!((o.margin(), o.limiting), (Err(UNLIMITED), Some(0)));
        assert!(o.points[1].growing);
    }

    #[test]
    fn velocity_verlet_on_an_oscillator_and_a_saddle() {
        // x'' = -4 x: Omega = 2, at dt = 0.5 Omega dt = 1, so dt may double
        // (z = i, the edge at 2i: margin 1); eq. 22's closed form and the
        // step matrix's bisection agree.
        let (a, b) = ([-4.0], [0.0]);
        let sys = SecondOrder {
            n: 1,
            a: &a,
            b: &b,
            fast: None,
        };
        let o = Overlay::verlet(Scheme::VelocityVerlet, &sys, 0.5, 1).unwrap();
        assert!((o.margin().unwrap() - 1.0).abs() < 1e-12, "{o:?}");
        let k = edge_multiple(Scheme::VelocityVerlet, &sys, (0.5, 1), 1.0, 1e4).unwrap();
        assert!((k.unwrap() - 2.0).abs() < 1e-8, "{k:?}");
        let (z, edge) = o.edge_point().unwrap();
        assert!((z.abs() - 1.0).abs() < 1e-12 && (edge.unwrap().abs() - 2.0).abs() < 1e-7);
        // x'' = +x: the flow's own saddle, no limit.
        let (a, b) = ([1.0], [0.0]);
        let sys = SecondOrder {
            n: 1,
            a: &a,
            b: &b,
            fast: None,
        };
        let o = Overlay::verlet(Scheme::VelocityVerlet, &sys, 0.5, 1).unwrap();
        assert_eq!(o.headroom, Headroom::Nothing);
        assert_eq!(o.margin(), Err(NOTHING));
    }
}
