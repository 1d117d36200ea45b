//! Pole–zero maps (MATLAB's `pzmap`): poles as crosses and zeros as circles in the complex
//! plane, with the stable left half-plane and the unstable right half-plane shaded and named.
//!
//! **Invariant:** both half-planes are always in view (the real axis spans both signs), so a
//! reader sees on which side every pole lies; coinciding points are drawn once with their
//! multiplicity written next to them.

use plotters::prelude::*;

use crate::{
    LABEL_POINTS, OVERSAMPLING, PALETTE, PlotError, accessible_name, cartesian_chart, check_series,
    draw_grid, draw_legend, drawing_error, emptiest_corner, font, render_svg,
};

/// A pole–zero map: points of the complex plane as (real part, imaginary part).
#[derive(Debug, Clone, PartialEq)]
pub struct PoleZeroPlot {
    title: Option<String>,
    /// Whether the title is drawn in the picture (not when a caption shows it).
    title_drawn: bool,
    poles: Vec<(f64, f64)>,
    zeros: Vec<(f64, f64)>,
    unit: String,
    size: (u32, u32),
}

impl Default for PoleZeroPlot {
    fn default() -> PoleZeroPlot {
        PoleZeroPlot::new()
    }
}

titled_plot_methods!(PoleZeroPlot);

impl PoleZeroPlot {
    /// An empty map, 720 × 480 px, with axes in 1/s.
    pub fn new() -> PoleZeroPlot {
        PoleZeroPlot {
            title: None,
            title_drawn: true,
            poles: Vec::new(),
            zeros: Vec::new(),
            unit: "1/s".to_string(),
            size: (720, 480),
        }
    }

    /// The unit of both axes (1/s unless set; rad/s reads as well for the imaginary part).
    pub fn unit(mut self, unit: impl Into<String>) -> PoleZeroPlot {
        self.unit = unit.into();
        self
    }

    /// Adds poles, each as (real part, imaginary part).
    pub fn poles(mut self, poles: &[(f64, f64)]) -> PoleZeroPlot {
        self.poles.extend_from_slice(poles);
        self
    }

    /// Adds zeros, each as (real part, imaginary part).
    pub fn zeros(mut self, zeros: &[(f64, f64)]) -> PoleZeroPlot {
        self.zeros.extend_from_slice(zeros);
        self
    }

    /// The size in pixels.
    pub fn size(mut self, width: u32, height: u32) -> PoleZeroPlot {
        self.size = (width.max(240), height.max(200));
        self
    }

    /// What a screen reader announces: the title, or "pole-zero map".
    pub fn accessible_name(&self) -> String {
        accessible_name("pole-zero map", self.title.as_deref(), None, None)
    }

