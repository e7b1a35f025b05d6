//! Physical parameters (docs/model.md sections 1, 4, 5; Table 1 of the paper) and their validation.

use crate::number::format_real;
use std::fmt;

/// Degrees to radians.
pub const DEG: f64 = std::f64::consts::PI / 180.0;

/// Geometry and inertia of the shift lever and the robot links (docs/model.md section 1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotParams {
    /// A to centroid of Link 1 (m).
    pub rho1: f64,
    /// Length of Link 1, A to B (m).
    pub l1: f64,
    /// Mass of Link 1 (kg).
    pub m1: f64,
    /// Inertia of Link 1 about its centroid (kg m^2).
    pub j1: f64,
    /// Centroid of Link 2 measured from C (m).
    pub rho2: f64,
    /// Length of Link 2, B to C (m).
    pub l2: f64,
    pub m2: f64,
    pub j2: f64,
    /// D to centroid of Link 3 (m).
    pub rho3: f64,
    pub m3: f64,
    pub j3: f64,
    /// Height of D above A (m).
    pub h: f64,
    /// Gravity (m/s^2).
    pub g: f64,
}

impl Default for RobotParams {
    fn default() -> Self {
        RobotParams {
            rho1: 0.2784325,
            l1: 0.367,
            m1: 1.321,
            j1: 0.0,
            rho2: 0.059091,
            l2: 0.2105,
            m2: 0.63,
            j2: 0.0,
            rho3: 0.067897,
            m3: 0.252,
            j3: 0.0,
            h: 0.6779,
            g: 9.81,
        }
    }
}

/// Detent (spring-loaded ball on the tooth-shaped plate) parameters (docs/model.md section 4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DetentParams {
    /// Spring stiffness k (N/m).
    pub k: f64,
    /// Spring deformation with the ball in P, x0 (m).
    pub x0: f64,
    /// Ball-centre radius in P, R0 (m).
    pub r0: f64,
    /// Ball radius r (m).
    pub ball_radius: f64,
    /// Spring-lever offset delta (rad): alpha = q - delta.
    pub offset: f64,
    /// Friction coefficient mu.
    pub mu: f64,
    /// Restitution coefficient e of the passive-joint blocks.
    pub restitution: f64,
    /// Restitution coefficient of the housing's end stops, beyond P and beyond S.
    pub end_stop_restitution: f64,
    /// How far inside the plate's travel the end stops stand (rad of lever angle).
    pub end_stop_margin: f64,
    /// Standard deviation of the profile's measurement in y (m); 0 interpolates the points
    /// exactly, more fits a smoothing spline to them (docs/model.md section 4).
    pub profile_noise: f64,
    /// The least depth of a notch that is a gear (m of ball-centre travel).
    pub min_depth: f64,
}

/// Default least gear depth (m): a tenth of a millimetre of ball-centre travel. The shipped
/// plate's shallowest gear (N) is 1.49 mm deep, fifteen times more; the ripple that a
/// measurement's noise of 10 um leaves in R stays far below it.
pub const DEFAULT_MIN_DETENT_DEPTH: f64 = 1e-4;

/// Default restitution of the end stops: a housing stop with a polymer buffer, softer than the
/// blocks' steel on steel. The paper gives none; a shifter file sets its own.
pub const DEFAULT_END_STOP_RESTITUTION: f64 = 0.3;

/// Default distance of the end stops inside the plate's travel: half a degree of lever angle.
pub const DEFAULT_END_STOP_MARGIN: f64 = 0.5 * DEG;

impl Default for DetentParams {
    /// The default shifter: the values of `resources/shifter.toml` (checked against it in tests).
    fn default() -> Self {
        DetentParams {
            k: 12700.0,
            x0: 0.004,
            r0: 0.11911,
            ball_radius: 0.0015,
            offset: 23.08 * DEG,
            mu: 0.15,
            restitution: 0.55,
            end_stop_restitution: DEFAULT_END_STOP_RESTITUTION,
            end_stop_margin: DEFAULT_END_STOP_MARGIN,
            profile_noise: 0.0,
            min_depth: DEFAULT_MIN_DETENT_DEPTH,
        }
    }
}

/// The least measurement noise (m) of a plate other than 0: a picometre, far below any
/// profilometer's. Far below it the smoothing spline's weights (σ²) underflow, and the fit
/// would be the interpolant to rounding anyway.
pub const MIN_PROFILE_NOISE: f64 = 1e-12;

/// A parameter outside its physical range, or out of its relation to another parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub value: ParamValue,
    pub requirement: &'static str,
    /// The other parameter of a relation (`rho1` at most `l1`) and its value.
    pub against: Option<(&'static str, ParamValue)>,
}

