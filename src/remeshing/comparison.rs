//! Beale's method against remeshing (notes sec.2.3.1): one set of
//! distorted 1-D particles carried to a regular set twice, by Beale's
//! iteration (strengths that reproduce the smoothed field at the new
//! points) and by remeshing with a kernel (eq. 49). Beale's converges
//! slowly and does not conserve sum Gamma, the notes' reasons to prefer
//! remeshing.

use super::beale::{beale_1d, BealeResult};
use super::{remesh_1d, Grid};
use crate::kernels::{Convention, Kernel, Mollifier};

/// Particles on [-4, 4] with spacing h.
const H: f64 = 0.1;
const NODES: usize = 81;
const ORIGIN: f64 = -4.0;
/// Each old particle sits this many h off its node.
const DISTORTION: f64 = 0.35;
/// Beale stops here or at the iteration cap.
const TOLERANCE: f64 = 1e-12;

pub struct Comparison {
    /// The distorted particles (x, Gamma).
    pub old: Vec<(f64, f64)>,
    pub new_x: Vec<f64>,
    pub eps: f64,
    pub beale: BealeResult,
    /// Strengths at the new points by remeshing.
    pub remeshed: Vec<f64>,
    /// The smoothed field of the old particles at the new points, and those
    /// of Beale's and of the remeshed strengths.
    pub target: Vec<f64>,
    pub beale_field: Vec<f64>,
    pub remesh_field: Vec<f64>,
}

fn smoothed(particles: &[(f64, f64)], at: &[f64], eps: f64) -> Vec<f64> {
    at.iter()
        .map(|&x| {
            particles
                .iter()
                .map(|&(xq, g)| {
                    g * Mollifier::Gaussian.zeta_eps((x - xq).abs(), eps, 1, Convention::Notes)
                })
                .sum()
        })
        .collect()
}

impl Comparison {
    /// eps = overlap h; Beale runs at most `cap` iterations.
    pub fn new(kernel: Kernel, overlap: f64, cap: u32) -> Self {
        let grid = Grid {
            n: NODES,
            h: H,
            origin: ORIGIN,
            periodic: false,
        };
        let new_x: Vec<f64> = (0..NODES).map(|p| grid.node(p)).collect();
        let moved: Vec<f64> = new_x
            .iter()
            .enumerate()
            .map(|(q, &x)| x + DISTORTION * H * libm::sin(2.3 * q as f64 + 0.5))
            .collect();
        // Each carries u(x) = exp(-x^2) times its own volume, half the gap
        // to its two neighbours, so the distorted set still represents u.
        let old: Vec<(f64, f64)> = (0..NODES)
            .map(|q| {
                let left = if q > 0 { moved[q - 1] } else { moved[q] - H };
                let right = if q + 1 < NODES {
                    moved[q + 1]
                } else {
                    moved[q] + H
                };
                let x = moved[q];
                (x, libm::exp(-x * x) * 0.5 * (right - left))
            })
            .collect();
        let eps = overlap * H;
        let beale = beale_1d(
            &old,
            &new_x,
            H,
            (Mollifier::Gaussian, eps, Convention::Notes),
            (TOLERANCE, cap),
        );
        let remeshed = remesh_1d(kernel, grid, &old);
        let at_new = |strengths: &[f64]| -> Vec<(f64, f64)> {
            new_x
                .iter()
                .copied()
                .zip(strengths.iter().copied())
                .collect()
        };
        let target = smoothed(&old, &new_x, eps);
        let beale_field = smoothed(&at_new(&beale.strengths), &new_x, eps);
        let remesh_field = smoothed(&at_new(&remeshed), &new_x, eps);
        Comparison {
            old,
            new_x,
            eps,
            beale,
            remeshed,
            target,
            beale_field,
            remesh_field,
        }
    }

    fn mass(strengths: impl Iterator<Item = f64>) -> f64 {
        strengths.sum()
    }

    /// |sum Gamma_new - sum Gamma_old| / sum Gamma_old.
    pub fn mass_change(&self, strengths: &[f64]) -> f64 {
        let before = Self::mass(self.old.iter().map(|p| p.1));
        (Self::mass(strengths.iter().copied()) - before).abs() / before
    }

    /// max_p |field(x_p) - target(x_p)|.
    pub fn field_error(&self, field: &[f64]) -> f64 {
        field
            .iter()
            .zip(&self.target)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
}
