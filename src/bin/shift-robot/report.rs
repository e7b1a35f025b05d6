//! The test report (`rig --report DIR`, `characteristic --report DIR`): one self-contained HTML
//! file, `DIR/report.html`, with inline SVG figures and no external resource, that prints well.
//! It holds the rig's test sequence, the force–travel characteristic's metrics with their
//! verdicts against a spec, the figures (the shift-force diagram, the lever angle over the
//! sequence and the characteristic), and the parameters the sequence ran with: the shifter's and
//! the robot's (ShiftRobot's, with the robot starting in the first gear and the limit block as
//! fitted) and the rig controller's (RigController's: the crests, the push and the release), each
//! by the name its FMU gives it.

use shift_robot::fmu::schema::{Causality, Kind, Variable};
use shift_robot::fmus::rig_controller::RigSettings;
use shift_robot::model::quality::{Characteristic, Check};
use shift_robot::model::Settings;
use shift_robot::number::format_real;
use shift_robot::physics::DEG;
use shift_robot::rig::system::RigSample;
use shift_robot::rig::Stage;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One row of the report's test-sequence table.
pub struct ShiftLine {
    pub shift: String,
    pub released_at_deg: f64,
    pub peak_effort_nm: f64,
    pub displacement_deg: f64,
    pub rest_angle_deg: f64,
    pub gear: String,
    pub outcome: &'static str,
    pub settle_time_s: f64,
}

/// What a report shows.
pub struct Report<'a> {
    /// The shifter's and the robot's parameters as the sequence ran.
    pub settings: &'a Settings,
    /// The controller's parameters as the sequence ran (none where a recording does not say).
    pub controller: Option<&'a shift_robot::rig::RigParams>,
    /// The communication step between controller and robot (s), where known.
    pub step: Option<f64>,
    pub profile: String,
    pub shifts: &'a [ShiftLine],
    pub summary: &'a str,
    pub samples: &'a [RigSample],
    pub characteristic: &'a Characteristic,
    /// The spec's verdicts on the characteristic and on the shifts (empty without a spec).
    pub checks: &'a [Check],
    /// The spec's file and whether it passed, as the command judged it (none without a spec).
    pub verdict: Option<(String, bool)>,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A line chart as inline SVG: `series` of (label, points), axes with ticks, x reversed when
/// `reverse_x` (lever angle falls toward S).
fn svg_chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[(String, Vec<(f64, f64)>)],
    reverse_x: bool,
) -> String {
    const W: f64 = 760.0;
    const H: f64 = 340.0;
    const L: f64 = 62.0;
    const R: f64 = 16.0;
    const T: f64 = 30.0;
    const B: f64 = 44.0;
    const COLORS: [&str; 6] = [
        "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
    ];
    let all = series.iter().flat_map(|s| s.1.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in all {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if x0 >= x1 {
        x1 = x0 + 1.0;
    }
    let pad = 0.06 * (y1 - y0).max(1e-9);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let px = |x: f64| {
        let f = (x - x0) / (x1 - x0);
        L + (W - L - R) * if reverse_x { 1.0 - f } else { f }
    };
    let py = |y: f64| T + (H - T - B) * (1.0 - (y - y0) / (y1 - y0));
    let mut s = format!(
        "<svg viewBox=\"0 0 {W} {H}\" role=\"img\" aria-label=\"{t}\"><title>{t}</title>\n",
        t = esc(title)
    );
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"18\" text-anchor=\"middle\" class=\"t\">{}</text>",
        W / 2.0,
        esc(title)
    );
    let _ = writeln!(
        s,
        "<rect x=\"{L}\" y=\"{T}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>",
        W - L - R,
        H - T - B
    );
    let (xs, x_decimals) = nice_ticks(x0, x1);
    for x in xs {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" class=\"k\">{x:.x_decimals$}</text>",
            px(x),
            H - B + 16.0
        );
    }
    let (ys, y_decimals) = nice_ticks(y0, y1);
    for y in ys {
        let _ = writeln!(
            s,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" class=\"k\">{y:.y_decimals$}</text><line x1=\"{L}\" x2=\"{:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"#ddd\"/>",
            L - 6.0, py(y) + 4.0, W - R, py(y), py(y)
        );
    }
    if y0 < 0.0 && y1 > 0.0 {
        let _ = writeln!(
            s,
            "<line x1=\"{L}\" x2=\"{:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"#888\"/>",
            W - R,
            py(0.0),
            py(0.0)
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" class=\"a\">{}</text><text transform=\"translate(14 {:.1}) rotate(-90)\" text-anchor=\"middle\" class=\"a\">{}</text>",
        L + (W - L - R) / 2.0, H - 8.0, esc(x_label), T + (H - T - B) / 2.0, esc(y_label)
    );
    for (i, (label, pts)) in series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let path: Vec<String> = pts
            .iter()
            .map(|&(x, y)| format!("{:.1},{:.1}", px(x), py(y)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{c}\" stroke-width=\"1.6\" points=\"{}\"/>",
            path.join(" ")
        );
        if !label.is_empty() {
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"{c}\" class=\"k\">{}</text>",
                W - R - 90.0,
                T + 16.0 + 14.0 * i as f64,
                esc(label)
            );
        }
    }
    s.push_str("</svg>\n");
    s
}

