//! Eigenvalues of a small dense real matrix (the 2x2 and 4x4 Jacobians of
//! the integrators' problems, the Verlet family's step matrices, a pair's
//! 6x6 Hessian block): balanced (Parlett and Reinsch, Numer. Math. 1969),
//! reduced to upper Hessenberg form by Householder reflections, then the
//! implicit double-shift QR iteration of Francis (Golub and Van Loan,
//! "Matrix Computations", Alg. 7.5.1-7.5.2) with deflation. Only the
//! eigenvalues are kept, so the transformations touch the active block
//! alone.

use super::Complex;

/// A matrix row-major, n x n.
pub struct Square<'a> {
    pub n: usize,
    pub a: &'a [f64],
}

/// Iterations allowed per eigenvalue before the QR iteration gives up.
const ITERATIONS_PER_EIGENVALUE: usize = 40;

/// All n eigenvalues of `m` (complex ones in conjugate pairs), or why not
/// (a wrong size, a non-finite entry, no convergence).
pub fn eigenvalues(m: Square) -> Result<Vec<Complex>, String> {
    let n = m.n;
    if m.a.len() != n * n {
        return Err(format!("{} entries for a {n} x {n} matrix", m.a.len()));
    }
    if m.a.iter().any(|x| !x.is_finite()) {
        return Err("the matrix has a non-finite entry".into());
    }
    let mut h = m.a.to_vec();
    balance(&mut h, n);
    hessenberg(&mut h, n);
    hessenberg_eigenvalues(&mut h, n)
}

/// The largest modulus among the eigenvalues.
pub fn spectral_radius(m: Square) -> Result<f64, String> {
    Ok(eigenvalues(m)?
        .into_iter()
        .map(Complex::abs)
        .fold(0.0, f64::max))
}

/// Scales rows and columns by powers of two (exact) until each row and
/// column have similar norms: the eigenvalues are unchanged, and the
/// rounding errors of the QR iteration, relative to the matrix norm, now
/// relate to the size of the entries that matter.
fn balance(h: &mut [f64], n: usize) {
    let mut done = false;
    while !done {
        done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                c += h[j * n + i].abs();
                r += h[i * n + j].abs();
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            while c < 0.5 * r {
                f *= 2.0;
                c *= 4.0;
            }
            while c > 2.0 * r {
                f *= 0.5;
                c *= 0.25;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                for j in 0..n {
                    h[i * n + j] /= f;
                    h[j * n + i] *= f;
                }
            }
        }
    }
}

/// A Householder reflector I - beta v v^T mapping `x` to a multiple of e1
/// (beta = 0 when x is already zero).
fn reflector(x: &[f64]) -> (Vec<f64>, f64) {
    let scale: f64 = x.iter().map(|v| v.abs()).sum();
    if scale == 0.0 {
        return (x.to_vec(), 0.0);
    }
    let mut v: Vec<f64> = x.iter().map(|v| v / scale).collect();
    let norm = libm::sqrt(v.iter().map(|a| a * a).sum());
    let alpha = if v[0] >= 0.0 { -norm } else { norm };
    v[0] -= alpha;
    let vv: f64 = v.iter().map(|a| a * a).sum();
    (v, if vv == 0.0 { 0.0 } else { 2.0 / vv })
}

/// H = P H P on rows/columns `at..at + v.len()`, with P = I - beta v v^T,
/// applied from the left to columns `cols` and from the right to rows `rows`.
fn reflect(
    h: &mut [f64],
    n: usize,
    (v, beta): (&[f64], f64),
    at: usize,
    cols: std::ops::RangeInclusive<usize>,
    rows: std::ops::RangeInclusive<usize>,
) {
    if beta == 0.0 {
        return;
    }
    for j in cols {
        let d = beta
            * (0..v.len())
                .map(|k| v[k] * h[(at + k) * n + j])
                .sum::<f64>();
        (0..v.len()).for_each(|k| h[(at + k) * n + j] -= d * v[k]);
    }
    for i in rows {
        let d = beta * (0..v.len()).map(|k| h[i * n + at + k] * v[k]).sum::<f64>();
        (0..v.len()).for_each(|k| h[i * n + at + k] -= d * v[k]);
    }
}

/// Upper Hessenberg form by n - 2 Householder similarity transforms.
fn hessenberg(h: &mut [f64], n: usize) {
    for k in 0..n.saturating_sub(2) {
        let x: Vec<f64> = (k + 1..n).map(|i| h[i * n + k]).collect();
        let (v, beta) = reflector(&x);
        reflect(h, n, (&v, beta), k + 1, k..=n - 1, 0..=n - 1);
        (k + 2..n).for_each(|i| h[i * n + k] = 0.0);
    }
}

