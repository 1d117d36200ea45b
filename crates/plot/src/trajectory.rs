//! 3-D trajectory plots: curves t ↦ (x(t), y(t), z(t)) in a box with labelled axes, as
//! MATLAB's `plot3`.
//!
//! **Invariant:** the view (yaw, pitch, scale) is part of the description, so the picture does
//! not depend on anything but the data and the settings.

use plotters::prelude::*;

use crate::{
    LABEL_POINTS, OVERSAMPLING, PlotError, TITLE_POINTS, accessible_name, check_series,
    draw_legend, drawing_error, font, legend_swatch, padded_range, render_svg, series_style,
    tick_label,
};

/// A 3-D plot of one or more curves.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPlot3 {
    title: Option<String>,
    /// Whether the title is drawn in the picture (not when a caption shows it).
    title_drawn: bool,
    labels: [Option<String>; 3],
    curves: Vec<Curve>,
    size: (u32, u32),
    yaw: f64,
    pitch: f64,
}

/// One named curve of a [`TrajectoryPlot3`].
#[derive(Debug, Clone, PartialEq)]
struct Curve {
    name: String,
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
}

impl Default for TrajectoryPlot3 {
    fn default() -> TrajectoryPlot3 {
        TrajectoryPlot3::new()
    }
}

titled_plot_methods!(TrajectoryPlot3);

impl TrajectoryPlot3 {
    /// An empty plot, 720 × 560 px, seen from a corner.
    pub fn new() -> TrajectoryPlot3 {
        TrajectoryPlot3 {
            title: None,
            title_drawn: true,
            labels: [None, None, None],
            curves: Vec::new(),
            size: (720, 560),
            yaw: 0.6,
            pitch: 0.35,
        }
    }

    /// What a screen reader announces: the title, or the axis labels.
    pub fn accessible_name(&self) -> String {
        let labels: Vec<&str> = self.labels.iter().flatten().map(String::as_str).collect();
        let labels = labels.join(", ");
        accessible_name("3-D trajectory", self.title.as_deref(), Some(&labels), None)
    }

    /// The labels of the three axes.
    pub fn axis_labels(
        mut self,
        x: impl Into<String>,
        y: impl Into<String>,
        z: impl Into<String>,
    ) -> TrajectoryPlot3 {
        self.labels = [Some(x.into()), Some(y.into()), Some(z.into())];
        self
    }

    /// The direction of view: rotation about the vertical axis and tilt, in radians.
    pub fn view(mut self, yaw: f64, pitch: f64) -> TrajectoryPlot3 {
        self.yaw = yaw;
        self.pitch = pitch;
        self
    }

    /// Adds a curve `name` through the points `(x[i], y[i], z[i])`.
    pub fn curve(
        mut self,
        name: impl Into<String>,
        x: &[f64],
        y: &[f64],
        z: &[f64],
    ) -> TrajectoryPlot3 {
        self.curves.push(Curve {
            name: name.into(),
            x: x.to_vec(),
            y: y.to_vec(),
            z: z.to_vec(),
        });
        self
    }

    /// Draws the plot as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.curves.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for curve in &self.curves {
            check_series(&curve.name, &[&curve.x, &curve.y, &curve.z])?;
        }
        let x_range = padded_range(self.curves.iter().flat_map(|curve| curve.x.iter()));
        let y_range = padded_range(self.curves.iter().flat_map(|curve| curve.y.iter()));
        let z_range = padded_range(self.curves.iter().flat_map(|curve| curve.z.iter()));
        render_svg(self.size, &self.accessible_name(), |area| {
            let mut builder = ChartBuilder::on(area);
            builder.margin(16 * OVERSAMPLING);
            if let Some(title) = self.title.as_ref().filter(|_| self.title_drawn) {
                builder.caption(title, font(TITLE_POINTS));
            }
            // plotters' 3-D charts put their second axis vertically; our z (the third
            // coordinate) is drawn upwards, so the ranges are passed as (x, z, y).
            let mut chart = builder
                .build_cartesian_3d(x_range, z_range, y_range)
                .map_err(drawing_error)?;
            let (yaw, pitch) = (self.yaw, self.pitch);
            chart.with_projection(move |mut projection| {
                projection.yaw = yaw;
                projection.pitch = pitch;
                projection.scale = 0.85;
                projection.into_matrix()
            });
            chart
                .configure_axes()
                .light_grid_style(BLACK.mix(0.08))
                .max_light_lines(4)
                .label_style(font(LABEL_POINTS - 2))
                .x_formatter(&tick_label)
                .y_formatter(&tick_label)
                .z_formatter(&tick_label)
                .draw()
                .map_err(drawing_error)?;
            for (index, Curve { name, x, y, z }) in self.curves.iter().enumerate() {
                let style = series_style(index);
                let points: Vec<(f64, f64, f64)> = (0..x.len())
                    .map(|point| (x[point], z[point], y[point]))
                    .collect();
                chart
                    .draw_series(LineSeries::new(points, style))
                    .map_err(drawing_error)?
                    .label(name)
                    .legend(legend_swatch(style));
            }
            let named = self.curves.iter().any(|curve| !curve.name.is_empty());
            if named {
                draw_legend(&mut chart, SeriesLabelPosition::UpperRight)?;
            }
            let axis_names: Vec<String> = ["x", "y", "z"]
                .iter()
                .zip(&self.labels)
                .map(|(axis, label)| format!("{axis}: {}", label.as_deref().unwrap_or(axis)))
                .collect();
            let caption = format!("axes: {} (upwards)", axis_names.join(", "));
            let height = (self.size.1 * OVERSAMPLING) as i32;
            let margin = (16 * OVERSAMPLING) as i32;
            area.draw(&Text::new(
                caption,
                (margin, height - 2 * margin),
                font(LABEL_POINTS),
            ))
            .map_err(drawing_error)?;
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn helix() -> TrajectoryPlot3 {
        let t: Vec<f64> = (0..200).map(|step| f64::from(step) * 0.1).collect();
        let x: Vec<f64> = t.iter().map(|time| time.cos()).collect();
        let y: Vec<f64> = t.iter().map(|time| time.sin()).collect();
        TrajectoryPlot3::new()
            .title("helix")
            .axis_labels("y", "ẏ", "t")
            .curve("trajectory", &x, &y, &t)
    }

    #[test]
    fn the_same_trajectory_gives_the_same_bytes() {
        assert_eq!(helix().to_svg().unwrap(), helix().to_svg().unwrap());
    }

    #[test]
    fn axis_names_and_title_are_drawn() {
        let svg = helix().to_svg().unwrap();
        assert!(svg.contains("helix"));
        assert!(svg.contains("z: t"));
        assert!(svg.contains("y: ẏ"));
    }

    #[test]
    fn mismatched_axes_are_an_error() {
        let error = TrajectoryPlot3::new()
            .curve("c", &[1.0], &[1.0, 2.0], &[1.0])
            .to_svg()
            .unwrap_err();
        assert!(matches!(error, PlotError::LengthMismatch { .. }));
    }
}
