//! The binary of `ShiftRobot.fmu`: the packager copies this cdylib to
//! `binaries/<platform>/ShiftRobot.so` of the FMI 2.0 FMU and `binaries/<platform tuple>/` of the FMI
//! 3.0 one: the library exports both versions' functions.

shift_robot::export_fmi2!(shift_robot::model::ShiftRobot);
shift_robot::export_fmi3!(shift_robot::model::ShiftRobot);
