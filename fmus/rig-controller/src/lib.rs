//! The binary of `RigController.fmu`: the packager copies this cdylib to
//! `binaries/<platform>/RigController.so`.

shift_robot::export_fmi2!(shift_robot::fmus::rig_controller::RigControllerFmu);
