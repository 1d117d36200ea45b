//! Plots as deterministic SVG: line plots, 3-D trajectories, pole-zero maps, Bode diagrams and phase portraits, drawn with plotters.
//!
//! A plot is described first ([`LinePlot`], [`TrajectoryPlot3`]) and drawn in one call
//! (`to_svg`), which checks the data and returns an error naming what is wrong instead of a
//! broken picture. The crate depends on nothing else of symlab: series are plain `f64` slices,
//! labels plain Unicode text (the engine's `to_plain()` gives φ₁, ẏ and so on).
//!
//! **Invariant:** the same description gives the same SVG bytes on every run and machine:
//! text is measured with a fixed estimate (no system fonts), and nothing time- or
//! address-dependent is written. Every SVG has an accessible name: a `<title>` element and
//! `role="img"` with an `aria-label`, from the plot's title or, without one, its axis labels.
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

/// The title methods every plot type shares, for a struct with the fields `title:
/// Option<String>` and `title_drawn: bool`, `Clone`, and a `to_svg` method: `title` (the
/// builder), `title_text`, and `to_svg_without_title`, the SVG for a figure whose caption
/// carries the title.
macro_rules! titled_plot_methods {
    ($plot:ty) => {
        impl $plot {
            /// The title above the plot; a figure made from the plot takes it as its caption.
            pub fn title(mut self, title: impl Into<String>) -> $plot {
                self.title = Some(title.into());
                self
            }

            /// The title, if one was set.
            pub fn title_text(&self) -> Option<&str> {
                self.title.as_deref()
            }

            /// Draws the plot for a figure whose caption carries the title: the same SVG
            /// without the title drawn above the plot, still named by it for screen readers.
            pub fn to_svg_without_title(&self) -> Result<String, PlotError> {
                let mut untitled = self.clone();
                untitled.title_drawn = false;
                untitled.to_svg()
            }
        }
    };
}

use symlab_outputs::escape_markup;

mod bode;
mod line;
mod phase_portrait;
mod pole_zero;
mod trajectory;

pub use bode::BodePlot;
pub use line::{LinePlot, Stroke};
pub use phase_portrait::PhasePortraitPlot;
pub use pole_zero::PoleZeroPlot;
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
    /// An axis cannot be drawn from the data or settings given.
    #[error("plot: the {axis} axis cannot be drawn: {reason}")]
    BadAxis {
        /// The axis.
        axis: &'static str,
        /// Why.
        reason: &'static str,
    },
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

/// Draws on a white SVG canvas of nominal `size` (oversampled) and returns the document,
/// named `accessible_name` for screen readers; the one place where a plot's canvas is created
/// and finished.
pub(crate) fn render_svg(
    size: (u32, u32),
    accessible_name: &str,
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
    Ok(with_accessible_name(&svg, accessible_name))
}

/// A plot's 2-D chart in the house layout: margins, label areas and, when drawn, the title.
pub(crate) fn cartesian_chart<'area, 'svg>(
    area: &'area plotters::drawing::DrawingArea<
        plotters::prelude::SVGBackend<'svg>,
        plotters::coord::Shift,
    >,
    title: Option<&str>,
    x_range: std::ops::Range<f64>,
    y_range: std::ops::Range<f64>,
) -> Result<LinearChart<'area, 'svg>, PlotError> {
    let mut builder = plotters::prelude::ChartBuilder::on(area);
    builder
        .margin(12 * OVERSAMPLING)
        .x_label_area_size(60 * OVERSAMPLING)
        .y_label_area_size(92 * OVERSAMPLING);
    if let Some(title) = title {
        builder.caption(title, font(TITLE_POINTS));
    }
    builder
        .build_cartesian_2d(x_range, y_range)
        .map_err(drawing_error)
}

/// A chart with two linear `f64` axes on a plot's SVG canvas.
pub(crate) type LinearChart<'area, 'svg> = plotters::chart::ChartContext<
    'area,
    plotters::prelude::SVGBackend<'svg>,
    plotters::coord::cartesian::Cartesian2d<
        plotters::coord::types::RangedCoordf64,
        plotters::coord::types::RangedCoordf64,
    >,
>;

/// The grid, tick labels and axis descriptions of a [`cartesian_chart`], in the house style.
pub(crate) fn draw_grid(
    chart: &mut LinearChart<'_, '_>,
    x_label: Option<&str>,
    y_label: Option<&str>,
) -> Result<(), PlotError> {
    use plotters::style::{BLACK, Color};
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(BLACK.mix(0.06))
        .bold_line_style(BLACK.mix(0.18))
        .x_label_formatter(&tick_label)
        .y_label_formatter(&tick_label);
    if let Some(label) = x_label {
        mesh.x_desc(label);
    }
    if let Some(label) = y_label {
        mesh.y_desc(label);
    }
    mesh.label_style(font(LABEL_POINTS))
        .draw()
        .map_err(drawing_error)
}

/// The SVG document with `role="img"`, an `aria-label` and a `<title>` naming it: the text
/// alternative a screen reader announces for an inline SVG. A document that already has a
/// `<title>` or an `aria-label`, or has no `<svg` element, is returned unchanged.
pub fn with_accessible_name(svg: &str, accessible_name: &str) -> String {
    let Some(start) = svg.find("<svg") else {
        return svg.to_string();
    };
    let Some(tag_length) = svg[start..].find('>') else {
        return svg.to_string();
    };
    let tag_end = start + tag_length;
    let opening = &svg[start..tag_end];
    if opening.contains("aria-label") || svg.contains("<title") {
        return svg.to_string();
    }
    let name = escape_markup(accessible_name);
    let self_closing = opening.ends_with('/');
    let opening = opening.trim_end_matches('/');
    let rest = &svg[tag_end + 1..];
    let closing = if self_closing { "</svg>" } else { "" };
    format!(
        "{}{opening} role=\"img\" aria-label=\"{name}\">\n<title>{name}</title>{closing}{rest}",
        &svg[..start]
    )
}