/// A parameter's value as an error names it: a Real, or a Boolean (an option of the model).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamValue {
    Real(f64),
    Bool(bool),
}

impl From<f64> for ParamValue {
    fn from(v: f64) -> Self {
        ParamValue::Real(v)
    }
}

impl From<bool> for ParamValue {
    fn from(v: bool) -> Self {
        ParamValue::Bool(v)
    }
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ParamValue::Real(v) => f.write_str(&format_real(v)),
            ParamValue::Bool(b) => write!(f, "{b}"),
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter {} = {} is invalid: it must be {}",
            self.name, self.value, self.requirement
        )?;
        if let Some((other, v)) = self.against {
            write!(f, ", and {other} = {v}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ParamError {}

/// Check one value against a rule; used by every parameter check so the messages are uniform.
pub fn check(name: &'static str, value: f64, rule: Rule) -> Result<(), ParamError> {
    let ok = value.is_finite()
        && match rule {
            Rule::Positive => value > 0.0,
            Rule::NonNegative => value >= 0.0,
            Rule::Unit => (0.0..=1.0).contains(&value),
            Rule::Finite => true,
        };
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value: value.into(),
            requirement: rule.text(),
            against: None,
        })
    }
}

/// The physical range a parameter must lie in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    Positive,
    NonNegative,
    Unit,
    Finite,
}

impl Rule {
    pub fn text(self) -> &'static str {
        match self {
            Rule::Positive => "finite and > 0",
            Rule::NonNegative => "finite and >= 0",
            Rule::Unit => "in [0, 1]",
            Rule::Finite => "finite",
        }
    }
}

impl RobotParams {
    /// Check every parameter: each on its own, then their relations.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// Check each parameter on its own against its physical range.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use Rule::*;
        check("rho1", self.rho1, Positive)?;
        check("l1", self.l1, Positive)?;
        check("m1", self.m1, Positive)?;
        check("J1", self.j1, NonNegative)?;
        check("rho2", self.rho2, NonNegative)?;
        check("l2", self.l2, Positive)?;
        check("m2", self.m2, NonNegative)?;
        check("J2", self.j2, NonNegative)?;
        check("rho3", self.rho3, NonNegative)?;
        check("m3", self.m3, NonNegative)?;
        check("J3", self.j3, NonNegative)?;
        check("H", self.h, Positive)?;
        check("g", self.g, NonNegative)?;
        // plausibility: finite but absurd values would make the model overflow or meaningless
        for (name, v) in [
            ("rho1", self.rho1),
            ("l1", self.l1),
            ("rho2", self.rho2),
            ("l2", self.l2),
            ("rho3", self.rho3),
            ("H", self.h),
        ] {
            at_most(name, v, 10.0, "at most 10 m (a shift lever and its robot)")?;
        }
        for (name, v) in [("m1", self.m1), ("m2", self.m2), ("m3", self.m3)] {
            at_most(name, v, 1000.0, "at most 1000 kg")?;
        }
        for (name, v) in [("J1", self.j1), ("J2", self.j2), ("J3", self.j3)] {
            at_most(name, v, 100.0, "at most 100 kg.m2")?;
        }
        at_most("g", self.g, 100.0, "at most 100 m/s2")
    }

    /// Check the relations between the parameters (of values each in its range).
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        let (h, l1, l2) = (("H", self.h), ("l1", self.l1), ("l2", self.l2));
        relations(&[
            (
                self.h > self.l1,
                h,
                l1,
                "greater than l1 (D above the lever top)",
            ),
            (
                self.rho1 <= self.l1,
                ("rho1", self.rho1),
                l1,
                "at most l1 (the centroid lies on the lever)",
            ),
            (
                self.rho2 <= self.l2,
                ("rho2", self.rho2),
                l2,
                "at most l2 (the centroid lies on Link 2)",
            ),
        ])
    }
}

fn at_most(
    name: &'static str,
    value: f64,
    max: f64,
    requirement: &'static str,
) -> Result<(), ParamError> {
    if value <= max {
        Ok(())
    } else {
        Err(ParamError {
            name,
            value: value.into(),
            requirement,
            against: None,
        })
    }
}

