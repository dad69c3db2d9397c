//! Grid transfers between a mesh and the one with half as many intervals:
//! full-weighting restriction and bilinear prolongation (the pair whose
//! orders add to more than the Laplacian's, Brandt, Math. Comp. 1977).
//!
//! Fine and coarse nodes coincide at coarse stored index I <-> fine stored
//! index 2 I (Dirichlet: nodes at multiples of h from the edge) or 2 I - 1
//! (periodic: nodes from 0); see `mesh` for the storage.

use crate::poisson::mesh::{Boundary, Field};
use crate::poisson::operator::{Work, FLOPS_PROLONG, FLOPS_RESTRICT};

/// Fine stored index of the node that coincides with coarse stored index 1
/// minus 2 (so fine = 2 * coarse - shift).
fn shift(fine: &Field) -> usize {
    match fine.mesh.boundary {
        Boundary::Periodic => 1,
        _ => 0,
    }
}

/// Full weighting, the adjoint of bilinear interpolation divided by 4:
/// (1/16) [1 2 1; 2 4 2; 1 2 1] around each coinciding fine node.
pub fn full_weighting(fine: &Field, coarse: &mut Field, work: &mut Work) {
    let (nc, sf, sc) = (coarse.mesh.n, fine.mesh.stride(), coarse.mesh.stride());
    let sh = shift(fine);
    let d = &fine.data;
    for jc in 1..=nc {
        let jf = 2 * jc - sh;
        for ic in 1..=nc {
            let c = jf * sf + 2 * ic - sh;
            let edges = d[c - 1] + d[c + 1] + d[c - sf] + d[c + sf];
            let corners = d[c - sf - 1] + d[c - sf + 1] + d[c + sf - 1] + d[c + sf + 1];
            coarse.data[jc * sc + ic] = 0.0625 * (4.0 * d[c] + 2.0 * edges + corners);
        }
    }
    coarse.wrap();
    work.add(FLOPS_RESTRICT, nc * nc);
}

/// For each fine stored index 1..=n along an axis: the two coarse stored
/// indices it interpolates from and their weights (1 and 0 where the nodes
/// coincide, 1/2 and 1/2 between).
fn axis_weights(fine: &Field) -> Vec<(usize, usize, f64, f64)> {
    let sh = shift(fine);
    (1..=fine.mesh.n)
        .map(|i| {
            let a = i + sh;
            if a.is_multiple_of(2) {
                (a / 2, a / 2, 1.0, 0.0)
            } else {
                ((a - 1) / 2, a.div_ceil(2), 0.5, 0.5)
            }
        })
        .collect()
}

/// Bilinear interpolation of the coarse field, added to (`add`) or written
/// into the fine unknowns; the fine ghost ring is left alone (Dirichlet
/// boundary values) or re-wrapped (periodic). The coarse ghost ring must
/// hold its boundary values (zero for a correction) or be wrapped.
pub fn bilinear(coarse: &Field, fine: &mut Field, add: bool, work: &mut Work) {
    let (n, sf, sc) = (fine.mesh.n, fine.mesh.stride(), coarse.mesh.stride());
    let w = axis_weights(fine);
    let c = &coarse.data;
    for (j, &(j0, j1, wj0, wj1)) in w.iter().enumerate() {
        let row = (j + 1) * sf;
        for (i, &(i0, i1, wi0, wi1)) in w.iter().enumerate() {
            let v = wj0 * (wi0 * c[j0 * sc + i0] + wi1 * c[j0 * sc + i1])
                + wj1 * (wi0 * c[j1 * sc + i0] + wi1 * c[j1 * sc + i1]);
            let t = &mut fine.data[row + i + 1];
            *t = if add { *t + v } else { v };
        }
    }
    fine.wrap();
    work.add(FLOPS_PROLONG, n * n);
}

/// Dirichlet boundary values of the fine ring at the coarse ring's nodes
/// (injection: every other node).
pub fn inject_ring(fine: &Field, coarse: &mut Field) {
    if fine.mesh.boundary != Boundary::Dirichlet {
        return;
    }
    let (sf, sc) = (fine.mesh.stride(), coarse.mesh.stride());
    let last = sc - 1;
    for k in 0..sc {
        for (jc, ic) in [(0, k), (last, k), (k, 0), (k, last)] {
            coarse.data[jc * sc + ic] = fine.data[2 * jc * sf + 2 * ic];
        }
    }
}
