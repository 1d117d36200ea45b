//! Phase portraits of planar systems ẋ = f(x, y), ẏ = g(x, y): the direction field as
//! arrows on a grid, trajectories drawn over it, equilibria marked.
//!
//! **Invariant:** every arrow has the same length on the page and shows only the direction of
//! the field (a field that varies over orders of magnitude would otherwise hide its small
//! arrows); where the field vanishes no arrow is drawn.

use plotters::prelude::*;

use crate::{
    OVERSAMPLING, PlotError, accessible_name, cartesian_chart, check_series, draw_grid,
    draw_legend, drawing_error, emptiest_corner, legend_swatch, render_svg, series_style,
};

/// A phase portrait over a fixed window of the plane.
#[derive(Debug, Clone, PartialEq)]
pub struct PhasePortraitPlot {
    title: Option<String>,
    /// Whether the title is drawn in the picture (not when a caption shows it).
    title_drawn: bool,
    x_label: Option<String>,
    y_label: Option<String>,
    x_range: (f64, f64),
    y_range: (f64, f64),
    arrows: Vec<((f64, f64), (f64, f64))>,
    trajectories: Vec<(String, Vec<f64>, Vec<f64>)>,
    equilibria: Vec<(f64, f64)>,
    size: (u32, u32),
}

/// Arrows per axis of the direction field.
const GRID: usize = 17;

titled_plot_methods!(PhasePortraitPlot);

impl PhasePortraitPlot {
    /// An empty portrait of the window `x_range` × `y_range`, 720 × 560 px.
    pub fn new(x_range: (f64, f64), y_range: (f64, f64)) -> PhasePortraitPlot {
        PhasePortraitPlot {
            title: None,
            title_drawn: true,
            x_label: None,
            y_label: None,
            x_range,
            y_range,
            arrows: Vec::new(),
            trajectories: Vec::new(),
            equilibria: Vec::new(),
            size: (720, 560),
        }
    }

