//! What the Lennard-Jones scenes (md, neighbours, lyapunov) share.

use super::params::format_number;
use super::Params;
use crate::md::geometry::Geometry;

/// The units of the 3-D Lennard-Jones scenes, named once.
pub const UNITS_3D: &str = "Lennard-Jones reduced units: lengths in σ, energies in ε, time in τ = σ√(m/ε), temperature in ε/k_B, pressure in ε/σ³ (m = σ = ε = k_B = 1).";

/// The one cutoff rule ([`Geometry::max_cutoff`]): an `rc` longer than
/// half the box is shortened to it, and the note says so.
pub fn settle_cutoff(p: &mut Params, g: &Geometry) -> Vec<String> {
    let (rc, max) = (p.number("rc"), g.max_cutoff());
    if rc <= max {
        return Vec::new();
    }
    p.correct("rc", max);
    vec![format!(
        "rc = {} is more than half the box (shortest edge {:.4}); set to {}",
        format_number(rc),
        g.shortest_edge(),
        format_number(max)
    )]
}
