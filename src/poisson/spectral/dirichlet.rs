//! The Dirichlet square solved by the discrete sine transform: the sines
//! sin(j pi x) sin(k pi y) are the 5-point Laplacian's eigenvectors there,
//! with eigenvalues -(4/h^2)(sin^2(j pi / 2(n+1)) + sin^2(k pi / 2(n+1))). Boundary
//! values on the field's ghost ring are moved to the right-hand side.

use super::fft2::{transpose_square, FftBackend, SineTransform};
use crate::poisson::mesh::{Boundary, Field, Mesh};
use crate::poisson::operator::Work;
use std::f64::consts::PI;

/// Which inverse is applied (as for the periodic box).
pub use super::periodic::Symbol;

/// A fast Dirichlet solver for one mesh.
pub struct DirichletDst {
    pub mesh: Mesh,
    pub symbol: Symbol,
    dst: SineTransform,
    /// 1 / lambda_{jk}, row-major over (j, k).
    inverse_symbol: Vec<f64>,
}

impl DirichletDst {
    pub fn new(mesh: Mesh, symbol: Symbol, backend: FftBackend) -> Result<DirichletDst, String> {
        if mesh.boundary != Boundary::Dirichlet {
            return Err("the sine-transform solve is for the Dirichlet square".into());
        }
        let (n, h) = (mesh.n, mesh.h);
        let eig = |k: usize| -> f64 {
            match symbol {
                Symbol::FivePoint => {
                    let s = libm::sin(0.5 * PI * (k + 1) as f64 / (n + 1) as f64);
                    -4.0 * s * s / (h * h)
                }
                Symbol::Exact => {
                    // sin((k + 1) pi x / side), side = (n + 1) h
                    let w = PI * (k + 1) as f64 / ((n + 1) as f64 * h);
                    -w * w
                }
            }
        };
        let mut inverse_symbol = vec![0.0; n * n];
        for j in 0..n {
            for k in 0..n {
                inverse_symbol[j * n + k] = 1.0 / (eig(j) + eig(k));
            }
        }
        Ok(DirichletDst {
            mesh,
            symbol,
            dst: SineTransform::new(n, backend),
            inverse_symbol,
        })
    }

    /// u with Delta_h u = f in the interior and u's ghost ring as the
    /// boundary values.
    pub fn solve(&mut self, u: &mut Field, f: &Field, work: &mut Work) {
        let n = self.mesh.n;
        let mut g = f.interior();
        boundary_to_rhs(u, &mut g);
        self.dst.apply(&mut g);
        transpose_square(&mut g, n);
        self.dst.apply(&mut g);
        let norm = (2.0 / (n + 1) as f64) * (2.0 / (n + 1) as f64);
        for (v, s) in g.iter_mut().zip(&self.inverse_symbol) {
            *v *= s * norm;
        }
        self.dst.apply(&mut g);
        transpose_square(&mut g, n);
        self.dst.apply(&mut g);
        u.set_interior(&g);
        // Four passes of n/2 complex FFTs of length 2(n + 1).
        work.add_fft(2 * (n + 1), 4 * n.div_ceil(2));
        work.add(1, n * n);
    }
}

/// Moves known boundary values into the right-hand side: at a point next
/// to the edge, Delta_h u = f becomes (inner terms) = f - u_edge / h^2.
fn boundary_to_rhs(u: &Field, g: &mut [f64]) {
    let m = u.mesh;
    let (n, s) = (m.n, m.stride());
    let inv_h2 = 1.0 / (m.h * m.h);
    let d = &u.data;
    for k in 0..n {
        g[k] -= d[k + 1] * inv_h2;
        g[(n - 1) * n + k] -= d[(n + 1) * s + k + 1] * inv_h2;
        g[k * n] -= d[(k + 1) * s] * inv_h2;
        g[k * n + n - 1] -= d[(k + 1) * s + n + 1] * inv_h2;
    }
}
