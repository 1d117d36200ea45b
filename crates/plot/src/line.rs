//! 2-D line plots: several series over a shared pair of axes, with title, axis labels, grid and
//! legend.
//!
//! **Invariant:** a `LinePlot` holds only data and labels; all drawing happens in `to_svg`, so
//! a plot can be built up in several blocks and drawn when complete.

use plotters::prelude::*;

use crate::{
    OVERSAMPLING, PlotError, accessible_name, cartesian_chart, check_series, dashed_legend_swatch,
    draw_grid, draw_legend, drawing_error, emptiest_corner, legend_swatch, padded_range,
    render_svg, series_style,
};

/// A 2-D plot of one or more line series.
#[derive(Debug, Clone, PartialEq)]
pub struct LinePlot {
    title: Option<String>,
    /// Whether the title is drawn in the picture (not when a caption shows it).
    title_drawn: bool,
    x_label: Option<String>,
    y_label: Option<String>,
    series: Vec<Series>,
    size: (u32, u32),
}

/// How a series' line is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A continuous line.
    Solid,
    /// A dashed line, for a series that is expected to lie on top of another (an
    /// approximation drawn over the exact curve) so that both stay visible.
    Dashed,
}

/// One series of a [`LinePlot`].
#[derive(Debug, Clone, PartialEq)]
struct Series {
    name: String,
    x: Vec<f64>,
    y: Vec<f64>,
    stroke: Stroke,
}

impl Default for LinePlot {
    fn default() -> LinePlot {
        LinePlot::new()
    }
}

titled_plot_methods!(LinePlot);

impl LinePlot {
    /// An empty plot, 720 × 420 px.
    pub fn new() -> LinePlot {
        LinePlot {
            title: None,
            title_drawn: true,
            x_label: None,
            y_label: None,
            series: Vec::new(),
            size: (720, 420),
        }
    }

    /// The label of the horizontal axis.
    pub fn x_label(mut self, label: impl Into<String>) -> LinePlot {
        self.x_label = Some(label.into());
        self
    }

    /// The label of the vertical axis.
    pub fn y_label(mut self, label: impl Into<String>) -> LinePlot {
        self.y_label = Some(label.into());
        self
    }

    /// The size in pixels (the SVG scales to the page width anyway).
    pub fn size(mut self, width: u32, height: u32) -> LinePlot {
        self.size = (width.max(200), height.max(150));
        self
    }

    /// Adds a series `name` through the points `(x[i], y[i])`.
    pub fn line(self, name: impl Into<String>, x: &[f64], y: &[f64]) -> LinePlot {
        self.line_with_stroke(name, x, y, Stroke::Solid)
    }

    /// Adds a dashed series `name` through the points `(x[i], y[i])`: for a curve drawn over
    /// another one it is close to, such as a linearised model's response over the nonlinear one.
    pub fn dashed_line(self, name: impl Into<String>, x: &[f64], y: &[f64]) -> LinePlot {
        self.line_with_stroke(name, x, y, Stroke::Dashed)
    }

    /// Adds a series `name` through the points `(x[i], y[i])`, drawn with `stroke`.
    pub fn line_with_stroke(
        mut self,
        name: impl Into<String>,
        x: &[f64],
        y: &[f64],
        stroke: Stroke,
    ) -> LinePlot {
        self.series.push(Series {
            name: name.into(),
            x: x.to_vec(),
            y: y.to_vec(),
            stroke,
        });
        self
    }

    /// What a screen reader announces for the plot (its `<title>`): the title, or the axis
    /// labels ("line plot of y against t"), the series' names standing in for a missing
    /// vertical label.
    pub fn accessible_name(&self) -> String {
        let names: Vec<&str> = self
            .series
            .iter()
            .map(|series| series.name.as_str())
            .filter(|name| !name.is_empty())
            .collect();
        let names = names.join(", ");
        accessible_name(
            "line plot",
            self.title.as_deref(),
            self.y_label.as_deref().or(Some(names.as_str())),
            self.x_label.as_deref(),
        )
    }

