//! Plate profile: CSV loading with errors that name the file and line, and the cubic spline in
//! chord length through the points (docs/model.md section 4).

use nalgebra::Vector2;
use std::fmt;
use std::path::Path;

/// A profile that could not be loaded.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileError {
    pub file: String,
    /// 1-based line number, when the problem is on one line.
    pub line: Option<usize>,
    pub message: String,
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{}: {}", self.file, l, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for ProfileError {}

/// Plate points in metres, ordered by increasing polar angle about A.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    pub points: Vec<Vector2<f64>>,
    /// The source line of each point (1-based), for messages.
    pub lines: Vec<usize>,
    /// Where the profile came from (file path or a label), for messages.
    pub source: String,
}

/// What [`Profile::check_dimensions`] reads of a plate whatever the shifter
/// ([`Profile::dimensions`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dimensions {
    /// The median distance of the points from the lever pivot (m).
    pub median_radius: f64,
    /// The widest gap between neighbouring points (m).
    pub widest_gap: f64,
}

/// The largest profile file read (16 MiB: a million points at 16 bytes each).
pub const MAX_PROFILE_BYTES: u64 = 16 << 20;

impl Profile {
    /// Read a profile CSV (`x_mm,y_mm` header, one point per line, millimetres).
    pub fn load(path: &Path) -> Result<Profile, ProfileError> {
        use std::io::Read;
        let file = path.display().to_string();
        let fail = |message: String| ProfileError {
            file: file.clone(),
            line: None,
            message,
        };
        // only a regular file, and not a huge one: a device or a FIFO would never end or never
        // answer (metadata follows symbolic links, so a link to a regular file is fine)
        let meta =
            std::fs::metadata(path).map_err(|e| fail(format!("cannot read profile: {e}")))?;
        if !meta.is_file() {
            return Err(fail("the profile is not a regular file".into()));
        }
        if meta.len() > MAX_PROFILE_BYTES {
            return Err(fail(format!(
                "the profile has {} bytes, more than the {MAX_PROFILE_BYTES} a plate profile can need",
                meta.len()
            )));
        }
        // room for the whole file, read in one call (and the call that finds its end)
        let mut text = String::with_capacity(meta.len() as usize + 1);
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_PROFILE_BYTES + 1).read_to_string(&mut text))
            .map_err(|e| fail(format!("cannot read profile: {e}")))?;
        if text.len() as u64 > MAX_PROFILE_BYTES {
            return Err(fail(
                "the profile grew beyond the size limit while it was read".into(),
            ));
        }
        Profile::parse(&text, &file)
    }

    /// Parse profile CSV text; `file` names the source in error messages.
    pub fn parse(text: &str, file: &str) -> Result<Profile, ProfileError> {
        let err = |line: Option<usize>, message: String| ProfileError {
            file: file.to_string(),
            line,
            message,
        };
        let mut lines = lines_of(crate::csv_file::without_bom(text))
            .enumerate()
            .filter(|(_, l)| !trim(l).is_empty());
        let (hline, header) = lines
            .next()
            .ok_or_else(|| err(None, "file is empty".into()))?;
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        if cols != ["x_mm", "y_mm"] {
            return Err(err(
                Some(hline + 1),
                format!(
                    "the first line has {}, expected the header `x_mm,y_mm`{}",
                    crate::csv_file::describe_fields(header),
                    crate::csv_file::other_separator(header)
                        .map(|_| format!(": {}", crate::csv_file::COMMAS))
                        .unwrap_or_default()
                ),
            ));
        }
        let mut points = Vec::new();
        let mut line_of = Vec::new();
        for (i, line) in lines {
            let (Some(x), Some(y), None) = two_cells(line) else {
                return Err(err(
                    Some(i + 1),
                    format!(
                        "expected 2 cells (x_mm,y_mm), found {}",
                        line.split(',').count()
                    ),
                ));
            };
            let mut xy = [0.0; 2];
            for (k, cell) in [x, y].iter().enumerate() {
                xy[k] = number(cell).filter(|v| v.is_finite()).ok_or_else(|| {
                    let column = ["x_mm", "y_mm"][k];
                    err(
                        Some(i + 1),
                        format!(
                            "the {column} cell ({} characters) is not a finite number",
                            cell.chars().count()
                        ),
                    )
                })?;
            }
            points.push(Vector2::new(xy[0] * 1e-3, xy[1] * 1e-3));
            line_of.push(i + 1);
        }
        if points.len() < 4 {
            return Err(err(
                None,
                format!("a profile needs at least 4 points, found {}", points.len()),
            ));
        }
        // The plate must be a curve monotone in polar angle about the lever pivot A: R(alpha)
        // is where the ray at alpha meets it, once.
        for k in 0..points.len() {
            if points[k].norm() == 0.0 {
                return Err(err(
                    Some(line_of[k]),
                    "point coincides with the lever pivot".into(),
                ));
            }
        }
        let angles: Vec<f64> = points.iter().map(|p| p.y.atan2(p.x)).collect();
        let increasing = angles[1] > angles[0];
        for k in 1..points.len() {
            let (a0, a1) = (angles[k - 1], angles[k]);
            // the same ray, to rounding of the file's digits
            if (a1 - a0).abs() <= 1e-12 {
                return Err(err(
                    Some(line_of[k]),
                    format!(
                        "the point lies on the same ray from the pivot as the one on line {} ({:.6} deg): the plate is not a function of its polar angle",
                        line_of[k - 1],
                        a1.to_degrees()
                    ),
                ));
            }
            if (a1 > a0) != increasing {
                // folds back: say where it crosses its own earlier part, if it does
                let crossing = (k - 1..points.len() - 1).find_map(|j| {
                    (0..j.saturating_sub(1)).find_map(|i| {
                        segments_cross(points[i], points[i + 1], points[j], points[j + 1])
                            .then_some((i, j))
                    })
                });
                let message = match crossing {
                    Some((i, j)) => format!(
                        "the profile crosses itself: the segment from line {} to {} crosses the one from line {} to {}",
                        line_of[j],
                        line_of[j + 1],
                        line_of[i],
                        line_of[i + 1]
                    ),
                    None => format!(
                        "the profile folds back: its polar angle about the pivot turns from {} to {} ({:.6} deg after {:.6} deg); the plate must be a function of its polar angle",
                        if increasing { "increasing" } else { "decreasing" },
                        if increasing { "decreasing" } else { "increasing" },
                        a1.to_degrees(),
                        a0.to_degrees()
                    ),
                };
                return Err(err(Some(line_of[k]), message));
            }
        }
        if !increasing {
            points.reverse();
            line_of.reverse();
        }
        Ok(Profile {
            points,
            lines: line_of,
            source: file.to_string(),
        })
    }
}

