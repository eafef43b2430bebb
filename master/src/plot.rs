//! Time-history figures from a recorded CSV, as SVG and PNG (plotters; the PNG's text is drawn with a font built into
//! the binary, Ubuntu Light from `epaint_default_fonts`, so no system font library is needed).
//!
//! A [`Figure`] names its series by the CSV's column names (`component.variable`, the part of a header before
//! ` [unit]`) and states the SI unit it expects of them; the plotted values are the column times [`Figure::scale`]
//! in the figure's display unit (kN, mm, kPa). A column with another unit is refused, never silently rescaled.

use crate::error::MasterError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// One line of a figure: a recorded column and its legend text.
#[derive(Debug, Clone, Copy)]
pub struct Series {
    /// Column name without the unit (`track.wheelset1.left.Fz`).
    pub column: &'static str,
    /// Legend text.
    pub label: &'static str,
    /// Box-filter window [s]: each plotted value is the mean of the recorded values over the last `window` seconds
    /// (what a box-filtered sensor reads); 0 plots the values as recorded.
    pub window: f64,
}

/// The extremes of one plotted line, in the figure's display unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Extremes {
    /// The line's legend text.
    pub label: &'static str,
    /// Largest value and its time [s].
    pub max: (f64, f64),
    /// Smallest value and its time [s].
    pub min: (f64, f64),
}

/// Mean over the last `window` seconds of every value (fewer at the start); the samples must be equally spaced.
fn trailing_mean(time: &[f64], values: &[f64], window: f64) -> Vec<f64> {
    if window <= 0.0 || time.len() < 2 {
        return values.to_vec();
    }
    let dt = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
    let n = ((window / dt).round() as usize).max(1);
    let mut sum = 0.0;
    let mut out = Vec::with_capacity(values.len());
    for i in 0..values.len() {
        sum += values[i];
        if i >= n {
            sum -= values[i - n];
        }
        out.push(sum / (i + 1).min(n) as f64);
    }
    out
}

/// At most `2·bins` points that draw the same picture as `points` at `bins` pixel columns: per column its smallest
/// and largest value, in time order (min–max decimation, so no peak is lost).
fn decimate(points: Vec<(f64, f64)>, bins: usize) -> Vec<(f64, f64)> {
    if points.len() <= 2 * bins {
        return points;
    }
    let per = points.len().div_ceil(bins);
    let mut out = Vec::with_capacity(2 * bins);
    for chunk in points.chunks(per) {
        let lo = chunk.iter().min_by(|a, b| a.1.total_cmp(&b.1)).copied();
        let hi = chunk.iter().max_by(|a, b| a.1.total_cmp(&b.1)).copied();
        if let (Some(lo), Some(hi)) = (lo, hi) {
            if lo.0 <= hi.0 {
                out.extend([lo, hi]);
            } else {
                out.extend([hi, lo]);
            }
        }
    }
    out
}

fn extremes(label: &'static str, time: &[f64], values: &[f64]) -> Extremes {
    let mut e = Extremes { label, max: (f64::NEG_INFINITY, 0.0), min: (f64::INFINITY, 0.0) };
    for (t, v) in time.iter().zip(values).filter(|p| p.1.is_finite()) {
        if *v > e.max.0 {
            e.max = (*v, *t);
        }
        if *v < e.min.0 {
            e.min = (*v, *t);
        }
    }
    e
}

/// A time-history figure.
#[derive(Debug, Clone, Copy)]
pub struct Figure {
    /// File stem of the SVG and PNG.
    pub stem: &'static str,
    /// Caption.
    pub title: &'static str,
    /// What the y axis shows, e.g. `vertical force`.
    pub quantity: &'static str,
    /// The unit the y axis shows values in (after [`Self::scale`]), e.g. `kN`.
    pub display_unit: &'static str,
    /// The unit the columns must have in the CSV.
    pub unit: &'static str,
    /// Display value = recorded value × scale.
    pub scale: f64,
    /// The lines.
    pub series: &'static [Series],
}

