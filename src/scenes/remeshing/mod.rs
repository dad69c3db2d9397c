//! Scene `remeshing`: interpolation kernels and their moments (notes ch.2
//! sec.2.3, eqs. 49-54), and a particle set distorted by a flow, remeshed
//! every k steps (or never) with the chosen kernel.

mod beale_view;
mod figure;
mod flows;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::kernels::Kernel;
use crate::remeshing::{remesh_2d, Grid};
use crate::render::Figure;
use flows::{blob, Flow};

const VIEWS: &[(&str, &str)] = &[
    ("flow", "a distorted particle set"),
    ("kernels", "kernels and their moments"),
    ("beale", "Beale's method against remeshing (1-D)"),
];
const KERNELS: &[(&str, &str)] = &[
    ("ngp", "NGP (m = 1)"),
    ("linear", "linear (m = 2)"),
    ("lambda2", "Λ2 quadratic (m = 3)"),
    ("m4_prime", "M4' (m = 3)"),
    ("m6_prime", "M6' (m = 5)"),
];
const FLOWS: &[(&str, &str)] = &[
    ("rotation", "solid rotation"),
    ("shear", "shear"),
    ("strain", "strain"),
    ("vortex", "vortex (winds up)"),
];

static PARAMS: [ParamSpec; 8] = [
    ParamSpec::choice("view", "view", "flow", VIEWS)
        .help("The flow experiment, or the kernels W(u) with their moment sums."),
    ParamSpec::choice("kernel", "kernel", "m4_prime", KERNELS)
        .help("The interpolation kernel W of eq. 49."),
    ParamSpec::choice("flow", "flow", "vortex", FLOWS)
        .help("What distorts the particles (advected by the exact flow map)."),
    ParamSpec::integer("remesh_every", "remesh every k steps", "5", 0.0, 200.0)
        .help("0 = never remesh: watch the particles distort."),
    ParamSpec::number("h", "mesh spacing h", "0.05", 0.02, 0.2)
        .log()
        .help("Spacing of the remeshing mesh (and of the initial particles)."),
    ParamSpec::number("dt", "time step dt", "0.05", 0.005, 0.5)
        .log()
        .unit("time")
        .help("Time per step; the flow map is exact."),
    ParamSpec::number("overlap", "Beale: overlap eps/h", "1.5", 0.5, 4.0)
        .help("The Gaussian mollifier's radius in particle spacings (view beale)."),
    ParamSpec::integer("beale_iterations", "Beale: at most", "500", 1.0, 5000.0)
        .help("Iterations of Beale's method (view beale)."),
];

pub const SPEC: SceneSpec = SceneSpec {
    name: "remeshing",
    title: "Remeshing",
    lesson: "NGP, linear, quadratic and M4'/M6' kernels, their moments, and remeshing a distorted particle set.",
    try_this: "",
    units: "",
    notes: "ch.2 sec.2.3",
    params: &PARAMS,
    thumbnail: (40, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Remeshing::new(p)),
};

/// The mesh covers [-HALF, HALF]^2.
const HALF: f64 = 1.2;

pub struct Remeshing {
    view: String,
    kernel: Kernel,
    flow: Flow,
    every: u64,
    grid: Grid,
    dt: f64,
    steps: u64,
    /// (x, y, Gamma).
    particles: Vec<(f64, f64, f64)>,
    /// The moments at t = 0: mass, x, y, |x|^2.
    initial: [f64; 4],
    /// What remeshing alone has changed in each moment, summed over the
    /// remeshings (the flow itself moves the first moments).
    remesh_change: [f64; 4],
    history: Vec<Record>,
    remeshes: u64,
    /// The beale view's experiment, when that view is shown.
    beale: Option<beale_view::BealeView>,
}

/// (t, L2 error, remeshing's change of each moment relative to the initial
/// mass, or to the initial |x|^2 moment for the last).
pub type Record = (f64, f64, [f64; 4]);

fn moments(particles: &[(f64, f64, f64)]) -> [f64; 4] {
    particles.iter().fold([0.0; 4], |m, &(x, y, g)| {
        [
            m[0] + g,
            m[1] + g * x,
            m[2] + g * y,
            m[3] + g * (x * x + y * y),
        ]
    })
}

impl Remeshing {
    pub fn new(p: &Params) -> Self {
        let h = p.number("h");
        let n = (2.0 * HALF / h).round() as usize + 1;
        let grid = Grid {
            n,
            h: 2.0 * HALF / (n - 1) as f64,
            origin: -HALF,
            periodic: false,
        };
        let particles: Vec<(f64, f64, f64)> = (0..n * n)
            .map(|k| {
                let (x, y) = (grid.node(k % n), grid.node(k / n));
                (x, y, blob(x, y) * grid.h * grid.h)
            })
            .filter(|p| p.2.abs() > 1e-14)
            .collect();
        let initial = moments(&particles);
        let mut scene = Remeshing {
            view: p.choice("view").to_string(),
            kernel: Kernel::from_name(p.choice("kernel")).unwrap_or(Kernel::M4Prime),
            flow: Flow::from_name(p.choice("flow")),
            every: p.number("remesh_every") as u64,
            grid,
            dt: p.number("dt"),
            steps: 0,
            particles,
            initial,
            remesh_change: [0.0; 4],
            history: Vec::new(),
            remeshes: 0,
            beale: None,
        };
        if scene.view == "beale" {
            scene.beale = Some(beale_view::BealeView::new(
                scene.kernel,
                p.number("overlap"),
                p.number("beale_iterations") as u32,
            ));
        }
        scene.record();
        scene
    }

