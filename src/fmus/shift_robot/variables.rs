//! The variable table of the ShiftRobot FMU: every parameter, input and output of the model
//! (docs/model.md, "Variables"), declared once with a pinned value reference. Getters, setters,
//! start values, the model description, the documentation page and the CLI's CSV columns are
//! all generated from [`VARIABLES`].

use crate::fmu::schema::{Causality, Deps, Kind, Variability, Variable};
use crate::model::{Outputs, Settings};

/// A row of this table.
pub type Row = Variable<Settings, Outputs>;

macro_rules! real_setting {
    ($vr:expr, $name:expr, $caus:ident, $var:ident, $unit:expr, $disp:expr, $desc:expr, $($path:ident).+) => {
        Row::new($vr, $name, Causality::$caus, Variability::$var, $desc, Kind::RealSetting {
            get: |s| s.$($path).+,
            set: |s, v| s.$($path).+ = v,
        })
        .units($unit, $disp)
    };
}

macro_rules! bool_setting {
    ($vr:expr, $name:expr, $caus:ident, $var:ident, $desc:expr, $($path:ident).+) => {
        Row::new($vr, $name, Causality::$caus, Variability::$var, $desc, Kind::BoolSetting {
            get: |s| s.$($path).+,
            set: |s, v| s.$($path).+ = v,
        })
    };
}

/// A calculated value: `Real`, `Integer` or `Boolean`, an output of that type; `Local`, a
/// continuous value that is no output (a state or its derivative).
macro_rules! output {
    (@discrete $vr:expr, $name:expr, $desc:expr, $kind:ident, $field:ident) => {
        Row::new($vr, $name, Causality::Output, Variability::Discrete, $desc, Kind::$kind(|o| o.$field))
            .deps(ROD)
            .initial_inputs(START)
    };
    (@continuous $caus:ident, $vr:expr, $name:expr, $unit:expr, $disp:expr, $desc:expr, $field:ident) => {
        Row::new($vr, $name, Causality::$caus, Variability::Continuous, $desc, Kind::RealOutput(|o| o.$field))
            .units($unit, $disp)
            .deps(ROD)
            .initial_inputs(START)
    };
    ($vr:expr, $name:expr, Real, $unit:expr, $disp:expr, $desc:expr, $field:ident) => {
        output!(@continuous Output, $vr, $name, $unit, $disp, $desc, $field)
    };
    ($vr:expr, $name:expr, Local, $unit:expr, $disp:expr, $desc:expr, $field:ident) => {
        output!(@continuous Local, $vr, $name, $unit, $disp, $desc, $field)
    };
    ($vr:expr, $name:expr, Integer, $desc:expr, $field:ident) => {
        output!(@discrete $vr, $name, $desc, IntegerOutput, $field)
    };
    ($vr:expr, $name:expr, Boolean, $desc:expr, $field:ident) => {
        output!(@discrete $vr, $name, $desc, BoolOutput, $field)
    };
}

const M: Option<&str> = Some("m");
const MM: Option<&str> = Some("mm");
const RAD: Option<&str> = Some("rad");
const DEGU: Option<&str> = Some("deg");
const KG: Option<&str> = Some("kg");
const KGM2: Option<&str> = Some("kg.m2");
const NM: Option<&str> = Some("N.m");
const N: Option<&str> = Some("N");
const J: Option<&str> = Some("J");
const S: Option<&str> = Some("s");
const NONE: Option<&str> = None;

/// Outputs depend on the continuous states and, in the active phase, directly on the rod
/// position `x` (the lever follows the rod) and on `y` (the transverse angle).
/// The forces, the acceleration and the energy also depend on the base's acceleration.
const ROD: Deps = Deps::StatesAnd(&["x", "y", "base_ax", "base_ay"]);

/// In Initialization Mode everything calculated depends on the start: locked, the lever at
/// `phi0`; unlocked, where the rod (`x`, `y`) puts it.
const START: &[&str] = &["x", "y", "locked", "base_ax", "base_ay"];

/// The acceleration and the friction power depend on the lever's angle and speed, not on the
/// friction work.
const MECHANICAL: Deps = Deps::On(&["phi1", "phi1_dot"]);

/// The acceleration also depends on the base's acceleration.
const ACCELERATION: Deps = Deps::On(&["phi1", "phi1_dot", "base_ax", "base_ay"]);

