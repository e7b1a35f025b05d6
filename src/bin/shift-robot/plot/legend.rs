//! Where a figure's legend goes: the place along the plotting area's edges where it hides least
//! of what is drawn.

use super::{err, Chart};
use plotters::prelude::*;

/// The legend of the labelled series (`labels`), on a translucent white box with a black border,
/// at the place along the plotting area's edges where it covers least of the `lines` drawn (each
/// a polyline in data coordinates).
pub(super) fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    labels: &[String],
    lines: &[&[(f64, f64)]],
) -> Result<(), String> {
    let base = chart.plotting_area().get_base_pixel();
    let area = chart.plotting_area().dim_in_pixel();
    let mut pixels = Vec::new();
    for line in lines {
        let at = |p: &(f64, f64)| {
            let (x, y) = chart.backend_coord(p);
            (x - base.0, y - base.1)
        };
        // the points of each segment every 4 pixels, so that a line between sparse points counts
        for w in line.windows(2) {
            let (a, b) = (at(&w[0]), at(&w[1]));
            let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / 4).clamp(1, 1000);
            pixels.extend((0..n).map(|k| (a.0 + (b.0 - a.0) * k / n, a.1 + (b.1 - a.1) * k / n)));
        }
        pixels.extend(line.last().map(at));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(clear_place(&pixels, area, labels))
        .draw()
        .map_err(err)
}

/// Of the eight places along the edges of a plotting area of `area` pixels, the one where a
/// legend of `labels` (about 7 pixels a character and 16 a line, as plotters draws it) covers
/// fewest of `pixels` (relative to the area); on a tie the first of upper right, upper left,
/// lower right, lower left, upper middle, lower middle, middle right, middle left.
fn clear_place(pixels: &[(i32, i32)], area: (u32, u32), labels: &[String]) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as i32;
    let (w, h) = (longest * 7 + 50, labels.len() as i32 * 16 + 20);
    let (aw, ah) = (area.0 as i32, area.1 as i32);
    // where plotters puts the box's corner: 5 pixels in from an edge, or centred
    let corner = |p: &SeriesLabelPosition| match p {
        UpperLeft => (5, 5),
        UpperMiddle => ((aw - w) / 2, 5),
        UpperRight => (aw - w - 5, 5),
        MiddleLeft => (5, (ah - h) / 2),
        MiddleRight => (aw - w - 5, (ah - h) / 2),
        LowerLeft => (5, ah - h - 5),
        LowerMiddle => ((aw - w) / 2, ah - h - 5),
        _ => (aw - w - 5, ah - h - 5),
    };
    [
        UpperRight,
        UpperLeft,
        LowerRight,
        LowerLeft,
        UpperMiddle,
        LowerMiddle,
        MiddleRight,
        MiddleLeft,
    ]
    .into_iter()
    .min_by_key(|p| {
        let (x, y) = corner(p);
        pixels
            .iter()
            .filter(|&&(px, py)| (x..x + w).contains(&px) && (y..y + h).contains(&py))
            .count()
    })
    .unwrap_or(UpperRight)
}

#[cfg(test)]
mod tests {
    use super::clear_place;
    use plotters::prelude::SeriesLabelPosition;

    #[test]
    fn the_legend_goes_where_it_covers_least_of_the_lines() {
        let area = (900, 500);
        let labels = ["P->R".to_string(), "D->S".to_string()];
        let grid = |x0: i32, x1: i32, y0: i32, y1: i32| -> Vec<(i32, i32)> {
            (x0..x1)
                .step_by(4)
                .flat_map(|x| (y0..y1).step_by(4).map(move |y| (x, y)))
                .collect()
        };
        // nothing drawn: upper right, the first place
        assert!(matches!(
            clear_place(&[], area, &labels),
            SeriesLabelPosition::UpperRight
        ));
        // a curve over the whole top half: a lower corner
        assert!(matches!(
            clear_place(&grid(0, 900, 0, 250), area, &labels),
            SeriesLabelPosition::LowerRight
        ));
        // and over the right half too: lower left
        let mut drawn = grid(0, 900, 0, 250);
        drawn.extend(grid(450, 900, 250, 500));
        assert!(matches!(
            clear_place(&drawn, area, &labels),
            SeriesLabelPosition::LowerLeft
        ));
    }
}
