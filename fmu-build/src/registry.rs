//! The models fmu-build exports: one entry each. An entry names the model's type (a
//! [`shift_robot::fmu::FmuModel`]) and where its FMUs go; everything else (the binary, both model descriptions,
//! the documentation, the checked-in copies, docs/variables.md) follows from the type.
//! Adding a model is one line here (docs/export-layer.md).

use crate::{Exported, Group, Model};

/// The registry: `type path => group`.
macro_rules! registry {
    ($($ty:path => $group:ident;)*) => {
        /// Every model fmu-build exports, in build order.
        pub fn models() -> Vec<Box<dyn Exported>> {
            vec![$(Box::new(Model::<$ty>::new(stringify!($ty), Group::$group))),*]
        }
    };
}

registry! {
    shift_robot::model::ShiftRobot => Rig;
    shift_robot::fmus::rig_controller::RigControllerFmu => Rig;
    shift_robot::fmus::bouncing_ball::BouncingBall => Example;
}
