//! Building the list: atoms binned into cells of side >= reach / STENCIL
//! (the chaining mesh of notes sec.6.2.1), renumbered in cell order, and
//! their periodic images near the box's far faces added as ghost atoms, so
//! the force loop needs no minimum image: a pair's image is the slot it
//! points at. Each owned atom lists the later atoms of its own cell and
//! every atom of the cells in the forward half of a block STENCIL cells
//! deep, within reach.

use super::{Layout, DUMMY_DISTANCE};
use crate::md::geometry::Geometry;
use crate::md::lanes::LANES;

/// How many cells deep the stencil reaches (cells of side >= reach / 2:
/// about a third of the pair tests cells of side reach would take).
pub const STENCIL: i64 = 2;

/// The chaining mesh of the build, extended by STENCIL cells on every
/// side (2-D: not along z), where the ghost cells live.
struct Mesh {
    m: [i64; 3],
    side: [f64; 3],
    /// Cells per axis of the extended mesh, m + 2 depth.
    ext: [i64; 3],
    depth: [i64; 3],
}

impl Mesh {
    fn new(g: &Geometry, reach: f64) -> Mesh {
        let (mut m, mut side, mut depth) = ([1; 3], [1.0; 3], [0; 3]);
        for k in 0..g.dim {
            m[k] = ((g.edge[k] * STENCIL as f64 / reach).floor() as i64).max(1);
            side[k] = g.edge[k] / m[k] as f64;
            // STENCIL, unless the box is shorter than the stencil's reach
            // (one cell per axis): then as many images as reach needs.
            depth[k] = ((reach / side[k] * (1.0 - 1e-12)).ceil() as i64).max(1);
        }
        let ext = std::array::from_fn(|k| m[k] + 2 * depth[k]);
        Mesh {
            m,
            side,
            ext,
            depth,
        }
    }

    fn index(&self, e: [i64; 3]) -> usize {
        let c = |k: usize| e[k] + self.depth[k];
        (c(0) + self.ext[0] * (c(1) + self.ext[1] * c(2))) as usize
    }

    fn owned(&self, e: [i64; 3]) -> bool {
        (0..3).all(|k| (0..self.m[k]).contains(&e[k]))
    }

    /// True if some owned cell's forward stencil reaches the cell at e
    /// (offsets o with |o_k| <= depth, lexicographically positive, z first).
    fn reachable(&self, e: [i64; 3]) -> bool {
        let hi = |k: usize| e[k].min(self.depth[k]);
        hi(2) > 0 || (hi(2) == 0 && (hi(1) > 0 || (hi(1) == 0 && hi(0) > 0)))
    }

    /// The forward offsets, with their index steps and gap lines.
    fn stencil(&self) -> Vec<(isize, [(f64, f64); 3])> {
        let d = self.depth;
        let mut out = Vec::new();
        for oz in -d[2]..=d[2] {
            for oy in -d[1]..=d[1] {
                for ox in -d[0]..=d[0] {
                    let o = [ox, oy, oz];
                    if o.iter().rev().find(|&&v| v != 0).is_some_and(|&v| v > 0) {
                        let step = ox + self.ext[0] * (oy + self.ext[1] * oz);
                        out.push((step as isize, gap_lines(&o, &self.side)));
                    }
                }
            }
        }
        out
    }
}

/// The gap along each axis from a point at u inside its cell to the cell
/// `o` cells away, as a + b u: (o side - u) ahead, (u - (o + 1) side)
/// behind, 0 level with it.
fn gap_lines(o: &[i64; 3], side: &[f64; 3]) -> [(f64, f64); 3] {
    std::array::from_fn(|k| match o[k] {
        0 => (0.0, 0.0),
        n if n > 0 => (n as f64 * side[k], -1.0),
        n => (-((n + 1) as f64) * side[k], 1.0),
    })
}

/// Every slot's build position, its cell and the cells' slot ranges.
struct Sorted {
    layout: Layout,
    /// Positions at the build of owned slots then ghosts.
    w: Vec<[f64; 3]>,
    /// Place inside its cell of each owned slot.
    local: Vec<[f64; 3]>,
    cell_of: Vec<usize>,
    range: Vec<(u32, u32)>,
}