/// A recorded CSV: the time column and every other column with its unit.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// `time [s]`.
    pub time: Vec<f64>,
    /// (name, unit, values) of every other column, in file order.
    pub columns: Vec<(String, String, Vec<f64>)>,
}

impl Table {
    /// Read a CSV as the recorder writes it: `time [s]` first, `name [unit]` headers, numbers (Booleans as 0/1).
    pub fn read(path: &Path) -> Result<Self, MasterError> {
        let fail = |why: String| MasterError::Output { path: path.to_path_buf(), why };
        let mut reader = csv::Reader::from_path(path).map_err(|e| fail(e.to_string()))?;
        let headers = reader.headers().map_err(|e| fail(e.to_string()))?.clone();
        let split = |h: &str| match h.rsplit_once(" [") {
            Some((name, unit)) if unit.ends_with(']') => (name.to_string(), unit.trim_end_matches(']').to_string()),
            _ => (h.to_string(), String::new()),
        };
        if headers.get(0) != Some("time [s]") {
            return Err(fail(format!("the first column is {:?}, not \"time [s]\"", headers.get(0).unwrap_or(""))));
        }
        // Text columns (String variables) are not plotted.
        let numeric: Vec<usize> =
            (1..headers.len()).filter(|&i| split(headers.get(i).unwrap_or("")).1 != "text").collect();
        let mut table = Table {
            time: Vec::new(),
            columns: numeric
                .iter()
                .map(|&i| {
                    let (n, u) = split(headers.get(i).unwrap_or(""));
                    (n, u, Vec::new())
                })
                .collect(),
        };
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| fail(e.to_string()))?;
            let value = |i: usize| -> Result<f64, MasterError> {
                let text = record.get(i).unwrap_or("");
                text.parse::<f64>()
                    .map_err(|_| fail(format!("row {}, column {}: {text:?} is not a number", row + 2, i + 1)))
            };
            table.time.push(value(0)?);
            for (column, &i) in table.columns.iter_mut().zip(&numeric) {
                column.2.push(value(i)?);
            }
        }
        Ok(table)
    }

    /// The column `name` with its unit.
    pub fn column(&self, name: &str) -> Option<(&str, &[f64])> {
        self.columns.iter().find(|c| c.0 == name).map(|c| (c.1.as_str(), c.2.as_slice()))
    }
}

/// Line colours, in series order.
const COLOURS: [RGBColor; 5] =
    [RGBColor(0, 90, 181), RGBColor(220, 50, 32), RGBColor(0, 140, 60), RGBColor(140, 60, 160), RGBColor(90, 90, 90)];

/// Picture size [px].
const SIZE: (u32, u32) = (960, 540);

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The font is a valid TrueType file built into epaint_default_fonts; a failure here would be a broken crate.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, epaint_default_fonts::UBUNTU_LIGHT);
    });
}

/// What [`draw`] wrote: the SVG and the PNG, and each line's extremes.
#[derive(Debug, Clone)]
pub struct Drawn {
    /// `{stem}.svg` and `{stem}.png`.
    pub files: [PathBuf; 2],
    /// Per line, in legend order.
    pub extremes: Vec<Extremes>,
}

