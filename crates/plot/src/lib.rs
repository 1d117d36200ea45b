//! Plots as deterministic SVG: 2-D line plots and 3-D trajectories, drawn with plotters.
//!
//! A plot is described first ([`LinePlot`], [`TrajectoryPlot3`]) and drawn in one call
//! (`to_svg`), which checks the data and returns an error naming what is wrong instead of a
//! broken picture. The crate depends on nothing else of symlab: series are plain `f64` slices,
//! labels plain Unicode text (the engine's `to_plain()` gives φ₁, ẏ and so on).
//!
//! **Invariant:** the same description gives the same SVG bytes on every run and machine:
//! text is measured with a fixed estimate (no system fonts), and nothing time- or
//! address-dependent is written.
//!
//! ```
//! use symlab_plot::LinePlot;
//!
//! let times: Vec<f64> = (0..=100).map(|step| step as f64 * 0.1).collect();
//! let values: Vec<f64> = times.iter().map(|time| (-0.2 * time).exp() * time.cos()).collect();
//! let svg = LinePlot::new()
//!     .title("A damped oscillation")
//!     .x_label("t in s")
//!     .y_label("y(t)")
//!     .line("y", &times, &values)
//!     .to_svg()
//!     .unwrap();
//! assert!(svg.starts_with("<svg"));
//! assert!(svg.contains("A damped oscillation"));
//! ```

mod line;
mod trajectory;

pub use line::{LinePlot, Stroke};
pub use trajectory::TrajectoryPlot3;

/// A plot of y against x, like MATLAB's `plot(x, y)`; add titles, labels and more series with
/// the [`LinePlot`] methods.
pub fn plot(x: &[f64], y: &[f64]) -> LinePlot {
    LinePlot::new().line("", x, y)
}

/// A 3-D curve through (x, y, z), like MATLAB's `plot3(x, y, z)`.
pub fn plot3(x: &[f64], y: &[f64], z: &[f64]) -> TrajectoryPlot3 {
    TrajectoryPlot3::new().curve("", x, y, z)
}

/// Why a plot could not be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    /// A series has no points.
    #[error("plot: the series `{series}` has no points")]
    EmptySeries {
        /// The series' name.
        series: String,
    },
    /// The coordinate slices of a series differ in length.
    #[error("plot: the series `{series}` has {first} values on one axis but {second} on another")]
    LengthMismatch {
        /// The series' name.
        series: String,
        /// Length of the first axis' values.
        first: usize,
        /// Length of the other axis' values.
        second: usize,
    },
    /// A value is NaN or infinite.
    #[error("plot: the series `{series}` has a value that is not a finite number at index {index}")]
    NotFinite {
        /// The series' name.
        series: String,
        /// Index of the first bad value.
        index: usize,
    },
    /// Nothing to draw.
    #[error("plot: add at least one series before drawing")]
    NoSeries,
    /// plotters failed while drawing.
    #[error("plot: drawing failed: {0}")]
    Drawing(String),
}

/// The colours of successive series: a qualitative palette that stays distinguishable in
/// print and for common colour-vision deficiencies (Okabe & Ito, 2008).
pub(crate) const PALETTE: [(u8, u8, u8); 7] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (204, 121, 167),
    (230, 159, 0),
    (86, 180, 233),
    (0, 0, 0),
];

/// Draws on a white SVG canvas of nominal `size` (oversampled) and returns the document; the
/// one place where a plot's canvas is created and finished.
pub(crate) fn render_svg(
    size: (u32, u32),
    draw: impl FnOnce(
        &plotters::drawing::DrawingArea<plotters::prelude::SVGBackend<'_>, plotters::coord::Shift>,
    ) -> Result<(), PlotError>,
) -> Result<String, PlotError> {
    use plotters::prelude::*;
    let mut svg = String::new();
    {
        let area =
            SVGBackend::with_string(&mut svg, (size.0 * OVERSAMPLING, size.1 * OVERSAMPLING))
                .into_drawing_area();
        area.fill(&WHITE).map_err(drawing_error)?;
        draw(&area)?;
        area.present().map_err(drawing_error)?;
    }
    Ok(svg)
}

/// Turns an error of plotters into ours.
pub(crate) fn drawing_error(error: impl std::fmt::Display) -> PlotError {
    PlotError::Drawing(error.to_string())
}