/// Owned atoms in cell order, wrapped into the box, then the ghosts.
fn sort(g: &Geometry, mesh: &Mesh, x: &[f64]) -> Sorted {
    let dim = g.dim;
    let n = x.len() / dim;
    let mut wrap = vec![[0.0; 3]; n];
    let mut coord = vec![[0_i64; 3]; n];
    for i in 0..n {
        for k in 0..dim {
            let shift = g.edge[k] * (x[i * dim + k] / g.edge[k]).floor();
            let w = x[i * dim + k] - shift;
            wrap[i][k] = shift;
            coord[i][k] = ((w / mesh.side[k]).floor().max(0.0) as i64).min(mesh.m[k] - 1);
        }
    }
    let cells = mesh.ext.iter().product::<i64>() as usize;
    let mut count = vec![0_u32; cells + 1];
    coord.iter().for_each(|c| count[mesh.index(*c) + 1] += 1);
    for c in 0..cells {
        count[c + 1] += count[c];
    }
    let mut fill = count.clone();
    let mut atom = vec![0_u32; n];
    for (i, c) in coord.iter().enumerate() {
        let e = mesh.index(*c);
        atom[fill[e] as usize] = i as u32;
        fill[e] += 1;
    }
    let mut range: Vec<(u32, u32)> = (0..cells).map(|e| (count[e], count[e])).collect();
    let mut s = Sorted {
        layout: Layout {
            wrap: atom.iter().map(|&i| wrap[i as usize]).collect(),
            atom,
            ..Layout::default()
        },
        w: Vec::with_capacity(2 * n),
        local: Vec::with_capacity(n),
        cell_of: Vec::with_capacity(n),
        range: Vec::new(),
    };
    for (slot, &i) in s.layout.atom.iter().enumerate() {
        let c = coord[i as usize];
        let w: [f64; 3] = std::array::from_fn(|k| {
            if k < dim {
                x[i as usize * dim + k] - s.layout.wrap[slot][k]
            } else {
                0.0
            }
        });
        s.local
            .push(std::array::from_fn(|k| w[k] - c[k] as f64 * mesh.side[k]));
        s.cell_of.push(mesh.index(c));
        s.w.push(w);
        range[mesh.index(c)].1 = fill[mesh.index(c)];
    }
    add_ghosts(g, mesh, &mut s, &mut range);
    s.range = range;
    s
}

/// The images of owned cells that some forward stencil reaches, as ghost
/// slots after the owned ones, cell by cell in mesh order.
fn add_ghosts(g: &Geometry, mesh: &Mesh, s: &mut Sorted, range: &mut [(u32, u32)]) {
    let n = s.layout.atom.len() as u32;
    let d = mesh.depth;
    for ez in -d[2]..mesh.m[2] + d[2] {
        for ey in -d[1]..mesh.m[1] + d[1] {
            for ex in -d[0]..mesh.m[0] + d[0] {
                let e = [ex, ey, ez];
                if mesh.owned(e) || !mesh.reachable(e) {
                    continue;
                }
                let image: [i64; 3] = std::array::from_fn(|k| e[k].div_euclid(mesh.m[k]));
                let home: [i64; 3] = std::array::from_fn(|k| e[k].rem_euclid(mesh.m[k]));
                let shift: [f64; 3] = std::array::from_fn(|k| image[k] as f64 * g.edge[k]);
                let (from, to) = range[mesh.index(home)];
                let first = n + s.layout.ghost_owner.len() as u32;
                for slot in from..to {
                    let w = s.w[slot as usize];
                    s.w.push(std::array::from_fn(|k| w[k] + shift[k]));
                    s.layout.ghost_owner.push(slot);
                    s.layout.ghost_shift.push(shift);
                }
                range[mesh.index(e)] = (first, first + (to - from));
            }
        }
    }
}

/// The rows of the list: for each owned slot its partners within reach,
/// padded to a multiple of LANES with the dummy slot.
pub(super) fn build(g: &Geometry, reach: f64, x: &[f64], hint: usize) -> Layout {
    let mesh = Mesh::new(g, reach);
    let stencil = mesh.stencil();
    let mut s = sort(g, &mesh, x);
    let n = s.layout.atom.len();
    let dummy = (n + s.layout.ghost_owner.len()) as u32;
    let reach2 = reach * reach;
    let mut start = Vec::with_capacity(n + 1);
    let mut partner = Vec::with_capacity(hint);
    start.push(0_u32);
    let dim = g.dim;
    let near = |a: &[f64; 3], b: &[f64; 3]| {
        let mut r2 = 0.0;
        for k in 0..dim {
            let d = a[k] - b[k];
            r2 += d * d;
        }
        r2 < reach2
    };
    for i in 0..n {
        let (wi, u, cell) = (s.w[i], s.local[i], s.cell_of[i]);
        let (_, own_end) = s.range[cell];
        for j in i as u32 + 1..own_end {
            if near(&wi, &s.w[j as usize]) {
                partner.push(j);
            }
        }
        for (step, lines) in &stencil {
            let gap2: f64 = (0..dim)
                .map(|k| {
                    let gk = lines[k].0 + lines[k].1 * u[k];
                    gk * gk
                })
                .sum();
            if gap2 >= reach2 {
                continue;
            }
            let (from, to) = s.range[(cell as isize + step) as usize];
            for j in from..to {
                if near(&wi, &s.w[j as usize]) {
                    partner.push(j);
                }
            }
        }
        while !(partner.len() - *start.last().unwrap_or(&0) as usize).is_multiple_of(LANES) {
            partner.push(dummy);
        }
        start.push(partner.len() as u32);
    }
    debug_assert!(DUMMY_DISTANCE > 2.0 * g.shortest_edge());
    s.layout.start = start;
    s.layout.partner = partner;
    s.layout
}