/// Draw `figure` from `table` into `dir` as `{stem}.svg` and `{stem}.png`, or `None` when the table has none of
/// the figure's columns (a system without that component).
pub fn draw(figure: &Figure, table: &Table, dir: &Path) -> Result<Option<Drawn>, MasterError> {
    let mut lines = Vec::new();
    for s in figure.series {
        if let Some((unit, values)) = table.column(s.column) {
            if unit != figure.unit {
                return Err(MasterError::Output {
                    path: dir.join(figure.stem),
                    why: format!(
                        "column {} has unit {unit}, figure {:?} needs {}",
                        s.column, figure.title, figure.unit
                    ),
                });
            }
            let scaled: Vec<f64> = values.iter().map(|v| v * figure.scale).collect();
            lines.push((s.label, trailing_mean(&table.time, &scaled, s.window)));
        }
    }
    if lines.is_empty() || table.time.len() < 2 {
        return Ok(None);
    }
    std::fs::create_dir_all(dir).map_err(|e| MasterError::Output { path: dir.to_path_buf(), why: e.to_string() })?;
    let svg = dir.join(format!("{}.svg", figure.stem));
    let png = dir.join(format!("{}.png", figure.stem));
    let fail = |path: &Path, why: String| MasterError::Output { path: path.to_path_buf(), why };
    // Both backends measure text with the registered font.
    register_font();
    render(SVGBackend::new(&svg, SIZE).into_drawing_area(), figure, &table.time, &lines).map_err(|e| fail(&svg, e))?;
    render(BitMapBackend::new(&png, SIZE).into_drawing_area(), figure, &table.time, &lines)
        .map_err(|e| fail(&png, e))?;
    let extremes = lines.iter().map(|(label, v)| extremes(label, &table.time, v)).collect();
    Ok(Some(Drawn { files: [svg, png], extremes }))
}

