//! PNG figures with plotters: lever angle against time (the paper's Fig. 8, 10 and 11) and shift
//! effort against travel.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use shift_robot::model::scenario::Process;
use shift_robot::model::Outputs;
use shift_robot::physics::{Detent, DEG};
use std::path::{Path, PathBuf};

mod legend;
use legend::legend;

/// A lever-angle trace of one process: robot attached, process, (time s, angle deg) points.
pub type ProcessTrace = (bool, Process, Vec<(f64, f64)>);

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// The one font of every figure, embedded (DejaVu Sans, resources/fonts/): no system font
/// library is loaded, and a figure looks the same on every machine.
static FONT: &[u8] = include_bytes!("../../../resources/fonts/DejaVuSans.ttf");

/// Register the embedded font as `sans-serif` (every figure's), before drawing.
fn register_fonts() {
    // the embedded file is a valid TrueType font: a failure is a build defect, and a figure
    // drawn without it would lose its text
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .unwrap_or_else(|_| panic!("the embedded DejaVuSans.ttf does not parse"));
}

fn err<E: std::fmt::Display>(e: E) -> String {
    format!("plot: {e}")
}

fn ensure_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))
}

/// Where a chart sits in its image: the margin around it and the room for each axis's labels.
#[derive(Clone, Copy)]
struct Layout {
    margin: u32,
    x_labels: u32,
    y_labels: u32,
}

/// A figure of its own.
const FIGURE: Layout = Layout {
    margin: 15,
    x_labels: 45,
    y_labels: 60,
};

/// One of the four panels of a process grid.
const PANEL: Layout = Layout {
    margin: 12,
    x_labels: 40,
    y_labels: 55,
};

/// A chart with two linear axes on a bitmap.
type Chart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A white image of `size` pixels, written to `path` when it is presented.
fn canvas(path: &Path, size: (u32, u32)) -> Result<DrawingArea<BitMapBackend<'_>, Shift>, String> {
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    Ok(root)
}

/// A chart on `area` with its caption (text, font size), its axes (x and y ranges; a range
/// from the higher to the lower value runs the axis that way) and their titles, the mesh drawn.
fn chart<'a, 'b>(
    area: &'a DrawingArea<BitMapBackend<'b>, Shift>,
    layout: Layout,
    (caption, size): (&str, u32),
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    (x_desc, y_desc): (&str, &str),
) -> Result<Chart<'a, 'b>, String> {
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", size))
        .margin(layout.margin)
        .x_label_area_size(layout.x_labels)
        .y_label_area_size(layout.y_labels)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// One panel per process: lever angle (deg) against time (s), gear notches as dashed lines.
fn process_grid(
    path: &Path,
    title: &str,
    series: &[(Process, &Vec<(f64, f64)>)],
    detent: &Detent,
) -> Result<(), String> {
    let root = canvas(path, (1200, 900))?;
    let root = root.titled(title, ("sans-serif", 26)).map_err(err)?;
    let panels = root.split_evenly((2, 2));
    for (panel, (p, pts)) in panels.iter().zip(series) {
        let t_max = pts.last().map(|v| v.0).unwrap_or(1.0).max(0.1);
        let (mut lo, mut hi) = pts
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v.1), b.max(v.1)));
        lo -= 1.0;
        hi += 1.0;
        let mut chart = chart(
            panel,
            PANEL,
            (
                &format!("{} (phi0 = {:.1} deg)", p.name(), p.phi0() / DEG),
                20,
            ),
            0.0..t_max,
            lo..hi,
            ("time (s)", "lever angle (deg)"),
        )?;
        for g in &detent.gears {
            let a = g.notch / DEG;
            if a > lo && a < hi {
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(0.0, a), (t_max, a)],
                        6,
                        4,
                        BLACK.mix(0.4).stroke_width(1),
                    ))
                    .map_err(err)?
                    .label(format!("{} notch", g.name));
            }
        }
        chart
            .draw_series(LineSeries::new(
                pts.iter().copied(),
                COLORS[0].stroke_width(2),
            ))
            .map_err(err)?;
    }
    root.present().map_err(err)
}

