//! Numbers as text, one rule for every message and generated file.

/// Shortest text that parses back to the same f64: exponential where it is very small or large
/// (`1e-300`, not three hundred zeros), without a trailing `.0`.
pub fn format_real(v: f64) -> String {
    let s = format!("{v:?}");
    s.strip_suffix(".0").map(str::to_string).unwrap_or(s)
}

/// A value converted to another unit for display, to 15 significant digits and then as
/// [`format_real`] writes it: the conversion's rounding is not shown, so a value reads as it was
/// given (3e-5 m is 0.03 mm, not 0.030000000000000002 mm). Not for values read back.
pub fn format_converted(v: f64) -> String {
    let rounded: f64 = format!("{v:.14e}").parse().unwrap_or(v);
    format_real(rounded)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_converted_value_reads_as_it_was_given_not_with_the_conversions_rounding() {
        assert_eq!(format_real(3e-5 * 1e3), "0.030000000000000002");
        assert_eq!(format_converted(3e-5 * 1e3), "0.03");
        assert_eq!(format_converted(1e-7 * 1e3), "0.0001");
        assert_eq!(format_converted(1e-3 * 1e3), "1");
        assert_eq!(format_converted(1.5e-3 * 1e3), "1.5");
        // 15 significant digits are kept
        assert_eq!(format_converted(1.0 / 3.0), "0.333333333333333");
        assert_eq!(format_converted(-2.5e-300), "-2.5e-300");
        for v in [0.0, f64::INFINITY, f64::NAN] {
            assert_eq!(format_converted(v), format_real(v));
        }
    }
}
