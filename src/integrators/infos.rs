//! What each scheme declares: order, storage, force evaluations per step.
//! Storage counts f64 words per degree of freedom of y = (x, v), the state
//! included (the notes' N, sec.6.1): x, v and a are half a word each.

use super::scheme::{Evals, SchemeInfo};

const fn info(
    name: &'static str,
    label: &'static str,
    order: u32,
    storage: f64,
    evals: Evals,
    notes: &'static str,
) -> SchemeInfo {
    SchemeInfo {
        name,
        label,
        order,
        storage,
        jacobian: 0.0,
        evals,
        symplectic: false,
        notes,
    }
}

const fn symplectic(mut s: SchemeInfo) -> SchemeInfo {
    s.symplectic = true;
    s
}

/// Newton's matrix (N^2) plus da/dx and da/dv ((N/2)^2 each).
const fn implicit(mut s: SchemeInfo) -> SchemeInfo {
    s.jacobian = 1.5;
    s
}

pub const EXPLICIT_EULER: SchemeInfo = info(
    "euler",
    "explicit Euler",
    1,
    2.0,
    Evals::Fixed(1),
    "eqs. 11-12, Example 1.2",
);
pub const IMPLICIT_EULER: SchemeInfo = implicit(info(
    "implicit_euler",
    "implicit Euler",
    1,
    4.0,
    Evals::PerNewtonIteration { extra: 0 },
    "Example 1.2, sec.5.0.1",
));
pub const TRAPEZOIDAL: SchemeInfo = implicit(info(
    "trapezoidal",
    "trapezoidal",
    2,
    5.0,
    Evals::PerNewtonIteration { extra: 1 },
    "Example 1.2",
));
pub const AB2: SchemeInfo = info(
    "ab2",
    "Adams-Bashforth 2",
    2,
    3.0,
    Evals::Fixed(1),
    "Example 1.2",
);
pub const AB3: SchemeInfo = info(
    "ab3",
    "Adams-Bashforth 3",
    3,
    4.0,
    Evals::Fixed(1),
    "Example 1.2",
);
pub const TWO_STEP_LEAPFROG: SchemeInfo = info(
    "two_step_leapfrog",
    "two-step leapfrog",
    2,
    3.0,
    Evals::Fixed(1),
    "sec.5 (y^{n+1} = y^{n-1} + 2 dt f^n)",
);
pub const LEAPFROG: SchemeInfo = symplectic(info(
    "leapfrog",
    "leapfrog (staggered)",
    2,
    2.0,
    Evals::Fixed(1),
    "eqs. 13-14",
));
pub const STORMER_VERLET: SchemeInfo = symplectic(info(
    "stormer_verlet",
    "Stormer-Verlet (position form)",
    2,
    2.0,
    Evals::Fixed(1),
    "sec.4.3",
));
pub const VELOCITY_VERLET: SchemeInfo = symplectic(info(
    "velocity_verlet",
    "velocity Verlet",
    2,
    1.5,
    Evals::Fixed(1),
    "sec.7.1",
));
pub const POSITION_VERLET: SchemeInfo = symplectic(info(
    "position_verlet",
    "position Verlet",
    2,
    1.5,
    Evals::Fixed(1),
    "sec.7.1",
));
pub const VELOCITY_CORRECTED_VERLET: SchemeInfo = symplectic(info(
    "velocity_corrected_verlet",
    "velocity-corrected Verlet",
    2,
    3.5,
    Evals::Fixed(1),
    "sec.7.1",
));
pub const RK4: SchemeInfo = info(
    "rk4",
    "RK4 (classical, 4N)",
    4,
    4.0,
    Evals::Fixed(4),
    "sec.6.1",
);
pub const WILLIAMSON_RK3: SchemeInfo = info(
    "williamson_rk3",
    "Williamson RK3 (2N)",
    3,
    2.0,
    Evals::Fixed(3),
    "Example 1.4",
);
pub const RESPA: SchemeInfo = symplectic(info(
    "respa",
    "r-RESPA (Tuckerman)",
    2,
    2.0,
    Evals::Respa,
    "ref. [12]",
));

/// Every scheme, in the order the scene lists them.
pub const ALL: [&SchemeInfo; 14] = [
    &EXPLICIT_EULER,
    &IMPLICIT_EULER,
    &TRAPEZOIDAL,
    &AB2,
    &AB3,
    &TWO_STEP_LEAPFROG,
    &LEAPFROG,
    &STORMER_VERLET,
    &VELOCITY_VERLET,
    &POSITION_VERLET,
    &VELOCITY_CORRECTED_VERLET,
    &RK4,
    &WILLIAMSON_RK3,
    &RESPA,
];