    /// Draws the map as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.poles.is_empty() && self.zeros.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for (name, points) in [("poles", &self.poles), ("zeros", &self.zeros)] {
            let re: Vec<f64> = points.iter().map(|point| point.0).collect();
            let im: Vec<f64> = points.iter().map(|point| point.1).collect();
            if !points.is_empty() {
                check_series(name, &[&re, &im])?;
            }
        }
        let all = || self.poles.iter().chain(&self.zeros);
        let extent = all()
            .map(|point| point.0.abs().max(point.1.abs()))
            .fold(0.0, f64::max)
            .max(1e-3);
        let pad = 0.15 * extent;
        let re_low = all().map(|point| point.0).fold(-0.3 * extent, f64::min) - pad;
        let re_high = all().map(|point| point.0).fold(0.3 * extent, f64::max) + pad;
        let im_low = all().map(|point| point.1).fold(-0.3 * extent, f64::min) - pad;
        let im_high = all().map(|point| point.1).fold(0.3 * extent, f64::max) + pad;
        let tolerance = 1e-9 * extent;
        let poles = grouped(&self.poles, tolerance);
        let zeros = grouped(&self.zeros, tolerance);
        let unit = &self.unit;
        let legend_at = emptiest_corner(
            all().copied(),
            &(re_low..re_high),
            &(im_low..im_high),
            &["poles", "zeros"],
            (
                self.size.0.saturating_sub(96),
                self.size.1.saturating_sub(92),
            ),
        )
        .position;
        render_svg(self.size, &self.accessible_name(), |area| {
            let title = self.title.as_deref().filter(|_| self.title_drawn);
            let mut chart = cartesian_chart(area, title, re_low..re_high, im_low..im_high)?;
            let stable = RGBColor(0, 158, 115);
            let unstable = RGBColor(213, 94, 0);
            chart
                .draw_series([
                    Rectangle::new(
                        [(re_low, im_low), (0.0, im_high)],
                        stable.mix(0.10).filled(),
                    ),
                    Rectangle::new(
                        [(0.0, im_low), (re_high, im_high)],
                        unstable.mix(0.10).filled(),
                    ),
                ])
                .map_err(drawing_error)?;
            draw_grid(
                &mut chart,
                Some(&format!("real part in {unit}")),
                Some(&format!("imaginary part in {unit}")),
            )?;
            let axis = BLACK.mix(0.6).stroke_width(OVERSAMPLING);
            chart
                .draw_series([
                    PathElement::new(vec![(0.0, im_low), (0.0, im_high)], axis),
                    PathElement::new(vec![(re_low, 0.0), (re_high, 0.0)], BLACK.mix(0.3)),
                ])
                .map_err(drawing_error)?;
            let label_y = im_low + 0.04 * (im_high - im_low);
            let half_label = |text: &str, x: f64, colour: RGBColor| {
                Text::new(
                    text.to_string(),
                    (x, label_y),
                    font(LABEL_POINTS).into_font().color(&colour.mix(0.9)),
                )
            };
            chart
                .draw_series([
                    half_label(
                        "stable: Re s < 0",
                        re_low + 0.03 * (re_high - re_low),
                        stable,
                    ),
                    half_label("unstable: Re s > 0", 0.03 * (re_high - re_low), unstable),
                ])
                .map_err(drawing_error)?;
            let (red, green, blue) = PALETTE[0];
            let pole_colour = RGBColor(red, green, blue);
            let (red, green, blue) = PALETTE[1];
            let zero_colour = RGBColor(red, green, blue);
            let mark = 7 * OVERSAMPLING;
            let pole_style = pole_colour.stroke_width(2 * OVERSAMPLING);
            let zero_style = zero_colour.stroke_width(2 * OVERSAMPLING);
            if !poles.is_empty() {
                chart
                    .draw_series(
                        poles
                            .iter()
                            .map(|(point, _)| Cross::new(*point, mark, pole_style)),
                    )
                    .map_err(drawing_error)?
                    .label("poles")
                    .legend(move |(x, y)| {
                        Cross::new((x + 10 * OVERSAMPLING as i32, y), mark, pole_style)
                    });
            }
            if !zeros.is_empty() {
                chart
                    .draw_series(
                        zeros
                            .iter()
                            .map(|(point, _)| Circle::new(*point, mark, zero_style)),
                    )
                    .map_err(drawing_error)?
                    .label("zeros")
                    .legend(move |(x, y)| {
                        Circle::new((x + 10 * OVERSAMPLING as i32, y), mark, zero_style)
                    });
            }
            let offset = 0.025 * (re_high - re_low);
            let counts = poles
                .iter()
                .chain(&zeros)
                .filter(|(_, count)| *count > 1)
                .map(|((x, y), count)| {
                    Text::new(
                        format!("{count}"),
                        (x + offset, y + offset),
                        font(LABEL_POINTS),
                    )
                });
            chart.draw_series(counts).map_err(drawing_error)?;
            draw_legend(&mut chart, legend_at)?;
            Ok(())
        })
    }
}

/// The distinct points of `points` with how often each occurs; points closer than `tolerance`
/// in both parts count as one.
fn grouped(points: &[(f64, f64)], tolerance: f64) -> Vec<((f64, f64), usize)> {
    let mut groups: Vec<((f64, f64), usize)> = Vec::new();
    for &point in points {
        match groups.iter_mut().find(|(seen, _)| {
            (seen.0 - point.0).abs() <= tolerance && (seen.1 - point.1).abs() <= tolerance
        }) {
            Some((_, count)) => *count += 1,
            None => groups.push((point, 1)),
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poles_zeros_and_half_planes_are_drawn() {
        let svg = PoleZeroPlot::new()
            .title("pendulum")
            .poles(&[
                (0.0, 0.0),
                (0.0, 0.0),
                (-1.0, 2.0),
                (-1.0, -2.0),
                (3.0, 0.0),
            ])
            .zeros(&[(-4.0, 0.0)])
            .to_svg()
            .unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        for text in [
            "stable: Re s &lt; 0",
            "unstable: Re s &gt; 0",
            "poles",
            "zeros",
            "real part in 1/s",
            "\n2\n",
        ] {
            assert!(svg.contains(text), "{text} in the SVG");
        }
        assert_eq!(
            grouped(&[(0.0, 0.0), (1e-12, 0.0), (1.0, 0.0)], 1e-9),
            vec![((0.0, 0.0), 2), ((1.0, 0.0), 1)]
        );
    }

    #[test]
    fn an_empty_map_is_an_error() {
        assert_eq!(PoleZeroPlot::new().to_svg(), Err(PlotError::NoSeries));
        assert!(matches!(
            PoleZeroPlot::new().poles(&[(f64::NAN, 0.0)]).to_svg(),
            Err(PlotError::NotFinite { .. })
        ));
    }
}
