//! Figures: complete SVG documents shown below their block.
//!
//! **Invariant:** a figure holds the SVG text exactly as produced; renderers embed it without
//! re-encoding, so the same input gives the same bytes in HTML and PDF.

use symlab_outputs::Record;

/// A figure given as an SVG document, with an optional caption.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Figure {
    svg: String,
    caption: Option<String>,
}

impl Figure {
    /// A figure from SVG source text.
    pub fn from_svg(svg: impl Into<String>) -> Figure {
        Figure {
            svg: svg.into(),
            caption: None,
        }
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

    /// The record that shows this figure.
    pub fn to_record(&self) -> Record {
        Record::Figure {
            svg: self.svg.clone(),
            caption: self.caption.clone(),
        }
    }
}
