//! Line plots (SVG, plotters) shared by the study examples.

use plotters::prelude::*;

/// How a plot looks: size in pixels, line width, and whether the series' names form a legend.
pub struct Style {
    pub size: (u32, u32),
    pub stroke: u32,
    pub legend: bool,
}

/// Plot `series` (name, values, colour) over `x` to the SVG file `path`.
pub fn lines(
    path: &std::path::Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    x: &[f64],
    series: &[(&str, Vec<f64>, RGBColor)],
    style: &Style,
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, style.size).into_drawing_area();
    root.fill(&WHITE)?;
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.1.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    // At least a millionth of the values' size: a flat series (a constant pressure) would otherwise give plotters an
    // axis narrower than the values' rounding, on which its tick search never ends.
    let pad = 0.05 * (hi - lo).max(1e-6 * lo.abs().max(hi.abs())).max(1e-12);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x[0]..*x.last().unwrap_or(&1.0), (lo - pad)..(hi + pad))?;
    chart.configure_mesh().x_desc(x_label).y_desc(y_label).draw()?;
    for (name, y, colour) in series {
        let c = *colour;
        let drawn = chart
            .draw_series(LineSeries::new(x.iter().cloned().zip(y.iter().cloned()), c.stroke_width(style.stroke)))?;
        if style.legend {
            drawn.label(*name).legend(move |(a, b)| PathElement::new(vec![(a, b), (a + 20, b)], c));
        }
    }
    if style.legend {
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    }
    root.present()?;
    Ok(())
}
