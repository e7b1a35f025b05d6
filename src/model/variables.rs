//! The variable table: every parameter, input and output of MODEL.md section 10, declared once
//! with a pinned value reference. Getters, setters, start values, the model description, the
//! documentation page and the CLI's CSV columns are all generated from [`VARIABLES`].

use super::hybrid::{Config, Inputs, Outputs};
use crate::physics::{DetentParams, ParamError};

/// Everything a user can set: parameters and inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub config: Config,
    pub detent: DetentParams,
    /// File name under the resources directory, or an absolute path.
    pub detent_profile: String,
    pub inputs: Inputs,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            config: Config::default(),
            detent: DetentParams::default(),
            detent_profile: DEFAULT_PROFILE.to_string(),
            inputs: Inputs::default(),
        }
    }
}

/// The default plate profile file name.
pub const DEFAULT_PROFILE: &str = "detent_profile.csv";

impl Settings {
    /// Check every parameter and input against its physical range.
    pub fn validate(&self) -> Result<(), ParamError> {
        use crate::physics::params::{check, Rule};
        self.config.validate()?;
        self.detent.validate()?;
        check("x", self.inputs.x, Rule::Finite)?;
        check("y", self.inputs.y, Rule::Finite)?;
        Ok(())
    }

    /// Resolve the profile file: an absolute path as it is, otherwise under `resources`.
    pub fn profile_path(&self, resources: &std::path::Path) -> std::path::PathBuf {
        let p = std::path::Path::new(&self.detent_profile);
        if p.is_absolute() {
            p.to_path_buf()
        } else {
            resources.join(p)
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    /// Internal continuous state or derivative (Model Exchange), readable but not an output.
    Local,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The value type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// How a variable is read and written.
#[derive(Clone, Copy)]
pub enum Kind {
    /// A Real parameter or input, stored in [`Settings`].
    RealSetting {
        get: fn(&Settings) -> f64,
        set: fn(&mut Settings, f64),
    },
    BoolSetting {
        get: fn(&Settings) -> bool,
        set: fn(&mut Settings, bool),
    },
    StringSetting {
        get: fn(&Settings) -> &str,
        set: fn(&mut Settings, &str),
    },
    RealOutput(fn(&Outputs) -> f64),
    IntegerOutput(fn(&Outputs) -> i32),
    BoolOutput(fn(&Outputs) -> bool),
}

/// One row of the table.
#[derive(Clone, Copy)]
pub struct Variable {
    pub vr: u32,
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub kind: Kind,
    /// For a state derivative: the name of the continuous state it is the derivative of.
    pub derivative_of: Option<&'static str>,
}

impl Variable {
    pub fn var_type(&self) -> VarType {
        match self.kind {
            Kind::RealSetting { .. } | Kind::RealOutput(_) => VarType::Real,
            Kind::IntegerOutput(_) => VarType::Integer,
            Kind::BoolSetting { .. } | Kind::BoolOutput(_) => VarType::Boolean,
            Kind::StringSetting { .. } => VarType::String,
        }
    }

    /// Start value as XML text (parameters and inputs), from [`Settings::default`].
    pub fn start_text(&self) -> Option<String> {
        let d = Settings::default();
        match self.kind {
            Kind::RealSetting { get, .. } => Some(format_real(get(&d))),
            Kind::BoolSetting { get, .. } => Some(get(&d).to_string()),
            Kind::StringSetting { get, .. } => Some(get(&d).to_string()),
            _ => None,
        }
    }
}

/// Shortest text that parses back to the same f64.
pub fn format_real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

macro_rules! real_setting {
    ($vr:expr, $name:expr, $caus:ident, $var:ident, $unit:expr, $disp:expr, $desc:expr, $($path:ident).+) => {
        Variable {
            vr: $vr,
            name: $name,
            causality: Causality::$caus,
            variability: Variability::$var,
            unit: $unit,
            display_unit: $disp,
            description: $desc,
            kind: Kind::RealSetting { get: |s| s.$($path).+, set: |s, v| s.$($path).+ = v },
            derivative_of: None,
        }
    };
}

macro_rules! bool_setting {
    ($vr:expr, $name:expr, $caus:ident, $var:ident, $desc:expr, $($path:ident).+) => {
        Variable {
            vr: $vr,
            name: $name,
            causality: Causality::$caus,
            variability: Variability::$var,
            unit: None,
            display_unit: None,
            description: $desc,
            kind: Kind::BoolSetting { get: |s| s.$($path).+, set: |s, v| s.$($path).+ = v },
            derivative_of: None,
        }
    };
}

macro_rules! output {
    (@discrete $vr:expr, $name:expr, $desc:expr, $kind:ident, $field:ident) => {
        Variable {
            vr: $vr,
            name: $name,
            causality: Causality::Output,
            variability: Variability::Discrete,
            unit: None,
            display_unit: None,
            description: $desc,
            kind: Kind::$kind(|o| o.$field),
            derivative_of: None,
        }
    };
    ($vr:expr, $name:expr, Real, $unit:expr, $disp:expr, $desc:expr, $field:ident) => {
        output!($vr, $name, Output, $unit, $disp, $desc, $field, None)
    };
    ($vr:expr, $name:expr, $caus:ident, $unit:expr, $disp:expr, $desc:expr, $field:ident, $der:expr) => {
        Variable {
            vr: $vr,
            name: $name,
            causality: Causality::$caus,
            variability: Variability::Continuous,
            unit: $unit,
            display_unit: $disp,
            description: $desc,
            kind: Kind::RealOutput(|o| o.$field),
            derivative_of: $der,
        }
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

/// The variables of the FMU, in the order of the model description. Value references are
/// pinned here and never follow the order.
pub static VARIABLES: &[Variable] = &[
    // ---- robot geometry and inertia (MODEL.md section 1)
    real_setting!(
        1,
        "l1",
        Parameter,
        Fixed,
        M,
        MM,
        "Length of Link 1 (shift lever), A to B",
        config.robot.l1
    ),
    real_setting!(
        2,
        "rho1",
        Parameter,
        Fixed,
        M,
        MM,
        "A to centroid of Link 1",
        config.robot.rho1
    ),
    real_setting!(
        3,
        "m1",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 1",
        config.robot.m1
    ),
    real_setting!(
        4,
        "J1",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 1 about its centroid",
        config.robot.j1
    ),
    real_setting!(
        5,
        "l2",
        Parameter,
        Fixed,
        M,
        MM,
        "Length of Link 2, B to C",
        config.robot.l2
    ),
    real_setting!(
        6,
        "rho2",
        Parameter,
        Fixed,
        M,
        MM,
        "Centroid of Link 2 measured from C",
        config.robot.rho2
    ),
    real_setting!(
        7,
        "m2",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 2",
        config.robot.m2
    ),
    real_setting!(
        8,
        "J2",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 2 about its centroid",
        config.robot.j2
    ),
    real_setting!(
        9,
        "rho3",
        Parameter,
        Fixed,
        M,
        MM,
        "D to centroid of Link 3",
        config.robot.rho3
    ),
    real_setting!(
        10,
        "m3",
        Parameter,
        Fixed,
        KG,
        NONE,
        "Mass of Link 3",
        config.robot.m3
    ),
    real_setting!(
        11,
        "J3",
        Parameter,
        Fixed,
        KGM2,
        NONE,
        "Inertia of Link 3 about its centroid",
        config.robot.j3
    ),
    real_setting!(
        12,
        "H",
        Parameter,
        Fixed,
        M,
        MM,
        "Height of D (actuator carriage) above the lever pivot A",
        config.robot.h
    ),
    real_setting!(
        13,
        "g",
        Parameter,
        Fixed,
        Some("m/s2"),
        NONE,
        "Gravity",
        config.robot.g
    ),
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
    ),
    // ---- detent (MODEL.md sections 4-5)
    Variable {
        vr: 40,
        name: "detent_profile",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        display_unit: None,
        description:
            "Plate profile CSV (x_mm,y_mm): a file name under resources/ or an absolute path",
        kind: Kind::StringSetting {
            get: |s| &s.detent_profile,
            set: |s, v| s.detent_profile = v.to_string(),
        },
        derivative_of: None,
    },
    real_setting!(
        15,
        "detent_k",
        Parameter,
        Fixed,
        Some("N/m"),
        NONE,
        "Detent spring stiffness k",
        detent.k
    ),
    real_setting!(
        16,
        "detent_x0",
        Parameter,
        Fixed,
        M,
        MM,
        "Spring deformation with the ball in P, x0",
        detent.x0
    ),
    real_setting!(
        17,
        "detent_R0",
        Parameter,
        Fixed,
        M,
        MM,
        "Ball-centre radius in P, R0",
        detent.r0
    ),
    real_setting!(
        18,
        "detent_ball_radius",
        Parameter,
        Fixed,
        M,
        MM,
        "Ball radius r",
        detent.ball_radius
    ),
    real_setting!(
        19,
        "detent_offset",
        Parameter,
        Fixed,
        RAD,
        DEGU,
        "Spring-lever offset delta (alpha = phi1 - delta)",
        detent.offset
    ),
    real_setting!(
        20,
        "mu",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Friction coefficient between ball and plate",
        detent.mu
    ),
    real_setting!(
        21,
        "restitution",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Restitution coefficient e of the passive-joint blocks",
        detent.restitution
    ),
    bool_setting!(
        31,
        "limit_block_enabled",
        Parameter,
        Fixed,
        "Limit block on the passive joint fitted",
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
    ),
    real_setting!(
        23,
        "rel_tol",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Relative tolerance of the integrator",
        config.tol.rel
    ),
    real_setting!(
        24,
        "abs_tol",
        Parameter,
        Fixed,
        NONE,
        NONE,
        "Absolute tolerance of the integrator",
        config.tol.abs
    ),
    real_setting!(
        25,
        "rest_speed",
        Parameter,
        Fixed,
        Some("rad/s"),
        Some("deg/s"),
        "Rebound speed below which the lever comes to rest on a block",
        config.rest_speed
    ),
    // ---- inputs (MODEL.md section 6)
    real_setting!(
        100,
        "x",
        Input,
        Continuous,
        M,
        MM,
        "X actuator position: D at (x, H)",
        inputs.x
    ),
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
    // ---- outputs (MODEL.md section 10)
    output!(200, "phi1", Real, RAD, DEGU, "Shift-lever angle", phi1),
    output!(
        201,
        "phi1_dot",
        Output,
        Some("rad/s"),
        Some("deg/s"),
        "Shift-lever angular velocity",
        phi1_dot,
        Some("phi1")
    ),
    output!(
        216,
        "phi1_ddot",
        Output,
        Some("rad/s2"),
        NONE,
        "Shift-lever angular acceleration",
        phi1_ddot,
        Some("phi1_dot")
    ),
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
        "Time from the start of the passive process to settling (-1 before)",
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
        "First gear below phi0 of the passive process",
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
        "Settled in a gear other than the target",
        gear_skip
    ),
    // ---- continuous state of the friction work and its derivative (Model Exchange)
    output!(
        240,
        "friction_work",
        Local,
        J,
        NONE,
        "Work done by friction since the start (a continuous state)",
        friction_work,
        None
    ),
    output!(
        241,
        "friction_power",
        Local,
        Some("W"),
        NONE,
        "Power dissipated by friction",
        friction_power,
        Some("friction_work")
    ),
];

/// The variable with value reference `vr` and type `ty`, if any (a linear scan over ~50 rows is
/// faster than hashing at this size and needs no allocation).
pub fn lookup(ty: VarType, vr: u32) -> Option<&'static Variable> {
    VARIABLES.iter().find(|v| v.vr == vr && v.var_type() == ty)
}

/// Variables by causality, in table order.
/// The continuous states (Model Exchange), in the order of the state vector, and their
/// derivatives: `(state, derivative)`.
pub fn states() -> Vec<(&'static Variable, &'static Variable)> {
    VARIABLES
        .iter()
        .filter_map(|d| {
            d.derivative_of.map(|s| {
                (
                    VARIABLES
                        .iter()
                        .find(|v| v.name == s)
                        .expect("state in table"),
                    d,
                )
            })
        })
        .collect()
}

impl Settings {
    /// Load the shifter and build the robot in its starting state. Errors name the file or the
    /// parameter.
    pub fn build(&self, resources: &std::path::Path) -> Result<super::ShiftRobot, String> {
        self.validate().map_err(|e| e.to_string())?;
        let detent = crate::physics::load_detent(&self.profile_path(resources), self.detent)?;
        super::ShiftRobot::new(
            self.config.clone(),
            std::sync::Arc::new(detent),
            self.inputs,
        )
        .map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::DEG;
    use std::collections::HashSet;

    #[test]
    fn value_references_and_names_are_unique() {
        let mut vrs = HashSet::new();
        let mut names = HashSet::new();
        for v in VARIABLES {
            assert!(vrs.insert(v.vr), "duplicate value reference {}", v.vr);
            assert!(names.insert(v.name), "duplicate name {}", v.name);
        }
    }

    #[test]
    fn table_declares_every_name_of_model_md_section_10() {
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
    fn setters_write_the_field_their_getter_reads() {
        for v in VARIABLES {
            let mut s = Settings::default();
            match v.kind {
                Kind::RealSetting { get, set } => {
                    set(&mut s, 0.123456);
                    assert_eq!(get(&s), 0.123456, "{}", v.name);
                    // and no other real setting changed
                    for w in VARIABLES {
                        if let Kind::RealSetting { get: g2, .. } = w.kind {
                            if w.vr != v.vr {
                                assert_eq!(
                                    g2(&s),
                                    g2(&Settings::default()),
                                    "{} changed {}",
                                    v.name,
                                    w.name
                                );
                            }
                        }
                    }
                }
                Kind::BoolSetting { get, set } => {
                    let d = get(&s);
                    set(&mut s, !d);
                    assert_eq!(get(&s), !d);
                }
                Kind::StringSetting { get, set } => {
                    set(&mut s, "other.csv");
                    assert_eq!(get(&s), "other.csv");
                }
                _ => {}
            }
        }
    }

    #[test]
    fn continuous_states_are_phi1_phi1_dot_and_friction_work() {
        let names: Vec<(&str, &str)> = states().iter().map(|(s, d)| (s.name, d.name)).collect();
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
        let phi0 = lookup(VarType::Real, 14).unwrap();
        assert_eq!(
            phi0.start_text().unwrap().parse::<f64>().unwrap(),
            90.0 * DEG
        );
        assert_eq!(
            lookup(VarType::Boolean, 102).unwrap().start_text().unwrap(),
            "true"
        );
        assert_eq!(
            lookup(VarType::String, 40).unwrap().start_text().unwrap(),
            DEFAULT_PROFILE
        );
        assert!(lookup(VarType::Real, 200).unwrap().start_text().is_none());
    }
}
