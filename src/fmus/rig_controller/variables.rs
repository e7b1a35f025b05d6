//! The variable table of the RigController FMU, declared once with pinned value references.
//! The results of each shift are in four slots, `shift1_*` … `shift4_*` (a sequence holds at
//! most four shifts, P to S).

use super::{RigOutputs, RigSettings, SlotOutputs};
use crate::fmu::schema::{Causality, Kind, Variability, Variable};

/// A row of this table.
pub type Row = Variable<RigSettings, RigOutputs>;

macro_rules! param {
    ($vr:expr, $name:expr, $unit:expr, $disp:expr, $desc:expr, $($path:tt)+) => {
        Row::new($vr, $name, Causality::Parameter, Variability::Fixed, $desc, Kind::RealSetting {
            get: |s| s.params.$($path)+,
            set: |s, v| s.params.$($path)+ = v,
        })
        .units($unit, $disp)
    };
}

macro_rules! input {
    ($vr:expr, $name:expr, $unit:expr, $disp:expr, $desc:expr, $field:ident) => {
        Row::new(
            $vr,
            $name,
            Causality::Input,
            Variability::Continuous,
            $desc,
            Kind::RealSetting {
                get: |s| s.sensors.$field,
                set: |s, v| s.sensors.$field = v,
            },
        )
        .units($unit, $disp)
    };
}

/// Outputs at the end of a step come from the inputs at its start: no feedthrough (the
/// default `Deps::None`).
macro_rules! output {
    ($vr:expr, $name:expr, $var:ident, $unit:expr, $disp:expr, $desc:expr, $kind:ident, $get:expr) => {
        Row::new(
            $vr,
            $name,
            Causality::Output,
            Variability::$var,
            $desc,
            Kind::$kind($get),
        )
        .units($unit, $disp)
    };
}

/// The nine rows of result slot `$k` (value references from `$base`).
macro_rules! slot {
    ($k:literal, $base:literal, $from:literal, $to:literal, $rel:literal, $peak:literal, $disp:literal, $rest:literal, $gear:literal, $skip:literal, $settle:literal) => {
        [
            output!(
                $base,
                $from,
                Discrete,
                NONE,
                NONE,
                "Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)",
                IntegerOutput,
                |o| slot(o, $k).from
            ),
            output!(
                $base + 1,
                $to,
                Discrete,
                NONE,
                NONE,
                "Target gear of the shift",
                IntegerOutput,
                |o| slot(o, $k).to
            ),
            output!(
                $base + 2,
                $rel,
                Discrete,
                RAD,
                DEG,
                "Lever angle at which the actuators stopped (release)",
                RealOutput,
                |o| slot(o, $k).released_at
            ),
            output!(
                $base + 3,
                $peak,
                Discrete,
                NM,
                NONE,
                "Largest resistance the rod met in the push (-robot_torque)",
                RealOutput,
                |o| slot(o, $k).peak_effort
            ),
            output!(
                $base + 4,
                $disp,
                Discrete,
                RAD,
                DEG,
                "Shift displacement: passive-joint travel from release to rest",
                RealOutput,
                |o| slot(o, $k).displacement
            ),
            output!(
                $base + 5,
                $rest,
                Discrete,
                RAD,
                DEG,
                "Lever angle at rest",
                RealOutput,
                |o| slot(o, $k).rest_angle
            ),
            output!(
                $base + 6,
                $gear,
                Discrete,
                NONE,
                NONE,
                "Gear the measured rest angle lies in",
                IntegerOutput,
                |o| slot(o, $k).gear_reached
            ),
            output!(
                $base + 7,
                $skip,
                Discrete,
                NONE,
                NONE,
                "The lever came to rest past the target gear (a gear_reached before it is a fall-back)",
                BoolOutput,
                |o| slot(o, $k).gear_skip
            ),
            output!(
                $base + 8,
                $settle,
                Discrete,
                S,
                NONE,
                "From release until the lever was at rest (s)",
                RealOutput,
                |o| slot(o, $k).settle_time
            ),
        ]
    };
}

fn slot(o: &RigOutputs, k: usize) -> &SlotOutputs {
    &o.slots[k]
}