/// The variables of the FMU, in the order of the model description. Value references are
/// pinned here and never follow the order.
pub static VARIABLES: &[Row] = &[
    // ---- robot geometry and inertia (docs/model.md section 1)
    real_setting!(
        1,
        "l1",
        Parameter,
        Fixed,
        M,
        MM,
        "Length of Link 1 (shift lever), A to B",
        config.robot.l1
    ).range(0.0, 10.0),

    real_setting!(
        2,
        "rho1",
        Parameter,
        Fixed,
        M,
        MM,
        "A to centroid of Link 1",
        config.robot.rho1
    ).range(0.0, 10.0),

    real_setting!(
        3,
        "m1",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 1",
        config.robot.m1
    ).range(0.0, 1000.0),

    real_setting!(
        4,
        "J1",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 1 about its centroid",
        config.robot.j1
    ).range(0.0, 100.0),

    real_setting!(
        5,
        "l2",
        Parameter,
        Fixed,
        M,
        MM,
        "Length of Link 2, B to C",
        config.robot.l2
    ).range(0.0, 10.0),

    real_setting!(
        6,
        "rho2",
        Parameter,
        Fixed,
        M,
        MM,
        "Centroid of Link 2 measured from C",
        config.robot.rho2
    ).range(0.0, 10.0),

    real_setting!(
        7,
        "m2",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 2",
        config.robot.m2
    ).range(0.0, 1000.0),

    real_setting!(
        8,
        "J2",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 2 about its centroid",
        config.robot.j2
    ).range(0.0, 100.0),

    real_setting!(
        9,
        "rho3",
        Parameter,
        Fixed,
        M,
        MM,
        "D to centroid of Link 3",
        config.robot.rho3
    ).range(0.0, 10.0),

    real_setting!(
        10,
        "m3",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 3",
        config.robot.m3
    ).range(0.0, 1000.0),

    real_setting!(
        11,
        "J3",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 3 about its centroid",
        config.robot.j3
    ).range(0.0, 100.0),

    real_setting!(
        12,
        "H",
        Parameter,
        Fixed,
        M,
        MM,
        "Height of D (actuator carriage) above the lever pivot A",
        config.robot.h
    ).range(0.0, 10.0),

    real_setting!(
        13,
        "g",
        Parameter,
        Fixed,
        Some("m/s2"),
        NONE,
        "Gravity",
        config.robot.g
    ).range(0.0, 100.0),

    bool_setting!(
        30,
        "robot_attached",
        Parameter,
        Fixed,
        "Robot attached (false: the lever alone, Eq. 11)",
        config.robot_attached
    ),
    real_setting!(
        14,
        "phi0",
        Parameter,
        Fixed,
        RAD,
        DEGU,
        "Start lever angle when starting locked (passive process from rest)",
        config.phi0
    ).range(0.0, std::f64::consts::PI),

    // ---- detent (docs/model.md sections 4-5)
    Row::new(
        40,
        "detent_profile",
        Causality::Parameter,
        Variability::Fixed,
        "Plate profile CSV (x_mm,y_mm): a file name under resources/ or an absolute path",
        Kind::StringSetting {
            get: |s| &s.detent_profile,
            set: |s, v| s.detent_profile = v.to_string(),
        },
    ),
    real_setting!(
        15,
        "detent_k",
        Parameter,
        Fixed,
        Some("N/m"),
        NONE,
        "Detent spring stiffness k",
        detent.k
    ).range(0.0, 1.000000e08),

    real_setting!(
        16,
        "detent_x0",
        Parameter,
        Fixed,
        M,
        MM,
        "Spring deformation with the ball in P, x0",
        detent.x0
    ).range(-10.0, 10.0),

    real_setting!(
        17,
        "detent_R0",
        Parameter,
        Fixed,
        M,
        MM,
        "Ball-centre radius in P, R0",
        detent.r0
    ).range(0.0, 10.0),

    real_setting!(
        18,
        "detent_ball_radius",
        Parameter,
        Fixed,
        M,
        MM,
        "Ball radius r",
        detent.ball_radius
    ).range(0.0, 10.0),

    real_setting!(
        19,
        "detent_offset",
        Parameter,
        Fixed,
        RAD,
        DEGU,
        "Spring-lever offset delta (alpha = phi1 - delta)",
        detent.offset
    ).range(-std::f64::consts::PI, std::f64::consts::PI),

    real_setting!(
        20,
        "mu",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Friction coefficient between ball and plate",
        detent.mu
    ).range(0.0, 10.0),

    real_setting!(
        21,
        "restitution",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Restitution coefficient e of the passive-joint blocks",
        detent.restitution
    ).range(0.0, 1.0),
    real_setting!(
        32,
        "end_stop_restitution",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Restitution coefficient of the housing's end stops, beyond P and beyond S",
        detent.end_stop_restitution
    ).range(0.0, 1.0),
    real_setting!(
        33,
        "end_stop_margin",
        Parameter,
        Fixed,
        RAD,
        DEGU,
        "How far inside the plate's travel the end stops stand (lever angle)",
        detent.end_stop_margin
    ).range(0.0, 0.5),

    real_setting!(
        26,
        "profile_noise",
        Parameter,
        Fixed,
        M,
        MM,
        "Standard deviation of the plate profile's measurement in y: 0 interpolates the points, more fits a smoothing spline whose residual matches it",
        detent.profile_noise
    ).range(0.0, 10.0),

    real_setting!(
        27,
        "detent_min_depth",
        Parameter,
        Fixed,
        M,
        MM,
        "Least depth of a plate notch that is a gear (ball-centre travel); shallower notches are reported, not named",
        detent.min_depth
    ).range(0.0, 10.0),

    bool_setting!(
        31,
        "limit_block_enabled",
        Parameter,
        Fixed,
        "Limit block on the passive joint fitted (with the robot only: robot_attached = false and a block fail to initialize)",
        config.limit_block_enabled
    ),
    real_setting!(
        22,
        "limit_block_joint_angle",
        Parameter,
        Fixed,
        RAD,
        DEGU,
        "Passive-joint angle at which the limit block stops Link 2",
        config.limit_block_joint_angle
    ).range(0.0, std::f64::consts::TAU),

    real_setting!(
        23,
        "rel_tol",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Relative tolerance of the integrator",
        config.tol.rel
    ).range(1.000000e-14, 0.1),

    real_setting!(
        24,
        "abs_tol",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Absolute tolerance of the integrator",
        config.tol.abs
    ).at_least(0.0),

    real_setting!(
        25,
        "rest_speed",
        Parameter,
        Fixed,
        Some("rad/s"),
        Some("deg/s"),
        "Rebound speed below which the lever comes to rest on a block",
        config.rest_speed
    ).at_least(0.0),

    // ---- inputs (docs/model.md section 6)
    real_setting!(
        100,
        "x",
        Input,
        Continuous,
        M,
        MM,
        "X actuator position: D at (x, H)",
        inputs.x
    ).range(-10.0, 10.0),

    real_setting!(
        101,
        "y",
        Input,
        Continuous,
        M,
        MM,
        "Y actuator position (transverse angle gamma = atan2(H, y))",
        inputs.y
    ),
    bool_setting!(
        102,
        "locked",
        Input,
        Discrete,
        "Actuators locked: true = passive process, false = active push",
        inputs.locked
    ),
    real_setting!(
        103,
        "base_ax",
        Input,
        Continuous,
        Some("m/s2"),
        NONE,
        "Acceleration of the base (rig table or vehicle body at the shifter mount) along X; Co-Simulation holds it over a step",
        inputs.base.ax
    ).range(-1e4, 1e4),
    real_setting!(
        104,
        "base_ay",
        Input,
        Continuous,
        Some("m/s2"),
        NONE,
        "Acceleration of the base along Y (up); gravity in the base's frame is (0, -g) minus the base's acceleration",
        inputs.base.ay
    ).range(-1e4, 1e4),
    // ---- outputs (docs/variables.md)
    output!(200, "phi1", Real, RAD, DEGU, "Shift-lever angle", phi1),
    output!(
        201,
        "phi1_dot",
        Real,
        Some("rad/s"),
        Some("deg/s"),
        "Shift-lever angular velocity",
        phi1_dot
    ).derivative_of("phi1", Deps::On(&["phi1_dot"])),
    output!(
        216,
        "phi1_ddot",
        Real,
        Some("rad/s2"),
        NONE,
        "Shift-lever angular acceleration",
        phi1_ddot
    ).derivative_of("phi1_dot", ACCELERATION),
    output!(
        202,
        "phi2",
        Real,
        RAD,
        DEGU,
        "Angle of the robot rod (B to D)",
        phi2
    ),
    output!(
        203,
        "l3",
        Real,
        M,
        MM,
        "Length D to C of the cylindrical pair",
        l3
    ),
    output!(
        204,
        "joint_angle",
        Real,
        RAD,
        DEGU,
        "Passive-joint angle ABC = phi2 - phi1 + pi",
        joint_angle
    ),
    output!(
        205,
        "gamma",
        Real,
        RAD,
        DEGU,
        "Transverse angle atan2(H, y)",
        gamma
    ),
    output!(
        206,
        "shift_torque",
        Real,
        NM,
        NONE,
        "Shift torque of the shifter on the lever, detent + friction",
        shift_torque
    ),
    output!(
        207,
        "detent_torque",
        Real,
        NM,
        NONE,
        "Normal-force torque F R'(alpha)",
        detent_torque
    ),
    output!(
        208,
        "friction_torque",
        Real,
        NM,
        NONE,
        "Friction torque of ball on plate",
        friction_torque
    ),
    output!(
        209,
        "spring_force",
        Real,
        N,
        NONE,
        "Detent spring force F",
        spring_force
    ),
    output!(
        210,
        "transmission_angle",
        Real,
        RAD,
        DEGU,
        "Transmission angle lambda = atan(R'/R)",
        transmission_angle
    ),
    output!(
        211,
        "robot_torque",
        Real,
        NM,
        NONE,
        "Torque the robot applies to the lever (shift effort)",
        robot_torque
    ),
    output!(
        212,
        "energy",
        Real,
        J,
        NONE,
        "Mechanical energy T + V + U",
        energy
    ),
    output!(
        213,
        "dissipated_energy",
        Real,
        J,
        NONE,
        "Friction work plus impact losses (energy + this is constant)",
        dissipated_energy
    ),
    output!(
        214,
        "settle_time",
        Real,
        S,
        NONE,
        "Time from the start of the passive process to the lever's last coming to rest (-1 while it moves)",
        settle_time
    ),
    output!(
        215,
        "limit_block_lever_angle",
        Real,
        RAD,
        DEGU,
        "Lever angle at which the limit block is met in this process",
        limit_block_lever_angle
    ),
    output!(
        220,
        "gear",
        Integer,
        "Gear basin containing the lever (0 = P ... 4 = S)",
        gear
    ),
    output!(
        221,
        "target_gear",
        Integer,
        "First gear at or below phi0 of the passive process",
        target_gear
    ),
    output!(
        222,
        "limit_hits",
        Integer,
        "Impacts on the limit block in this passive process",
        limit_hits
    ),
    output!(
        223,
        "lock_hits",
        Integer,
        "Impacts on the self-lock block in this passive process",
        lock_hits
    ),
    output!(
        224,
        "end_stop_hits",
        Integer,
        "Impacts on the housing's end stops (beyond P and beyond S) in this passive process",
        end_stop_hits
    ),
    output!(
        230,
        "settled",
        Boolean,
        "The lever sticks or rests on a block",
        settled
    ),
    output!(
        231,
        "gear_skip",
        Boolean,
        "Settled in a gear past the target (the lever ran on toward S)",
        gear_skip
    ),
    output!(
        232,
        "fall_back",
        Boolean,
        "Settled in a gear before the target (the lever fell back or stayed)",
        fall_back
    ),
    // ---- continuous state of the friction work and its derivative (Model Exchange)
    output!(
        240,
        "friction_work",
        Local,
        J,
        NONE,
        "Work done by friction since the start (a continuous state)",
        friction_work
    ),
    output!(
        241,
        "friction_power",
        Local,
        Some("W"),
        NONE,
        "Power dissipated by friction",
        friction_power
    ).derivative_of("friction_work", MECHANICAL),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::schema::{lookup, states, table_problems, VarType};
    use crate::model::DEFAULT_PROFILE;
    use crate::physics::DEG;
    use std::collections::HashSet;

    #[test]
    fn table_has_unique_references_defined_units_and_faithful_setters() {
        assert_eq!(table_problems(VARIABLES), Vec::<String>::new());
    }

    #[test]
    fn table_declares_every_name_of_the_model_interface() {
        let names: HashSet<&str> = VARIABLES.iter().map(|v| v.name).collect();
        let contract = "l1 rho1 m1 J1 l2 rho2 m2 J2 rho3 m3 J3 H g robot_attached phi0 detent_profile detent_k \
            detent_x0 detent_R0 detent_ball_radius detent_offset mu restitution limit_block_enabled \
            limit_block_joint_angle rel_tol abs_tol x y locked phi1 phi1_dot phi2 l3 joint_angle gamma \
            shift_torque detent_torque friction_torque spring_force transmission_angle robot_torque energy \
            dissipated_energy gear target_gear limit_hits lock_hits settled gear_skip settle_time \
            limit_block_lever_angle";
        for n in contract.split_whitespace() {
            assert!(names.contains(n), "missing {n}");
        }
    }

    #[test]
    fn continuous_states_are_phi1_phi1_dot_and_friction_work() {
        let names: Vec<(&str, &str)> = states(VARIABLES)
            .iter()
            .map(|(s, d, _)| (s.name, d.name))
            .collect();
        assert_eq!(
            names,
            [
                ("phi1", "phi1_dot"),
                ("phi1_dot", "phi1_ddot"),
                ("friction_work", "friction_power")
            ]
        );
    }

    #[test]
    fn start_values_come_from_the_defaults() {
        let phi0 = lookup(VARIABLES, VarType::Real, 14).unwrap();
        assert_eq!(
            phi0.start_text().unwrap().parse::<f64>().unwrap(),
            90.0 * DEG
        );
        assert_eq!(
            lookup(VARIABLES, VarType::Boolean, 102)
                .unwrap()
                .start_text()
                .unwrap(),
            "true"
        );
        assert_eq!(
            lookup(VARIABLES, VarType::String, 40)
                .unwrap()
                .start_text()
                .unwrap(),
            DEFAULT_PROFILE
        );
        assert!(lookup(VARIABLES, VarType::Real, 200)
            .unwrap()
            .start_text()
            .is_none());
    }
}