impl Profile {
    /// Checks that need the shifter's dimensions: the plate's distance from the pivot against
    /// the ball-centre radius `r0` (a profile in another unit than millimetres is a thousand,
    /// 25.4 or ten times off), and every gap between neighbouring points against the ball's
    /// diameter (across a wider gap the ball would drop where the plate was not measured).
    pub fn check_dimensions(&self, ball_radius: f64, r0: f64) -> Result<(), ProfileError> {
        self.check_dimensions_with(&self.dimensions(), ball_radius, r0)
    }

    /// What [`Profile::check_dimensions`] reads of the plate whatever the shifter, found once.
    pub fn dimensions(&self) -> Dimensions {
        let mut radii: Vec<f64> = self.points.iter().map(|p| p.norm()).collect();
        let half = radii.len() / 2;
        let median_radius = *radii.select_nth_unstable_by(half, f64::total_cmp).1;
        let widest_gap = self
            .points
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .fold(0.0, f64::max);
        Dimensions {
            median_radius,
            widest_gap,
        }
    }

    /// [`Profile::check_dimensions`] with the plate's [`Profile::dimensions`] found before, so
    /// that checking many shifters on one plate (a study's runs) reads the points only where a
    /// gap is too wide, to name it: the same outcome and message, bit for bit. `dims` must be
    /// this profile's.
    pub fn check_dimensions_with(
        &self,
        dims: &Dimensions,
        ball_radius: f64,
        r0: f64,
    ) -> Result<(), ProfileError> {
        let err = |line: Option<usize>, message: String| ProfileError {
            file: self.source.clone(),
            line,
            message,
        };
        let median = dims.median_radius;
        let ratio = r0 / median;
        if !(0.5..=2.0).contains(&ratio) {
            let unit = [(1e3, "metres"), (25.4, "inches"), (10.0, "centimetres"), (1e-3, "micrometres")]
                .iter()
                .find(|(f, _)| (ratio / f).ln().abs() < 0.3)
                .map(|(f, u)| format!(": the coordinates look like {u} (x_mm and y_mm are millimetres; multiply by {f})"))
                .unwrap_or_default();
            return Err(err(
                None,
                format!(
                    "the plate lies {:.6} mm from the lever pivot, but the ball centre in P is at detent_R0 = {:.3} mm{unit}",
                    median * 1e3,
                    r0 * 1e3
                ),
            ));
        }
        // the widest gap is one of the gaps, so a gap is wider than the ball only if it is
        if dims.widest_gap <= 2.0 * ball_radius {
            return Ok(());
        }
        for (k, w) in self.points.windows(2).enumerate() {
            let gap = (w[1] - w[0]).norm();
            if gap > 2.0 * ball_radius {
                return Err(err(
                    Some(self.lines[k + 1]),
                    format!(
                        "a gap of {:.3} mm from line {}: wider than the ball ({:.3} mm across) can bridge, so the plate between is unknown",
                        gap * 1e3,
                        self.lines[k],
                        2e3 * ball_radius
                    ),
                ));
            }
        }
        Ok(())
    }
}

