//! The shifter file: one gear shifter as a TOML table whose keys are ShiftRobot's parameter names
//! (SI units, as the FMU takes them), plus `profile`, the plate CSV, relative to the file. Every
//! command of the CLI, the study and fmu-build's SSP read it, so one file stands for one shifter
//! wherever it is run:
//!
//! ```toml
//! profile = "my_plate.csv"
//! profile_noise = 5e-6
//! detent_k = 11500.0
//! detent_x0 = 0.0043
//! mu = 0.13
//! ```
//!
//! Values go through the variable table's setters and ranges, then the settings' own checks;
//! unknown keys and bad values are refused with the file's line.

use super::variables::VARIABLES;
use crate::fmu::schema::{by_name, format_real, Causality, Kind};
use crate::model::Settings;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use toml::Spanned;

/// The parameters a shifter file sets: the shifter's (plate, detent, friction, impacts), not
/// the robot's, the process's or the integrator's.
pub const KEYS: &[&str] = &[
    "profile",
    "profile_noise",
    "detent_min_depth",
    "detent_k",
    "detent_x0",
    "detent_R0",
    "detent_ball_radius",
    "detent_offset",
    "mu",
    "restitution",
    "end_stop_restitution",
    "end_stop_margin",
];

/// A shifter file, read and checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Shifter {
    /// The file it was read from.
    pub file: PathBuf,
    /// The plate CSV as an absolute path (`profile`, relative to the file), if it names one.
    pub profile: Option<PathBuf>,
    /// The Real parameters it sets, by FMU name, in the file's order of keys (sorted).
    pub values: Vec<(String, f64)>,
}

impl Shifter {
    /// Read and check the shifter file at `path`.
    pub fn load(path: &Path) -> Result<Shifter, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Shifter::parse(&text, path)
    }

    /// Parse a shifter file's text; `path` names it in errors and anchors `profile`.
    pub fn parse(text: &str, path: &Path) -> Result<Shifter, String> {
        let file = path.display().to_string();
        let table: BTreeMap<Spanned<String>, Spanned<toml::Value>> =
            crate::toml_file::parse(text, &file)?;
        let at = |span, m| crate::toml_file::at(text, &file, span, m);
        let mut shifter = Shifter {
            file: path.to_path_buf(),
            profile: None,
            values: Vec::new(),
        };
        let mut trial = Settings::default();
        for (key, value) in &table {
            let name = key.get_ref().as_str();
            if !KEYS.contains(&name) {
                let hint = match by_name(VARIABLES, name) {
                    Some(_) if name == "detent_profile" => " (the plate is `profile`)".to_string(),
                    Some(_) => {
                        " (it is the robot's, the process's or the integrator's)".to_string()
                    }
                    None => String::new(),
                };
                return Err(at(
                    key.span(),
                    format!(
                        "`{name}` is not a shifter parameter{hint}; a shifter file sets {}",
                        KEYS.join(", ")
                    ),
                ));
            }
            if name == "profile" {
                let toml::Value::String(p) = value.get_ref() else {
                    return Err(at(
                        value.span(),
                        "profile must be a file name (a string)".into(),
                    ));
                };
                let base = path.parent().unwrap_or(Path::new("."));
                let full = base.join(p);
                let abs = std::fs::canonicalize(&full)
                    .map_err(|e| at(value.span(), format!("profile `{}`: {e}", full.display())))?;
                shifter.profile = Some(abs);
                continue;
            }
            let x = match value.get_ref() {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                _ => {
                    return Err(at(
                        value.span(),
                        format!("{name} must be a number (SI units)"),
                    ))
                }
            };
            let row = by_name(VARIABLES, name).expect("every key but profile is a variable");
            debug_assert_eq!(row.causality, Causality::Parameter);
            let Kind::RealSetting { set, .. } = row.kind else {
                unreachable!("the shifter's keys are Real parameters")
            };
            if !x.is_finite() {
                return Err(at(value.span(), format!("{name} = {x} is not finite")));
            }
            row.check_range(x)
                .map_err(|m| at(value.span(), format!("{name}: {m}")))?;
            set(&mut trial, x);
            trial
                .validate()
                .map_err(|m| at(value.span(), format!("{name} = {}: {m}", format_real(x))))?;
            shifter.values.push((name.to_string(), x));
        }
        Ok(shifter)
    }

    /// Does the file set parameter `name` (or `profile`)?
    pub fn sets(&self, name: &str) -> bool {
        if name == "profile" {
            return self.profile.is_some();
        }
        self.values.iter().any(|(n, _)| n == name)
    }

    /// Put the shifter into `settings` (its plate as an absolute path); errors name the file.
    pub fn apply(&self, settings: &mut Settings) -> Result<(), String> {
        for (name, x) in &self.values {
            match by_name(VARIABLES, name).map(|r| r.kind) {
                Some(Kind::RealSetting { set, .. }) => set(settings, *x),
                _ => unreachable!("checked at parse"),
            }
        }
        if let Some(p) = &self.profile {
            settings.detent_profile = p.display().to_string();
        }
        settings
            .validate()
            .map_err(|e| format!("{}: {e}", self.file.display()))
    }

    /// The shifter file of `settings`' shifter, to be written at `file` (`fit --write-shifter`):
    /// every key, and the plate relative to the file where it lies in the file's directory or
    /// below (the two then move together, as a shifter's directory sent to a colleague), by its
    /// absolute path otherwise.
    pub fn render(settings: &Settings, resources: &Path, file: &Path) -> String {
        let mut s = String::from(
            "# A gear shifter for shift-robot (--shifter): ShiftRobot's parameter names, SI units.\n",
        );
        let plate = settings.profile_path(resources);
        let plate = std::fs::canonicalize(&plate).unwrap_or(plate);
        let dir = file.parent().filter(|d| !d.as_os_str().is_empty());
        let dir = std::fs::canonicalize(dir.unwrap_or(Path::new(".")));
        let named = match dir.as_ref().map(|d| plate.strip_prefix(d)) {
            Ok(Ok(inside)) => inside,
            _ => &plate,
        };
        // a TOML string as the toml crate writes it: any character a file name may hold, escaped
        let named = toml::Value::String(named.display().to_string());
        s.push_str(&format!("profile = {named}\n"));
        for name in &KEYS[1..] {
            if let Some(Kind::RealSetting { get, .. }) = by_name(VARIABLES, name).map(|r| r.kind) {
                s.push_str(&format!("{name} = {}\n", toml_number(get(settings))));
            }
        }
        s
    }
}