/// Axis ticks for the range `lo..=hi`: the multiples in it of the smallest round step (1, 2, 2.5
/// or 5 times a power of ten) that gives at most eight of them, and the decimals that write the
/// step exactly.
fn nice_ticks(lo: f64, hi: f64) -> (Vec<f64>, usize) {
    let range = hi - lo;
    if !(range > 0.0 && range.is_finite()) {
        return (vec![lo], 2);
    }
    // a tick within a billionth of a step of an end is on the axis (0.012 / 0.002 is not 6)
    let first = |step: f64| (lo / step - 1e-9).ceil();
    let last = |step: f64| (hi / step + 1e-9).floor();
    let count = |step: f64| last(step) - first(step) + 1.0;
    let mut power = 10f64.powf(range.log10().floor() - 2.0);
    let (mantissa, step) = loop {
        let found = [1.0, 2.0, 2.5, 5.0]
            .into_iter()
            .map(|m| (m, m * power))
            .find(|&(_, step)| count(step) <= 8.0);
        if let Some(found) = found {
            break found;
        }
        power *= 10.0;
    };
    let decimals = (-(step.log10().floor()) as i64 + i64::from(mantissa == 2.5)).max(0) as usize;
    let ticks = (first(step) as i64..=last(step) as i64)
        .map(|k| k as f64 * step)
        .collect();
    (ticks, decimals)
}

/// The parameters of an FMU's variable `table` with their values in `settings`: each in its
/// display unit where it has one (deg, mm), else as the FMU takes it, with its unit.
fn parameters_table<S, O>(table: &[Variable<S, O>], settings: &S) -> String {
    let mut h = String::from(
        "<table><tr><th>parameter</th><th>value</th><th class=\"d\">description</th></tr>\n",
    );
    for v in table.iter().filter(|v| v.causality == Causality::Parameter) {
        let value = match v.kind {
            Kind::RealSetting { get, .. } => {
                let x = get(settings);
                match (v.display_unit, v.unit) {
                    (Some("deg"), _) => format!("{:.4} deg", x / DEG),
                    (Some("deg/s"), _) => format!("{:.4} deg/s", x / DEG),
                    (Some("mm"), _) => format!("{:.4} mm", x * 1e3),
                    (_, Some(unit)) => format!("{} {unit}", format_real(x)),
                    (_, None) => format_real(x),
                }
            }
            Kind::BoolSetting { get, .. } => get(settings).to_string(),
            Kind::StringSetting { get, .. } => get(settings).to_string(),
            _ => continue,
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td class=\"v\">{}</td><td class=\"d\">{}</td></tr>",
            v.name,
            esc(&value),
            esc(v.description)
        );
    }
    h.push_str("</table>\n");
    h
}