/// Whether the closed segments a0-a1 and b0-b1 cross (touching counts).
fn segments_cross(a0: Vector2<f64>, a1: Vector2<f64>, b0: Vector2<f64>, b1: Vector2<f64>) -> bool {
    let side = |p: Vector2<f64>, q: Vector2<f64>, r: Vector2<f64>| {
        let (u, v) = (q - p, r - p);
        u.x * v.y - u.y * v.x
    };
    let (d1, d2) = (side(b0, b1, a0), side(b0, b1, a1));
    let (d3, d4) = (side(a0, a1, b0), side(a0, a1, b1));
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

/// Natural cubic spline of the plate, parameterized by cumulative chord length `s` (m).
#[derive(Clone, Debug)]
pub struct PlateSpline {
    s: Vec<f64>,
    p: Vec<Vector2<f64>>,
    /// Second derivatives d2p/ds2 at the knots.
    m: Vec<Vector2<f64>>,
    /// 1 / (s[i+1] - s[i]) per segment (the evaluation's divisions, done once).
    inv_h: Vec<f64>,
}

impl PlateSpline {
    pub fn new(profile: &Profile) -> PlateSpline {
        let p = profile.points.clone();
        let n = p.len();
        let mut s = vec![0.0; n];
        for i in 1..n {
            s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
        }
        // Tridiagonal system for the natural spline (m_0 = m_{n-1} = 0), Thomas algorithm.
        let mut m = vec![Vector2::zeros(); n];
        let mut c_prime = vec![0.0; n];
        let mut d_prime = vec![Vector2::zeros(); n];
        for i in 1..n - 1 {
            let h0 = s[i] - s[i - 1];
            let h1 = s[i + 1] - s[i];
            let a = h0 / 6.0;
            let b = (h0 + h1) / 3.0;
            let c = h1 / 6.0;
            let rhs = (p[i + 1] - p[i]) / h1 - (p[i] - p[i - 1]) / h0;
            let denom = b - a * c_prime[i - 1];
            c_prime[i] = c / denom;
            d_prime[i] = (rhs - d_prime[i - 1] * a) / denom;
        }
        for i in (1..n - 1).rev() {
            m[i] = d_prime[i] - m[i + 1] * c_prime[i];
        }
        let inv_h = s.windows(2).map(|w| 1.0 / (w[1] - w[0])).collect();
        PlateSpline { s, p, m, inv_h }
    }

    pub fn knots(&self) -> &[f64] {
        &self.s
    }

    pub fn points(&self) -> &[Vector2<f64>] {
        &self.p
    }

    pub fn len(&self) -> usize {
        self.s.len()
    }

    pub fn is_empty(&self) -> bool {
        self.s.is_empty()
    }

    /// Segment index containing `s` (clamped to the curve).
    fn segment(&self, s: f64) -> usize {
        let n = self.s.len();
        match self
            .s
            .binary_search_by(|v| v.partial_cmp(&s).unwrap_or(std::cmp::Ordering::Less))
        {
            Ok(i) => i.min(n - 2),
            Err(i) => i.saturating_sub(1).min(n - 2),
        }
    }

    /// Point, first and second derivative with respect to chord length at `s`.
    pub fn eval(&self, s: f64) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>) {
        self.eval_on(self.segment(s), s)
    }

    /// [`Self::eval`] on segment `i` (between knots i and i + 1), known to the caller.
    #[inline(always)]
    pub fn eval_on(&self, i: usize, s: f64) -> (Vector2<f64>, Vector2<f64>, Vector2<f64>) {
        let h = self.s[i + 1] - self.s[i];
        let inv_h = self.inv_h[i];
        let a = (self.s[i + 1] - s) * inv_h;
        let b = (s - self.s[i]) * inv_h;
        let (p0, p1, m0, m1) = (self.p[i], self.p[i + 1], self.m[i], self.m[i + 1]);
        let p = p0 * a + p1 * b + (m0 * (a * a * a - a) + m1 * (b * b * b - b)) * (h * h / 6.0);
        let dp =
            (p1 - p0) * inv_h + (m1 * (3.0 * b * b - 1.0) - m0 * (3.0 * a * a - 1.0)) * (h / 6.0);
        let ddp = m0 * a + m1 * b;
        (p, dp, ddp)
    }
}

