//! Measured plates: a shipped profile with measurement noise, fitted by the smoothing spline,
//! gives the clean plate's gears and the paper's outcomes; without smoothing, noise never makes
//! a gear; bad plates are refused with file and line.

use shift_robot::model::scenario;
use shift_robot::model::Config;
use shift_robot::physics::{Detent, DetentParams, Profile};
mod plates;
use plates::{noisy_profile_text, scaled_profile_text, shipped_text};
use std::sync::Arc;

/// The shipped profile with Gaussian noise of `sigma` (m) on y, the points' spacing in x kept.
fn noisy_profile(sigma: f64, seed: u64) -> Profile {
    Profile::parse(
        &noisy_profile_text(sigma, seed),
        &format!("noisy-{sigma}-{seed}.csv"),
    )
    .unwrap()
}

fn detent(profile: &Profile, noise: f64) -> Result<Detent, String> {
    Detent::new(
        profile,
        DetentParams {
            profile_noise: noise,
            ..Default::default()
        },
    )
}

/// The shipped profile, clean.
fn shipped() -> Profile {
    Profile::parse(&shipped_text(), "detent_profile.csv").unwrap()
}

/// The shipped profile's lines as (x_mm, y_mm).
fn shipped_points() -> Vec<(f64, f64)> {
    shipped_text()
        .lines()
        .skip(1)
        .map(|l| {
            let (x, y) = l.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn csv(points: &[(f64, f64)]) -> String {
    let mut out = String::from("x_mm,y_mm\n");
    for (x, y) in points {
        out += &format!("{x},{y}\n");
    }
    out
}

#[test]
fn noisy_plates_with_profile_noise_give_the_clean_plates_gears_and_section_8_outcomes() {
    let clean = shipped();
    let cfg = Config::default();
    let base = scenario::paper_table(&cfg, Arc::new(detent(&clean, 0.0).unwrap())).unwrap();
    for sigma in [2e-6, 5e-6, 10e-6] {
        for seed in 1..=3 {
            let prof = noisy_profile(sigma, seed);
            let d = detent(&prof, sigma).unwrap();
            let names: Vec<&str> = d.gears.iter().map(|g| g.name.as_str()).collect();
            assert_eq!(
                names,
                ["P", "R", "N", "D", "S"],
                "sigma {sigma}, seed {seed}"
            );
            assert_eq!(
                d.minor, None,
                "the smoothed plate has no notch that is not a gear"
            );
            let table = scenario::paper_table(&cfg, Arc::new(d)).unwrap();
            for ((process, with, without), (_, with0, without0)) in table.iter().zip(&base) {
                for (run, clean_run) in [(with, with0), (without, without0)] {
                    let what = format!(
                        "{process:?} robot {} sigma {sigma} seed {seed}",
                        run.robot_attached
                    );
                    assert_eq!(run.final_gear, clean_run.final_gear, "{what}");
                    assert_eq!(run.gear_skip, clean_run.gear_skip, "{what}");
                    let angle = (run.final_angle_deg - clean_run.final_angle_deg).abs();
                    assert!(angle < 0.05, "{what}: final angle {angle} deg off");
                    let settle = (run.settle_time - clean_run.settle_time).abs();
                    assert!(settle < 5e-3, "{what}: settle time {settle} s off");
                }
            }
        }
    }
}

#[test]
fn noisy_plates_without_profile_noise_keep_five_gears_and_report_the_noise_notches() {
    for sigma in [2e-6, 5e-6, 10e-6, 20e-6] {
        for seed in 1..=3 {
            let d = detent(&noisy_profile(sigma, seed), 0.0).unwrap();
            let names: Vec<&str> = d.gears.iter().map(|g| g.name.as_str()).collect();
            assert_eq!(
                names,
                ["P", "R", "N", "D", "S"],
                "sigma {sigma}, seed {seed}"
            );
            let minor = d.minor.expect("the noise makes shallow maxima of R");
            assert!(minor.count > 0 && minor.largest_depth < d.params.min_depth);
            let warning = d.minor_notches_warning().unwrap();
            assert!(
                warning.contains(&format!("{} notches", minor.count))
                    && warning.contains("not gears"),
                "{warning}"
            );
        }
    }
    // the clean plate has none
    let clean = detent(&shipped(), 0.0).unwrap();
    assert_eq!((clean.minor, clean.minor_notches_warning()), (None, None));
}

#[test]
fn a_notch_shallower_than_the_least_gear_depth_is_no_gear() {
    // the shipped plate with a dent 0.05 mm deep in the crest between R and N
    let mut pts = shipped_points();
    let centre = 82.7f64.to_radians() - DetentParams::default().offset;
    for p in pts.iter_mut() {
        let (rho, theta) = ((p.0 * p.0 + p.1 * p.1).sqrt(), p.1.atan2(p.0));
        let x = (theta - centre) * rho / 0.6; // 1.2 mm wide
        if x.abs() < 1.0 {
            let rho = rho + 0.05 * (0.5 + 0.5 * (std::f64::consts::PI * x).cos());
            *p = (rho * theta.cos(), rho * theta.sin());
        }
    }
    let prof = Profile::parse(&csv(&pts), "dented.csv").unwrap();
    let d = detent(&prof, 0.0).unwrap();
    assert_eq!(d.gears.len(), 5);
    let minor = d.minor.unwrap();
    assert_eq!(minor.count, 1);
    assert!(minor.largest_depth > 1e-6 && minor.largest_depth < 1e-4);
    // with a least depth below the dent's, the dent is a sixth gear, and the names are numbers
    let d = Detent::new(
        &prof,
        DetentParams {
            min_depth: 0.5 * minor.largest_depth,
            ..Default::default()
        },
    )
    .unwrap();
    let names: Vec<&str> = d.gears.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(names, ["G1", "G2", "G3", "G4", "G5", "G6"]);
}

fn refused(text: &str, file: &str) -> String {
    match Profile::parse(text, file) {
        Err(e) => e.to_string(),
        Ok(p) => Detent::new(&p, DetentParams::default())
            .map(|_| ())
            .expect_err("the plate must be refused"),
    }
}

#[test]
fn a_plate_that_folds_back_is_refused_at_its_line() {
    let mut pts = shipped_points();
    pts.swap(300, 302); // the plate steps back along itself
    let e = refused(&csv(&pts), "fold.csv");
    assert!(e.starts_with("fold.csv:"), "{e}");
    assert!(
        e.contains("folds back") || e.contains("crosses itself"),
        "{e}"
    );
}

#[test]
fn a_plate_that_crosses_itself_is_refused_naming_both_segments() {
    // polar angles 30, 35, 40, 45 deg at 115 mm, back to 33 deg at 125 mm, on to 50 deg at 100 mm
    let pts = vec![
        (99.593, 57.5),
        (94.202, 65.961),
        (88.095, 73.921),
        (81.317, 81.317),
        (104.834, 68.08),
        (64.279, 76.604),
        (57.358, 81.915),
    ];
    let e = refused(&csv(&pts), "cross.csv");
    assert!(
        e.starts_with("cross.csv:6: the profile crosses itself"),
        "{e}"
    );
    assert!(
        e.contains("from line 6 to 7 crosses the one from line 3 to 4"),
        "{e}"
    );
}

#[test]
fn a_plate_not_a_function_of_its_polar_angle_is_refused() {
    // two points on one ray from the pivot
    let pts = vec![
        (100.0, 60.0),
        (95.0, 66.0),
        (90.0, 72.0),
        (100.0, 80.0),
        (80.0, 85.0),
    ];
    let e = refused(&csv(&pts), "ray.csv");
    assert!(e.starts_with("ray.csv:5:") && e.contains("same ray"), "{e}");
}

#[test]
fn too_few_points_are_refused() {
    let e = refused("x_mm,y_mm\n90,70\n89,71\n88,72\n", "few.csv");
    assert!(e.contains("at least 4 points"), "{e}");
}

#[test]
fn a_gap_wider_than_the_ball_is_refused_at_its_line() {
    let mut pts = shipped_points();
    pts.drain(400..440); // about 4 mm of plate missing
    let e = refused(&csv(&pts), "gap.csv");
    assert!(
        e.starts_with("gap.csv:402:") && e.contains("from line 401"),
        "{e}"
    );
    assert!(e.contains("wider than the ball"), "{e}");
}

#[test]
fn a_plate_in_another_unit_is_refused_with_the_unit_it_seems_to_be_in() {
    for (factor, unit) in [
        (1e-3, "metres"),
        (1.0 / 25.4, "inches"),
        (1e3, "micrometres"),
    ] {
        let pts: Vec<(f64, f64)> = shipped_points()
            .iter()
            .map(|p| (p.0 * factor, p.1 * factor))
            .collect();
        let e = refused(&csv(&pts), "unit.csv");
        assert!(
            e.starts_with("unit.csv: the plate lies") && e.contains(unit),
            "{unit}: {e}"
        );
    }
}

#[test]
fn a_plate_with_fewer_than_two_gears_is_refused() {
    // a plain arc: no notch at all
    let arc: Vec<(f64, f64)> = (0..400)
        .map(|i| {
            let a = (40.0 + 0.1 * i as f64).to_radians();
            (115.0 * a.cos(), 115.0 * a.sin())
        })
        .collect();
    let e = refused(&csv(&arc), "arc.csv");
    assert!(
        e.contains("0 gear notches") && e.contains("two or more"),
        "{e}"
    );
    // the shipped plate cut after P's notch: one gear
    let pts = shipped_points();
    let one: Vec<(f64, f64)> = pts[pts.len() - 220..].to_vec();
    let e = refused(&csv(&one), "one.csv");
    assert!(
        e.contains("1 gear notch ") && e.contains("two or more"),
        "{e}"
    );
}

#[test]
fn an_r0_off_the_plates_radius_in_p_warns_and_names_the_r0_that_makes_x0_the_deformation_in_p() {
    // the shipped shifter, and a ball within the shipped study's tolerance: no warning
    // (the paper gives R0 to 0.01 mm; R in P is 0.0009 mm off it)
    for ball in [1.5e-3, 1.5e-3 + 15e-6] {
        let params = DetentParams {
            ball_radius: ball,
            ..DetentParams::default()
        };
        let d = Detent::new(&shipped(), params).unwrap();
        assert_eq!(d.preload_warning(), None, "ball {ball}");
    }
    // a plate of one's own, 0.9 times the shipped one's radius, with the shipped R0 left
    let plate = Profile::parse(&scaled_profile_text(0.9), "scaled.csv").unwrap();
    let left = Detent::new(&plate, DetentParams::default()).unwrap();
    let (r_p, deformation, gear) = left.spring_in_first_gear().unwrap();
    assert_eq!(gear, "P");
    let p = DetentParams::default();
    assert!((deformation - (p.x0 + p.r0 - r_p)).abs() < 1e-15);
    let w = left.preload_warning().expect("R0 is 12 mm off R in P");
    let rounded = (r_p * 1e7).round() / 1e7;
    let kept = ((deformation) * 1e7).round() / 1e7;
    for part in [
        format!("detent_R0 = {:.4} mm", p.r0 * 1e3),
        format!("R = {:.4} mm", r_p * 1e3),
        format!(
            "deformation in P is x0 + R0 - R = {:.4} mm",
            deformation * 1e3
        ),
        format!("not detent_x0 = {:.4} mm", p.x0 * 1e3),
        format!("Set detent_R0 = {rounded} (m)"),
        format!("detent_R0 = {rounded} with detent_x0 = {kept} keeps this spring"),
    ] {
        assert!(w.contains(&part), "{part:?} in {w}");
    }
    // the R0 it says: x0 is the deformation in P, no warning
    let own = Detent::new(
        &plate,
        DetentParams {
            r0: rounded,
            ..DetentParams::default()
        },
    )
    .unwrap();
    assert_eq!(own.preload_warning(), None);
    assert!((own.spring_in_first_gear().unwrap().1 - p.x0).abs() < 1e-7);
    // the pair it says: the same spring force everywhere, to the 0.1 um it rounds to
    let same = Detent::new(
        &plate,
        DetentParams {
            r0: rounded,
            x0: kept,
            ..DetentParams::default()
        },
    )
    .unwrap();
    assert_eq!(same.preload_warning(), None);
    let (lo, hi) = left.lever_range();
    for k in 1..100 {
        let q = lo + (hi - lo) * k as f64 / 100.0;
        let (a, b) = (left.at(q).unwrap(), same.at(q).unwrap());
        assert!(
            (a.force - b.force).abs() <= p.k * 1e-7,
            "{q}: {} {}",
            a.force,
            b.force
        );
    }
    // a tenth of x0 is the bound: a bigger ball on the shipped plate moves R in P by its
    // growth (the ball centre sits that much nearer the pivot)
    for (growth, warned) in [(0.3e-3, false), (0.5e-3, true)] {
        let d = Detent::new(
            &shipped(),
            DetentParams {
                ball_radius: 1.5e-3 + growth,
                ..DetentParams::default()
            },
        )
        .unwrap();
        assert_eq!(
            d.preload_warning().is_some(),
            warned,
            "ball 1.5 mm + {growth}"
        );
    }
}