/// The eigenvalues of an upper Hessenberg matrix, deflating from the
/// bottom: a negligible subdiagonal entry splits off a 1x1 or 2x2 block.
fn hessenberg_eigenvalues(h: &mut [f64], n: usize) -> Result<Vec<Complex>, String> {
    let norm = h.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let mut out = Vec::with_capacity(n);
    let mut end = n; // the active block is rows and columns lo..end
    let mut iterations = 0;
    while end > 0 {
        let hi = end - 1;
        let lo = (1..=hi)
            .rev()
            .find(|&l| {
                let near = h[(l - 1) * n + l - 1].abs() + h[l * n + l].abs();
                let near = if near == 0.0 { norm } else { near };
                h[l * n + l - 1].abs() <= f64::EPSILON * near
            })
            .unwrap_or(0);
        if lo > 0 {
            h[lo * n + lo - 1] = 0.0;
        }
        if lo == hi {
            out.push(Complex::real(h[hi * n + hi]));
            end -= 1;
            iterations = 0;
        } else if lo + 1 == hi {
            let at = |i: usize, j: usize| h[i * n + j];
            out.extend(block_eigenvalues(
                at(lo, lo),
                at(lo, hi),
                at(hi, lo),
                at(hi, hi),
            ));
            end -= 2;
            iterations = 0;
        } else {
            iterations += 1;
            if iterations > ITERATIONS_PER_EIGENVALUE {
                return Err(format!(
                    "the QR iteration did not converge in {ITERATIONS_PER_EIGENVALUE} steps"
                ));
            }
            francis_step(h, n, (lo, hi), iterations % 10 == 0);
        }
    }
    Ok(out)
}

/// The eigenvalues of [[a, b], [c, d]], without cancellation in the real case.
fn block_eigenvalues(a: f64, b: f64, c: f64, d: f64) -> [Complex; 2] {
    let half = 0.5 * (a + d);
    let p = 0.5 * (a - d);
    let disc = p * p + b * c;
    if disc >= 0.0 {
        let root = libm::sqrt(disc);
        let big = half + if half >= 0.0 { root } else { -root };
        let det = a * d - b * c;
        let small = if big == 0.0 { half - root } else { det / big };
        [Complex::real(big), Complex::real(small)]
    } else {
        let im = libm::sqrt(-disc);
        [Complex::new(half, im), Complex::new(half, -im)]
    }
}

