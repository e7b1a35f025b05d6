//! The binary of `RigController.fmu`: the packager copies this cdylib to
//! `binaries/<platform>/RigController.so` of the FMI 2.0 FMU and `binaries/<platform tuple>/` of the
//! FMI 3.0 one: the library exports both versions' functions.

shift_robot::export_fmi2!(shift_robot::fmus::rig_controller::RigControllerFmu);
shift_robot::export_fmi3!(shift_robot::fmus::rig_controller::RigControllerFmu);