    fn t(&self) -> f64 {
        self.steps as f64 * self.dt
    }

    /// The field on the mesh: the particles interpolated with the kernel.
    pub fn mesh_field(&self) -> Vec<f64> {
        let h2 = self.grid.h * self.grid.h;
        remesh_2d(self.kernel, self.grid, self.grid, &self.particles)
            .into_iter()
            .map(|g| g / h2)
            .collect()
    }

    /// The exactly advected field on the mesh: the blob at the back-traced point.
    pub fn exact_field(&self) -> Vec<f64> {
        let n = self.grid.n;
        (0..n * n)
            .map(|k| {
                let (x, y) = self
                    .flow
                    .map((self.grid.node(k % n), self.grid.node(k / n)), -self.t());
                blob(x, y)
            })
            .collect()
    }

    fn l2_error(&self) -> f64 {
        let h = self.grid.h;
        let e: f64 = self
            .mesh_field()
            .iter()
            .zip(self.exact_field())
            .map(|(a, b)| (a - b).powi(2))
            .sum();
        libm::sqrt(e * h * h)
    }

    fn record(&mut self) {
        let scale = [
            self.initial[0].abs(),
            self.initial[0].abs(),
            self.initial[0].abs(),
            self.initial[3].abs(),
        ];
        let change = [0, 1, 2, 3].map(|i| self.remesh_change[i] / scale[i]);
        let e = self.l2_error();
        self.history.push((self.t(), e, change));
    }

    /// Eq. 49: new particles at the mesh nodes carrying the interpolated strengths.
    fn remesh(&mut self) {
        let before = moments(&self.particles);
        let n = self.grid.n;
        let strengths = remesh_2d(self.kernel, self.grid, self.grid, &self.particles);
        self.particles = strengths
            .into_iter()
            .enumerate()
            .filter(|(_, g)| *g != 0.0)
            .map(|(k, g)| (self.grid.node(k % n), self.grid.node(k / n), g))
            .collect();
        let after = moments(&self.particles);
        for i in 0..4 {
            self.remesh_change[i] += (after[i] - before[i]).abs();
        }
        self.remeshes += 1;
    }
}

impl Scene for Remeshing {
    fn step(&mut self) -> Result<(), String> {
        if self.view != "flow" {
            return Ok(());
        }
        let (flow, dt) = (self.flow, self.dt);
        for p in &mut self.particles {
            let (x, y) = flow.map((p.0, p.1), dt);
            (p.0, p.1) = (x, y);
        }
        self.steps += 1;
        if self.every > 0 && self.steps.is_multiple_of(self.every) {
            self.remesh();
        }
        self.record();
        Ok(())
    }

    fn observables(&self) -> Vec<Observable> {
        if let Some(b) = &self.beale {
            return b.observables();
        }
        let (t, e, d) = *self.history.last().expect("recorded at t = 0");
        vec![
            Observable::legacy("t", "time t", t),
            Observable::legacy("l2_error", "L2 error of the mesh field", e),
            Observable::legacy(
                "mass_change",
                "remeshing's change of the mass (relative)",
                d[0],
            ),
            Observable::legacy(
                "x_moment_change",
                "remeshing's change of Σ Γ x (/ mass)",
                d[1],
            ),
            Observable::legacy(
                "second_moment_change",
                "remeshing's change of Σ Γ |x|² (relative)",
                d[3],
            ),
            Observable::legacy("particles", "particles", self.particles.len() as f64),
            Observable::legacy("remeshes", "remeshings so far", self.remeshes as f64),
            Observable::legacy(
                "kernel_moments",
                "moments the kernel conserves",
                self.kernel.moments() as f64,
            ),
        ]
    }

    fn series(&self) -> Vec<Series> {
        if let Some(b) = &self.beale {
            return b.series();
        }
        let rows = self
            .history
            .iter()
            .map(|(t, e, d)| vec![*t, *e, d[0], d[1], d[2], d[3]])
            .collect();
        let history = Series {
            name: "history".into(),
            columns: [
                "t",
                "l2_error",
                "mass_change",
                "x_moment_change",
                "y_moment_change",
                "second_moment_change",
            ]
            .map(String::from)
            .to_vec(),
            rows,
        };
        let kernel_rows = (0..=120)
            .map(|i| {
                let u = -3.0 + i as f64 * 0.05;
                std::iter::once(u)
                    .chain(Kernel::ALL.iter().map(|k| k.weight(u)))
                    .collect()
            })
            .collect();
        let mut columns = vec!["u".to_string()];
        columns.extend(Kernel::ALL.iter().map(|k| k.name().to_string()));
        vec![
            history,
            Series {
                name: "kernels".into(),
                columns,
                rows: kernel_rows,
            },
            figure::moment_series(self.kernel),
        ]
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