/// The lines of `text`, as `str::lines` gives them (split at "\n", a "\r" before it dropped),
/// by a byte scan: a profile has a few thousand short lines, for which the general searcher's
/// set-up costs more than the search.
fn lines_of(text: &str) -> impl Iterator<Item = &str> {
    let mut rest = text;
    std::iter::from_fn(move || {
        if rest.is_empty() {
            return None;
        }
        match rest.bytes().position(|b| b == b'\n') {
            Some(end) => {
                let line = &rest[..end];
                rest = &rest[end + 1..];
                Some(line.strip_suffix('\r').unwrap_or(line))
            }
            None => Some(std::mem::take(&mut rest)),
        }
    })
}

/// A line's first two comma-separated cells, trimmed, and whether it has a third, by a byte
/// scan (see [`lines_of`]).
fn two_cells(line: &str) -> (Option<&str>, Option<&str>, Option<()>) {
    let Some(comma) = line.bytes().position(|b| b == b',') else {
        return (Some(trim(line)), None, None);
    };
    let rest = &line[comma + 1..];
    let (y, more) = match rest.bytes().position(|b| b == b',') {
        Some(end) => (&rest[..end], Some(())),
        None => (rest, None),
    };
    (Some(trim(&line[..comma])), Some(trim(y)), more)
}

/// `str::trim`, with the ASCII white space (the usual case) stripped by a byte scan: the
/// general one decodes every character it looks at. Where a non-ASCII character is left at an
/// end, the rest goes to `str::trim`, so the result is always the same.
fn trim(cell: &str) -> &str {
    // the ASCII characters of Unicode's White_Space, which `str::trim` strips
    let space = |b: &u8| matches!(b, b' ' | b'\t' | b'\n' | 0x0b | 0x0c | b'\r');
    let bytes = cell.as_bytes();
    let start = bytes.iter().position(|b| !space(b)).unwrap_or(bytes.len());
    let end = bytes
        .iter()
        .rposition(|b| !space(b))
        .map_or(start, |e| e + 1);
    // both ends are at ASCII bytes or at the text's ends, so they are character boundaries
    let inner = &cell[start..end];
    match (inner.as_bytes().first(), inner.as_bytes().last()) {
        (Some(a), Some(b)) if !a.is_ascii() || !b.is_ascii() => inner.trim(),
        _ => inner,
    }
}

