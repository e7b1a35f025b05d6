//! `shift-robot plate`: what a plate and ball make of a shifter: every gear (its notch and
//! depth), every crest between two gears, the lever's travel, the spring in P, the shallow maxima
//! that are no gears, and the crest parameters of RigController for it.

use crate::common::*;
use crate::plot;
use clap::Args;
use serde::Serialize;
use shift_robot::number::format_converted;
use shift_robot::physics::{Detent, DEG};
use shift_robot::rig::CREST_NAMES;
use std::path::PathBuf;

// The plate's gears and crests for the ball (and the rest of the shifter).
#[derive(Args)]
pub struct PlateArgs {
    /// Write R against the lever angle, with the gears and crests marked (PNG), into DIR.
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
}

#[derive(Serialize)]
struct GearRow<'a> {
    name: &'a str,
    notch_deg: f64,
    notch_rad: f64,
    depth_mm: f64,
    radius_mm: f64,
}

#[derive(Serialize)]
struct CrestRow {
    between: String,
    lever_angle_deg: f64,
    lever_angle_rad: f64,
    radius_mm: f64,
}

#[derive(Serialize)]
struct Minor {
    count: usize,
    largest_depth_mm: f64,
}

/// The spring with the ball in the first gear (P).
#[derive(Serialize)]
struct SpringRow<'a> {
    gear: &'a str,
    /// The ball-centre radius there (mm).
    radius_mm: f64,
    /// x0 + R0 - R (mm): detent_x0 where detent_R0 is that radius.
    deformation_mm: f64,
    detent_x0_mm: f64,
    detent_r0_mm: f64,
}

#[derive(Serialize)]
struct PlateReport<'a> {
    profile: String,
    ball_radius_mm: f64,
    min_depth_mm: f64,
    gears: Vec<GearRow<'a>>,
    crests: Vec<CrestRow>,
    /// The lever angles the plate covers, P's end first (deg).
    travel_deg: [f64; 2],
    spring: SpringRow<'a>,
    /// Maxima of R shallower than `min_depth_mm`: no gears.
    minor_notches: Option<Minor>,
    /// RigController's crest parameters (rad) for this plate; only for the five gears P to S.
    controller: Option<std::collections::BTreeMap<&'static str, f64>>,
}

pub fn run(cli: &Global, a: &PlateArgs) -> Result<(), String> {
    let detent = cli.detent()?;
    let profile = cli.profile_path()?;
    let report = report(&detent, profile.display().to_string());
    if cli.json {
        print_json(&report)?;
    } else {
        print_text(&report);
    }
    if let Some(dir) = &a.plot {
        let f = plot::plate_figure(dir, &detent)?;
        if !cli.json {
            out!("wrote {}", f.display());
        }
    }
    Ok(())
}

fn radius_mm(d: &Detent, q: f64) -> f64 {
    d.at(q).map(|s| s.r * 1e3).unwrap_or(f64::NAN)
}

fn report(d: &Detent, profile: String) -> PlateReport<'_> {
    let gears = d
        .gears
        .iter()
        .map(|g| GearRow {
            name: &g.name,
            notch_deg: g.notch / DEG,
            notch_rad: g.notch,
            depth_mm: g.depth * 1e3,
            radius_mm: radius_mm(d, g.notch),
        })
        .collect();
    let crests = d
        .crests
        .iter()
        .zip(d.gears.windows(2))
        .map(|(&c, w)| CrestRow {
            between: format!("{}-{}", w[0].name, w[1].name),
            lever_angle_deg: c / DEG,
            lever_angle_rad: c,
            radius_mm: radius_mm(d, c),
        })
        .collect();
    let (lo, hi) = d.lever_range();
    let (radius, deformation, gear) =
        d.spring_in_first_gear()
            .unwrap_or((f64::NAN, f64::NAN, &d.gears[0].name));
    let controller = (d.crests.len() == CREST_NAMES.len() && d.gears[0].name == "P").then(|| {
        CREST_NAMES
            .iter()
            .copied()
            .zip(d.crests.iter().copied())
            .collect()
    });
    PlateReport {
        profile,
        ball_radius_mm: d.params.ball_radius * 1e3,
        min_depth_mm: d.params.min_depth * 1e3,
        gears,
        crests,
        travel_deg: [hi / DEG, lo / DEG],
        spring: SpringRow {
            gear,
            radius_mm: radius * 1e3,
            deformation_mm: deformation * 1e3,
            detent_x0_mm: d.params.x0 * 1e3,
            detent_r0_mm: d.params.r0 * 1e3,
        },
        minor_notches: d.minor.map(|m| Minor {
            count: m.count,
            largest_depth_mm: m.largest_depth * 1e3,
        }),
        controller,
    }
}

fn print_text(r: &PlateReport) {
    out!(
        "Plate {} with a ball of {} mm (gears: notches at least {} mm deep)",
        r.profile,
        format_converted(r.ball_radius_mm),
        format_converted(r.min_depth_mm)
    );
    out!("gear  notch (deg)  depth (mm)  R (mm)");
    for g in &r.gears {
        out!(
            "{:<4}  {:>11.4}  {:>10.4}  {:>8.4}",
            g.name,
            g.notch_deg,
            g.depth_mm,
            g.radius_mm
        );
    }
    out!("crest  lever angle (deg)  R (mm)");
    for c in &r.crests {
        out!(
            "{:<5}  {:>17.4}  {:>8.4}",
            c.between,
            c.lever_angle_deg,
            c.radius_mm
        );
    }
    out!(
        "travel: lever angle {:.4} deg to {:.4} deg",
        r.travel_deg[0],
        r.travel_deg[1]
    );
    let s = &r.spring;
    out!(
        "spring in {}: deformation x0 + R0 - R = {:.4} mm (detent_x0 {:.4} mm, detent_R0 {:.4} mm, R {:.4} mm)",
        s.gear,
        s.deformation_mm,
        s.detent_x0_mm,
        s.detent_r0_mm,
        s.radius_mm
    );
    match &r.minor_notches {
        None => out!("shallow maxima that are no gears: none"),
        Some(m) => out!(
            "shallow maxima that are no gears: {} (the deepest {:.4} mm)",
            m.count,
            m.largest_depth_mm
        ),
    }
    match &r.controller {
        Some(c) => {
            let parts: Vec<String> = CREST_NAMES
                .iter()
                .map(|k| format!("{k} = {:?} rad ({:.4} deg)", c[k], c[k] / DEG))
                .collect();
            out!("RigController: {}", parts.join(", "));
        }
        None => out!("RigController: the plate has not the five gears P, R, N, D, S"),
    }
}
