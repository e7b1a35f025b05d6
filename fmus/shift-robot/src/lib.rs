//! The binary of `ShiftRobot.fmu`: the packager copies this cdylib to
//! `binaries/<platform>/ShiftRobot.so`.

shift_robot::export_fmi2!(shift_robot::model::ShiftRobot);