    /// Draws the plot as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.series.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for series in &self.series {
            check_series(&series.name, &[&series.x, &series.y])?;
        }
        let x_range = padded_range(self.series.iter().flat_map(|series| series.x.iter()));
        let y_range = padded_range(self.series.iter().flat_map(|series| series.y.iter()));
        let labels: Vec<&str> = self
            .series
            .iter()
            .map(|series| series.name.as_str())
            .collect();
        let points = self
            .series
            .iter()
            .flat_map(|series| series.x.iter().copied().zip(series.y.iter().copied()));
        let plot_area = (
            self.size.0.saturating_sub(96),
            self.size.1.saturating_sub(92),
        );
        let mut legend = emptiest_corner(points, &x_range, &y_range, &labels, plot_area);
        let has_legend = self.series.len() > 1 || !self.series[0].name.is_empty();
        let y_range = if has_legend {
            legend.make_room(y_range)
        } else {
            y_range
        };
        let legend_at = legend.position;
        render_svg(self.size, &self.accessible_name(), |area| {
            let title = self.title.as_deref().filter(|_| self.title_drawn);
            let mut chart = cartesian_chart(area, title, x_range, y_range)?;
            draw_grid(&mut chart, self.x_label.as_deref(), self.y_label.as_deref())?;
            for (index, series) in self.series.iter().enumerate() {
                let style = series_style(index);
                let points = series.x.iter().copied().zip(series.y.iter().copied());
                let dash = (8 * OVERSAMPLING) as i32;
                match series.stroke {
                    Stroke::Solid => chart
                        .draw_series(LineSeries::new(points, style))
                        .map_err(drawing_error)?
                        .label(&series.name)
                        .legend(legend_swatch(style)),
                    Stroke::Dashed => chart
                        .draw_series(DashedLineSeries::new(points, dash, dash / 2, style))
                        .map_err(drawing_error)?
                        .label(&series.name)
                        .legend(dashed_legend_swatch(style)),
                };
            }
            if has_legend {
                draw_legend(&mut chart, legend_at)?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> LinePlot {
        let x: Vec<f64> = (0..50).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|value| value.sin()).collect();
        LinePlot::new()
            .title("sine")
            .x_label("t")
            .y_label("ẏ(t)")
            .line("sin", &x, &y)
            .line("half", &x, &y.iter().map(|v| v / 2.0).collect::<Vec<_>>())
    }

    #[test]
    fn the_same_plot_gives_the_same_bytes() {
        assert_eq!(sample().to_svg().unwrap(), sample().to_svg().unwrap());
    }

    #[test]
    fn labels_and_legend_are_in_the_svg() {
        let svg = sample().to_svg().unwrap();
        for text in ["sine", "ẏ(t)", "sin", "half"] {
            assert!(svg.contains(text), "{text} in the SVG");
        }
    }

    #[test]
    fn the_svg_is_named_for_screen_readers_and_parses() {
        let svg = sample().to_svg().unwrap();
        let document = roxmltree::Document::parse(&svg).unwrap();
        let root = document.root_element();
        assert_eq!(root.attribute("role"), Some("img"));
        assert_eq!(root.attribute("aria-label"), Some("sine"));
        let title = root.first_element_child().unwrap();
        assert_eq!(
            (title.tag_name().name(), title.text()),
            ("title", Some("sine"))
        );
        let untitled =
            LinePlot::new()
                .x_label("t in s")
                .y_label("x in m")
                .line("", &[0.0, 1.0], &[0.0, 1.0]);
        assert_eq!(
            untitled.accessible_name(),
            "line plot of x in m against t in s"
        );
    }

    #[test]
    fn the_legend_goes_to_the_corner_without_data() {
        // A rising line fills the upper right and the lower left; a falling one the other two.
        let x: Vec<f64> = (0..=100).map(f64::from).collect();
        let rising = LinePlot::new().line("a", &x, &x).line("b", &x, &x);
        let falling: Vec<f64> = x.iter().map(|value| 100.0 - value).collect();
        let falling = LinePlot::new()
            .line("a", &x, &falling)
            .line("b", &x, &falling);
        let legend_x = |svg: &str| {
            // The legend's box is the last rectangle with the light fill.
            let at = svg.rfind("<rect").unwrap();
            let x_at = svg[at..].find(" x=\"").unwrap() + at + 4;
            svg[x_at..svg[x_at..].find('"').unwrap() + x_at]
                .parse::<f64>()
                .unwrap()
        };
        let width = f64::from(720 * OVERSAMPLING);
        assert!(
            legend_x(&rising.to_svg().unwrap()) < width / 2.0,
            "rising: upper left"
        );
        assert!(
            legend_x(&falling.to_svg().unwrap()) > width / 2.0,
            "falling: upper right"
        );
    }

    #[test]
    fn a_legend_with_no_free_corner_gets_room_above_the_data() {
        // A fast sine fills every corner of its box, so the range grows at the top by the
        // legend's height and the legend goes to the upper right, above every point.
        let x: Vec<f64> = (0..=2000).map(|step| f64::from(step) * 0.05).collect();
        let y: Vec<f64> = x.iter().map(|value| value.sin()).collect();
        let y_range = padded_range(y.iter());
        let points = x.iter().copied().zip(y.iter().copied());
        let x_range = padded_range(x.iter());
        let mut legend = emptiest_corner(points, &x_range, &y_range, &["a", "b"], (624, 328));
        assert!(legend.covered_points > 0);
        let widened = legend.make_room(y_range.clone());
        let legend_bottom = widened.end - legend.height_fraction * (widened.end - widened.start);
        assert!(
            legend_bottom >= y_range.end - 1e-12,
            "{legend_bottom} above {y_range:?}"
        );
        assert_eq!(legend.position, SeriesLabelPosition::UpperRight);
    }

    #[test]
    fn bad_data_is_an_error_naming_the_series() {
        let error = LinePlot::new()
            .line("y", &[0.0, 1.0], &[1.0])
            .to_svg()
            .unwrap_err();
        assert_eq!(
            error,
            PlotError::LengthMismatch {
                series: "y".into(),
                first: 2,
                second: 1
            }
        );
        let error = LinePlot::new()
            .line("y", &[0.0, 1.0], &[1.0, f64::NAN])
            .to_svg()
            .unwrap_err();
        assert_eq!(
            error.to_string(),
            "plot: the series `y` has a value that is not a finite number at index 1"
        );
        assert_eq!(LinePlot::new().to_svg().unwrap_err(), PlotError::NoSeries);
        assert_eq!(
            LinePlot::new().line("y", &[], &[]).to_svg().unwrap_err(),
            PlotError::EmptySeries { series: "y".into() }
        );
    }

    #[test]
    fn a_dashed_series_is_drawn_in_pieces() {
        // A straight line from (0, 0) to (10, 10): solid, it is one polyline; dashed, the
        // same path is cut into many short segments (plus the legend's two dashes).
        let x = [0.0, 10.0];
        let count = |svg: &str| svg.matches("<polyline").count();
        let solid = LinePlot::new().line("", &x, &x).to_svg().unwrap();
        let dashed = LinePlot::new().dashed_line("", &x, &x).to_svg().unwrap();
        assert!(
            count(&dashed) >= count(&solid) + 10,
            "solid {} vs dashed {}",
            count(&solid),
            count(&dashed)
        );
    }
}
