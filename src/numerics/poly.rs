//! Polynomials with real coefficients, and the roots of complex polynomials.

use super::Complex;

/// A polynomial with real coefficients, lowest degree first:
/// `c[0] + c[1] x + c[2] x^2 + ...`.
#[derive(Clone, Debug, PartialEq)]
pub struct Poly(pub Vec<f64>);

impl Poly {
    pub fn constant(c: f64) -> Self {
        Poly(vec![c])
    }

    /// The monomial `c x^k`.
    pub fn monomial(c: f64, k: usize) -> Self {
        let mut v = vec![0.0; k + 1];
        v[k] = c;
        Poly(v)
    }

    pub fn degree(&self) -> usize {
        self.0.iter().rposition(|&c| c != 0.0).unwrap_or(0)
    }

    pub fn add(&self, o: &Poly) -> Poly {
        let n = self.0.len().max(o.0.len());
        let at = |p: &Poly, i: usize| p.0.get(i).copied().unwrap_or(0.0);
        Poly((0..n).map(|i| at(self, i) + at(o, i)).collect())
    }

    pub fn scale(&self, s: f64) -> Poly {
        Poly(self.0.iter().map(|c| c * s).collect())
    }

    pub fn mul(&self, o: &Poly) -> Poly {
        let mut v = vec![0.0; self.0.len() + o.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                v[i + j] += a * b;
            }
        }
        Poly(v)
    }

    /// Horner evaluation at a complex point.
    pub fn eval(&self, x: Complex) -> Complex {
        self.0
            .iter()
            .rev()
            .fold(Complex::ZERO, |acc, &c| acc * x + Complex::real(c))
    }
}

/// Evaluates a polynomial with complex coefficients (lowest degree first).
pub fn eval_complex(coeffs: &[Complex], x: Complex) -> Complex {
    coeffs
        .iter()
        .rev()
        .fold(Complex::ZERO, |acc, &c| acc * x + c)
}

/// All roots of `c[0] + c[1] x + ... + c[n] x^n`, with multiplicity.
///
/// Leading zero coefficients are dropped first (the degree falls). Degrees 1
/// and 2 use closed forms (the quadratic in its cancellation-free form);
/// higher degrees use the Aberth-Ehrlich iteration, which converges cubically
/// to simple roots from a circle of starting points. `warm` may supply
/// starting guesses (e.g. the roots at a nearby parameter), which keeps the
/// order of the roots continuous along a curve.
pub fn roots(coeffs: &[Complex], warm: Option<&[Complex]>) -> Vec<Complex> {
    let n = coeffs.iter().rposition(|c| c.abs() != 0.0).unwrap_or(0);
    let c = &coeffs[..=n];
    match n {
        0 => Vec::new(),
        1 => vec![-c[0] / c[1]],
        2 => quadratic_roots(c[0], c[1], c[2]),
        _ => aberth(c, warm),
    }
}

/// Roots of `a0 + a1 x + a2 x^2` without catastrophic cancellation.
fn quadratic_roots(a0: Complex, a1: Complex, a2: Complex) -> Vec<Complex> {
    let disc = (a1 * a1 - Complex::real(4.0) * a2 * a0).sqrt();
    // Pick the sign that adds magnitudes: q = -(a1 + sign * disc) / 2.
    let plus = a1 + disc;
    let minus = a1 - disc;
    let q = if plus.abs() >= minus.abs() {
        plus
    } else {
        minus
    }
    .scale(-0.5);
    if q.abs() == 0.0 {
        return vec![Complex::ZERO, Complex::ZERO];
    }
    vec![q / a2, a0 / q]
}

fn aberth(c: &[Complex], warm: Option<&[Complex]>) -> Vec<Complex> {
    let n = c.len() - 1;
    let deriv: Vec<Complex> = (1..=n).map(|k| c[k].scale(k as f64)).collect();
    let mut z: Vec<Complex> = match warm {
        Some(w) if w.len() == n => w.to_vec(),
        _ => initial_circle(c),
    };
    for _ in 0..200 {
        let mut largest_step: f64 = 0.0;
        for i in 0..n {
            let p = eval_complex(c, z[i]);
            if p.abs() == 0.0 {
                continue;
            }
            let ratio = p / eval_complex(&deriv, z[i]);
            let repulsion = (0..n)
                .filter(|&j| j != i)
                .fold(Complex::ZERO, |acc, j| acc + Complex::ONE / (z[i] - z[j]));
            let step = ratio / (Complex::ONE - ratio * repulsion);
            if step.is_finite() {
                z[i] = z[i] - step;
                largest_step = largest_step.max(step.abs() / z[i].abs().max(1.0));
            }
        }
        if largest_step < 1e-15 {
            break;
        }
    }
    z
}

/// Starting points on a circle of the Cauchy-bound radius, rotated off the
/// real axis so that conjugate pairs separate.
fn initial_circle(c: &[Complex]) -> Vec<Complex> {
    let n = c.len() - 1;
    let lead = c[n].abs();
    let radius = c[..n]
        .iter()
        .map(|a| a.abs() / lead)
        .fold(0.0_f64, f64::max)
        .max(1e-3);
    (0..n)
        .map(|k| Complex::cis(2.0 * std::f64::consts::PI * k as f64 / n as f64 + 0.4).scale(radius))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_from_roots(rs: &[Complex]) -> Vec<Complex> {
        let mut c = vec![Complex::ONE];
        for &r in rs {
            let mut next = vec![Complex::ZERO; c.len() + 1];
            for (k, &a) in c.iter().enumerate() {
                next[k + 1] = next[k + 1] + a;
                next[k] = next[k] - a * r;
            }
            c = next;
        }
        c
    }

    #[test]
    fn roots_are_recovered_for_every_degree() {
        let want = [
            Complex::new(-2.5, 0.0),
            Complex::new(0.3, 1.2),
            Complex::new(0.3, -1.2),
            Complex::new(1.0, 0.0),
            Complex::new(-0.7, 0.1),
        ];
        for n in 1..=want.len() {
            let got = roots(&poly_from_roots(&want[..n]), None);
            assert_eq!(got.len(), n);
            for w in &want[..n] {
                let nearest = got.iter().map(|g| (*g - *w).abs()).fold(f64::MAX, f64::min);
                assert!(
                    nearest < 1e-12,
                    "degree {n}: root {w:?} not found in {got:?}"
                );
            }
        }
    }

    #[test]
    fn quadratic_has_no_cancellation_for_small_roots() {
        // x^2 - 1e8 x + 1 has roots 1e8 and 1e-8: the naive formula loses the small one.
        let got = roots(&[Complex::ONE, Complex::real(-1e8), Complex::ONE], None);
        let small = got.iter().map(|r| r.abs()).fold(f64::MAX, f64::min);
        assert!((small - 1e-8).abs() < 1e-22, "small root {small}");
    }

    #[test]
    fn polynomial_arithmetic() {
        let p = Poly(vec![1.0, 1.0]).mul(&Poly(vec![-1.0, 1.0]));
        assert_eq!(p, Poly(vec![-1.0, 0.0, 1.0]));
        assert_eq!(p.add(&Poly::monomial(2.0, 3)).degree(), 3);
        assert_eq!(p.eval(Complex::I), Complex::real(-2.0));
    }
}
