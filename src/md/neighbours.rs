//! Neighbour searches for short-range forces (notes ch.1 sec.6.2), all
//! giving the same forces: all pairs, O(N^2); the chaining mesh (sec.6.2.1:
//! cells of side >= rc, coordinates sorted into cell lists, the 13 (3-D) or
//! 4 (2-D) forward neighbour cells with Newton's third law); the linked
//! lists (sec.6.2.2: HOC and LL tables, 1-based, 0 ends a chain); and a
//! Verlet list with a skin (`pair_list`), built from cells and rebuilt when
//! two atoms together may have moved the skin.

use super::pair_forces::lj_pair_forces;
use super::pair_list::PairList;
use super::real::Real;
use super::LennardJones;

/// The periodic box the positions live in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    pub dim: usize,
    pub edge: [f64; 3],
}

impl Geometry {
    /// The minimum image of a separation component s along axis k.
    #[inline]
    pub fn minimum_image(&self, k: usize, s: f64) -> f64 {
        s - self.edge[k] * (s / self.edge[k]).nearest()
    }

    /// Squared minimum-image distance and the separation vector i - j.
    #[inline]
    fn separation(&self, x: &[f64], i: usize, j: usize) -> (f64, [f64; 3]) {
        let mut d = [0.0; 3];
        let mut r2 = 0.0;
        for k in 0..self.dim {
            let s = self.minimum_image(k, x[i * self.dim + k] - x[j * self.dim + k]);
            d[k] = s;
            r2 += s * s;
        }
        (r2, d)
    }

    /// Squared minimum-image distance of atoms i and j.
    pub fn distance2(&self, x: &[f64], i: usize, j: usize) -> f64 {
        self.separation(x, i, j).0
    }
}

/// Forces and what was counted while computing them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Forces {
    pub f: Vec<f64>,
    pub energy: f64,
    /// W = sum over pairs of r_ij . f_ij.
    pub virial: f64,
    /// Pair distances computed (the cost the scene counts).
    pub pair_tests: u64,
    /// The closest pair seen and its distance.
    pub closest: Option<(usize, usize, f64)>,
}

impl Forces {
    fn reset(&mut self, len: usize) {
        self.f.clear();
        self.f.resize(len, 0.0);
        self.energy = 0.0;
        self.virial = 0.0;
        self.pair_tests = 0;
        self.closest = None;
    }

    /// Tests pair (i, j) and, inside the cutoff, adds its force both ways.
    #[inline]
    fn pair(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], i: usize, j: usize) {
        self.pair_tests += 1;
        let (r2, d) = g.separation(x, i, j);
        if r2 >= lj.rc2() {
            return;
        }
        if self.closest.is_none_or(|c| r2 < c.2 * c.2) {
            self.closest = Some((i, j, libm::sqrt(r2)));
        }
        let (u, fr) = lj.pair(r2);
        self.energy += u;
        self.virial += fr * r2;
        for (k, dk) in d.iter().enumerate().take(g.dim) {
            self.f[i * g.dim + k] += fr * dk;
            self.f[j * g.dim + k] -= fr * dk;
        }
    }
}

/// A way of finding the pairs within the cutoff.
pub trait NeighbourSearch {
    fn forces(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], out: &mut Forces);
    fn name(&self) -> &'static str;
}

/// Every pair i < j: N (N - 1) / 2 tests.
pub struct AllPairs;

impl NeighbourSearch for AllPairs {
    fn forces(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], out: &mut Forces) {
        let n = x.len() / g.dim;
        out.reset(x.len());
        for i in 0..n {
            for j in i + 1..n {
                out.pair(g, lj, x, i, j);
            }
        }
    }
    fn name(&self) -> &'static str {
        "all_pairs"
    }
}

/// The cells: M_k = floor(L_k / (factor rc)) per axis, so a side is at
/// least rc (the notes' ceil would make it shorter); at least 3, else the
/// neighbour cells would repeat.
#[derive(Clone, Debug, PartialEq)]
pub struct Cells {
    pub m: [usize; 3],
    pub side: [f64; 3],
}

impl Cells {
    pub fn new(g: &Geometry, reach: f64) -> Option<Cells> {
        let mut m = [1; 3];
        let mut side = [1.0; 3];
        for k in 0..g.dim {
            m[k] = (g.edge[k] / reach).floor() as usize;
            if m[k] < 3 {
                return None;
            }
            side[k] = g.edge[k] / m[k] as f64;
        }
        Some(Cells { m, side })
    }