/// A float as TOML writes it: the shortest text that reads back to the same value, with a
/// decimal point or an exponent.
fn toml_number(x: f64) -> String {
    let t = format_real(x);
    if t.contains(['.', 'e', 'E']) || t.contains("inf") || t.contains("NaN") {
        t
    } else {
        format!("{t}.0")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Shifter, String> {
        Shifter::parse(text, Path::new("/tmp/shifter.toml"))
    }

    #[test]
    fn a_shifter_file_sets_the_named_parameters_through_the_table() {
        let s = parse("detent_k = 11500\ndetent_x0 = 0.0043\nmu = 0.13\n").unwrap();
        let mut settings = Settings::default();
        s.apply(&mut settings).unwrap();
        assert_eq!(settings.detent.k, 11500.0);
        assert_eq!(settings.detent.x0, 0.0043);
        assert_eq!(settings.detent.mu, 0.13);
        assert_eq!(settings.detent.r0, Settings::default().detent.r0);
    }

    #[test]
    fn unknown_keys_wrong_types_and_bad_values_are_refused_with_their_line() {
        let e = parse("mu = 0.1\nspring = 3\n").unwrap_err();
        assert!(
            e.starts_with("/tmp/shifter.toml:2: `spring` is not a shifter parameter"),
            "{e}"
        );
        let e = parse("phi0 = 1.3\n").unwrap_err();
        assert!(
            e.contains(":1: `phi0` is not a shifter parameter (it is the robot's"),
            "{e}"
        );
        let e = parse("\ndetent_k = \"stiff\"\n").unwrap_err();
        assert!(e.contains(":2: detent_k must be a number"), "{e}");
        let e = parse("\n\nmu = -0.2\n").unwrap_err();
        assert!(e.contains(":3: mu"), "{e}");
        let e = parse("mu = 0.1\ndetent_k == 3\n").unwrap_err();
        assert!(e.starts_with("/tmp/shifter.toml:2:"), "{e}");
        let e = parse("profile = \"no_such_plate.csv\"\n").unwrap_err();
        assert!(e.contains(":1: profile `/tmp/no_such_plate.csv`"), "{e}");
    }

    #[test]
    fn the_shipped_shifter_file_holds_the_fmus_defaults() {
        let path = crate::physics::default_resources_dir().join("shifter.toml");
        let shifter = Shifter::load(&path).unwrap();
        let mut s = Settings::default();
        shifter.apply(&mut s).unwrap();
        let d = Settings::default();
        assert_eq!(s.detent, d.detent);
        let plate = std::fs::canonicalize(d.profile_path(&crate::physics::default_resources_dir()));
        assert_eq!(std::path::PathBuf::from(&s.detent_profile), plate.unwrap());
        assert_eq!(
            shifter.values.len(),
            KEYS.len() - 2,
            "every key but profile and min depth"
        );
    }

    #[test]
    fn a_rendered_shifter_names_a_plate_in_its_directory_relative_to_itself_and_others_absolute() {
        let dir = std::env::temp_dir().join(format!("shifter-rel-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("plates")).unwrap();
        let resources = crate::physics::default_resources_dir();
        let shipped = Settings::default().profile_path(&resources);
        std::fs::copy(&shipped, dir.join("plates/mine.csv")).unwrap();
        let mut settings = Settings {
            detent_profile: dir.join("plates/mine.csv").display().to_string(),
            ..Settings::default()
        };
        let first_line = |text: String| text.lines().nth(1).unwrap().to_string();
        let inside = first_line(Shifter::render(&settings, &resources, &dir.join("s.toml")));
        assert_eq!(inside, "profile = \"plates/mine.csv\"");
        // the file below the plate's directory: the plate is not in its directory
        let below = dir.join("plates/fits/s.toml");
        std::fs::create_dir_all(below.parent().unwrap()).unwrap();
        let absolute = std::fs::canonicalize(dir.join("plates/mine.csv")).unwrap();
        let outside = first_line(Shifter::render(&settings, &resources, &below));
        assert_eq!(
            outside,
            format!("profile = {:?}", absolute.display().to_string())
        );
        // a directory not yet made holds no plate
        let unmade = first_line(Shifter::render(
            &settings,
            &resources,
            &dir.join("new/s.toml"),
        ));
        assert_eq!(unmade, outside);
        // a file name with characters a TOML string escapes reads back as that file
        let odd = "we\"ird\\plate\t\u{1b}'s.csv";
        std::fs::copy(&shipped, dir.join(odd)).unwrap();
        settings.detent_profile = dir.join(odd).display().to_string();
        let path = dir.join("odd.toml");
        std::fs::write(&path, Shifter::render(&settings, &resources, &path)).unwrap();
        let back = Shifter::load(&path).unwrap().profile.unwrap();
        assert_eq!(back, std::fs::canonicalize(dir.join(odd)).unwrap());
        settings.detent_profile = Settings::default().detent_profile;
        let shipped = std::fs::canonicalize(shipped).unwrap();
        let default = first_line(Shifter::render(&settings, &resources, &dir.join("s.toml")));
        assert_eq!(
            default,
            format!("profile = {:?}", shipped.display().to_string())
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_rendered_shifter_reads_back_to_the_same_settings() {
        let mut settings = Settings::default();
        settings.detent.k = 11234.5;
        settings.detent.mu = 0.125;
        let resources = crate::physics::default_resources_dir();
        let dir = std::env::temp_dir().join(format!("shifter-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.toml");
        let text = Shifter::render(&settings, &resources, &path);
        std::fs::write(&path, &text).unwrap();
        let back = Shifter::load(&path).unwrap();
        let mut again = Settings::default();
        back.apply(&mut again).unwrap();
        assert_eq!(again.detent, settings.detent);
        assert_eq!(
            std::path::PathBuf::from(&again.detent_profile),
            std::fs::canonicalize(settings.profile_path(&resources)).unwrap()
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
