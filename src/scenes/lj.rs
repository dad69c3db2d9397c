//! What the Lennard-Jones scenes (md, neighbours, lyapunov) share.

use super::params::format_number;
use super::Params;
use crate::md::geometry::Geometry;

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
