//! Newton's equations linearised at a state (notes ch.1 sec.5.0.1: "the
//! first order behavior of the propagation of the error ... corresponds to
//! the homogeneous part of the equation"): x'' = a(x, v, t) becomes
//! d(dx)'' = A dx + B dv with A = da/dx and B = da/dv, and the first-order
//! system y = (x, v) has the Jacobian J = [[0, I], [A, B]], whose
//! eigenvalues times dt are the z each scheme's region must hold.
//!
//! A and B are the problem's own analytic Jacobian (every problem here has
//! one; the test compares it with central differences of the force). The
//! fast part of a split force (r-RESPA's) has no analytic Jacobian in the
//! `Split` trait, so it is differenced.

use crate::integrators::Problem;
use crate::integrators::Scheme;
use crate::numerics::Complex;
use crate::stability::characteristic;
use crate::stability::overlay::{first_order_eigenvalues, Overlay};
use crate::stability::verlet::SecondOrder;

#[derive(Clone, Debug, PartialEq)]
pub struct Linearisation {
    pub n: usize,
    /// da/dx and da/dv, row-major n x n.
    pub da_dx: Vec<f64>,
    pub da_dv: Vec<f64>,
    /// The fast force's (da/dx, da/dv), if the problem splits.
    pub fast: Option<(Vec<f64>, Vec<f64>)>,
}

/// The linearisation of `p` at (x, v, t).
pub fn linearise(p: &dyn Problem, x: &[f64], v: &[f64], t: f64) -> Linearisation {
    let n = x.len();
    let (mut da_dx, mut da_dv) = (vec![0.0; n * n], vec![0.0; n * n]);
    p.jacobian(x, v, t, &mut da_dx, &mut da_dv);
    let fast = p.split().map(|s| {
        differences(
            &|x: &[f64], v: &[f64], out: &mut [f64]| {
                out.fill(0.0);
                s.accumulate_fast(x, v, t, 1.0, out);
            },
            x,
            v,
        )
    });
    Linearisation {
        n,
        da_dx,
        da_dv,
        fast,
    }
}

type Force<'a> = &'a dyn Fn(&[f64], &[f64], &mut [f64]);

/// (da/dx, da/dv) of `a` at (x, v) by central differences, each step
/// 1e-6 of the coordinate's size (at least 1e-6).
pub fn differences(a: Force, x: &[f64], v: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
    let mut column = |which: usize, j: usize, out: &mut Vec<f64>| {
        let (mut xp, mut vp) = (x.to_vec(), v.to_vec());
        let base = if which == 0 { x[j] } else { v[j] };
        let h = 1e-6 * base.abs().max(1.0);
        let probe = |xp: &mut Vec<f64>, vp: &mut Vec<f64>, to: f64| {
            if which == 0 {
                xp[j] = to;
            } else {
                vp[j] = to;
            }
        };
        probe(&mut xp, &mut vp, base + h);
        a(&xp, &vp, &mut plus);
        probe(&mut xp, &mut vp, base - h);
        a(&xp, &vp, &mut minus);
        for i in 0..n {
            out[i * n + j] = (plus[i] - minus[i]) / (2.0 * h);
        }
    };
    let (mut dx, mut dv) = (vec![0.0; n * n], vec![0.0; n * n]);
    for j in 0..n {
        column(0, j, &mut dx);
        column(1, j, &mut dv);
    }
    (dx, dv)
}

/// (da/dx, da/dv) of the problem's whole force by central differences.
pub fn differenced(p: &dyn Problem, x: &[f64], v: &[f64], t: f64) -> (Vec<f64>, Vec<f64>) {
    differences(
        &|x: &[f64], v: &[f64], out: &mut [f64]| p.acceleration(x, v, t, out),
        x,
        v,
    )
}

