//! Numbers as text, one rule for every message and generated file.

/// Shortest text that parses back to the same f64: exponential where it is very small or large
/// (`1e-300`, not three hundred zeros), without a trailing `.0`.
pub fn format_real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}