    /// The labels of the two state axes.
    pub fn axis_labels(
        mut self,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> PhasePortraitPlot {
        self.x_label = Some(x_label.into());
        self.y_label = Some(y_label.into());
        self
    }

    /// The direction field of `field(x, y) = (ẋ, ẏ)`, sampled on a 17 × 17 grid of the
    /// window. Points where the field is not finite or zero get no arrow.
    pub fn field(mut self, field: impl Fn(f64, f64) -> (f64, f64)) -> PhasePortraitPlot {
        self.arrows.clear();
        let (x_low, x_high) = self.x_range;
        let (y_low, y_high) = self.y_range;
        for row in 0..GRID {
            for col in 0..GRID {
                let x = x_low + (x_high - x_low) * (col as f64 + 0.5) / GRID as f64;
                let y = y_low + (y_high - y_low) * (row as f64 + 0.5) / GRID as f64;
                let (dx, dy) = field(x, y);
                if dx.is_finite() && dy.is_finite() && (dx != 0.0 || dy != 0.0) {
                    self.arrows.push(((x, y), (dx, dy)));
                }
            }
        }
        self
    }

    /// Adds a trajectory `name` through the points `(x[i], y[i])`; its start is marked.
    pub fn trajectory(
        mut self,
        name: impl Into<String>,
        x: &[f64],
        y: &[f64],
    ) -> PhasePortraitPlot {
        self.trajectories
            .push((name.into(), x.to_vec(), y.to_vec()));
        self
    }

    /// Marks an equilibrium.
    pub fn equilibrium(mut self, x: f64, y: f64) -> PhasePortraitPlot {
        self.equilibria.push((x, y));
        self
    }

    /// What a screen reader announces: the title, or the axis labels.
    pub fn accessible_name(&self) -> String {
        accessible_name(
            "phase portrait",
            self.title.as_deref(),
            self.y_label.as_deref(),
            self.x_label.as_deref(),
        )
    }

    /// Draws the portrait as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        let (x_low, x_high) = self.x_range;
        let (y_low, y_high) = self.y_range;
        let finite = [x_low, x_high, y_low, y_high]
            .iter()
            .all(|end| end.is_finite());
        if !finite || x_low >= x_high || y_low >= y_high {
            return Err(PlotError::BadAxis {
                axis: "state",
                reason: "the window of a phase portrait needs finite ends with low < high",
            });
        }
        if self.arrows.is_empty() && self.trajectories.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for (name, x, y) in &self.trajectories {
            check_series(name, &[x, y])?;
        }
        let labels: Vec<&str> = self
            .trajectories
            .iter()
            .map(|(name, _, _)| name.as_str())
            .collect();
        let plot_area = (
            self.size.0.saturating_sub(96),
            self.size.1.saturating_sub(92),
        );
        let points = self
            .trajectories
            .iter()
            .flat_map(|(_, x, y)| x.iter().copied().zip(y.iter().copied()));
        let legend_at = emptiest_corner(
            points,
            &(x_low..x_high),
            &(y_low..y_high),
            &labels,
            plot_area,
        )
        .position;
        // Arrow geometry in page units: each axis scaled to its pixel extent, so all arrows
        // have the same length on the page whatever the aspect of the window.
        let (width, height) = (f64::from(plot_area.0), f64::from(plot_area.1));
        let x_per_pixel = (x_high - x_low) / width;
        let y_per_pixel = (y_high - y_low) / height;
        let length = 0.6 * width.min(height) / GRID as f64;
        let arrow_paths: Vec<Vec<(f64, f64)>> = self
            .arrows
            .iter()
            .map(|&((x, y), (dx, dy))| {
                let (u, v) = (dx / x_per_pixel, dy / y_per_pixel);
                let norm = u.hypot(v);
                let (u, v) = (u / norm * length, v / norm * length);
                let tail = (x - 0.5 * u * x_per_pixel, y - 0.5 * v * y_per_pixel);
                let tip = (x + 0.5 * u * x_per_pixel, y + 0.5 * v * y_per_pixel);
                let head = |angle: f64| {
                    let (sin, cos) = angle.sin_cos();
                    let (hu, hv) = (-(u * cos - v * sin) * 0.35, -(u * sin + v * cos) * 0.35);
                    (tip.0 + hu * x_per_pixel, tip.1 + hv * y_per_pixel)
                };
                vec![tail, tip, head(0.45), tip, head(-0.45)]
            })
            .collect();
        render_svg(self.size, &self.accessible_name(), |area| {
            let title = self.title.as_deref().filter(|_| self.title_drawn);
            let mut chart = cartesian_chart(area, title, x_low..x_high, y_low..y_high)?;
            draw_grid(&mut chart, self.x_label.as_deref(), self.y_label.as_deref())?;
            let arrow_style = BLACK.mix(0.45).stroke_width(OVERSAMPLING);
            chart
                .draw_series(
                    arrow_paths
                        .into_iter()
                        .map(|path| PathElement::new(path, arrow_style)),
                )
                .map_err(drawing_error)?;
            for (index, (name, x, y)) in self.trajectories.iter().enumerate() {
                let style = series_style(index);
                let points = x.iter().copied().zip(y.iter().copied());
                chart
                    .draw_series(LineSeries::new(points, style))
                    .map_err(drawing_error)?
                    .label(name)
                    .legend(legend_swatch(style));
                chart
                    .draw_series([Circle::new((x[0], y[0]), 5 * OVERSAMPLING, style.filled())])
                    .map_err(drawing_error)?;
            }
            let equilibrium_style = BLACK.stroke_width(2 * OVERSAMPLING);
            chart
                .draw_series(
                    self.equilibria
                        .iter()
                        .map(|&point| Circle::new(point, 6 * OVERSAMPLING, equilibrium_style)),
                )
                .map_err(drawing_error)?;
            if labels.iter().any(|label| !label.is_empty()) {
                draw_legend(&mut chart, legend_at)?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrows_follow_the_field_and_trajectories_are_drawn() {
        // The harmonic oscillator ẋ = y, ẏ = −x turns clockwise; its trajectory is the circle.
        let angles: Vec<f64> = (0..=100).map(|step| f64::from(step) * 0.0628).collect();
        let x: Vec<f64> = angles.iter().map(|angle| angle.cos()).collect();
        let y: Vec<f64> = angles.iter().map(|angle| -angle.sin()).collect();
        let portrait = PhasePortraitPlot::new((-2.0, 2.0), (-2.0, 2.0))
            .title("oscillator")
            .axis_labels("x in m", "y in m/s")
            .field(|x, y| (y, -x))
            .trajectory("x(0) = 1", &x, &y)
            .equilibrium(0.0, 0.0);
        // The centre of the grid is the equilibrium, where the field vanishes and no arrow is drawn.
        assert_eq!(portrait.arrows.len(), GRID * GRID - 1);
        let svg = portrait.to_svg().unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        for text in ["oscillator", "x in m", "y in m/s", "x(0) = 1"] {
            assert!(svg.contains(text), "{text} in the SVG");
        }
        // One path per arrow plus the trajectory and the legend's swatch.
        assert!(svg.matches("<polyline").count() > GRID * GRID);
    }

    #[test]
    fn a_bad_window_is_an_error() {
        let error = PhasePortraitPlot::new((1.0, 1.0), (0.0, 1.0))
            .field(|x, y| (x, y))
            .to_svg()
            .unwrap_err();
        assert!(matches!(error, PlotError::BadAxis { .. }), "{error}");
    }
}
