//! What a run shows next to its known answer: the invariants (with their
//! drift from the start) and, per preset, the measured number against the
//! classical one (`known`), each with its relative error. A value that
//! cannot be measured yet says why instead of showing a number.

use super::known::{Known, MERGER_RATIO};
use super::observables::{energy, enstrophy, peak_vorticity, Moments};
use super::state::Simulation;
use super::viscous::Diffusion;
use crate::diffusion::norms;

/// One measured number and its known answer.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    pub name: &'static str,
    pub label: &'static str,
    pub measured: Result<f64, String>,
    pub known: Option<f64>,
    /// Where the known answer comes from, or a remark on it.
    pub note: String,
}

impl Readout {
    /// |measured - known| / |known| where both exist and known != 0.
    pub fn relative_error(&self) -> Option<f64> {
        let (m, k) = (*self.measured.as_ref().ok()?, self.known?);
        (k != 0.0).then(|| (m - k).abs() / k.abs())
    }
}

/// The invariants now.
#[derive(Clone, Debug, PartialEq)]
pub struct Invariants {
    pub time: f64,
    pub particles: usize,
    pub moments: Moments,
    /// None where the energy is not defined here (the periodic box), or
    /// when not asked for (it costs a sum over pairs).
    pub energy: Option<f64>,
    pub enstrophy: Option<f64>,
    pub peak_vorticity: Option<f64>,
    /// max |omega| dt: the Lagrangian CFL number (a core turns by about
    /// half of it per step).
    pub lagrangian_cfl: Option<f64>,
    pub core: f64,
}

impl Simulation {
    /// The invariants; the energy only if `with_energy` (O(N^2) below 4,000
    /// particles, the treecode above).
    pub fn invariants(&self, with_energy: bool) -> Invariants {
        let p = &self.particles;
        Invariants {
            time: self.time(),
            particles: p.len(),
            moments: Moments::of(&p.x, &p.gamma),
            energy: if with_energy {
                energy(p, &self.kernel, self.domain)
            } else {
                None
            },
            enstrophy: enstrophy(p),
            peak_vorticity: peak_vorticity(p),
            lagrangian_cfl: peak_vorticity(p).map(|w| w * self.config.dt),
            core: self.kernel.core(),
        }
    }

    /// The relative L2 error of the vorticity against Lamb-Oseen now, read
    /// the way the diffusion method carries it (particle values for none
    /// and PSE, smoothed blobs for core spreading, M4' binning on the
    /// lattice for the random walk), weighted by the particle volume.
    pub fn lamb_oseen_error(&self) -> Result<f64, String> {
        let problem = self.known.lamb_oseen().ok_or("not a Lamb-Oseen flow")?;
        let (t, nu) = (self.time(), self.config.nu);
        let x = &self.particles.x;
        let values = match self.config.diffusion {
            Diffusion::None | Diffusion::Pse => self.particle_values(),
            Diffusion::CoreSpreading | Diffusion::RandomWalk => self.vorticity_at(x),
        }
        .ok_or("no vorticity field to compare")?;
        let exact: Vec<f64> = x
            .iter()
            .map(|&q| problem.value(q, t, nu).unwrap_or(0.0))
            .collect();
        norms::relative_l2(&vec![1.0; x.len()], &values, &exact)
            .ok_or_else(|| "the exact field vanishes at the particles".into())
    }

    /// The preset's measured numbers against their known answers.
    pub fn readouts(&self) -> Vec<Readout> {
        match self.known {
            Known::LambOseen { .. } => self.lamb_oseen_readouts(),
            Known::CoRotating { .. } => self.pair_readouts(),
            Known::Dipole { .. } => vec![Readout {
                name: "speed",
                label: "translation speed",
                measured: self
                    .translation
                    .speed()
                    .ok_or_else(|| "needs 3 steps".into()),
                known: self.known.speed(),
                note: "Gamma / (2 pi d)".into(),
            }],
            Known::Kirchhoff { a, b, .. } => vec![
                rate_readout(self),
                Readout {
                    name: "aspect",
                    label: "aspect ratio a/b",
                    measured: self.rotation.aspect().ok_or_else(|| "no vorticity".into()),
                    known: Some(a.max(b) / a.min(b)),
                    note: if self.known.expected_stable() == Some(true) {
                        "stable below a/b = 3 (Love 1893): stays".into()
                    } else {
                        "unstable above a/b = 3 (Love 1893): the m = 3 wave grows".into()
                    },
                },
            ],
            Known::Sheet { delta } => self.sheet_readouts(delta),
            Known::None => Vec::new(),
        }
    }

