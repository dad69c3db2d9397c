//! Dense linear solves for the small systems of Newton's method.

/// Solves A x = b in place (A row-major n x n, overwritten by its LU
/// factors; b becomes x) by Gaussian elimination with partial pivoting.
/// Returns false if A is singular to working precision.
pub fn solve_in_place(a: &mut [f64], b: &mut [f64]) -> bool {
    let n = b.len();
    debug_assert_eq!(a.len(), n * n);
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))
            .unwrap_or(col);
        let scale = a[pivot * n + col].abs();
        if scale == 0.0 || !scale.is_finite() {
            return false;
        }
        if pivot != col {
            for k in 0..n {
                a.swap(col * n + k, pivot * n + k);
            }
            b.swap(col, pivot);
        }
        let d = a[col * n + col];
        for row in col + 1..n {
            let m = a[row * n + col] / d;
            if m != 0.0 {
                for k in col..n {
                    a[row * n + k] -= m * a[col * n + k];
                }
                b[row] -= m * b[col];
            }
        }
    }
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| a[row * n + k] * b[k]).sum();
        b[row] = (b[row] - s) / a[row * n + row];
    }
    true
}

#[cfg(test)]
mod tests {
    #[test]
    fn solves_a_system_that_needs_pivoting() {
        let mut a = vec![0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 2.0, 0.0, 3.0];
        let x = [1.0, -2.0, 0.5];
        let mut b = vec![2.0 * x[1] + x[2], x[0] + x[1], 2.0 * x[0] + 3.0 * x[2]];
        assert!(super::solve_in_place(&mut a, &mut b));
        for (g, w) in b.iter().zip(x) {
            assert!((g - w).abs() < 1e-14);
        }
        let mut singular = vec![1.0, 2.0, 2.0, 4.0];
        assert!(!super::solve_in_place(&mut singular, &mut [1.0, 1.0]));
    }
}
