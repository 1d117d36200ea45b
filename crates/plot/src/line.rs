//! 2-D line plots: several series over a shared pair of axes, with title, axis labels, grid and
//! legend.
//!
//! **Invariant:** a `LinePlot` holds only data and labels; all drawing happens in `to_svg`, so
//! a plot can be built up in several blocks and drawn when complete.

use plotters::prelude::*;

use crate::{
    OVERSAMPLING, PlotError, check_series, draw_legend, drawing_error, font, legend_swatch,
    padded_range, render_svg, series_style, tick_label,
};

/// A 2-D plot of one or more line series.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinePlot {
    title: Option<String>,
    x_label: Option<String>,
    y_label: Option<String>,
    series: Vec<(String, Vec<f64>, Vec<f64>)>,
    size: (u32, u32),
}

impl LinePlot {
    /// An empty plot, 720 × 420 px.
    pub fn new() -> LinePlot {
        LinePlot {
            size: (720, 420),
            ..LinePlot::default()
        }
    }

    /// The title above the plot.
    pub fn title(mut self, title: impl Into<String>) -> LinePlot {
        self.title = Some(title.into());
        self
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
    pub fn line(mut self, name: impl Into<String>, x: &[f64], y: &[f64]) -> LinePlot {
        self.series.push((name.into(), x.to_vec(), y.to_vec()));
        self
    }

    /// Draws the plot as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.series.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for (name, x, y) in &self.series {
            check_series(name, &[x, y])?;
        }
        let x_range = padded_range(self.series.iter().flat_map(|(_, x, _)| x.iter()));
        let y_range = padded_range(self.series.iter().flat_map(|(_, _, y)| y.iter()));
        render_svg(self.size, |area| {
            let mut builder = ChartBuilder::on(area);
            builder
                .margin(12 * OVERSAMPLING)
                .x_label_area_size(48 * OVERSAMPLING)
                .y_label_area_size(72 * OVERSAMPLING);
            if let Some(title) = &self.title {
                builder.caption(title, font(20));
            }
            let mut chart = builder
                .build_cartesian_2d(x_range, y_range)
                .map_err(drawing_error)?;
            let mut mesh = chart.configure_mesh();
            mesh.light_line_style(BLACK.mix(0.06))
                .bold_line_style(BLACK.mix(0.18))
                .x_label_formatter(&tick_label)
                .y_label_formatter(&tick_label);
            if let Some(label) = &self.x_label {
                mesh.x_desc(label);
            }
            if let Some(label) = &self.y_label {
                mesh.y_desc(label);
            }
            mesh.label_style(font(14)).draw().map_err(drawing_error)?;
            for (index, (name, x, y)) in self.series.iter().enumerate() {
                let style = series_style(index);
                chart
                    .draw_series(LineSeries::new(
                        x.iter().copied().zip(y.iter().copied()),
                        style,
                    ))
                    .map_err(drawing_error)?
                    .label(name)
                    .legend(legend_swatch(style));
            }
            if self.series.len() > 1 || !self.series[0].0.is_empty() {
                draw_legend(&mut chart)?;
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
}