    pub fn count(&self) -> usize {
        self.m.iter().product()
    }

    /// The cell of atom i (positions are wrapped into the box first).
    pub fn of(&self, g: &Geometry, x: &[f64], i: usize) -> usize {
        let mut c = 0;
        for k in (0..g.dim).rev() {
            let w = x[i * g.dim + k].rem_euclid(g.edge[k]);
            let ck = ((w / self.side[k]) as usize).min(self.m[k] - 1);
            c = c * self.m[k] + ck;
        }
        c
    }

    /// Cell c and its forward half of the neighbour shell (13 in 3-D, 4 in 2-D).
    pub fn half_shell(&self, g: &Geometry, c: usize) -> Vec<usize> {
        let offsets: &[[i64; 3]] = if g.dim == 3 {
            &HALF_SHELL_3D
        } else {
            &HALF_SHELL_2D
        };
        let coord = self.coord(c);
        offsets.iter().map(|o| self.offset(&coord, o)).collect()
    }

    /// The integer coordinates of cell c.
    pub fn coord(&self, c: usize) -> [usize; 3] {
        [
            c % self.m[0],
            (c / self.m[0]) % self.m[1],
            c / (self.m[0] * self.m[1]),
        ]
    }

    /// The cell `o` cells away from the cell at `coord`, periodically.
    fn offset(&self, coord: &[usize; 3], o: &[i64; 3]) -> usize {
        let mut idx = 0;
        for k in (0..3).rev() {
            let mk = self.m[k] as i64;
            idx = idx * mk + (coord[k] as i64 + o[k]).rem_euclid(mk);
        }
        idx as usize
    }
}

impl Cells {
    /// The atoms sorted by cell (a counting sort): cell c holds
    /// `atoms[start[c]..start[c + 1]]`, in increasing index.
    pub fn sort(&self, g: &Geometry, x: &[f64]) -> (Vec<usize>, Vec<usize>) {
        let n = x.len() / g.dim;
        let owner: Vec<usize> = (0..n).map(|i| self.of(g, x, i)).collect();
        let mut start = vec![0; self.count() + 1];
        owner.iter().for_each(|&c| start[c + 1] += 1);
        for c in 0..self.count() {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut atoms = vec![0; n];
        for (i, &c) in owner.iter().enumerate() {
            atoms[fill[c]] = i;
            fill[c] += 1;
        }
        (start, atoms)
    }

    /// The cells of the (2 depth + 1)^dim block around cell c whose offset
    /// is lexicographically positive (last axis first), with their offsets:
    /// each unordered pair of cells within the block appears once. Needs
    /// m > 2 depth per axis.
    pub fn forward_block(&self, g: &Geometry, c: usize, depth: usize) -> Vec<(usize, [i64; 3])> {
        let r = depth as i64;
        let coord = self.coord(c);
        let span = |k: usize| if k < g.dim { -r..=r } else { 0..=0 };
        let mut out = Vec::new();
        for oz in span(2) {
            for oy in span(1) {
                for ox in span(0) {
                    let o = [ox, oy, oz];
                    let forward = o.iter().rev().find(|&&v| v != 0).is_some_and(|&v| v > 0);
                    if !forward {
                        continue;
                    }
                    out.push((self.offset(&coord, &o), o));
                }
            }
        }
        out
    }
}

/// Forward neighbours: each unordered pair of adjacent cells appears once.
const HALF_SHELL_3D: [[i64; 3]; 13] = [
    [1, 0, 0],
    [-1, 1, 0],
    [0, 1, 0],
    [1, 1, 0],
    [-1, -1, 1],
    [0, -1, 1],
    [1, -1, 1],
    [-1, 0, 1],
    [0, 0, 1],
    [1, 0, 1],
    [-1, 1, 1],
    [0, 1, 1],
    [1, 1, 1],
];
const HALF_SHELL_2D: [[i64; 3]; 4] = [[1, 0, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0]];

/// The chaining mesh of sec.6.2.1 with the atoms sorted into per-cell lists
/// (a counting sort: `start[c]..start[c + 1]` indexes `atoms`).
#[derive(Default)]
pub struct ChainingMesh {
    pub factor: f64,
    start: Vec<usize>,
    atoms: Vec<usize>,
}

impl ChainingMesh {
    pub fn new(factor: f64) -> Self {
        ChainingMesh {
            factor: factor.max(1.0),
            ..Default::default()
        }
    }
}

impl NeighbourSearch for ChainingMesh {
    fn forces(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], out: &mut Forces) {
        let Some(cells) = Cells::new(g, self.factor * lj.rc) else {
            return AllPairs.forces(g, lj, x, out);
        };
        (self.start, self.atoms) = cells.sort(g, x);
        out.reset(x.len());
        for c in 0..cells.count() {
            let own = &self.atoms[self.start[c]..self.start[c + 1]];
            for (a, &i) in own.iter().enumerate() {
                for &j in &own[a + 1..] {
                    out.pair(g, lj, x, i, j);
                }
            }
            for d in cells.half_shell(g, c) {
                for &i in own {
                    for &j in &self.atoms[self.start[d]..self.start[d + 1]] {
                        out.pair(g, lj, x, i, j);
                    }
                }
            }
        }
    }
    fn name(&self) -> &'static str {
        "chaining_mesh"
    }
}