fn checks_table(checks: &[Check]) -> String {
    let mut h = String::from(
        "<table><tr><th>judged</th><th>of</th><th>metric</th><th>value</th><th>limit</th><th>verdict</th></tr>\n",
    );
    for k in checks {
        let _ = writeln!(
            h,
            "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{:.4}</td><td>{}</td><td>{}</td></tr>",
            if k.pass { "pass" } else { "fail" },
            k.table,
            k.of,
            k.metric,
            k.value,
            esc(&k.limit),
            if k.pass { "pass" } else { "FAIL" }
        );
    }
    h.push_str("</table>\n");
    h
}

/// Write `dir/report.html`.
pub fn write(dir: &Path, r: &Report) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut h = String::from("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Shift test report</title>\n<style>\nbody{font-family:sans-serif;max-width:60em;margin:1.5em auto;color:#111}\ntable{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #bbb;padding:.15em .45em;text-align:right}th{background:#eee}td:first-child,th:first-child,.d{text-align:left}td.v{white-space:nowrap}\ntr.fail td{background:#fdd}svg{width:100%;height:auto;margin:.4em 0}svg .t{font-size:14px}svg .a{font-size:12px}svg .k{font-size:10px}\n.verdict{font-weight:bold}\n@media print{body{margin:0;max-width:none}h2{break-before:auto}figure,table,svg{break-inside:avoid}}\n</style></head><body>\n");
    let _ = writeln!(
        h,
        "<h1>Shift test report</h1>\n<p>shift-robot {}; plate <code>{}</code>{}.</p>",
        env!("CARGO_PKG_VERSION"),
        esc(&r.profile),
        r.verdict
            .as_ref()
            .map(|(s, _)| format!("; spec <code>{}</code>", esc(s)))
            .unwrap_or_default()
    );
    if let Some((_, pass)) = r.verdict {
        let _ = writeln!(
            h,
            "<p class=\"verdict\">{}</p>",
            crate::characteristic::verdict_text(r.checks, pass)
        );
    }
    h.push_str("<h2>Test sequence</h2>\n<table><tr><th>shift</th><th>released at (deg)</th><th>peak effort (N m)</th><th>shift displacement (deg)</th><th>rest angle (deg)</th><th>gear reached</th><th>outcome</th><th>settle time (s)</th></tr>\n");
    for s in r.shifts {
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{:.4}</td><td>{:.3}</td><td>{:.4}</td><td>{:.4}</td><td>{}</td><td>{}</td><td>{:.4}</td></tr>",
            s.shift, s.released_at_deg, s.peak_effort_nm, s.displacement_deg, s.rest_angle_deg, s.gear, s.outcome, s.settle_time_s
        );
    }
    let _ = writeln!(
        h,
        "</table>\n<p>{}{}</p>",
        esc(r.summary),
        r.step
            .map(|step| format!(
                " Communication step between controller and robot: {} ms.",
                shift_robot::number::format_converted(step * 1e3)
            ))
            .unwrap_or_default()
    );
    h.push_str("<h2>Force–travel characteristic</h2>\n<table><tr><th>transition</th><th>peak effort (N m)</th><th>at (deg)</th><th>min effort (N m)</th><th>force drop (N m)</th><th>snap ratio</th><th>crest (deg)</th><th>climb work (J)</th></tr>\n");
    for t in &r.characteristic.transitions {
        let _ = writeln!(
            h,
            "<tr><td>{}→{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td><td>{}</td><td>{:.4}</td></tr>",
            t.from, t.to, t.peak_effort_nm, t.peak_lever_angle_deg, t.min_effort_nm, t.force_drop_nm, t.snap_ratio, crate::characteristic::crest_text(t), t.climb_work_j
        );
    }
    h.push_str("</table>\n");
    if !r.checks.is_empty() {
        h.push_str("<h2>Verdicts against the spec</h2>\n");
        h.push_str(&checks_table(r.checks));
    }
    h.push_str("<h2>Figures</h2>\n");
    // the shift-force diagram: effort against lever angle while the rod pushes
    let mut pushes: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    let mut last = None;
    for s in r
        .samples
        .iter()
        .filter(|s| s.stage == Stage::Push && !s.command.locked)
    {
        if last != Some(s.shift) {
            let label = r
                .shifts
                .get(pushes.len())
                .map(|l| l.shift.clone())
                .unwrap_or_else(|| format!("shift {}", s.shift + 1));
            pushes.push((label, Vec::new()));
            last = Some(s.shift);
        }
        if let Some(p) = pushes.last_mut() {
            p.1.push((s.robot.phi1 / DEG, -s.robot.robot_torque));
        }
    }
    h.push_str(&svg_chart(
        "Shift-force diagram: the rig's pushes",
        "lever angle (deg)",
        "effort = -robot_torque (N m, + resists)",
        &pushes,
        true,
    ));
    let stride = (r.samples.len() / 2000).max(1);
    let lever: Vec<(f64, f64)> = r
        .samples
        .iter()
        .step_by(stride)
        .map(|s| (s.t, s.robot.phi1 / DEG))
        .collect();
    h.push_str(&svg_chart(
        "Lever angle over the test sequence",
        "time (s)",
        "lever angle (deg)",
        &[(String::new(), lever)],
        false,
    ));
    let ch: Vec<(f64, f64)> = r
        .characteristic
        .points
        .iter()
        .step_by(4)
        .map(|p| (p.0 / DEG, p.1))
        .collect();
    h.push_str(&svg_chart(
        "Force–travel characteristic (quasi-static push toward S)",
        "lever angle (deg)",
        "effort (N m, + resists)",
        &[(String::new(), ch)],
        true,
    ));
    h.push_str("<h2>Shifter and robot parameters</h2>\n");
    h.push_str(&parameters_table(
        shift_robot::fmus::shift_robot::variables::VARIABLES,
        r.settings,
    ));
    h.push_str("<h2>Rig controller parameters of the test sequence</h2>\n");
    match r.controller {
        Some(params) => h.push_str(&parameters_table(
            shift_robot::fmus::rig_controller::variables::VARIABLES,
            &RigSettings::from(params.clone()),
        )),
        None => h.push_str("<p>The recording does not name the controller's parameters (its rig.json has no <code>controller_parameters</code>).</p>\n"),
    }
    h.push_str("</body></html>\n");
    let path = dir.join("report.html");
    std::fs::write(&path, h).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::nice_ticks;

    #[test]
    fn axis_ticks_fall_on_round_numbers_four_to_eight_of_them_written_with_the_steps_decimals() {
        // the rig's lever angles, its efforts, a sequence's time and a small range
        for (lo, hi, want, decimals) in [
            (70.71, 94.0, vec![75.0, 80.0, 85.0, 90.0], 0),
            (-0.46, 6.04, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], 0),
            (-5.83, 6.34, vec![-4.0, -2.0, 0.0, 2.0, 4.0, 6.0], 0),
            (0.0, 8.98, vec![0.0, 2.0, 4.0, 6.0, 8.0], 0),
            (0.0, 17.0, vec![0.0, 2.5, 5.0, 7.5, 10.0, 12.5, 15.0], 1),
            (
                0.0,
                0.012,
                vec![0.0, 0.002, 0.004, 0.006, 0.008, 0.01, 0.012],
                3,
            ),
        ] {
            let (ticks, d) = nice_ticks(lo, hi);
            assert_eq!(d, decimals, "{lo}..{hi}");
            assert_eq!(ticks.len(), want.len(), "{lo}..{hi}: {ticks:?}");
            for (t, w) in ticks.iter().zip(&want) {
                assert!((t - w).abs() < 1e-12, "{lo}..{hi}: {ticks:?}");
            }
        }
        for (lo, hi) in [
            (64.9, 95.65),
            (1e-9, 3e-9),
            (-1e6, 1e6),
            (0.3, 0.31),
            (0.0, 1.0),
        ] {
            let (ticks, _) = nice_ticks(lo, hi);
            assert!((4..=8).contains(&ticks.len()), "{lo}..{hi}: {ticks:?}");
            let slack = 1e-9 * (hi - lo);
            assert!(
                ticks.iter().all(|t| (lo - slack..=hi + slack).contains(t)),
                "{lo}..{hi}: {ticks:?}"
            );
        }
        // an empty range still gets a label
        assert_eq!(nice_ticks(2.0, 2.0).0, vec![2.0]);
    }
}