impl Linearisation {
    /// The view the Verlet family's step matrices take.
    pub fn second_order(&self) -> SecondOrder<'_> {
        SecondOrder {
            n: self.n,
            a: &self.da_dx,
            b: &self.da_dv,
            fast: self
                .fast
                .as_ref()
                .map(|(a, b)| (a.as_slice(), b.as_slice())),
        }
    }

    /// The eigenvalues of J = [[0, I], [A, B]].
    pub fn eigenvalues(&self) -> Result<Vec<Complex>, String> {
        first_order_eigenvalues(&self.second_order())
    }

    /// The system's z = lambda dt on the region of `scheme` (r-RESPA with
    /// `substeps`): its own region for a scheme of first-order form, the
    /// step matrix for the Verlet family.
    pub fn overlay(&self, scheme: Scheme, dt: f64, substeps: u32) -> Result<Overlay, String> {
        if characteristic(scheme).is_none() {
            return Overlay::verlet(scheme, &self.second_order(), dt, substeps);
        }
        let zs: Vec<Complex> = self
            .eigenvalues()?
            .into_iter()
            .map(|l| l.scale(dt))
            .collect();
        Overlay::first_order(scheme, &zs)
    }
}

/// A scheme's overlay along a run: recomputed at each state, but kept
/// while the linearisation and dt do not change (a linear problem's
/// Jacobian is the same at every state, so its overlay is found once).
pub struct Watch {
    pub scheme: Scheme,
    substeps: u32,
    last: Option<(Linearisation, f64)>,
    pub now: Result<Overlay, String>,
}

impl Watch {
    pub fn new(scheme: Scheme, substeps: u32) -> Self {
        Watch {
            scheme,
            substeps,
            last: None,
            now: Err("not looked at yet".into()),
        }
    }

    /// The overlay at (x, v, t) with step dt; a state that is no longer
    /// finite has none.
    pub fn at(
        &mut self,
        p: &dyn Problem,
        (x, v, t): (&[f64], &[f64], f64),
        dt: f64,
    ) -> &Result<Overlay, String> {
        if x.iter().chain(v).any(|y| !y.is_finite()) {
            self.last = None;
            self.now = Err("none: the state is no longer finite".into());
            return &self.now;
        }
        let l = linearise(p, x, v, t);
        if self.last.as_ref() != Some(&(l.clone(), dt)) {
            self.now = l.overlay(self.scheme, dt, self.substeps);
            self.last = Some((l, dt));
        }
        &self.now
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::*;

    /// Every problem's analytic Jacobian against central differences, at
    /// its start and at a second state.
    #[test]
    fn every_analytic_jacobian_is_the_derivative_of_its_force() {
        let problems: Vec<Box<dyn TestProblem>> = vec![
            Box::new(Oscillator { omega: 3.0 }),
            Box::new(Pendulum { amplitude: 2.5 }),
            Box::new(Kepler { eccentricity: 0.7 }),
            Box::new(LjDimer { energy: 2.0 }),
            Box::new(DampedOscillator {
                omega: 2.0,
                gamma: 0.3,
            }),
            Box::new(StiffPair { stiffness: 1e3 }),
        ];
        for p in &problems {
            let (x0, v0) = p.initial();
            let x1: Vec<f64> = x0.iter().map(|x| 0.93 * x + 0.05).collect();
            let v1: Vec<f64> = v0.iter().map(|v| 1.1 * v - 0.2).collect();
            for (x, v) in [(&x0, &v0), (&x1, &v1)] {
                let l = linearise(p.as_ref(), x, v, 0.0);
                let (dx, dv) = differenced(p.as_ref(), x, v, 0.0);
                let scale = l
                    .da_dx
                    .iter()
                    .chain(&l.da_dv)
                    .fold(1.0_f64, |m, a| m.max(a.abs()));
                for (got, want) in l.da_dx.iter().zip(&dx).chain(l.da_dv.iter().zip(&dv)) {
                    assert!(
                        (got - want).abs() < 1e-6 * scale,
                        "{got} against {want} ({x:?})"
                    );
                }
            }
        }
    }

    #[test]
    fn the_stiff_pairs_eigenvalues_are_its_rates() {
        let p = StiffPair { stiffness: 1e4 };
        let (x, v) = p.initial();
        let got = linearise(&p, &x, &v, 0.0).eigenvalues().unwrap();
        for want in p.rates().unwrap() {
            let near = got
                .iter()
                .map(|g| (*g - want).abs())
                .fold(f64::INFINITY, f64::min);
            assert!(near < 1e-10 * want.abs(), "{want:?} not in {got:?}");
        }
    }
}