/// The linked lists of sec.6.2.2, exactly as the notes build them: HOC(q)
/// the head of chain of cell q, LL(i) the next atom after i; both 1-based,
/// 0 meaning "none" (the coordinates themselves are not moved).
#[derive(Default)]
pub struct LinkedList {
    pub hoc: Vec<usize>,
    pub ll: Vec<usize>,
}

impl LinkedList {
    /// Steps (1) and (2) of the notes: clear HOC, then push each atom onto
    /// its cell's chain.
    pub fn build(&mut self, g: &Geometry, cells: &Cells, x: &[f64]) {
        let n = x.len() / g.dim;
        self.hoc = vec![0; cells.count()];
        self.ll = vec![0; n + 1];
        for i in 1..=n {
            let q = cells.of(g, x, i - 1);
            self.ll[i] = self.hoc[q];
            self.hoc[q] = i;
        }
    }

    /// Every candidate pair once: each atom with the atoms after it on its
    /// own chain and with the chains of the forward half of its shell.
    pub fn for_each_candidate(
        &self,
        g: &Geometry,
        cells: &Cells,
        mut visit: impl FnMut(usize, usize),
    ) {
        for q in 0..cells.count() {
            let shell = cells.half_shell(g, q);
            for i in self.chain(q) {
                let mut j = self.ll[i + 1];
                while j != 0 {
                    visit(i, j - 1);
                    j = self.ll[j];
                }
                for &d in &shell {
                    self.chain(d).for_each(|j| visit(i, j));
                }
            }
        }
    }

    fn chain(&self, q: usize) -> ChainIter<'_> {
        ChainIter {
            ll: &self.ll,
            next: self.hoc[q],
        }
    }
}

struct ChainIter<'a> {
    ll: &'a [usize],
    next: usize,
}

impl Iterator for ChainIter<'_> {
    type Item = usize;
    fn next(&mut self) -> Option<usize> {
        (self.next != 0).then(|| {
            let i = self.next;
            self.next = self.ll[i];
            i - 1
        })
    }
}

impl NeighbourSearch for LinkedList {
    fn forces(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], out: &mut Forces) {
        let Some(cells) = Cells::new(g, lj.rc) else {
            return AllPairs.forces(g, lj, x, out);
        };
        self.build(g, &cells, x);
        out.reset(x.len());
        self.for_each_candidate(g, &cells, |i, j| out.pair(g, lj, x, i, j));
    }
    fn name(&self) -> &'static str {
        "linked_list"
    }
}

/// The Verlet list of [`PairList`] with the force loop of
/// [`lj_pair_forces`] (rebuilt when two atoms may have closed the skin).
pub struct VerletList {
    pub list: PairList,
}

impl VerletList {
    pub fn new(skin: f64) -> Self {
        VerletList {
            list: PairList::new(skin),
        }
    }
}

impl NeighbourSearch for VerletList {
    fn forces(&mut self, g: &Geometry, lj: &LennardJones, x: &[f64], out: &mut Forces) {
        self.list.update(g, lj.rc, x);
        out.reset(x.len());
        let sums = lj_pair_forces(g, lj, &self.list, x, &mut out.f, true);
        out.energy = sums.energy;
        out.virial = sums.virial;
        out.pair_tests = self.list.len() as u64;
        out.closest = sums.closest.map(|(i, j, r2)| (i, j, libm::sqrt(r2)));
    }
    fn name(&self) -> &'static str {
        "verlet_list"
    }
}
