//! Flows that distort a particle set, each with its exact flow map, so the
//! only error the scene shows is the remeshing's.

crate::choice_enum! {
    /// Flows with exact flow maps.
    pub enum Flow {
        /// Solid rotation, omega = 1.
        Rotation = ("rotation", "solid rotation"),
        /// Shear u = (y, 0).
        Shear = ("shear", "shear"),
        /// Strain u = (x/2, -y/2).
        Strain = ("strain", "strain"),
        /// A vortex omega(r) = 2 exp(-r^2 / 0.25): differential rotation winds the field up.
        Vortex = ("vortex", "vortex (winds up)"),
    }
}

impl Flow {
    /// Where the flow carries (x, y) in time t (t < 0 runs it backwards).
    pub fn map(self, (x, y): (f64, f64), t: f64) -> (f64, f64) {
        match self {
            Flow::Rotation | Flow::Vortex => {
                let omega = if self == Flow::Rotation {
                    1.0
                } else {
                    2.0 * libm::exp(-(x * x + y * y) / 0.25)
                };
                let (s, c) = (libm::sin(omega * t), libm::cos(omega * t));
                (c * x - s * y, s * x + c * y)
            }
            Flow::Shear => (x + y * t, y),
            Flow::Strain => (x * libm::exp(0.5 * t), y * libm::exp(-0.5 * t)),
        }
    }
}

/// The initial field: a Gaussian blob off the centre.
pub fn blob(x: f64, y: f64) -> f64 {
    libm::exp(-((x - 0.3) * (x - 0.3) + y * y) / (2.0 * 0.1 * 0.1))
}
