//! The cost of one force evaluation as N grows, for every method, measured
//! with the injected clock (so in the browser it is the browser's cost).

use super::{search, METHODS};
use crate::md::lattice::gas_2d;
use crate::md::neighbours::Forces;
use crate::md::LennardJones;
use crate::scenes::Series;

pub const SIZES: [usize; 8] = [100, 200, 400, 800, 1600, 3200, 6400, 12800];
/// All pairs beyond this N would hold a frame for too long.
const ALL_PAIRS_MAX: usize = 3200;
/// Evaluations per measurement; the fastest counts.
const REPEATS: usize = 3;

pub struct CostSweep {
    density: f64,
    lj: LennardJones,
    cell_factor: f64,
    skin: f64,
    /// Milliseconds per evaluation, [method][size].
    pub ms: Vec<Vec<f64>>,
    next: usize,
}

impl CostSweep {
    pub fn new(density: f64, lj: LennardJones, cell_factor: f64, skin: f64) -> Self {
        CostSweep {
            density,
            lj,
            cell_factor,
            skin,
            ms: vec![vec![f64::NAN; SIZES.len()]; METHODS.len()],
            next: 0,
        }
    }

    fn total() -> usize {
        METHODS.len() * SIZES.len()
    }

    pub fn progress(&self) -> f64 {
        self.next as f64 / Self::total() as f64
    }

    pub fn work(&mut self, clock: &dyn Fn() -> f64, budget_ms: f64) -> Option<f64> {
        if self.next >= Self::total() {
            return None;
        }
        let begin = clock();
        while self.next < Self::total() && clock() - begin < budget_ms {
            let (m, k) = (self.next / SIZES.len(), self.next % SIZES.len());
            self.next += 1;
            let (name, n) = (METHODS[m].0, SIZES[k]);
            if name == "all_pairs" && n > ALL_PAIRS_MAX {
                continue;
            }
            let s = gas_2d(n, self.density, 1.0, 1);
            let g = s.geometry();
            let mut finder = search(name, self.cell_factor, self.skin);
            let mut f = Forces::default();
            finder.forces(&g, &self.lj, &s.x, &mut f); // a Verlet list builds here
            let best = (0..REPEATS)
                .map(|_| {
                    let t = clock();
                    finder.forces(&g, &self.lj, &s.x, &mut f);
                    clock() - t
                })
                .fold(f64::INFINITY, f64::min);
            self.ms[m][k] = best;
        }
        (self.next < Self::total()).then(|| self.progress())
    }

    pub fn series(&self) -> Series {
        let mut columns = vec!["n".to_string()];
        columns.extend(METHODS.iter().map(|(name, _)| format!("{name}_ms")));
        let rows = SIZES
            .iter()
            .enumerate()
            .map(|(k, n)| {
                std::iter::once(*n as f64)
                    .chain(self.ms.iter().map(|row| row[k]))
                    .collect()
            })
            .collect();
        Series {
            name: "cost".into(),
            columns,
            rows,
        }
    }
}
