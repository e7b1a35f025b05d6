//! The variable table of BouncingBall, declared once, with the value references of
//! Reference-FMUs' BouncingBall (0 is FMI 3.0's `time`).

use super::{BallOutputs, BallSettings, V_MIN};
use crate::fmu::schema::{Causality, Deps, Kind, Variability, Variable};

/// A row of this table.
pub type Row = Variable<BallSettings, BallOutputs>;

/// A continuous value the model calculates: it depends on the ball's state only (there are no
/// inputs; the start is h0 and v0).
const fn calculated(
    vr: u32,
    name: &'static str,
    causality: Causality,
    unit: &'static str,
    description: &'static str,
    get: fn(&BallOutputs) -> f64,
) -> Row {
    Row::new(
        vr,
        name,
        causality,
        Variability::Continuous,
        description,
        Kind::RealOutput(get),
    )
    .units(Some(unit), None)
    .deps(Deps::States)
}

/// A Real parameter of the ball, fixed after initialization.
const fn parameter(
    vr: u32,
    name: &'static str,
    description: &'static str,
    get: fn(&BallSettings) -> f64,
    set: fn(&mut BallSettings, f64),
) -> Row {
    Row::new(
        vr,
        name,
        Causality::Parameter,
        Variability::Fixed,
        description,
        Kind::RealSetting { get, set },
    )
}

pub static VARIABLES: &[Row] = &[
    calculated(
        1,
        "h",
        Causality::Output,
        "m",
        "Position of the ball (height above the ground)",
        |o| o.h,
    ),
    calculated(
        2,
        "der_h",
        Causality::Local,
        "m/s",
        "Derivative of h",
        |o| o.der_h,
    )
    .derivative_of("h", Deps::On(&["v"])),
    calculated(
        3,
        "v",
        Causality::Output,
        "m/s",
        "Velocity of the ball (upward positive)",
        |o| o.v,
    ),
    calculated(
        4,
        "der_v",
        Causality::Local,
        "m/s2",
        "Derivative of v",
        |o| o.der_v,
    )
    .derivative_of("v", Deps::None),
    parameter(
        5,
        "g",
        "Gravity acting on the ball (negative: downward)",
        |s| s.g,
        |s, v| s.g = v,
    )
    .units(Some("m/s2"), None)
    .at_most(0.0),
    parameter(
        6,
        "e",
        "Coefficient of restitution",
        |s| s.e,
        |s, v| s.e = v,
    )
    .range(0.0, 1.0),
    Row::new(
        7,
        "v_min",
        Causality::Local,
        Variability::Constant,
        "Velocity below which the ball stops bouncing",
        Kind::RealConstant(V_MIN),
    )
    .units(Some("m/s"), None),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_passes_the_schema_checks() {
        assert_eq!(
            crate::fmu::schema::table_problems(VARIABLES),
            Vec::<String>::new()
        );
    }
}
