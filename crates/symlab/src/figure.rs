//! Figures: complete SVG documents shown below their block, still or animated.
//!
//! An animated figure carries still frames as well: the HTML page shows the animation, the PDF
//! the frames side by side (a filmstrip).
//!
//! **Invariant:** a figure holds the SVG text exactly as produced, except that an SVG without a
//! `<title>` or `aria-label` is named by its caption for screen readers; renderers embed it
//! without re-encoding, so the same input gives the same bytes in HTML and PDF.

use symlab_mechanics::ModelAnimation;
use symlab_outputs::{FilmstripFrame, Record};

/// A figure given as an SVG document, with an optional caption.
///
/// ```
/// use symlab::Figure;
/// use symlab_outputs::Record;
/// let figure = Figure::animated("<svg>moving</svg>", [("t = 0 s", "<svg>0</svg>"), ("t = 1 s", "<svg>1</svg>")])
///     .caption("A motion");
/// let Record::AnimatedFigure { still_frames, caption, .. } = figure.to_record() else { panic!() };
/// assert_eq!((still_frames.len(), caption.as_deref()), (2, Some("A motion")));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Figure {
    svg: String,
    caption: Option<String>,
    still_frames: Vec<FilmstripFrame>,
}

impl Figure {
    /// A figure from SVG source text.
    pub fn from_svg(svg: impl Into<String>) -> Figure {
        Figure {
            svg: svg.into(),
            caption: None,
            still_frames: Vec::new(),
        }
    }

    /// An animated figure from its animated SVG and its still frames `(label, svg)`, which
    /// the PDF shows side by side instead.
    pub fn animated<Label: Into<String>, Svg: Into<String>>(
        svg: impl Into<String>,
        still_frames: impl IntoIterator<Item = (Label, Svg)>,
    ) -> Figure {
        Figure {
            svg: svg.into(),
            caption: None,
            still_frames: still_frames
                .into_iter()
                .map(|(label, svg)| FilmstripFrame {
                    svg: svg.into(),
                    label: label.into(),
                })
                .collect(),
        }
    }

    /// The animated figure of a model's animation ([`ModelDrawing::animate`](symlab_mechanics::ModelDrawing::animate)).
    pub fn from_animation(animation: &ModelAnimation) -> Figure {
        Figure::animated(
            animation.svg.clone(),
            animation
                .still_frames
                .iter()
                .map(|frame| (frame.label.clone(), frame.svg.clone())),
        )
    }

    /// Sets the caption shown under the figure.
    pub fn caption(mut self, caption: impl Into<String>) -> Figure {
        self.caption = Some(caption.into());
        self
    }

    /// The SVG source.
    pub fn svg(&self) -> &str {
        &self.svg
    }

    /// The record that shows this figure; its caption also names an SVG that has no name of
    /// its own.
    pub fn to_record(&self) -> Record {
        let svg = match &self.caption {
            Some(caption) => symlab_plot::with_accessible_name(&self.svg, caption),
            None => self.svg.clone(),
        };
        if self.still_frames.is_empty() {
            Record::Figure {
                svg,
                caption: self.caption.clone(),
                reference_label: None,
            }
        } else {
            Record::AnimatedFigure {
                svg,
                still_frames: self.still_frames.clone(),
                caption: self.caption.clone(),
                reference_label: None,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caption_names_an_unnamed_svg_and_leaves_a_named_one_alone() {
        let record = Figure::from_svg("<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>")
            .caption("A & B")
            .to_record();
        let Record::Figure { svg, .. } = record else {
            panic!("a figure record");
        };
        assert_eq!(
            svg,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" aria-label=\"A &amp; B\">\n<title>A &amp; B</title><rect/></svg>"
        );
        let named = "<svg><title>own</title></svg>";
        let Record::Figure { svg, .. } = Figure::from_svg(named).caption("c").to_record() else {
            panic!("a figure record");
        };
        assert_eq!(svg, named);
    }
}
