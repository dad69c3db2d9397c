//! The quadtree of Barnes & Hut (Nature 324, 1986) in 2-D: the bounding
//! square of the sources split into four until a cell holds at most
//! `leaf_size` particles. The particles are reordered so every cell's are
//! one contiguous run, which the near-field loops read straight through.

/// One cell of the tree.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Lower-left corner and side of the cell's square.
    pub min: [f64; 2],
    pub side: f64,
    pub depth: u32,
    /// The cell's particles are `start..end` of the tree's order.
    pub start: usize,
    pub end: usize,
    /// Index of the first of the (up to 4, consecutive) children; 0 for a
    /// leaf (the root is cell 0, never anyone's child).
    pub first_child: usize,
    pub children: usize,
}

impl Cell {
    pub fn is_leaf(&self) -> bool {
        self.children == 0
    }
    pub fn count(&self) -> usize {
        self.end - self.start
    }
    pub fn centre(&self) -> [f64; 2] {
        [self.min[0] + 0.5 * self.side, self.min[1] + 0.5 * self.side]
    }
}

/// Below this side a cell is not split further (coincident particles).
const MAX_DEPTH: u32 = 40;

/// The tree over a set of points.
#[derive(Clone, Debug)]
pub struct Quadtree {
    pub cells: Vec<Cell>,
    /// order[k] is the input index of the k-th particle in tree order.
    pub order: Vec<usize>,
    pub leaf_size: usize,
}

impl Quadtree {
    /// Builds the tree; `leaf_size` is at least 1.
    pub fn build(points: &[[f64; 2]], leaf_size: usize) -> Quadtree {
        let leaf_size = leaf_size.max(1);
        let (min, side) = bounding_square(points);
        let mut tree = Quadtree {
            cells: vec![Cell {
                min,
                side,
                depth: 0,
                start: 0,
                end: points.len(),
                first_child: 0,
                children: 0,
            }],
            order: (0..points.len()).collect(),
            leaf_size,
        };
        // Breadth-first, so children of one cell are consecutive.
        let mut next = 0;
        while next < tree.cells.len() {
            tree.split(next, points);
            next += 1;
        }
        tree
    }

    fn split(&mut self, c: usize, points: &[[f64; 2]]) {
        let cell = self.cells[c];
        if cell.count() <= self.leaf_size || cell.depth >= MAX_DEPTH {
            return;
        }
        let half = 0.5 * cell.side;
        let mid = [cell.min[0] + half, cell.min[1] + half];
        let quadrant = |p: [f64; 2]| usize::from(p[0] >= mid[0]) + 2 * usize::from(p[1] >= mid[1]);
        // Counting sort of the cell's run by quadrant.
        let run = &mut self.order[cell.start..cell.end];
        let mut counts = [0usize; 4];
        for &k in run.iter() {
            counts[quadrant(points[k])] += 1;
        }
        let mut offsets = [0usize; 4];
        for q in 1..4 {
            offsets[q] = offsets[q - 1] + counts[q - 1];
        }
        let mut sorted = vec![0usize; run.len()];
        let mut fill = offsets;
        for &k in run.iter() {
            let q = quadrant(points[k]);
            sorted[fill[q]] = k;
            fill[q] += 1;
        }
        run.copy_from_slice(&sorted);
        let first = self.cells.len();
        for q in 0..4 {
            if counts[q] == 0 {
                continue;
            }
            let min = [
                cell.min[0] + half * (q % 2) as f64,
                cell.min[1] + half * (q / 2) as f64,
            ];
            let start = cell.start + offsets[q];
            self.cells.push(Cell {
                min,
                side: half,
                depth: cell.depth + 1,
                start,
                end: start + counts[q],
                first_child: 0,
                children: 0,
            });
        }
        self.cells[c].first_child = first;
        self.cells[c].children = self.cells.len() - first;
    }

    /// The children of cell c.
    pub fn children(&self, c: usize) -> std::ops::Range<usize> {
        let cell = &self.cells[c];
        cell.first_child..cell.first_child + cell.children
    }

    /// The deepest level.
    pub fn depth(&self) -> u32 {
        self.cells.iter().map(|c| c.depth).max().unwrap_or(0)
    }
}

/// The smallest square (slightly enlarged, so the points on its upper
/// edges fall inside) holding every point; the unit square at the origin
/// when there are none.
fn bounding_square(points: &[[f64; 2]]) -> ([f64; 2], f64) {
    if points.is_empty() {
        return ([0.0, 0.0], 1.0);
    }
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in points {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let side = if side > 0.0 {
        side * (1.0 + 1e-12)
    } else {
        1.0
    };
    (lo, side)
}
