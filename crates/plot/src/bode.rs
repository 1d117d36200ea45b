//! Bode diagrams (MATLAB's `bode`): magnitude in dB and phase in degrees over a logarithmic
//! frequency axis, in two panels that share the frequency axis.
//!
//! **Invariant:** the frequencies are positive and increasing and every series has one
//! magnitude and one phase per frequency; anything else is an error, never a distorted axis.

use plotters::prelude::*;

use crate::{
    LABEL_POINTS, OVERSAMPLING, PlotError, TITLE_POINTS, accessible_name, check_series,
    draw_legend, drawing_error, emptiest_corner, font, legend_swatch, padded_range, render_svg,
    series_style, tick_label,
};

/// A Bode diagram of one or more frequency responses.
#[derive(Debug, Clone, PartialEq)]
pub struct BodePlot {
    title: Option<String>,
    /// Whether the title is drawn in the picture (not when a caption shows it).
    title_drawn: bool,
    frequencies: Vec<f64>,
    frequency_unit: String,
    series: Vec<BodeSeries>,
    size: (u32, u32),
}

/// One frequency response of a [`BodePlot`].
#[derive(Debug, Clone, PartialEq)]
struct BodeSeries {
    name: String,
    magnitude_db: Vec<f64>,
    phase_degrees: Vec<f64>,
}

titled_plot_methods!(BodePlot);

impl BodePlot {
    /// A diagram over `frequencies` (positive, increasing, in rad/s unless
    /// [`frequency_unit`](BodePlot::frequency_unit) says otherwise), 720 × 560 px.
    pub fn new(frequencies: &[f64]) -> BodePlot {
        BodePlot {
            title: None,
            title_drawn: true,
            frequencies: frequencies.to_vec(),
            frequency_unit: "rad/s".to_string(),
            series: Vec::new(),
            size: (720, 560),
        }
    }

    /// The unit of the frequency axis.
    pub fn frequency_unit(mut self, unit: impl Into<String>) -> BodePlot {
        self.frequency_unit = unit.into();
        self
    }

    /// Adds a response `name` with its magnitude in dB and its phase in degrees.
    pub fn response(
        mut self,
        name: impl Into<String>,
        magnitude_db: &[f64],
        phase_degrees: &[f64],
    ) -> BodePlot {
        self.series.push(BodeSeries {
            name: name.into(),
            magnitude_db: magnitude_db.to_vec(),
            phase_degrees: phase_degrees.to_vec(),
        });
        self
    }

    /// What a screen reader announces: the title, or "Bode diagram".
    pub fn accessible_name(&self) -> String {
        accessible_name("Bode diagram", self.title.as_deref(), None, None)
    }

