//! The Verlet neighbour list (notes sec.6.2; Verlet 1967): every pair closer
//! than rc + skin, found with the linked-list cells of sec.6.2.2 and kept
//! until some atom has moved half the skin, so no pair inside rc can be
//! missed in between.
//!
//! The list is canonical: compressed rows, partners of atom i (all j > i)
//! in increasing order. The pairs inside rc, and therefore the order in
//! which forces are summed, do not depend on when the list was rebuilt, so
//! two runs through the same states give the same bits even if one rebuilt
//! its list at a different step (the Lyapunov twins rely on it).

use super::neighbours::{Cells, Geometry};
use super::real::Real;

/// How many cells deep the rebuild's stencil reaches.
const STENCIL: usize = 2;

#[derive(Clone, Debug, Default)]
pub struct PairList {
    pub skin: f64,
    /// Partners of atom i: `partner[start[i]..start[i + 1]]`.
    start: Vec<u32>,
    partner: Vec<u32>,
    /// Positions at the last build.
    reference: Vec<f64>,
    pub rebuilds: u64,
}

impl PairList {
    pub fn new(skin: f64) -> Self {
        PairList {
            skin,
            ..Default::default()
        }
    }

    pub fn len(&self) -> usize {
        self.partner.len()
    }

    pub fn is_empty(&self) -> bool {
        self.partner.is_empty()
    }

    /// Atom i's partners j > i.
    #[inline]
    pub fn partners(&self, i: usize) -> &[u32] {
        &self.partner[self.start[i] as usize..self.start[i + 1] as usize]
    }

    pub fn atoms(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// Rebuilds the list if needed; true if it did.
    pub fn update<T: Real>(&mut self, g: &Geometry, rc: f64, x: &[T]) -> bool {
        if !self.needs_rebuild(g, x) {
            return false;
        }
        let wide: Vec<f64> = x.iter().map(|v| v.wide()).collect();
        self.rebuild(g, rc + self.skin, &wide);
        true
    }

    /// True once any atom is more than skin / 2 from where it was at the
    /// last build (minimum image: positions are not wrapped).
    fn needs_rebuild<T: Real>(&self, g: &Geometry, x: &[T]) -> bool {
        if self.reference.len() != x.len() {
            return true;
        }
        let limit = 0.25 * self.skin * self.skin;
        x.chunks(g.dim)
            .zip(self.reference.chunks(g.dim))
            .any(|(a, b)| {
                let d2: f64 = (0..g.dim)
                    .map(|k| {
                        let s = a[k].wide() - b[k];
                        let s = s - g.edge[k] * (s / g.edge[k]).nearest();
                        s * s
                    })
                    .sum();
                d2 > limit
            })
    }

    fn rebuild(&mut self, g: &Geometry, reach: f64, x: &[f64]) {
        let n = x.len() / g.dim;
        let mut pairs = Vec::with_capacity(self.partner.len() + n);
        match g.dim {
            2 => candidates::<2>(g, reach, x, &mut pairs),
            _ => candidates::<3>(g, reach, x, &mut pairs),
        }
        // A counting sort into rows, then each short row in order.
        self.start = vec![0; n + 1];
        pairs
            .iter()
            .for_each(|&(i, _)| self.start[i as usize + 1] += 1);
        for i in 0..n {
            self.start[i + 1] += self.start[i];
        }
        let mut fill = self.start.clone();
        self.partner = vec![0; pairs.len()];
        for (i, j) in pairs {
            self.partner[fill[i as usize] as usize] = j;
            fill[i as usize] += 1;
        }
        for i in 0..n {
            let row = self.start[i] as usize..self.start[i + 1] as usize;
            self.partner[row].sort_unstable();
        }
        self.reference = x.to_vec();
        self.rebuilds += 1;
    }
}

/// Every pair closer than `reach`, (i, j) with i < j. Cells of side >=
/// reach / STENCIL and the forward half of a block STENCIL cells deep: in
/// a small box (1,000 atoms: 3 cells of side >= reach per axis, so the 13
/// forward cells are every cell) this tests about a third of the pairs
/// cells of side reach would. The positions are copied in cell order so
/// the inner loop reads them in sequence.
fn candidates<const D: usize>(g: &Geometry, reach: f64, x: &[f64], pairs: &mut Vec<(u32, u32)>) {
    let n = x.len() / D;
    let reach2 = reach * reach;
    let close = |a: &[f64; D], b: &[f64; D]| {
        let mut r2 = 0.0;
        for k in 0..D {
            let s = a[k] - b[k];
            let s = s - g.edge[k] * (s / g.edge[k]).nearest();
            r2 += s * s;
        }
        r2 < reach2
    };
    let cells =
        Cells::new(g, reach / STENCIL as f64).filter(|c| c.m[..D].iter().all(|&m| m > 2 * STENCIL));
    let Some(cells) = cells else {
        let (xs, _) = x.as_chunks::<D>();
        for i in 0..n {
            for j in i + 1..n {
                if close(&xs[i], &xs[j]) {
                    pairs.push((i as u32, j as u32));
                }
            }
        }
        return;
    };
    let (start, atoms) = cells.sort(g, x);
    let (xs, _) = x.as_chunks::<D>();
    let sorted: Vec<[f64; D]> = atoms.iter().map(|&i| xs[i]).collect();
    let mut push = |a: usize, b: usize| {
        let (i, j) = (atoms[a] as u32, atoms[b] as u32);
        pairs.push((i.min(j), i.max(j)));
    };
    for c in 0..cells.count() {
        let stencil = cells.forward_block(g, c, STENCIL);
        for a in start[c]..start[c + 1] {
            for b in a + 1..start[c + 1] {
                if close(&sorted[a], &sorted[b]) {
                    push(a, b);
                }
            }
            for &d in &stencil {
                for b in start[d]..start[d + 1] {
                    if close(&sorted[a], &sorted[b]) {
                        push(a, b);
                    }
                }
            }
        }
    }
}
