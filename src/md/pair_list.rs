//! The Verlet neighbour list (notes sec.6.2; Verlet 1967): every pair closer
//! than rc + skin, found with cells (sec.6.2.1) and kept until two atoms
//! together may have moved the skin, so no pair inside rc can be missed
//! in between.
//!
//! The list is canonical: compressed rows, partners of atom i (all j > i)
//! in increasing order. The pairs inside rc, and therefore the order in
//! which forces are summed, do not depend on when the list was rebuilt, so
//! two runs through the same states give the same bits even if one rebuilt
//! its list at a different step (the Lyapunov twins rely on it).

use super::geometry::{Cells, Geometry};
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
    /// Lists copied from a donor instead of rebuilt.
    pub adopted: u64,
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
        self.update_from(g, rc, x, None)
    }

    /// The same, but when a rebuild is due and `donor` (another run's list,
    /// built from nearby positions) is valid for x, it is copied instead of
    /// rebuilt: a canonical list is the same whichever positions it came
    /// from, as long as it holds every pair within rc, so the forces keep
    /// their bits. Lyapunov twins share one list this way.
    pub fn update_from<T: Real>(
        &mut self,
        g: &Geometry,
        rc: f64,
        x: &[T],
        donor: Option<&PairList>,
    ) -> bool {
        if !self.needs_rebuild(g, x) {
            return false;
        }
        if let Some(d) = donor.filter(|d| d.skin == self.skin && !d.needs_rebuild(g, x)) {
            let counts = (self.rebuilds, self.adopted + 1);
            self.clone_from(d);
            (self.rebuilds, self.adopted) = counts;
            return true;
        }
        let wide: Vec<f64> = x.iter().map(|v| v.wide()).collect();
        self.rebuild(g, rc + self.skin, &wide);
        true
    }

    /// True once two atoms may have closed the skin: a pair approaches by
    /// at most the sum of its atoms' displacements, so the list holds
    /// while the two largest displacements since the build sum to less
    /// than the skin (sharper than "any atom moved skin / 2", and as safe).
    fn needs_rebuild<T: Real>(&self, g: &Geometry, x: &[T]) -> bool {
        if self.reference.len() != x.len() {
            return true;
        }
        let (mut first, mut second) = (0.0_f64, 0.0_f64);
        for (a, b) in x.chunks(g.dim).zip(self.reference.chunks(g.dim)) {
            let d2: f64 = (0..g.dim)
                .map(|k| {
                    let s = g.minimum_image(k, a[k].wide() - b[k]);
                    s * s
                })
                .sum();
            if d2 > second {
                (first, second) = if d2 > first { (d2, first) } else { (first, d2) };
            }
        }
        libm::sqrt(first) + libm::sqrt(second) >= self.skin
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
/// cells of side reach would. Positions are wrapped into the box and
/// copied in cell order, so a pair's periodic image is the shift of its
/// two cells (no rounding per pair), and a stencil cell wholly beyond an
/// atom's reach is skipped.
fn candidates<const D: usize>(g: &Geometry, reach: f64, x: &[f64], pairs: &mut Vec<(u32, u32)>) {
    let n = x.len() / D;
    let reach2 = reach * reach;
    let cells =
        Cells::new(g, reach / STENCIL as f64).filter(|c| c.m[..D].iter().all(|&m| m > 2 * STENCIL));
    let Some(cells) = cells else {
        for i in 0..n {
            for j in i + 1..n {
                if g.distance2(x, i, j) < reach2 {
                    pairs.push((i as u32, j as u32));
                }
            }
        }
        return;
    };
    let (start, atoms) = cells.sort(g, x);
    let (xs, _) = x.as_chunks::<D>();
    let wrapped: Vec<[f64; D]> = atoms
        .iter()
        .map(|&i| std::array::from_fn(|k| xs[i][k].rem_euclid(g.edge[k])))
        .collect();
    // Each atom's place inside its own cell.
    let local: Vec<[f64; D]> = wrapped
        .iter()
        .map(|w| {
            std::array::from_fn(|k| {
                let c = (w[k] / cells.side[k]).floor().min(cells.m[k] as f64 - 1.0);
                w[k] - c * cells.side[k]
            })
        })
        .collect();
    let close = |a: &[f64; D], b: &[f64; D], shift: &[f64; D]| {
        let mut r2 = 0.0;
        for k in 0..D {
            let s = a[k] - b[k] + shift[k];
            r2 += s * s;
        }
        r2 < reach2
    };
    let mut push = |a: usize, b: usize| {
        let (i, j) = (atoms[a] as u32, atoms[b] as u32);
        pairs.push((i.min(j), i.max(j)));
    };
    for c in 0..cells.count() {
        let coord = cells.coord(c);
        let stencil: Vec<StencilCell<D>> = cells
            .forward_block(g, c, STENCIL)
            .into_iter()
            .map(|(d, o)| {
                (
                    d,
                    gap_lines(&o, &cells.side),
                    image_shift(&coord, &o, &cells.m, &g.edge),
                )
            })
            .collect();
        for a in start[c]..start[c + 1] {
            for b in a + 1..start[c + 1] {
                if close(&wrapped[a], &wrapped[b], &[0.0; D]) {
                    push(a, b);
                }
            }
            for (d, lines, shift) in &stencil {
                let u = &local[a];
                let gap2: f64 = (0..D)
                    .map(|k| (lines[k].0 + lines[k].1 * u[k]).powi(2))
                    .sum();
                if gap2 >= reach2 {
                    continue;
                }
                for b in start[*d]..start[*d + 1] {
                    if close(&wrapped[a], &wrapped[b], shift) {
                        push(a, b);
                    }
                }
            }
        }
    }
}

/// A stencil cell: its index, its gap lines (see `gap_lines`) and the
/// image shift of its atoms (see `image_shift`).
type StencilCell<const D: usize> = (usize, [(f64, f64); D], [f64; D]);

/// What to add to w_a - w_b (wrapped positions) for the image of an atom
/// in the cell `o` away from cell `coord`: -L where the neighbour cell
/// wrapped past the far face, +L past the near one.
fn image_shift<const D: usize>(
    coord: &[usize; 3],
    o: &[i64; 3],
    m: &[usize; 3],
    edge: &[f64; 3],
) -> [f64; D] {
    std::array::from_fn(|k| {
        let c = coord[k] as i64 + o[k];
        if c >= m[k] as i64 {
            -edge[k]
        } else if c < 0 {
            edge[k]
        } else {
            0.0
        }
    })
}

/// The gap along each axis from a point at u inside its cell to the cell
/// `o` cells away, as a + b u: (o side - u) ahead, (u - (o + 1) side)
/// behind, 0 level with it.
fn gap_lines<const D: usize>(o: &[i64; 3], side: &[f64; 3]) -> [(f64, f64); D] {
    std::array::from_fn(|k| match o[k] {
        0 => (0.0, 0.0),
        n if n > 0 => (n as f64 * side[k], -1.0),
        n => (-((n + 1) as f64) * side[k], 1.0),
    })
}