/// Fig. 8 (with the robot) and Fig. 10 (without).
pub fn paper_figures(
    dir: &Path,
    series: &[ProcessTrace],
    detent: &Detent,
) -> Result<Vec<PathBuf>, String> {
    register_fonts();
    ensure_dir(dir)?;
    let mut files = Vec::new();
    for (robot, name, title) in [
        (
            true,
            "fig8_lever_angle_with_robot.png",
            "Lever angle in the four passive processes, robot attached (Fig. 8)",
        ),
        (
            false,
            "fig10_lever_angle_without_robot.png",
            "Lever angle in the four passive processes, lever alone (Fig. 10)",
        ),
    ] {
        let s: Vec<(Process, &Vec<(f64, f64)>)> = series
            .iter()
            .filter(|(r, _, _)| *r == robot)
            .map(|(_, p, pts)| (*p, pts))
            .collect();
        let path = dir.join(name);
        process_grid(&path, title, &s, detent)?;
        files.push(path);
    }
    Ok(files)
}

/// Fig. 11: ND lever angle against time for each limit-block position; circles at impacts on
/// the block, squares where the lever settles.
pub fn sweep_figure(
    dir: &Path,
    series: &[(f64, Vec<Outputs>)],
    detent: &Detent,
) -> Result<PathBuf, String> {
    register_fonts();
    ensure_dir(dir)?;
    let path = dir.join("fig11_limit_block_sweep.png");
    let root = canvas(&path, (1200, 800))?;
    let t_max = series
        .iter()
        .flat_map(|s| s.1.last())
        .map(|o| o.time)
        .fold(0.1, f64::max);
    let mut chart = chart(
        &root,
        FIGURE,
        (
            "ND with the limit block at different lever angles (Fig. 11)",
            24,
        ),
        0.0..t_max,
        69.5..77.0,
        ("time (s)", "lever angle (deg)"),
    )?;
    let d = detent
        .gears
        .iter()
        .find(|g| g.name == "D")
        .map(|g| g.notch / DEG)
        .unwrap_or(73.0);
    // each line drawn and its label once, for the chart and for the legend's place
    let notch = vec![(0.0, d), (t_max, d)];
    let traces: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|(_, pts)| pts.iter().map(|o| (o.time, o.phi1 / DEG)).collect())
        .collect();
    let labels: Vec<String> = std::iter::once("D notch".to_string())
        .chain(
            series
                .iter()
                .map(|(angle, _)| format!("block at {angle:.2} deg")),
        )
        .collect();
    chart
        .draw_series(DashedLineSeries::new(
            notch.iter().copied(),
            6,
            4,
            BLACK.mix(0.4).stroke_width(1),
        ))
        .map_err(err)?
        .label(&labels[0])
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.mix(0.4)));
    for (i, ((_, pts), trace)) in series.iter().zip(&traces).enumerate() {
        let c = COLORS[i % COLORS.len()];
        chart
            .draw_series(LineSeries::new(trace.iter().copied(), c.stroke_width(2)))
            .map_err(err)?
            .label(&labels[i + 1])
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        let hits = pts
            .windows(2)
            .filter(|w| w[1].limit_hits > w[0].limit_hits)
            .map(|w| (w[1].time, w[1].phi1 / DEG));
        chart
            .draw_series(hits.map(|p| Circle::new(p, 6, c.stroke_width(2))))
            .map_err(err)?;
        if let Some(o) = pts.iter().find(|o| o.settled) {
            let p = (o.time, o.phi1 / DEG);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(p.0 - 0.004, p.1 - 0.08), (p.0 + 0.004, p.1 + 0.08)],
                    c.filled(),
                )))
                .map_err(err)?;
        }
    }
    let lines: Vec<&[(f64, f64)]> = traces
        .iter()
        .map(Vec::as_slice)
        .chain([notch.as_slice()])
        .collect();
    legend(&mut chart, &labels, &lines)?;
    root.present().map_err(err)?;
    drop(chart);
    drop(root);
    Ok(path)
}

/// One curve of lever angle (deg) against time (s).
fn lever_angle_chart(
    path: &Path,
    title: &str,
    size: (u32, u32),
    pts: &[(f64, f64)],
) -> Result<(), String> {
    let root = canvas(path, size)?;
    let t_max = pts.last().map(|p| p.0).unwrap_or(1.0).max(1e-3);
    let (lo, hi) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let mut chart = chart(
        &root,
        FIGURE,
        (title, 24),
        0.0..t_max,
        (lo - 0.5)..(hi + 0.5),
        ("time (s)", "lever angle (deg)"),
    )?;
    chart
        .draw_series(LineSeries::new(
            pts.iter().copied(),
            COLORS[0].stroke_width(2),
        ))
        .map_err(err)?;
    root.present().map_err(err)
}