    fn sheet_readouts(&self, delta: f64) -> Vec<Readout> {
        let lost = match self.lost_accuracy_at {
            Some(t) => Ok(t),
            None => Err(format!("resolved so far (t = {:.3})", self.time())),
        };
        vec![
            Readout {
                name: "spectral_tail",
                label: "upper half of the sheet's spectrum",
                measured: self.sheet_tail().ok_or_else(|| "no sheet".into()),
                known: None,
                note: format!(
                    "the share of the largest mode above |k| = N/4; the run stops above {:.0e}",
                    self.sheet_tolerance().unwrap_or(0.0)
                ),
            },
            Readout {
                name: "loss_of_accuracy",
                label: "time the sheet stopped being resolved",
                measured: lost,
                known: self.known.singularity_time(),
                note: if delta == 0.0 {
                    "Moore's singularity near t = 0.375 (Moore 1979, Krasny 1986); round-off can win before it".into()
                } else {
                    "delta > 0: no singularity; the sheet rolls up until N points no longer resolve it".into()
                },
            },
        ]
    }

    fn lamb_oseen_readouts(&self) -> Vec<Readout> {
        let (t, nu) = (self.time(), self.config.nu);
        let Known::LambOseen { circulation, a0 } = self.known else {
            return Vec::new();
        };
        let peak = circulation.abs() / (std::f64::consts::PI * (a0 * a0 + 4.0 * nu * t));
        let m2 = norms::second_moment(&self.particles.x, &self.particles.gamma);
        let mass = norms::mass(&self.particles.gamma);
        let nu_eff = if t > 0.0 && mass != 0.0 {
            Ok((m2 - self.initial_second_moment) / (4.0 * mass * t))
        } else {
            Err("needs t > 0".into())
        };
        vec![
            Readout {
                name: "vorticity_error",
                label: "vorticity error (relative L2)",
                measured: self.lamb_oseen_error(),
                known: None,
                note: format!(
                    "against omega = Gamma/(pi a^2) e^(-r^2/a^2), a^2 = a0^2 + 4 nu t, read by {}",
                    self.config.diffusion.label()
                ),
            },
            Readout {
                name: "peak_vorticity",
                label: "peak vorticity",
                measured: self.peak_reading(),
                known: Some(peak),
                note: "Gamma / (pi (a0^2 + 4 nu t))".into(),
            },
            Readout {
                name: "effective_viscosity",
                label: "viscosity from the second moment",
                measured: nu_eff,
                known: Some(nu),
                note: "(sum Gamma |x|^2 (t) - (0)) / (4 Gamma t)".into(),
            },
        ]
    }

    /// The largest vorticity as the diffusion method carries it (the
    /// particles' own values, or the field they make: random walkers keep
    /// their strengths, spread blobs their cores).
    fn peak_reading(&self) -> Result<f64, String> {
        let values = match self.config.diffusion {
            Diffusion::None | Diffusion::Pse => self.particle_values(),
            Diffusion::CoreSpreading | Diffusion::RandomWalk => {
                self.vorticity_at(&self.particles.x)
            }
        };
        values
            .map(|v| v.iter().fold(0.0f64, |m, w| m.max(w.abs())))
            .ok_or_else(|| "no vorticity field".into())
    }

    fn pair_readouts(&self) -> Vec<Readout> {
        let period = self.rotation.rate().map(|r| 2.0 * std::f64::consts::PI / r);
        let Known::CoRotating {
            separation, core, ..
        } = self.known
        else {
            return Vec::new();
        };
        let core_now = match self.config.diffusion {
            Diffusion::None => core,
            _ => libm::sqrt(core * core + 4.0 * self.config.nu * self.time()),
        };
        let b = self.rotation.separation().unwrap_or(separation);
        let onset = self.rotation.merger_onset(MERGER_ONSET);
        let merger = match onset {
            Some(t) => {
                let a = match self.config.diffusion {
                    Diffusion::None => core,
                    _ => libm::sqrt(core * core + 4.0 * self.config.nu * t),
                };
                Ok(a / self.rotation.initial_separation().unwrap_or(separation))
            }
            None => Err(format!("not merging yet (a/b = {:.3} now)", core_now / b)),
        };
        vec![
            Readout {
                name: "period",
                label: "rotation period",
                measured: period.ok_or_else(|| "needs 3 steps".into()),
                known: self.known.period(),
                note: "2 pi^2 d^2 / Gamma".into(),
            },
            Readout {
                name: "separation",
                label: "separation b",
                measured: Ok(b),
                known: Some(separation),
                note: "from the vorticity's principal axes".into(),
            },
            Readout {
                name: "merger_ratio",
                label: "a/b at the onset of merger",
                measured: merger,
                known: Some(0.5 * (MERGER_RATIO.0 + MERGER_RATIO.1)),
                note: format!(
                    "published {}-{} (Meunier et al. 2002, Le Dizes & Verga 2002); onset: the last time b = b0 before b < {MERGER_ONSET} b0",
                    MERGER_RATIO.0, MERGER_RATIO.1
                ),
            },
        ]
    }
}

/// The separation's fraction of its start that marks a merger.
pub const MERGER_ONSET: f64 = 0.9;

fn rate_readout(sim: &Simulation) -> Readout {
    Readout {
        name: "rotation_rate",
        label: "rotation rate",
        measured: sim.rotation.rate().ok_or_else(|| "needs 3 steps".into()),
        known: sim.known.rotation_rate(),
        note: "omega a b / (a + b)^2 (Kirchhoff)".into(),
    }
}