/// One implicit double-shift QR step on the unreduced block lo..=hi
/// (at least 3 x 3): the shifts are the trailing 2x2 block's eigenvalues,
/// or an exceptional pair after repeated steps without deflation.
fn francis_step(h: &mut [f64], n: usize, (lo, hi): (usize, usize), exceptional: bool) {
    let at = |h: &[f64], i: usize, j: usize| h[i * n + j];
    let (s, t) = if exceptional {
        let w = at(h, hi, hi - 1).abs() + at(h, hi - 1, hi - 2).abs();
        let d = 0.75 * w + at(h, hi, hi);
        (2.0 * d, d * d + 0.4375 * w * w)
    } else {
        let (a, b) = (at(h, hi - 1, hi - 1), at(h, hi - 1, hi));
        let (c, d) = (at(h, hi, hi - 1), at(h, hi, hi));
        (a + d, a * d - b * c)
    };
    // The first column of (H - s1)(H - s2) = H^2 - s H + t.
    let (h00, h01, h10, h11) = (
        at(h, lo, lo),
        at(h, lo, lo + 1),
        at(h, lo + 1, lo),
        at(h, lo + 1, lo + 1),
    );
    let mut x = h00 * h00 + h01 * h10 - s * h00 + t;
    let mut y = h10 * (h00 + h11 - s);
    let mut z = h10 * at(h, lo + 2, lo + 1);
    for k in lo..=hi - 2 {
        let (v, beta) = reflector(&[x, y, z]);
        let from = if k > lo { k - 1 } else { lo };
        reflect(h, n, (&v, beta), k, from..=hi, lo..=(k + 3).min(hi));
        if k > lo {
            h[(k + 1) * n + k - 1] = 0.0;
            h[(k + 2) * n + k - 1] = 0.0;
        }
        x = at(h, k + 1, k);
        y = at(h, k + 2, k);
        if k + 3 <= hi {
            z = at(h, k + 3, k);
        }
    }
    let (v, beta) = reflector(&[x, y]);
    reflect(h, n, (&v, beta), hi - 1, hi - 2..=hi, lo..=hi);
    h[hi * n + hi - 2] = 0.0;
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut v: Vec<Complex>) -> Vec<Complex> {
        v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        v
    }

    fn close(got: &[Complex], want: &[Complex], tol: f64) {
        let (got, want) = (sorted(got.to_vec()), sorted(want.to_vec()));
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (*g - *w).abs() <= tol * w.abs().max(1.0),
                "{got:?} against {want:?}"
            );
        }
    }

    /// The companion matrix of the monic polynomial with these roots.
    fn companion(roots: &[Complex]) -> Vec<f64> {
        let mut c = vec![Complex::ONE];
        for r in roots {
            let mut next = vec![Complex::ZERO; c.len() + 1];
            for (i, ci) in c.iter().enumerate() {
                next[i + 1] = next[i + 1] + *ci;
                next[i] = next[i] - *ci * *r;
            }
            c = next;
        }
        let n = roots.len();
        let mut a = vec![0.0; n * n];
        for i in 1..n {
            a[i * n + i - 1] = 1.0;
        }
        for i in 0..n {
            a[i * n + n - 1] = -c[i].re;
        }
        a
    }

    #[test]
    fn companion_matrices_give_back_their_roots() {
        let cases: Vec<Vec<Complex>> = vec![
            vec![1.0, 2.0, 3.0, 4.0]
                .into_iter()
                .map(Complex::real)
                .collect(),
            vec![
                Complex::new(0.0, 1.0),
                Complex::new(0.0, -1.0),
                Complex::real(-3.0),
            ],
            vec![
                Complex::new(-0.5, 7.0),
                Complex::new(-0.5, -7.0),
                Complex::new(2.0, 0.1),
                Complex::new(2.0, -0.1),
                Complex::real(-1e3),
                Complex::real(1e-3),
            ],
        ];
        for roots in cases {
            let a = companion(&roots);
            let got = eigenvalues(Square {
                n: roots.len(),
                a: &a,
            })
            .unwrap();
            close(&got, &roots, 1e-9);
        }
    }

    #[test]
    fn a_rotation_a_triangle_and_a_stiff_oscillator() {
        let rot = [0.0, -1.0, 1.0, 0.0];
        close(
            &eigenvalues(Square { n: 2, a: &rot }).unwrap(),
            &[Complex::I, -Complex::I],
            1e-15,
        );
        let tri = [1.0, 5.0, -3.0, 0.0, -2.0, 7.0, 0.0, 0.0, 4.0];
        let want: Vec<Complex> = [1.0, -2.0, 4.0].map(Complex::real).to_vec();
        close(
            &eigenvalues(Square { n: 3, a: &tri }).unwrap(),
            &want,
            1e-14,
        );
        // y' = (v, -w^2 x): +-i w, even at w = 1e4 against the unit entry.
        let w = 1e4;
        let osc = [0.0, 1.0, -w * w, 0.0];
        let got = eigenvalues(Square { n: 2, a: &osc }).unwrap();
        close(&got, &[Complex::new(0.0, w), Complex::new(0.0, -w)], 1e-14);
    }

    #[test]
    fn a_random_matrix_keeps_its_trace_and_the_trace_of_its_square() {
        let mut seed = 12345_u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let n = 7;
        let a: Vec<f64> = (0..n * n).map(|_| next()).collect();
        let l = eigenvalues(Square { n, a: &a }).unwrap();
        let trace: f64 = (0..n).map(|i| a[i * n + i]).sum();
        let trace2: f64 = (0..n)
            .flat_map(|i| (0..n).map(move |k| (i, k)))
            .map(|(i, k)| a[i * n + k] * a[k * n + i])
            .sum();
        let sum = l.iter().fold(Complex::ZERO, |s, x| s + *x);
        let sum2 = l.iter().fold(Complex::ZERO, |s, x| s + *x * *x);
        assert!(
            (sum.re - trace).abs() < 1e-12 && sum.im.abs() < 1e-12,
            "{sum:?} {trace}"
        );
        assert!(
            (sum2.re - trace2).abs() < 1e-12 && sum2.im.abs() < 1e-12,
            "{sum2:?} {trace2}"
        );
    }

    #[test]
    fn bad_input_is_refused() {
        assert!(eigenvalues(Square {
            n: 2,
            a: &[1.0, 2.0, 3.0]
        })
        .is_err());
        assert!(eigenvalues(Square {
            n: 1,
            a: &[f64::NAN]
        })
        .is_err());
        assert_eq!(eigenvalues(Square { n: 0, a: &[] }).unwrap(), vec![]);
    }
}
