//! The Lennard-Jones pair potential u(r) = 4 (r^-12 - r^-6) (epsilon =
//! sigma = 1) cut at rc, in the three treatments a student should compare.

use super::real::Real;

crate::choice_enum! {
    /// How the potential is cut at rc.
    pub enum Cutoff {
        /// u(r) for r < rc, 0 beyond: the energy jumps by u(rc) (LAMMPS lj/cut).
        Truncated = ("truncated", "plain cut (energy jumps)"),
        /// u(r) - u(rc): continuous energy, the force still jumps.
        Shifted = ("shifted", "energy-shifted"),
        /// u(r) - u(rc) - (r - rc) u'(rc): energy and force continuous.
        ForceShifted = ("force_shifted", "force-shifted"),
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LennardJones {
    pub rc: f64,
    pub cutoff: Cutoff,
    rc2: f64,
    u_rc: f64,
    du_rc: f64,
}

/// u(r) and u'(r) of the bare potential from r^2.
fn bare(r2: f64) -> (f64, f64) {
    let s2 = 1.0 / r2;
    let s6 = s2 * s2 * s2;
    let u = 4.0 * s6 * (s6 - 1.0);
    let du = -24.0 * s6 * (2.0 * s6 - 1.0) / libm::sqrt(r2);
    (u, du)
}

impl LennardJones {
    pub fn new(rc: f64, cutoff: Cutoff) -> Self {
        let (u_rc, du_rc) = bare(rc * rc);
        LennardJones {
            rc,
            cutoff,
            rc2: rc * rc,
            u_rc,
            du_rc,
        }
    }

    pub fn rc2(&self) -> f64 {
        self.rc2
    }

    /// u(rc) and u'(rc) of the bare potential, which the shifted
    /// treatments subtract.
    pub fn shift_terms(&self) -> (f64, f64) {
        (self.u_rc, self.du_rc)
    }

    /// (pair energy, f/r) at squared distance r2 < rc^2: the force on i is
    /// (f/r) (r_i - r_j). Inlined in the force loops.
    #[inline]
    pub fn pair(&self, r2: f64) -> (f64, f64) {
        self.pair_in(r2)
    }

    /// The same in the arithmetic of T (f64 or f32; the constants rounded
    /// to T once).
    #[inline]
    pub fn pair_in<T: Real>(&self, r2: T) -> (T, T) {
        let s2 = T::of(1.0) / r2;
        let s6 = s2 * s2 * s2;
        let u = T::of(4.0) * s6 * (s6 - T::of(1.0));
        let f_over_r = T::of(24.0) * s6 * (T::of(2.0) * s6 - T::of(1.0)) * s2;
        match self.cutoff {
            Cutoff::Truncated => (u, f_over_r),
            Cutoff::Shifted => (u - T::of(self.u_rc), f_over_r),
            Cutoff::ForceShifted => {
                let r = r2.sqrt();
                let du_rc = T::of(self.du_rc);
                (
                    u - T::of(self.u_rc) - (r - T::of(self.rc)) * du_rc,
                    f_over_r + du_rc / r,
                )
            }
        }
    }

    /// The long-range energy correction per system (docs/REFERENCE.md):
    /// U_lrc = (8/3) pi N rho [1/(3 rc^9) - 1/rc^3].
    pub fn energy_correction(&self, n: usize, density: f64) -> f64 {
        let rc3 = self.rc * self.rc * self.rc;
        8.0 / 3.0
            * std::f64::consts::PI
            * n as f64
            * density
            * (1.0 / (3.0 * rc3 * rc3 * rc3) - 1.0 / rc3)
    }

    /// The pressure correction (Allen and Tildesley eq. 2.144 in reduced units):
    /// P_lrc = (16/3) pi rho^2 [2/(3 rc^9) - 1/rc^3].
    pub fn pressure_correction(&self, density: f64) -> f64 {
        let rc3 = self.rc * self.rc * self.rc;
        16.0 / 3.0
            * std::f64::consts::PI
            * density
            * density
            * (2.0 / (3.0 * rc3 * rc3 * rc3) - 1.0 / rc3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn treatments_agree_inside_and_are_continuous_where_they_say() {
        let (rc, r2) = (2.5, 1.3 * 1.3);
        let t = LennardJones::new(rc, Cutoff::Truncated);
        let s = LennardJones::new(rc, Cutoff::Shifted);
        let f = LennardJones::new(rc, Cutoff::ForceShifted);
        assert_eq!(t.pair(r2).1, s.pair(r2).1);
        let near = (rc - 1e-9) * (rc - 1e-9);
        // docs/REFERENCE.md: the plain cut jumps by u(2.5) = -0.0163.
        assert!(
            (t.pair(near).0 - (-0.016316891)).abs() < 1e-8,
            "{}",
            t.pair(near).0
        );
        assert!(s.pair(near).0.abs() < 1e-9);
        assert!(f.pair(near).0.abs() < 1e-15 && f.pair(near).1.abs() < 1e-8);
        let (u, du) = bare(r2);
        assert!((t.pair(r2).0 - u).abs() < 1e-15 && (t.pair(r2).1 + du / 1.3).abs() < 1e-12);
    }
}