const M: Option<&str> = Some("m");
const MM: Option<&str> = Some("mm");
const RAD: Option<&str> = Some("rad");
const DEG: Option<&str> = Some("deg");
const NM: Option<&str> = Some("N.m");
const S: Option<&str> = Some("s");
const NONE: Option<&str> = None;

const SLOTS: [[Row; 9]; 4] = [
    slot!(
        0,
        300,
        "shift1_from",
        "shift1_to",
        "shift1_released_at",
        "shift1_peak_effort",
        "shift1_displacement",
        "shift1_rest_angle",
        "shift1_gear_reached",
        "shift1_gear_skip",
        "shift1_settle_time"
    ),
    slot!(
        1,
        320,
        "shift2_from",
        "shift2_to",
        "shift2_released_at",
        "shift2_peak_effort",
        "shift2_displacement",
        "shift2_rest_angle",
        "shift2_gear_reached",
        "shift2_gear_skip",
        "shift2_settle_time"
    ),
    slot!(
        2,
        340,
        "shift3_from",
        "shift3_to",
        "shift3_released_at",
        "shift3_peak_effort",
        "shift3_displacement",
        "shift3_rest_angle",
        "shift3_gear_reached",
        "shift3_gear_skip",
        "shift3_settle_time"
    ),
    slot!(
        3,
        360,
        "shift4_from",
        "shift4_to",
        "shift4_released_at",
        "shift4_peak_effort",
        "shift4_displacement",
        "shift4_rest_angle",
        "shift4_gear_reached",
        "shift4_gear_skip",
        "shift4_settle_time"
    ),
];