/// A trimmed cell's number, as `str::parse::<f64>` gives it. Plain decimals of at most 15
/// digits (`-90.667931`: every profile we have seen) are read by a byte scan: their digits
/// make an integer below 2^53 and their scale a power of ten up to 1e15, both exact in f64,
/// so the one correctly rounded division is the correctly rounded value of the decimal, which
/// is what the standard library returns (it takes the same path for them, after a general
/// scan that costs more than the digits). Anything else goes to `str::parse`.
fn number(cell: &str) -> Option<f64> {
    const SCALE: [f64; 16] = [
        1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
    ];
    let bytes = cell.as_bytes();
    let (negative, body) = match bytes.first() {
        Some(b'-') => (true, &bytes[1..]),
        Some(b'+') => (false, &bytes[1..]),
        _ => (false, bytes),
    };
    let (mut mantissa, mut digits, mut point) = (0u64, 0usize, None);
    for (i, &b) in body.iter().enumerate() {
        match b {
            b'0'..=b'9' if digits < 15 => {
                mantissa = mantissa * 10 + u64::from(b - b'0');
                digits += 1;
            }
            b'.' if point.is_none() => point = Some(i),
            _ => return cell.parse().ok(),
        }
    }
    if digits == 0 {
        return cell.parse().ok();
    }
    let decimals = point.map_or(0, |p| body.len() - 1 - p);
    let value = mantissa as f64 / SCALE[decimals];
    Some(if negative { -value } else { value })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plate_saved_with_a_byte_order_mark_reads_as_without_it() {
        let text = "x_mm,y_mm\n90.5,70.25\n80,80\n70,90\n60,95\n";
        let plain = Profile::parse(text, "p.csv").unwrap();
        let marked = Profile::parse(&format!("\u{feff}{text}"), "p.csv").unwrap();
        assert_eq!(marked.points, plain.points);
        assert_eq!(marked.lines, plain.lines);
    }

    #[test]
    fn the_byte_scan_splits_lines_and_cells_as_the_standard_library_does() {
        let texts = [
            "",
            "\n",
            "a",
            "a\n",
            "a\r\nb\r\n",
            "a\rb\r",
            "\n\nx,y\n\r\n 1 , 2 \n3,4,5\n6\n,7\n8,\n\u{e9},\u{2003}9\u{2003}",
            "x_mm,y_mm\r\n90.5,70.25\r\n,,\r",
            "\u{b}1\u{c},\t\u{a0}2\u{a0} \n \u{3000}\u{85}, \u{2028}x\u{b}\n\u{a0}\n\t \u{b}\n",
        ];
        for text in texts {
            let ours: Vec<&str> = lines_of(text).collect();
            let std: Vec<&str> = text.lines().collect();
            assert_eq!(ours, std, "{text:?}");
            for line in std {
                let mut split = line.split(',').map(str::trim);
                let cells = (split.next(), split.next(), split.next().map(|_| ()));
                assert_eq!(two_cells(line), cells, "{line:?}");
            }
        }
    }

    #[test]
    fn a_cell_is_read_as_the_standard_library_reads_it() {
        let mut cells: Vec<String> = [
            "",
            ".",
            "-",
            "+",
            "-.",
            "0",
            "-0",
            "+0.0",
            "-0.000",
            "1.",
            ".5",
            "-.5",
            "00012.3400",
            "1e3",
            "1E-3",
            "2.5e+2",
            "inf",
            "-inf",
            "NaN",
            "1..2",
            "1.2.3",
            "--1",
            "+-1",
            "1-",
            "0x10",
            "1_000",
            " 1",
            "1 ",
            "\u{e9}",
            "123456789012345",
            "1234567890123456",
            "0.123456789012345",
            "0.1234567890123456",
            "99999999999999.9",
            "9007199254740993",
            "90.667931",
            "-70.216090",
            "1e400",
            "1e-400",
        ]
        .map(String::from)
        .to_vec();
        // decimals of every length to 20 digits, every position of the point, both signs, from
        // a fixed linear congruential sequence of digits
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for len in 1..=20 {
            for point in 0..=len {
                for sign in ["", "-", "+"] {
                    let mut cell = String::from(sign);
                    for i in 0..len {
                        if i == point {
                            cell.push('.');
                        }
                        state = state.wrapping_mul(6364136223846793005).wrapping_add(1);
                        cell.push(char::from(b'0' + (state >> 60) as u8 % 10));
                    }
                    if point == len {
                        cell.push('.');
                    }
                    cells.push(cell);
                }
            }
        }
        for cell in &cells {
            let (ours, std) = (number(cell), cell.parse::<f64>().ok());
            assert_eq!(
                ours.map(f64::to_bits),
                std.map(f64::to_bits),
                "{cell:?}: {ours:?} against {std:?}"
            );
        }
    }

    #[test]
    fn a_plates_dimensions_found_once_refuse_the_balls_a_scan_of_every_gap_refuses() {
        // an arc of radius 115 mm, 0.5 degrees (1.0 mm) a step, with three wider gaps
        let mut angle = 30.0f64;
        let mut text = String::from("x_mm,y_mm\n");
        for step in [0.5; 20]
            .iter()
            .chain(&[1.3, 0.5, 0.5, 1.55, 0.5, 1.05, 0.5, 0.5])
        {
            angle += step;
            let a = angle.to_radians();
            text += &format!("{},{}\n", 115.0 * a.cos(), 115.0 * a.sin());
        }
        let plate = Profile::parse(&text, "gaps.csv").unwrap();
        let dims = plate.dimensions();
        for ball in [0.0005, 0.00101, 0.0011, 0.0013, 0.00151, 0.0016] {
            // the first gap wider than the ball's diameter, by a scan of every gap
            let first = plate
                .points
                .windows(2)
                .position(|w| (w[1] - w[0]).norm() > 2.0 * ball)
                .map(|k| plate.lines[k + 1]);
            let found = plate.check_dimensions_with(&dims, ball, 0.115);
            assert_eq!(
                found.as_ref().err().and_then(|e| e.line),
                first,
                "ball {ball}"
            );
            assert_eq!(found, plate.check_dimensions(ball, 0.115), "ball {ball}");
        }
        // a plate in metres is refused for its scale whatever the ball
        let e = plate
            .check_dimensions_with(&dims, 0.0015, 115.0)
            .unwrap_err();
        assert!(e.message.contains("look like metres"), "{e}");
    }

    #[test]
    fn malformed_cell_is_reported_with_file_and_line() {
        let text = "x_mm,y_mm\n90,70\n89,71\nabc,72\n88,73\n";
        let e = Profile::parse(text, "plate.csv").unwrap_err();
        assert_eq!(e.line, Some(4));
        assert!(e.to_string().starts_with("plate.csv:4:"), "{e}");
        assert!(
            e.to_string()
                .contains("the x_mm cell (3 characters) is not a finite number"),
            "{e}"
        );
    }

    #[test]
    fn fewer_than_four_points_is_an_error() {
        let e = Profile::parse("x_mm,y_mm\n90,70\n89,71\n88,72\n", "p.csv").unwrap_err();
        assert!(e.message.contains("at least 4"), "{e}");
    }

    #[test]
    fn a_profile_that_turns_back_across_itself_names_the_offending_line() {
        let text = "x_mm,y_mm\n90,70\n89,71\n88,72\n89.5,70.5\n87,73\n";
        let e = Profile::parse(text, "p.csv").unwrap_err();
        assert_eq!(e.line, Some(5), "{e}");
        assert!(e.message.contains("crosses itself"), "{e}");
    }

    #[test]
    fn a_spreadsheets_export_with_semicolons_is_told_to_use_commas() {
        let e = Profile::parse("x_mm;y_mm\r\n90,667931;70,216090\r\n", "plate.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.ends_with("plate.csv:1: the first line has 2 fields separated by ';', expected the header `x_mm,y_mm`: the file must be comma-separated, with '.' as the decimal point"),
            "{e}"
        );
    }

    #[test]
    fn a_file_that_is_not_a_plate_is_described_and_never_quoted() {
        let passwd =
            "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
        let e = Profile::parse(passwd, "/etc/passwd")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(
                "the first line has 7 fields separated by ':', expected the header `x_mm,y_mm`"
            ),
            "{e}"
        );
        assert!(!e.contains("root") && !e.contains("bash"), "{e}");
        let e = Profile::parse("x_mm,y_mm\n1,secret\n", "p.csv")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("y_mm cell (6 characters)") && !e.contains("secret"),
            "{e}"
        );
    }

    #[test]
    fn wrong_header_and_missing_file_are_errors() {
        assert_eq!(
            Profile::parse("x,y\n1,2\n", "p.csv").unwrap_err().line,
            Some(1)
        );
        let e = Profile::load(Path::new("/nonexistent/plate.csv")).unwrap_err();
        assert!(e.to_string().contains("/nonexistent/plate.csv"));
    }

    #[test]
    fn spline_reproduces_knots_and_a_circle() {
        let pts: String = (0..40)
            .map(|i| {
                let a = (30.0 + i as f64).to_radians();
                format!("{},{}\n", 100.0 * a.cos(), 100.0 * a.sin())
            })
            .collect();
        let prof = Profile::parse(&format!("x_mm,y_mm\n{pts}"), "circle").unwrap();
        let sp = PlateSpline::new(&prof);
        for (s, p) in sp.knots().iter().zip(prof.points.iter()) {
            assert!((sp.eval(*s).0 - p).norm() < 1e-15);
        }
        // interior point halfway between knots lies on the circle to spline accuracy
        let s = 0.5 * (sp.knots()[20] + sp.knots()[21]);
        let (p, dp, _) = sp.eval(s);
        assert!((p.norm() - 0.1).abs() < 1e-9);
        // chord-length parameter: |dp/ds| = arc/chord = 1 + theta^2/24 for knots theta = 1 deg apart
        let theta = 1f64.to_radians();
        assert!(
            (dp.norm() - (1.0 + theta * theta / 24.0)).abs() < 2e-6,
            "{}",
            dp.norm()
        );
    }
}