/// The line style of the series numbered `index`: its palette colour, two nominal pixels wide.
pub(crate) fn series_style(index: usize) -> plotters::style::ShapeStyle {
    use plotters::style::{Color, RGBColor};
    let (red, green, blue) = PALETTE[index % PALETTE.len()];
    RGBColor(red, green, blue).stroke_width(2 * OVERSAMPLING)
}

/// The legend entry of a series drawn in `style`: a short line of the same style.
pub(crate) fn legend_swatch(
    style: plotters::style::ShapeStyle,
) -> impl Fn((i32, i32)) -> plotters::element::PathElement<(i32, i32)> {
    move |(legend_x, legend_y)| {
        plotters::element::PathElement::new(
            vec![
                (legend_x, legend_y),
                (legend_x + 20 * OVERSAMPLING as i32, legend_y),
            ],
            style,
        )
    }
}

/// The legend entry of a dashed series drawn in `style`: two short dashes.
pub(crate) fn dashed_legend_swatch(
    style: plotters::style::ShapeStyle,
) -> impl Fn((i32, i32)) -> plotters::element::DashedPathElement<std::vec::IntoIter<(i32, i32)>, i32>
{
    move |(legend_x, legend_y)| {
        let dash = 8 * OVERSAMPLING as i32;
        plotters::element::DashedPathElement::new(
            vec![
                (legend_x, legend_y),
                (legend_x + 20 * OVERSAMPLING as i32, legend_y),
            ],
            dash,
            dash / 2,
            style,
        )
    }
}

/// Plots are drawn at this multiple of their nominal size. plotters places everything on
/// whole pixels; drawing large and letting the SVG scale down keeps curves smooth.
pub(crate) const OVERSAMPLING: u32 = 2;

/// A font of `points` nominal size, scaled like the rest of the drawing.
pub(crate) fn font(points: u32) -> (&'static str, u32) {
    ("sans-serif", points * OVERSAMPLING)
}

/// Formats a tick value: no `-0`, no trailing zeros beyond what the step needs.
pub(crate) fn tick_label(value: &f64) -> String {
    let rounded = (value * 1e9).round() / 1e9;
    let rounded = if rounded == 0.0 { 0.0 } else { rounded };
    let text = format!("{rounded}");
    if text.contains('e') {
        format!("{rounded:.3e}")
    } else {
        text
    }
}

/// Draws the legend of a chart in the house style: upper right, on a light box.
pub(crate) fn draw_legend<'area, DB, CT>(
    chart: &mut plotters::chart::ChartContext<'area, DB, CT>,
) -> Result<(), PlotError>
where
    DB: plotters::prelude::DrawingBackend + 'area,
    CT: plotters::coord::CoordTranslate,
{
    use plotters::prelude::*;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .legend_area_size(30 * OVERSAMPLING)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(font(14))
        .draw()
        .map_err(|error| PlotError::Drawing(error.to_string()))
}

/// Checks one series and returns its number of points.
pub(crate) fn check_series(name: &str, axes: &[&[f64]]) -> Result<usize, PlotError> {
    let length = axes[0].len();
    for axis in &axes[1..] {
        if axis.len() != length {
            return Err(PlotError::LengthMismatch {
                series: name.to_string(),
                first: length,
                second: axis.len(),
            });
        }
    }
    if length == 0 {
        return Err(PlotError::EmptySeries {
            series: name.to_string(),
        });
    }
    for axis in axes {
        if let Some(index) = axis.iter().position(|value| !value.is_finite()) {
            return Err(PlotError::NotFinite {
                series: name.to_string(),
                index,
            });
        }
    }
    Ok(length)
}

/// The range spanned by `values`, widened by 5 % on each side (and made non-empty).
pub(crate) fn padded_range<'a>(values: impl Iterator<Item = &'a f64>) -> std::ops::Range<f64> {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for value in values {
        low = low.min(*value);
        high = high.max(*value);
    }
    if !low.is_finite() {
        return 0.0..1.0;
    }
    let span = high - low;
    let pad = if span > 0.0 {
        0.05 * span
    } else {
        0.5 * low.abs().max(1.0)
    };
    (low - pad)..(high + pad)
}
