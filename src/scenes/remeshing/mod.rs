//! Scene `remeshing`: interpolation kernels and their moments (notes ch.2
//! sec.2.3, eqs. 49-54), a particle set distorted by a flow and remeshed
//! every k steps (or never) with the chosen kernel, and Beale's method
//! against remeshing. The numerics are `remeshing::{experiment,
//! comparison}` and `kernels`.

mod beale_figure;
mod figure;
mod readings;

use super::{Observable, ParamSpec, Params, Scene, SceneSpec, Series};
use crate::choice_enum;
use crate::kernels::Kernel;
use crate::remeshing::comparison::Comparison;
use crate::remeshing::experiment::FlowExperiment;
use crate::remeshing::flows::Flow;
use crate::render::Figure;

choice_enum! {
    /// What the figure shows.
    pub enum View {
        Flow = ("flow", "a distorted particle set"),
        Kernels = ("kernels", "kernels and their moments"),
        Beale = ("beale", "Beale's method against remeshing (1-D)"),
    }
}

static PARAMS: [ParamSpec; 8] = [
    ParamSpec::choice("view", "view", "flow", &View::OPTIONS)
        .help("The flow experiment, the kernels W(u) with their moment sums, or Beale's method."),
    ParamSpec::choice("kernel", "kernel", "m4_prime", &Kernel::OPTIONS)
        .help("The interpolation kernel W of eq. 49."),
    ParamSpec::choice("flow", "flow", "vortex", &Flow::OPTIONS)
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
    try_this: "Press Play with remesh every 0 and watch the vortex wind the blob into a spiral the particles can no longer represent; then remesh every 5 steps and compare the L2 error, and try NGP against M4'.",
    units: "Dimensionless: the blob lives in [-1.2, 1.2]^2 with unit peak; time in units of the flows' rates.",
    notes: "ch.2 sec.2.3",
    params: &PARAMS,
    thumbnail: (40, 0),
    speed: 1,
    settle: super::nothing_to_settle,
    build: |p| Box::new(Remeshing::new(p)),
};

pub struct Remeshing {
    view: View,
    kernel: Kernel,
    flow: FlowExperiment,
    /// The beale view's experiment, when that view is shown.
    beale: Option<Comparison>,
}

impl Remeshing {
    pub fn new(p: &Params) -> Self {
        let (view, kernel) = (p.pick::<View>("view"), p.pick::<Kernel>("kernel"));
        let flow = FlowExperiment::new(
            kernel,
            p.pick::<Flow>("flow"),
            p.number("remesh_every") as u64,
            p.number("h"),
            p.number("dt"),
        );
        let beale = (view == View::Beale).then(|| {
            Comparison::new(
                kernel,
                p.number("overlap"),
                p.number("beale_iterations") as u32,
            )
        });
        Remeshing {
            view,
            kernel,
            flow,
            beale,
        }
    }
}

impl Scene for Remeshing {
    fn step(&mut self) -> Result<(), String> {
        if self.view == View::Flow {
            self.flow.step();
        }
        Ok(())
    }

    fn still(&self) -> Option<&'static str> {
        match self.view {
            View::Flow => None,
            View::Kernels => Some("the kernels and their moment sums do not change in time"),
            View::Beale => Some(
                "Beale's iteration and the remeshing are computed once, when the view is built",
            ),
        }
    }

    fn inactive(&self) -> Vec<(&'static str, &'static str)> {
        let flow_only = "only the flow view advects particles";
        let beale_only = "only the beale view runs Beale's method";
        match self.view {
            View::Flow => vec![("overlap", beale_only), ("beale_iterations", beale_only)],
            View::Kernels => vec![
                ("flow", flow_only),
                ("remesh_every", flow_only),
                ("h", flow_only),
                ("dt", flow_only),
                ("overlap", beale_only),
                ("beale_iterations", beale_only),
            ],
            View::Beale => vec![
                ("flow", flow_only),
                ("remesh_every", flow_only),
                (
                    "h",
                    "the beale view's particles have a spacing of their own (0.1)",
                ),
                ("dt", flow_only),
            ],
        }
    }

    fn observables(&self) -> Vec<Observable> {
        match &self.beale {
            Some(b) => readings::beale(b),
            None => readings::flow(&self.flow),
        }
    }

    fn series(&self) -> Vec<Series> {
        match &self.beale {
            Some(b) => readings::beale_series(b),
            None => readings::flow_series(&self.flow, self.kernel),
        }
    }

    fn figure(&self) -> Figure {
        figure::build(self)
    }
}