const FIXED: [Row; 30] = [
    Row::new(
        1,
        "shift_order",
        Causality::Parameter,
        Variability::Fixed,
        "Gears in the order they are shifted, each the next toward S (PRNDS)",
        Kind::StringSetting {
            get: |s| &s.params.shift_order,
            set: |s, v| s.params.shift_order = v.to_string(),
        },
    ),
    param!(
        2,
        "H",
        M,
        MM,
        "Height of the actuator carriage above the lever pivot: x = H / tan(phi1)",
        h
    ).at_least(0.0),
    param!(
        3,
        "crest_PR",
        RAD,
        DEG,
        "Lever angle of the crest between P and R",
        crests[0]
    ).range(0.0, std::f64::consts::PI),
    param!(
        4,
        "crest_RN",
        RAD,
        DEG,
        "Lever angle of the crest between R and N",
        crests[1]
    ).range(0.0, std::f64::consts::PI),
    param!(
        5,
        "crest_ND",
        RAD,
        DEG,
        "Lever angle of the crest between N and D",
        crests[2]
    ).range(0.0, std::f64::consts::PI),
    param!(
        6,
        "crest_DS",
        RAD,
        DEG,
        "Lever angle of the crest between D and S",
        crests[3]
    ).range(0.0, std::f64::consts::PI),
    param!(
        7,
        "slider_speed",
        Some("m/s"),
        NONE,
        "Speed limit of the X slider's trapezoidal profile",
        slider_speed
    ).at_least(0.0),
    param!(
        8,
        "slider_accel",
        Some("m/s2"),
        NONE,
        "Acceleration limit of the X slider's trapezoidal profile",
        slider_accel
    ).at_least(0.0),
    param!(
        9,
        "overtravel",
        RAD,
        DEG,
        "The push ends this far past the crest if the release rule has not fired",
        overtravel
    ).range(0.0, std::f64::consts::PI),
    param!(
        10,
        "release_torque",
        NM,
        NONE,
        "Release when robot_torque rises above this after the rod met resistance",
        release_torque
    ).at_least(0.0),
    param!(
        11,
        "rest_speed",
        Some("rad/s"),
        Some("deg/s"),
        "The lever is at rest below this measured speed ...",
        rest_speed
    ).at_least(0.0),
    param!(
        12,
        "hold_time",
        S,
        NONE,
        "... held for this long",
        hold_time
    ).at_least(0.0),
    param!(
        13,
        "dwell",
        S,
        NONE,
        "Pause with the actuators locked before each push",
        dwell
    ).at_least(0.0),
    param!(
        14,
        "timeout",
        S,
        NONE,
        "Longest time a phase may take before the sequence stops with a fault (the characteristic's sweep: beyond its planned duration)",
        timeout
    ).at_least(0.0),
    Row::new(
        15,
        "characteristic",
        Causality::Parameter,
        Variability::Fixed,
        "Run the force-travel characteristic instead of the shifts: lead the lever from the first gear of shift_order to characteristic_end at characteristic_rate, never releasing (effort against phi1)",
        Kind::BoolSetting {
            get: |s| s.params.characteristic,
            set: |s, v| s.params.characteristic = v,
        },
    ),
    param!(
        16,
        "characteristic_rate",
        Some("rad/s"),
        Some("deg/s"),
        "Lever rate of the characteristic's sweep",
        characteristic_rate
    ).at_least(0.0),
    param!(
        17,
        "characteristic_end",
        RAD,
        DEG,
        "Lever angle where the characteristic's sweep ends: the last gear's notch",
        characteristic_end
    ).range(0.0, std::f64::consts::PI),
    input!(100, "phi1", RAD, DEG, "Lever angle (lever encoder)", phi1),
    input!(
        101,
        "joint_angle",
        RAD,
        DEG,
        "Passive-joint angle (joint encoder)",
        joint_angle
    ),
    input!(
        102,
        "robot_torque",
        NM,
        NONE,
        "Torque the robot applies to the lever (negative while resisting)",
        robot_torque
    ),
    // in Initialization Mode: the rod starts where the measured lever is
    output!(
        200,
        "x",
        Continuous,
        M,
        MM,
        "X actuator position command",
        RealOutput,
        |o| o.x
    ).initial_inputs(&["phi1"]),
    output!(
        201,
        "y",
        Continuous,
        M,
        MM,
        "Y actuator position command",
        RealOutput,
        |o| o.y
    ),
    output!(
        202,
        "locked",
        Discrete,
        NONE,
        NONE,
        "Actuators locked (true: passive process)",
        BoolOutput,
        |o| o.locked
    ),
    output!(
        210,
        "stage",
        Discrete,
        NONE,
        NONE,
        "Sequence stage: 0 dwell, 1 push, 2 passive, 3 done, 4 fault, 5 sweep (characteristic)",
        IntegerOutput,
        |o| o.stage
    ),
    output!(
        211,
        "shift",
        Discrete,
        NONE,
        NONE,
        "The shift under way (1-based)",
        IntegerOutput,
        |o| o.shift
    ),
    output!(
        212,
        "shifts_done",
        Discrete,
        NONE,
        NONE,
        "Shifts completed",
        IntegerOutput,
        |o| o.shifts_done
    ),
    output!(
        216,
        "shifts_planned",
        Discrete,
        NONE,
        NONE,
        "Shifts the sequence holds, one less than the gears of shift_order (done with fewer shifts_done: the sequence ended early)",
        IntegerOutput,
        |o| o.shifts_planned
    ),
    output!(
        213,
        "done",
        Discrete,
        NONE,
        NONE,
        "The sequence has ended (done or fault)",
        BoolOutput,
        |o| o.done
    ),
    output!(
        214,
        "gear",
        Discrete,
        NONE,
        NONE,
        "Gear the measured lever angle lies in",
        IntegerOutput,
        |o| o.gear
    ).initial_inputs(&["phi1"]),
    output!(
        215,
        "effort",
        Continuous,
        NM,
        NONE,
        "Measured shift effort (-robot_torque)",
        RealOutput,
        |o| o.effort
    ).initial_inputs(&["robot_torque"]),
];

const fn table() -> [Row; 66] {
    let mut out = [FIXED[0]; 66];
    let mut i = 0;
    while i < FIXED.len() {
        out[i] = FIXED[i];
        i += 1;
    }
    let mut k = 0;
    while k < 4 {
        let mut j = 0;
        while j < 9 {
            out[FIXED.len() + 9 * k + j] = SLOTS[k][j];
            j += 1;
        }
        k += 1;
    }
    out
}

/// The variables of the FMU, in the order of the model description.
pub static VARIABLES: &[Row] = &table();

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::schema::table_problems;

    #[test]
    fn controller_table_has_unique_references_defined_units_and_faithful_setters() {
        assert_eq!(table_problems(VARIABLES), Vec::<String>::new());
        assert_eq!(VARIABLES.len(), FIXED.len() + 36);
    }
}