/// The accessible name of a plot: its title, or what it shows: "`kind` of `shown` against
/// `across`" from whichever of the two descriptions there are.
pub(crate) fn accessible_name(
    kind: &str,
    title: Option<&str>,
    shown: Option<&str>,
    across: Option<&str>,
) -> String {
    if let Some(title) = title {
        return title.to_string();
    }
    match (
        shown.filter(|text| !text.is_empty()),
        across.filter(|text| !text.is_empty()),
    ) {
        (Some(shown), Some(across)) => format!("{kind} of {shown} against {across}"),
        (Some(shown), None) => format!("{kind} of {shown}"),
        (None, Some(across)) => format!("{kind} against {across}"),
        (None, None) => kind.to_string(),
    }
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

/// The size of tick labels, axis descriptions and legends: a 720 px wide plot shown in a
/// 650 px column (mdBook's content width) reads like the page's text at 100 % zoom, and like
/// 9 pt in the PDF.
pub(crate) const LABEL_POINTS: u32 = 18;

/// The size of a title drawn above a plot (in the book the caption carries it instead).
pub(crate) const TITLE_POINTS: u32 = 22;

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

/// Draws the legend of a chart in the house style: at `position`, on a light box.
pub(crate) fn draw_legend<'area, DB, CT>(
    chart: &mut plotters::chart::ChartContext<'area, DB, CT>,
    position: plotters::chart::SeriesLabelPosition,
) -> Result<(), PlotError>
where
    DB: plotters::prelude::DrawingBackend + 'area,
    CT: plotters::coord::CoordTranslate,
{
    use plotters::prelude::*;
    chart
        .configure_series_labels()
        .position(position)
        .legend_area_size(34 * OVERSAMPLING)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .label_font(font(LABEL_POINTS))
        .draw()
        .map_err(|error| PlotError::Drawing(error.to_string()))
}

/// The corner of the plotting area where a legend with `labels` covers the fewest data
/// points, upper right on a tie. `points` are in data coordinates, `plot_size` the nominal
/// size of the plotting area in pixels; the legend's size is estimated from its text at the
/// legend font (about 10 px per character and 26 px per row).
pub(crate) fn emptiest_corner(
    points: impl Iterator<Item = (f64, f64)>,
    x_range: &std::ops::Range<f64>,
    y_range: &std::ops::Range<f64>,
    labels: &[&str],
    plot_size: (u32, u32),
) -> LegendPlace {
    use plotters::chart::SeriesLabelPosition;
    let longest = labels
        .iter()
        .map(|label| label.chars().count())
        .max()
        .unwrap_or(0);
    let legend_width = (longest as f64 * 10.0 + 70.0) / f64::from(plot_size.0.max(1));
    let legend_height = (labels.len() as f64 * 26.0 + 20.0) / f64::from(plot_size.1.max(1));
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let mut covered = [0usize; 4];
    let x_span = (x_range.end - x_range.start).max(f64::MIN_POSITIVE);
    let y_span = (y_range.end - y_range.start).max(f64::MIN_POSITIVE);
    for (x, y) in points {
        let across = (x - x_range.start) / x_span;
        let up = (y - y_range.start) / y_span;
        for (count, (_, right, upper)) in covered.iter_mut().zip(corners.iter()) {
            let in_x = if *right {
                across >= 1.0 - legend_width
            } else {
                across <= legend_width
            };
            let in_y = if *upper {
                up >= 1.0 - legend_height
            } else {
                up <= legend_height
            };
            if in_x && in_y {
                *count += 1;
            }
        }
    }
    let best = (0..4).min_by_key(|&corner| covered[corner]).unwrap_or(0);
    let position = match corners[best].0 {
        SeriesLabelPosition::UpperLeft => SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight => SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft => SeriesLabelPosition::LowerLeft,
        _ => SeriesLabelPosition::UpperRight,
    };
    LegendPlace {
        position,
        covered_points: covered[best],
        height_fraction: legend_height,
    }
}

/// Where [`emptiest_corner`] puts a legend and how many data points it would still cover.
pub(crate) struct LegendPlace {
    /// The corner.
    pub(crate) position: plotters::chart::SeriesLabelPosition,
    /// The data points inside the legend's box there.
    pub(crate) covered_points: usize,
    /// The legend's height as a fraction of the plotting area's.
    pub(crate) height_fraction: f64,
}

impl LegendPlace {
    /// The vertical range with room for the legend: unchanged when a corner is free;
    /// otherwise raised at the top by the legend's height, so that the legend sits in the
    /// upper right above every data point.
    pub(crate) fn make_room(&mut self, y_range: std::ops::Range<f64>) -> std::ops::Range<f64> {
        if self.covered_points == 0 {
            return y_range;
        }
        self.position = plotters::chart::SeriesLabelPosition::UpperRight;
        let fraction = self.height_fraction.min(0.6);
        let span = y_range.end - y_range.start;
        y_range.start..y_range.end + span * fraction / (1.0 - fraction)
    }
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