/// The y range of the lines, padded by 5% (at least a millionth of the values' size, so that a constant series gets
/// an axis wider than its rounding).
fn y_range(lines: &[(&'static str, Vec<f64>)]) -> std::ops::Range<f64> {
    let (lo, hi) = lines
        .iter()
        .flat_map(|l| l.1.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let (lo, hi) = if lo <= hi { (lo, hi) } else { (0.0, 1.0) };
    let pad = 0.05 * (hi - lo).max(1e-6 * lo.abs().max(hi.abs())).max(1e-12);
    (lo - pad)..(hi + pad)
}

fn render<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    figure: &Figure,
    time: &[f64],
    lines: &[(&'static str, Vec<f64>)],
) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(text)?;
    let (t0, t1) = (time[0], time[time.len() - 1]);
    let mut chart = ChartBuilder::on(&root)
        .caption(figure.title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(76)
        .build_cartesian_2d(t0..t1, y_range(lines))
        .map_err(text)?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc(format!("{} [{}]", figure.quantity, figure.display_unit))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()
        .map_err(text)?;
    for (i, (label, values)) in lines.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let points = time.iter().copied().zip(values.iter().copied()).filter(|p| p.1.is_finite()).collect();
        chart
            .draw_series(LineSeries::new(decimate(points, SIZE.0 as usize), colour.stroke_width(1)))
            .map_err(text)?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(text)?;
    root.present().map_err(text)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const FIGURE: Figure = Figure {
        stem: "force",
        title: "A force",
        quantity: "force",
        display_unit: "kN",
        unit: "N",
        scale: 1e-3,
        series: &[
            Series { column: "a.F", label: "F", window: 0.0 },
            Series { column: "b.F", label: "not recorded", window: 0.0 },
        ],
    };

    /// A temporary directory, removed when it drops.
    fn scratch(name: &str) -> tempfile::TempDir {
        tempfile::Builder::new().prefix(&format!("master-plot-{name}-")).tempdir().unwrap()
    }

    fn table(unit: &str) -> Table {
        let time: Vec<f64> = (0..50).map(|i| i as f64 * 1e-3).collect();
        let force = time.iter().map(|t| 1e5 * (1.0 + (100.0 * t).sin())).collect();
        Table { time, columns: vec![("a.F".into(), unit.into(), force)] }
    }

    #[test]
    fn a_recorded_csv_reads_back_with_names_units_and_values() {
        let tmp = scratch("read");
        let dir = tmp.path();
        let path = dir.join("r.csv");
        std::fs::write(&path, "time [s],a.F [N],a.flag [1]\n0,1.5,0\n0.0001,-2e-7,1\n").unwrap();
        let t = Table::read(&path).unwrap();
        assert_eq!(t.time, vec![0.0, 1e-4]);
        assert_eq!(t.column("a.F"), Some(("N", &[1.5, -2e-7][..])));
        assert_eq!(t.column("a.flag"), Some(("1", &[0.0, 1.0][..])));
        std::fs::write(&path, "t,a.F [N]\n0,1\n").unwrap();
        assert!(Table::read(&path).unwrap_err().to_string().contains("not \"time [s]\""));
        std::fs::write(&path, "time [s],a.F [N]\n0,x\n").unwrap();
        assert!(Table::read(&path).unwrap_err().to_string().contains("row 2, column 2: \"x\" is not a number"));
    }

    #[test]
    fn a_figure_is_drawn_as_svg_and_png_from_the_columns_it_finds() {
        let tmp = scratch("draw");
        let dir = tmp.path();
        let drawn = draw(&FIGURE, &table("N"), dir).unwrap().unwrap();
        let [svg, png] = drawn.files;
        // 100·(1 + sin(100 t)) kN over 0..49 ms: largest at t = 16 ms (100 t nearest π/2), smallest at 47 ms.
        assert_eq!(drawn.extremes.len(), 1);
        let e = &drawn.extremes[0];
        assert!((e.max.0 - 100.0 * (1.0 + 1.6f64.sin())).abs() < 1e-9 && e.max.1 == 0.016, "{e:?}");
        assert!((e.min.0 - 100.0 * (1.0 + 4.7f64.sin())).abs() < 1e-9 && e.min.1 == 0.047, "{e:?}");
        let svg = std::fs::read_to_string(svg).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("A force") && svg.contains("force [kN]"), "{svg:.200}");
        assert!(!svg.contains("not recorded"), "a series without its column has no legend entry");
        let png = std::fs::read(png).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        // IHDR: width and height, big-endian, after the signature, the chunk length and "IHDR".
        let be = |i: usize| u32::from_be_bytes(png[i..i + 4].try_into().unwrap());
        assert_eq!((be(16), be(20)), SIZE);
    }

    #[test]
    fn the_box_filter_is_the_mean_over_the_last_window() {
        let time: Vec<f64> = (0..6).map(|i| i as f64 * 1e-4).collect();
        let values = [0.0, 3.0, 6.0, 3.0, 0.0, 3.0];
        assert_eq!(trailing_mean(&time, &values, 3e-4), vec![0.0, 1.5, 3.0, 4.0, 3.0, 2.0]);
        assert_eq!(trailing_mean(&time, &values, 0.0), values.to_vec());
    }

    #[test]
    fn decimation_keeps_every_column_s_extremes_in_time_order() {
        let points: Vec<(f64, f64)> = (0..1000).map(|i| (i as f64, ((i * 37) % 101) as f64)).collect();
        let d = decimate(points.clone(), 100);
        assert_eq!(d.len(), 200);
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0), "time order");
        for (k, chunk) in points.chunks(10).enumerate() {
            let max = chunk.iter().map(|p| p.1).fold(f64::MIN, f64::max);
            let min = chunk.iter().map(|p| p.1).fold(f64::MAX, f64::min);
            let kept = [d[2 * k].1, d[2 * k + 1].1];
            assert!(kept.contains(&max) && kept.contains(&min), "column {k}");
        }
        assert_eq!(decimate(points[..150].to_vec(), 100), points[..150].to_vec());
    }

    #[test]
    fn a_column_in_another_unit_is_refused_and_a_table_without_the_columns_draws_nothing() {
        let tmp = scratch("units");
        let dir = tmp.path();
        let e = draw(&FIGURE, &table("kN"), dir).unwrap_err().to_string();
        assert!(e.contains("column a.F has unit kN") && e.contains("needs N"), "{e}");
        let empty = Table { time: vec![0.0, 1.0], columns: vec![("c.F".into(), "N".into(), vec![0.0, 1.0])] };
        assert!(draw(&FIGURE, &empty, dir).unwrap().is_none());
        assert!(std::fs::read_dir(dir).unwrap().next().is_none(), "no file written");
    }
}