/// Lever angle against time, and for a push the shift effort (robot torque) against travel.
pub fn simulate_figures(
    dir: &Path,
    samples: &[Outputs],
    push: bool,
) -> Result<Vec<PathBuf>, String> {
    register_fonts();
    ensure_dir(dir)?;
    let mut files = Vec::new();
    let path = dir.join("lever_angle.png");
    let pts: Vec<(f64, f64)> = samples.iter().map(|o| (o.time, o.phi1 / DEG)).collect();
    lever_angle_chart(&path, "Lever angle", (1000, 600), &pts)?;
    files.push(path);
    if push {
        let path = dir.join("shift_effort_vs_travel.png");
        let pushing: Vec<(f64, f64)> = samples
            .iter()
            .take_while(|o| o.settle_time < 0.0 && o.phi1_dot == 0.0)
            .map(|o| (o.phi1 / DEG, o.robot_torque))
            .collect();
        if pushing.len() > 1 {
            effort_chart(
                &path,
                "Shift effort against travel (active push)",
                "robot torque (N m)",
                &[Curve {
                    label: None,
                    points: pushing,
                    dots: false,
                }],
            )?;
            files.push(path);
        }
    }
    Ok(files)
}

/// The rig's figures: the shift-force diagram (effort against lever angle while the rod
/// pushes, one curve per shift) and the lever angle over the whole sequence.
pub fn rig_figures(
    dir: &Path,
    samples: &[shift_robot::rig::system::RigSample],
) -> Result<Vec<PathBuf>, String> {
    register_fonts();
    use shift_robot::rig::{Stage, GEARS};
    ensure_dir(dir)?;
    let mut files = Vec::new();
    let path = dir.join("rig_effort_vs_lever_angle.png");
    {
        let mut curves: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
        for s in samples
            .iter()
            .filter(|s| s.stage == Stage::Push && !s.command.locked)
        {
            if curves.last().map(|c| c.0) != Some(s.shift) {
                curves.push((s.shift, Vec::new()));
            }
            let effort = -s.robot.robot_torque;
            curves
                .last_mut()
                .expect("pushed above")
                .1
                .push((s.robot.phi1 / DEG, effort));
        }
        let curves: Vec<Curve> = curves
            .into_iter()
            .map(|(shift, points)| Curve {
                label: Some(format!("{}->{}", GEARS[shift], GEARS[shift + 1])),
                points,
                dots: false,
            })
            .collect();
        if effort_chart(
            &path,
            "Shift effort against lever angle (rig pushes)",
            "effort = -robot_torque (N m, + resists)",
            &curves,
        )? {
            files.push(path);
        }
    }
    let path = dir.join("rig_lever_angle.png");
    let pts: Vec<(f64, f64)> = samples.iter().map(|s| (s.t, s.robot.phi1 / DEG)).collect();
    lever_angle_chart(
        &path,
        "Lever angle over the test sequence",
        (1200, 600),
        &pts,
    )?;
    files.push(path);
    Ok(files)
}

/// One curve of an effort chart: (lever angle deg, torque N m) points, drawn as a line or as dots.
pub struct Curve {
    pub label: Option<String>,
    pub points: Vec<(f64, f64)>,
    pub dots: bool,
}