    /// Draws the diagram as an SVG document.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.series.is_empty() {
            return Err(PlotError::NoSeries);
        }
        for series in &self.series {
            check_series(
                &series.name,
                &[
                    &self.frequencies,
                    &series.magnitude_db,
                    &series.phase_degrees,
                ],
            )?;
        }
        let increasing = self.frequencies.windows(2).all(|pair| pair[0] < pair[1]);
        if self.frequencies[0] <= 0.0 || !increasing {
            return Err(PlotError::BadAxis {
                axis: "frequency",
                reason: "the frequencies of a Bode diagram must be positive and increasing",
            });
        }
        let low = self.frequencies[0];
        let high = *self.frequencies.last().unwrap_or(&low);
        let high = if high > low { high } else { low * 10.0 };
        // A hair wider than the data, so that decades at the ends (0.1 and 100 for a diagram
        // from 0.1 to 100 rad/s) are inside the axis and get their tick labels.
        let axis = (low / 1.001)..(high * 1.001);
        let magnitude_range = padded_range(
            self.series
                .iter()
                .flat_map(|series| series.magnitude_db.iter()),
        );
        let phase_range = padded_range(
            self.series
                .iter()
                .flat_map(|series| series.phase_degrees.iter()),
        );
        let labels: Vec<&str> = self
            .series
            .iter()
            .map(|series| series.name.as_str())
            .collect();
        let named = labels.iter().any(|label| !label.is_empty());
        let log_position = |frequency: f64| (frequency / low).ln() / (high / low).ln();
        let panel = (self.size.0.saturating_sub(96), self.size.1 / 2);
        let magnitude_legend = emptiest_corner(
            self.series.iter().flat_map(|series| {
                self.frequencies
                    .iter()
                    .map(move |&frequency| log_position(frequency))
                    .zip(series.magnitude_db.iter().copied())
            }),
            &(0.0..1.0),
            &magnitude_range,
            &labels,
            panel,
        )
        .position;
        let frequency_label = format!("frequency ω in {}", self.frequency_unit);
        render_svg(self.size, &self.accessible_name(), |area| {
            let area = match self.title.as_ref().filter(|_| self.title_drawn) {
                Some(title) => area
                    .titled(title, font(TITLE_POINTS))
                    .map_err(drawing_error)?,
                None => area.clone(),
            };
            let (_, height) = area.dim_in_pixel();
            let (upper, lower) = area.split_vertically(height / 2);
            let mut magnitude = ChartBuilder::on(&upper)
                .margin(12 * OVERSAMPLING)
                .x_label_area_size(34 * OVERSAMPLING)
                .y_label_area_size(92 * OVERSAMPLING)
                .build_cartesian_2d(axis.clone().log_scale(), magnitude_range)
                .map_err(drawing_error)?;
            magnitude
                .configure_mesh()
                .light_line_style(BLACK.mix(0.06))
                .bold_line_style(BLACK.mix(0.18))
                .x_label_formatter(&tick_label)
                .y_label_formatter(&tick_label)
                .y_desc("magnitude in dB")
                .label_style(font(LABEL_POINTS))
                .draw()
                .map_err(drawing_error)?;
            let mut phase = ChartBuilder::on(&lower)
                .margin(12 * OVERSAMPLING)
                .x_label_area_size(60 * OVERSAMPLING)
                .y_label_area_size(92 * OVERSAMPLING)
                .build_cartesian_2d(axis.clone().log_scale(), phase_range)
                .map_err(drawing_error)?;
            phase
                .configure_mesh()
                .light_line_style(BLACK.mix(0.06))
                .bold_line_style(BLACK.mix(0.18))
                .x_label_formatter(&tick_label)
                .y_label_formatter(&tick_label)
                .x_desc(&frequency_label)
                .y_desc("phase in °")
                .label_style(font(LABEL_POINTS))
                .draw()
                .map_err(drawing_error)?;
            for (index, series) in self.series.iter().enumerate() {
                let style = series_style(index);
                let magnitudes = self
                    .frequencies
                    .iter()
                    .copied()
                    .zip(series.magnitude_db.iter().copied());
                magnitude
                    .draw_series(LineSeries::new(magnitudes, style))
                    .map_err(drawing_error)?
                    .label(&series.name)
                    .legend(legend_swatch(style));
                let phases = self
                    .frequencies
                    .iter()
                    .copied()
                    .zip(series.phase_degrees.iter().copied());
                phase
                    .draw_series(LineSeries::new(phases, style))
                    .map_err(drawing_error)?;
            }
            if named && self.series.len() > 1 {
                draw_legend(&mut magnitude, magnitude_legend)?;
            }
            Ok(())
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_panels_share_a_logarithmic_frequency_axis() {
        let frequencies: Vec<f64> = (0..=40)
            .map(|step| 10f64.powf(-2.0 + 0.1 * f64::from(step)))
            .collect();
        // A first-order lag 1/(s + 1): |G| = 1/√(1 + ω²), ∠G = −atan ω.
        let magnitude: Vec<f64> = frequencies
            .iter()
            .map(|omega| -10.0 * (1.0 + omega * omega).log10())
            .collect();
        let phase: Vec<f64> = frequencies
            .iter()
            .map(|omega| -omega.atan().to_degrees())
            .collect();
        let svg = BodePlot::new(&frequencies)
            .title("lag")
            .response("G", &magnitude, &phase)
            .to_svg()
            .unwrap();
        roxmltree::Document::parse(&svg).unwrap();
        for text in [
            "magnitude in dB",
            "phase in °",
            "frequency ω in rad/s",
            "lag",
        ] {
            assert!(svg.contains(text), "{text} in the SVG");
        }
    }

    #[test]
    fn frequencies_must_be_positive_and_increasing() {
        let error = BodePlot::new(&[0.0, 1.0])
            .response("G", &[0.0, 0.0], &[0.0, 0.0])
            .to_svg()
            .unwrap_err();
        assert!(matches!(error, PlotError::BadAxis { .. }), "{error}");
        let error = BodePlot::new(&[1.0, 2.0])
            .response("G", &[0.0], &[0.0, 0.0])
            .to_svg()
            .unwrap_err();
        assert!(matches!(error, PlotError::LengthMismatch { .. }), "{error}");
    }
}