/// A rule between two parameters: whether it holds, the parameter it names and its value, the
/// other parameter and its value, and the requirement.
type Relation = (bool, (&'static str, f64), (&'static str, f64), &'static str);

/// The first of `rules` that does not hold, as an error that names both values.
fn relations(rules: &[Relation]) -> Result<(), ParamError> {
    match rules.iter().find(|r| !r.0) {
        None => Ok(()),
        Some(&(_, (name, value), against, requirement)) => Err(ParamError {
            name,
            value: value.into(),
            requirement,
            against: Some((against.0, against.1.into())),
        }),
    }
}

impl DetentParams {
    /// Check every parameter: each on its own, then their relations.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_values()?;
        self.validate_relations()
    }

    /// Check each parameter on its own against its physical range.
    pub fn validate_values(&self) -> Result<(), ParamError> {
        use Rule::*;
        check("detent_k", self.k, Positive)?;
        check("detent_x0", self.x0, Finite)?;
        check("detent_R0", self.r0, Positive)?;
        check("detent_ball_radius", self.ball_radius, Positive)?;
        check("detent_offset", self.offset, Finite)?;
        check("mu", self.mu, NonNegative)?;
        check("restitution", self.restitution, Unit)?;
        check("end_stop_restitution", self.end_stop_restitution, Unit)?;
        check("end_stop_margin", self.end_stop_margin, NonNegative)?;
        at_most(
            "end_stop_margin",
            self.end_stop_margin,
            0.5,
            "at most 0.5 rad (the stops stand inside the plate's travel)",
        )?;
        check("profile_noise", self.profile_noise, NonNegative)?;
        if self.profile_noise > 0.0 && self.profile_noise < MIN_PROFILE_NOISE {
            return Err(ParamError {
                name: "profile_noise",
                value: self.profile_noise.into(),
                requirement: "0 (the points interpolated) or at least 1e-12 m (a picometre, far below any measurement)",
                against: None,
            });
        }
        check("detent_min_depth", self.min_depth, Positive)?;
        at_most("detent_k", self.k, 1e8, "at most 1e8 N/m")?;
        at_most("detent_R0", self.r0, 10.0, "at most 10 m")?;
        at_most(
            "detent_offset",
            self.offset.abs(),
            std::f64::consts::PI,
            "within +-180 deg",
        )?;
        at_most("mu", self.mu, 10.0, "at most 10")
    }

    /// Check the relations between the parameters (of values each in its range).
    pub fn validate_relations(&self) -> Result<(), ParamError> {
        let (ball, r0) = (
            ("detent_ball_radius", self.ball_radius),
            ("detent_R0", self.r0),
        );
        relations(&[
            (
                self.profile_noise <= self.ball_radius,
                ("profile_noise", self.profile_noise),
                ball,
                "below detent_ball_radius (a measurement noisier than the ball is no plate)",
            ),
            (
                self.min_depth <= self.r0,
                ("detent_min_depth", self.min_depth),
                r0,
                "below detent_R0",
            ),
            (
                self.x0.abs() <= self.r0,
                ("detent_x0", self.x0),
                r0,
                "at most detent_R0 in magnitude",
            ),
            (
                self.ball_radius <= self.r0,
                ball,
                r0,
                "below detent_R0 (the ball fits inside the plate)",
            ),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn validation_rejects_negative_mass_and_restitution_above_one() {
        let r = RobotParams {
            m2: -1.0,
            ..Default::default()
        };
        assert_eq!(r.validate().unwrap_err().name, "m2");
        let d = DetentParams {
            restitution: 1.5,
            ..Default::default()
        };
        assert_eq!(d.validate().unwrap_err().name, "restitution");
        let d = DetentParams {
            k: f64::NAN,
            ..Default::default()
        };
        assert_eq!(d.validate().unwrap_err().name, "detent_k");
    }

    #[test]
    fn a_measurement_noise_between_zero_and_a_picometre_is_refused_and_zero_and_a_picometre_are_not(
    ) {
        for noise in [1e-300, 5e-324, 0.999e-12] {
            let d = DetentParams {
                profile_noise: noise,
                ..Default::default()
            };
            let e = d.validate().unwrap_err();
            assert_eq!(e.name, "profile_noise", "{noise}");
            assert!(e.to_string().contains("at least 1e-12 m"), "{e}");
            assert!(e.to_string().len() < 160, "the value in few digits: {e}");
        }
        for noise in [0.0, MIN_PROFILE_NOISE, 2e-6] {
            let d = DetentParams {
                profile_noise: noise,
                ..Default::default()
            };
            assert_eq!(d.validate(), Ok(()), "{noise}");
        }
    }

    #[test]
    fn a_relation_broken_names_both_parameters_and_their_values() {
        let r = RobotParams {
            rho1: 0.5,
            ..Default::default()
        };
        assert_eq!(r.validate_values(), Ok(()));
        let e = r.validate_relations().unwrap_err();
        assert_eq!((e.name, e.against), ("rho1", Some(("l1", 0.367.into()))));
        assert_eq!(
            e.to_string(),
            "parameter rho1 = 0.5 is invalid: it must be at most l1 (the centroid lies on the lever), and l1 = 0.367"
        );
    }
}
