//! The iteration matrix itself (notes ch.2 sec.4.2), for small meshes: the
//! matrices A (the 5-point Laplacian), B (the splitting's easy part) and
//! M = I - B^{-1} A as dense arrays, M read off a sweep (column k is one
//! sweep of the unit error e_k with f = 0), and its spectral radius.

use super::mesh::{Field, Mesh};
use super::operator::Work;
use super::relaxation::{Ordering, Relaxation};

/// A dense square matrix, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Dense {
    pub size: usize,
    pub values: Vec<f64>,
}

impl Dense {
    pub fn zeros(size: usize) -> Dense {
        Dense {
            size,
            values: vec![0.0; size * size],
        }
    }
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.values[i * self.size + j]
    }
    pub fn product(&self, other: &Dense) -> Dense {
        let n = self.size;
        let mut out = Dense::zeros(n);
        for i in 0..n {
            for k in 0..n {
                let a = self.values[i * n + k];
                if a != 0.0 {
                    for j in 0..n {
                        out.values[i * n + j] += a * other.values[k * n + j];
                    }
                }
            }
        }
        out
    }
}

/// The unknowns' order index of (i, j): x fastest.
fn unknown(mesh: &Mesh, i: usize, j: usize) -> usize {
    j * mesh.n + i
}

/// The matrix of Delta_h (times h^2: -4 on the diagonal, 1 per neighbour)
/// on a Dirichlet or periodic mesh.
pub fn laplacian_matrix(mesh: &Mesh) -> Dense {
    let n = mesh.n;
    let mut a = Dense::zeros(n * n);
    let periodic = mesh.boundary == super::mesh::Boundary::Periodic;
    for j in 0..n {
        for i in 0..n {
            let row = unknown(mesh, i, j);
            a.values[row * n * n + row] -= 4.0;
            let neighbours = [
                (i as isize - 1, j as isize),
                (i as isize + 1, j as isize),
                (i as isize, j as isize - 1),
                (i as isize, j as isize + 1),
            ];
            for (a_i, a_j) in neighbours {
                let wrap = |v: isize| {
                    if periodic {
                        Some(v.rem_euclid(n as isize) as usize)
                    } else {
                        (0..n as isize).contains(&v).then_some(v as usize)
                    }
                };
                if let (Some(ii), Some(jj)) = (wrap(a_i), wrap(a_j)) {
                    a.values[row * n * n + unknown(mesh, ii, jj)] += 1.0;
                }
            }
        }
    }
    a
}

/// The rank of each unknown in the relaxation's visiting order.
fn visit_rank(mesh: &Mesh, ordering: Ordering) -> Vec<usize> {
    let n = mesh.n;
    let mut rank = vec![0; n * n];
    let mut next = 0;
    let colours: &[usize] = match ordering {
        Ordering::Lexicographic => &[2],
        Ordering::RedBlack => &[0, 1],
    };
    for &c in colours {
        for j in 0..n {
            for i in 0..n {
                if c == 2 || (i + j) % 2 == c {
                    rank[unknown(mesh, i, j)] = next;
                    next += 1;
                }
            }
        }
    }
    rank
}

/// B of the splitting A = B + R (times h^2, as A): diag(A)/omega for
/// Jacobi; (diag(A) + omega L(A))/omega for SOR, L the part of A below the
/// diagonal in the visiting order.
pub fn splitting_matrix(relaxation: &Relaxation, mesh: &Mesh) -> Dense {
    let a = laplacian_matrix(mesh);
    let size = a.size;
    let mut b = Dense::zeros(size);
    let (omega, rank) = match *relaxation {
        Relaxation::Jacobi { omega } => (omega, None),
        Relaxation::Sor { omega, ordering } => (omega, Some(visit_rank(mesh, ordering))),
    };
    for r in 0..size {
        b.values[r * size + r] = a.get(r, r) / omega;
        if let Some(rank) = &rank {
            for c in 0..size {
                if rank[c] < rank[r] {
                    b.values[r * size + c] = a.get(r, c);
                }
            }
        }
    }
    b
}

/// M read off the sweep: column k is one sweep applied to the unit error
/// e_k with f = 0.
pub fn iteration_matrix(relaxation: &Relaxation, mesh: &Mesh) -> Dense {
    let size = mesh.unknowns();
    let mut m = Dense::zeros(size);
    let zero = Field::zeros(*mesh);
    let mut scratch = Field::zeros(*mesh);
    let mut e = vec![0.0; size];
    for k in 0..size {
        e.fill(0.0);
        e[k] = 1.0;
        let mut u = Field::zeros(*mesh);
        u.set_interior(&e);
        relaxation.sweep(&mut u, &zero, &mut scratch, &mut Work::default());
        for (r, v) in u.interior().into_iter().enumerate() {
            m.values[r * size + k] = v;
        }
    }
    m
}

/// The spectral radius by the power method on M^T M's growth of ||M^k x||:
/// ||M^k x||^{1/k} for k = `power`, from a fixed start with every mode in it.
pub fn spectral_radius(m: &Dense, power: usize) -> f64 {
    let n = m.size;
    let mut x: Vec<f64> = (0..n)
        .map(|i| 1.0 + 0.37 * ((i * 7919) % 13) as f64)
        .collect();
    let mut log_growth = 0.0;
    for _ in 0..power {
        let y: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| m.get(i, j) * x[j]).sum())
            .collect();
        let norm = libm::sqrt(y.iter().map(|v| v * v).sum::<f64>());
        if norm == 0.0 {
            return 0.0;
        }
        log_growth += libm::log(norm / libm::sqrt(x.iter().map(|v| v * v).sum::<f64>()));
        x = y.into_iter().map(|v| v / norm).collect();
    }
    libm::exp(log_growth / power as f64)
}