/// Effort against lever angle, the angle decreasing to the right (the direction toward S), one
/// colour per curve with a legend for the labelled ones. `false` if there is nothing to draw.
pub fn effort_chart(
    path: &Path,
    title: &str,
    y_desc: &str,
    curves: &[Curve],
) -> Result<bool, String> {
    register_fonts();
    let all = curves.iter().flat_map(|c| c.points.iter());
    let (a, b, c, d) = all.fold(
        (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
        |(a, b, c, d), p| (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1)),
    );
    if a >= b || a.is_nan() || b.is_nan() {
        return Ok(false);
    }
    let pad = 0.05 * (d - c).max(1.0);
    let root = canvas(path, (1000, 600))?;
    let mut chart = chart(
        &root,
        FIGURE,
        (title, 24),
        b..a,
        (c - pad)..(d + pad),
        ("lever angle (deg)", y_desc),
    )?;
    for (k, curve) in curves.iter().enumerate() {
        let color = COLORS[k % COLORS.len()];
        let drawn = if curve.dots {
            chart
                .draw_series(
                    curve
                        .points
                        .iter()
                        .map(|&p| Circle::new(p, 2, color.mix(0.6).filled())),
                )
                .map_err(err)?
        } else {
            chart
                .draw_series(LineSeries::new(
                    curve.points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(err)?
        };
        if let Some(label) = &curve.label {
            drawn
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        }
    }
    let labels: Vec<String> = curves.iter().filter_map(|c| c.label.clone()).collect();
    if !labels.is_empty() {
        let lines: Vec<&[(f64, f64)]> = curves.iter().map(|c| c.points.as_slice()).collect();
        legend(&mut chart, &labels, &lines)?;
    }
    root.present().map_err(err)?;
    Ok(true)
}

/// The study's figures: the probabilities against the first grid axis with their 95 % intervals,
/// and the settle-time spread (5th to 95th percentile, median).
pub fn study_figures(dir: &Path, s: &shift_robot::study::Summary) -> Result<Vec<PathBuf>, String> {
    register_fonts();
    ensure_dir(dir)?;
    let Some(axis) = s
        .points
        .first()
        .and_then(|p| p.values.first())
        .map(|v| v.0.clone())
    else {
        return Ok(Vec::new());
    };
    let xs: Vec<f64> = s.points.iter().map(|p| p.values[0].1).collect();
    let (lo, hi) = xs
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
    let pad = 0.05 * (hi - lo).max(1e-9);
    let mut files = Vec::new();
    let path = dir.join("study_probabilities.png");
    {
        let root = canvas(&path, (1000, 600))?;
        let mut chart = chart(
            &root,
            FIGURE,
            (
                &format!("{} ({} samples per point)", s.study, s.samples),
                22,
            ),
            (lo - pad)..(hi + pad),
            0.0..100.0,
            (axis.as_str(), "probability (%)"),
        )?;
        type Pick = fn(
            &shift_robot::study::summary::PointSummary,
        ) -> shift_robot::study::summary::Proportion;
        let series: [(&str, Pick); 5] = [
            ("single hit, target gear", |p| p.single_hit_in_target),
            ("target gear", |p| p.target_gear),
            ("gear-skip", |p| p.gear_skip),
            ("fall-back", |p| p.fall_back),
            ("secondary collision", |p| p.secondary_collision),
        ];
        let mut lines = Vec::new();
        for (k, (label, pick)) in series.iter().enumerate() {
            let color = COLORS[k % COLORS.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|p| (p.values[0].1, 100.0 * pick(p).p))
                .collect();
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
                .map_err(err)?
                .label(*label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            chart
                .draw_series(s.points.iter().map(|p| {
                    let q = pick(p);
                    ErrorBar::new_vertical(
                        p.values[0].1,
                        100.0 * q.low,
                        100.0 * q.p,
                        100.0 * q.high,
                        color.filled(),
                        6,
                    )
                }))
                .map_err(err)?;
            lines.push(pts);
        }
        let labels: Vec<String> = series.iter().map(|(l, _)| l.to_string()).collect();
        let lines: Vec<&[(f64, f64)]> = lines.iter().map(Vec::as_slice).collect();
        legend(&mut chart, &labels, &lines)?;
        root.present().map_err(err)?;
    }
    files.push(path);
    let path = dir.join("study_settle_time.png");
    let spreads: Vec<(f64, shift_robot::study::summary::Spread)> = s
        .points
        .iter()
        .filter_map(|p| p.settle_time.map(|t| (p.values[0].1, t)))
        .collect();
    if !spreads.is_empty() {
        let top = spreads.iter().map(|t| t.1.max).fold(0.0, f64::max) * 1.05 + 1e-3;
        let root = canvas(&path, (1000, 600))?;
        let mut chart = chart(
            &root,
            FIGURE,
            ("Settle time: median and 5th to 95th percentile", 22),
            (lo - pad)..(hi + pad),
            0.0..top,
            (axis.as_str(), "settle time (s)"),
        )?;
        chart
            .draw_series(spreads.iter().map(|(x, t)| {
                ErrorBar::new_vertical(*x, t.p05, t.median, t.p95, COLORS[0].filled(), 8)
            }))
            .map_err(err)?;
        chart
            .draw_series(LineSeries::new(
                spreads.iter().map(|(x, t)| (*x, t.median)),
                COLORS[0].stroke_width(2),
            ))
            .map_err(err)?;
        root.present().map_err(err)?;
        drop(chart);
        drop(root);
        files.push(path);
    }
    Ok(files)
}

/// `DIR/plate_radius.png`: the ball-centre radius R against the lever angle over the plate's
/// travel, each gear's notch marked and each crest a dashed line.
pub fn plate_figure(dir: &Path, detent: &Detent) -> Result<PathBuf, String> {
    register_fonts();
    ensure_dir(dir)?;
    let path = dir.join("plate_radius.png");
    let (lo, hi) = detent.lever_range();
    let pts: Vec<(f64, f64)> = (0..=1000)
        .filter_map(|i| {
            let q = lo + (hi - lo) * i as f64 / 1000.0;
            detent.at(q).map(|s| (q / DEG, s.r * 1e3))
        })
        .collect();
    let (r_lo, r_hi) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let pad = 0.05 * (r_hi - r_lo).max(1e-3);
    let root = canvas(&path, (1100, 600))?;
    let mut chart = chart(
        &root,
        Layout {
            y_labels: 65,
            ..FIGURE
        },
        (
            "Ball-centre radius R against the lever angle: gears and crests",
            24,
        ),
        (hi / DEG)..(lo / DEG),
        (r_lo - pad)..(r_hi + pad),
        ("lever angle (deg)", "R (mm)"),
    )?;
    chart
        .draw_series(LineSeries::new(pts, COLORS[0].stroke_width(2)))
        .map_err(err)?
        .label("R");
    for c in &detent.crests {
        let a = c / DEG;
        chart
            .draw_series(DashedLineSeries::new(
                vec![(a, r_lo - pad), (a, r_hi + pad)],
                6,
                4,
                COLORS[3].stroke_width(1),
            ))
            .map_err(err)?;
    }
    for g in &detent.gears {
        if let Some(s) = detent.at(g.notch) {
            let p = (g.notch / DEG, s.r * 1e3);
            chart
                .draw_series([Circle::new(p, 5, COLORS[1].filled())])
                .map_err(err)?;
            chart
                .draw_series([Text::new(g.name.clone(), p, ("sans-serif", 18))])
                .map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    drop(chart);
    drop(root);
    Ok(path)
}

/// `DIR/characteristic.png`: the force–travel characteristic (effort against lever angle, P's
/// notch on the left), each transition's peak and most assisting effort marked and its crest a
/// dashed line.
pub fn characteristic_figure(
    dir: &Path,
    pts: &[(f64, f64)],
    transitions: &[shift_robot::model::quality::Transition],
) -> Result<PathBuf, String> {
    register_fonts();
    ensure_dir(dir)?;
    let path = dir.join("characteristic.png");
    let (q_lo, q_hi) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (e_lo, e_hi) = pts
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let pad = 0.1 * (e_hi - e_lo);
    let root = canvas(&path, (1100, 600))?;
    let mut chart = chart(
        &root,
        FIGURE,
        (
            "Force-travel characteristic: effort against lever angle (quasi-static, toward S)",
            22,
        ),
        q_hi..q_lo,
        (e_lo - pad)..(e_hi + pad),
        ("lever angle (deg)", "effort (N m, + resists)"),
    )?;
    chart
        .draw_series(LineSeries::new(
            pts.iter().copied(),
            COLORS[0].stroke_width(2),
        ))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            vec![(q_hi, 0.0), (q_lo, 0.0)],
            BLACK.mix(0.5),
        ))
        .map_err(err)?;
    for t in transitions {
        // a transition whose effort never turns to assist has no crest to mark
        if let Some(crest) = t.crest_lever_angle_deg {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![(crest, e_lo - pad), (crest, e_hi + pad)],
                    6,
                    4,
                    COLORS[3].stroke_width(1),
                ))
                .map_err(err)?;
        }
        let peak = (t.peak_lever_angle_deg, t.peak_effort_nm);
        chart
            .draw_series([Circle::new(peak, 5, COLORS[1].filled())])
            .map_err(err)?;
        chart
            .draw_series([Text::new(
                format!("{}->{} {:.2} N m", t.from, t.to, t.peak_effort_nm),
                peak,
                ("sans-serif", 16),
            )])
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    drop(chart);
    drop(root);
    Ok(path)
}
