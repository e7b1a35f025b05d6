//! Everything a user sets for one run of the shift robot: parameters, the plate file and the
//! inputs, with their validation and the build of the model from them.

use super::hybrid::{Config, Inputs, ShiftRobot};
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

/// Largest magnitude of the rod position input `x` (m).
pub const MAX_ROD_POSITION: f64 = 10.0;

/// Largest magnitude of a base acceleration input (m/s²): 1000 g, beyond any vehicle's shock.
pub const MAX_BASE_ACCELERATION: f64 = 1e4;

/// The default plate profile file name.
pub const DEFAULT_PROFILE: &str = "detent_profile.csv";

impl Settings {
    /// Check every parameter and input: each on its own, then their relations.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// Check the relations between parameters (`rho1` at most `l1`, the ball smaller than
    /// `detent_R0`, ...): an FMU checks them where the values are used together, as an importer
    /// sets them one at a time in any order.
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        self.config.validate_relations()?;
        self.detent.validate_relations()
    }

    /// Check each parameter and input on its own against its physical range.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use crate::physics::params::{check, Rule};
        self.config.validate_values()?;
        self.detent.validate_values()?;
        check("x", self.inputs.x, Rule::Finite)?;
        check("y", self.inputs.y, Rule::Finite)?;
        // the carriage rides on the rig: a rod position beyond 10 m is no rig's
        if self.inputs.x.abs() > MAX_ROD_POSITION {
            return Err(crate::physics::ParamError {
                name: "x",
                value: self.inputs.x.into(),
                requirement: "within [-10, 10] m (the carriage's travel on a rig)",
                against: None,
            });
        }
        for (name, v) in [
            ("base_ax", self.inputs.base.ax),
            ("base_ay", self.inputs.base.ay),
        ] {
            check(name, v, Rule::Finite)?;
            if v.abs() > MAX_BASE_ACCELERATION {
                return Err(crate::physics::ParamError {
                    name,
                    value: v.into(),
                    requirement: "within [-10000, 10000] m/s2 (1000 g)",
                    against: None,
                });
            }
        }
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

impl Settings {
    /// Load the shifter and build the robot in its starting state. Errors name the file or the
    /// parameter.
    pub fn build(&self, resources: &std::path::Path) -> Result<ShiftRobot, String> {
        self.validate().map_err(|e| e.to_string())?;
        let detent = crate::physics::load_detent(&self.profile_path(resources), self.detent)?;
        ShiftRobot::new(
            self.config.clone(),
            std::sync::Arc::new(detent),
            self.inputs,
        )
        .map_err(|e| e.to_string())
    }
}
