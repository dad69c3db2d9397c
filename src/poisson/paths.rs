//! The notes' two paths (ch.2 sec.4, eqs. 62-63) on one problem with a known
//! solution, the radial bump of `problems::RadialBump` in the unbounded
//! plane, sampled on the nodes of [-1, 1]^2:
//! - discretise, then invert: the 5-point Laplacian on the square, with the
//!   exact solution as Dirichlet data on its edges, solved by the sine
//!   transform ((L_h)^{-1} f_h);
//! - invert, then discretise: u = G * f with the free-space Green's
//!   function, the convolution done as a quadrature by domain doubling
//!   ((L^{-1})_h f_h), which needs no boundary data at all.
//!
//! The two differ at O(h^2): the inversion and the discretisation do not
//! commute.

use super::mesh::{Field, Mesh};
use super::operator::Work;
use super::problems::RadialBump;
use super::spectral::{DirichletDst, FftBackend, FreeSpace, Symbol};

/// Both paths' errors on one mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paths {
    /// Nodes per axis on [-1, 1] (edges included).
    pub nodes: usize,
    pub h: f64,
    /// Max error over the interior nodes of (L_h)^{-1} f_h.
    pub discretise_then_invert: f64,
    /// Max error over the interior nodes of (L^{-1})_h f_h.
    pub invert_then_discretise: f64,
    /// Max difference between the two answers.
    pub difference: f64,
}

fn radius(p: [f64; 2]) -> f64 {
    libm::hypot(p[0], p[1])
}

/// The two paths with `nodes` nodes per axis (at least 3).
pub fn compare_paths(nodes: usize) -> Result<Paths, String> {
    if nodes < 3 {
        return Err(format!("nodes must be at least 3 (got {nodes})"));
    }
    let h = 2.0 / (nodes - 1) as f64;
    let f = |x: f64, y: f64| RadialBump::f(libm::hypot(x, y));
    let u_exact = |x: f64, y: f64| RadialBump::u(libm::hypot(x, y));

    let inner = Mesh {
        n: nodes - 2,
        h,
        origin: [-1.0 + h, -1.0 + h],
        boundary: super::mesh::Boundary::Dirichlet,
    };
    let mut a = Field::zeros(inner);
    a.set_boundary(u_exact);
    let mut dst = DirichletDst::new(inner, Symbol::FivePoint, FftBackend::Scalar)?;
    dst.solve(&mut a, &Field::from_fn(inner, f), &mut Work::default());

    let whole = Mesh::free_space(nodes, h, [-1.0, -1.0]);
    let mut b = Field::zeros(whole);
    let mut doubling = FreeSpace::new(whole, FftBackend::Scalar)?;
    doubling.solve(&mut b, &Field::from_fn(whole, f), &mut Work::default());

    let (mut ea, mut eb, mut d) = (0.0_f64, 0.0_f64, 0.0_f64);
    for j in 0..inner.n {
        for i in 0..inner.n {
            let exact = RadialBump::u(radius(inner.point(i, j)));
            let (va, vb) = (a.at(i, j), b.at(i + 1, j + 1));
            ea = ea.max((va - exact).abs());
            eb = eb.max((vb - exact).abs());
            d = d.max((va - vb).abs());
        }
    }
    Ok(Paths {
        nodes,
        h,
        discretise_then_invert: ea,
        invert_then_discretise: eb,
        difference: d,
    })
}
