//! Where a figure's legend goes: the place along the plotting area's edges where it hides least
//! of what is drawn.

use super::{err, Chart};
use plotters::element::MultiLineText;
use plotters::prelude::*;

/// The legend box's padding around its text, and the room for each series' key left of its
/// label, in pixels: given to plotters, and used to measure the box before it is drawn.
const MARGIN: u32 = 10;
const KEY: u32 = 30;

/// The legend's font: the figures' embedded `sans-serif` at 12 pixels.
fn font() -> TextStyle<'static> {
    ("sans-serif", 12).into_font().into()
}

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
    let size = legend_size(labels)?;
    chart
        .configure_series_labels()
        .label_font(font())
        .margin(MARGIN)
        .legend_area_size(KEY)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(clear_place(&pixels, area, size))
        .draw()
        .map_err(err)
}

/// The legend box of `labels` in pixels (width, height), measured in its font as plotters lays
/// it out: the lines of text, the key's room beside them and the padding around.
fn legend_size(labels: &[String]) -> Result<(i32, i32), String> {
    let font = font();
    let mut text = MultiLineText::<_, &str>::new((0, 0), &font);
    for label in labels {
        text.push_line(label.as_str());
    }
    let (w, h) = text.estimate_dimension().map_err(err)?;
    Ok((w + (KEY + 2 * MARGIN) as i32, h + 2 * MARGIN as i32))
}

/// Of the eight places along the edges of a plotting area of `area` pixels, the one where a
/// legend box of `size` pixels covers fewest of `pixels` (relative to the area); on a tie the
/// first of upper right, upper left, lower right, lower left, upper middle, lower middle, middle
/// right, middle left.
fn clear_place(pixels: &[(i32, i32)], area: (u32, u32), size: (i32, i32)) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let (w, h) = size;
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
    use super::{clear_place, legend, legend_size};
    use plotters::prelude::*;

    #[test]
    fn the_legend_box_measured_before_drawing_is_the_box_plotters_draws() {
        super::super::register_fonts();
        let (w, h) = (600u32, 400u32);
        let mut image = vec![255u8; (w * h * 3) as usize];
        let labels = [
            "block at 72.25 deg".to_string(),
            "D notch".to_string(),
            "W".to_string(),
        ];
        {
            let root = BitMapBackend::with_buffer(&mut image, (w, h)).into_drawing_area();
            let mut chart = ChartBuilder::on(&root)
                .build_cartesian_2d(0.0..1.0, 0.0..1.0)
                .unwrap();
            for (i, label) in labels.iter().enumerate() {
                let y = 0.1 * i as f64;
                chart
                    .draw_series(LineSeries::new([(0.0, y), (0.01, y)], RED))
                    .unwrap()
                    .label(label)
                    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
            }
            legend(&mut chart, &labels, &[]).unwrap();
            root.present().unwrap();
        }
        // the box's border is the only black outside its text: its bounding box is the box
        let black: Vec<(u32, u32)> = (0..w * h)
            .filter(|&k| image[3 * k as usize..3 * k as usize + 3] == [0, 0, 0])
            .map(|k| (k % w, k / w))
            .collect();
        let x = (
            black.iter().map(|p| p.0).min(),
            black.iter().map(|p| p.0).max(),
        );
        let y = (
            black.iter().map(|p| p.1).min(),
            black.iter().map(|p| p.1).max(),
        );
        let drawn = (
            (x.1.unwrap() - x.0.unwrap()) as i32,
            (y.1.unwrap() - y.0.unwrap()) as i32,
        );
        assert_eq!(drawn, legend_size(&labels).unwrap());
    }

    #[test]
    fn the_legend_goes_where_it_covers_least_of_the_lines() {
        let area = (900, 500);
        let size = (90, 52);
        let grid = |x0: i32, x1: i32, y0: i32, y1: i32| -> Vec<(i32, i32)> {
            (x0..x1)
                .step_by(4)
                .flat_map(|x| (y0..y1).step_by(4).map(move |y| (x, y)))
                .collect()
        };
        // nothing drawn: upper right, the first place
        assert!(matches!(
            clear_place(&[], area, size),
            SeriesLabelPosition::UpperRight
        ));
        // a curve over the whole top half: a lower corner
        assert!(matches!(
            clear_place(&grid(0, 900, 0, 250), area, size),
            SeriesLabelPosition::LowerRight
        ));
        // and over the right half too: lower left
        let mut drawn = grid(0, 900, 0, 250);
        drawn.extend(grid(450, 900, 250, 500));
        assert!(matches!(
            clear_place(&drawn, area, size),
            SeriesLabelPosition::LowerLeft
        ));
    }
}
