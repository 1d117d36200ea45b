//! Figures: complete SVG documents shown below their block.
//!
//! **Invariant:** a figure holds the SVG text exactly as produced, except that an SVG without a
//! `<title>` or `aria-label` is named by its caption for screen readers; renderers embed it
//! without re-encoding, so the same input gives the same bytes in HTML and PDF.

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

    /// The record that shows this figure; its caption also names an SVG that has no name of
    /// its own.
    pub fn to_record(&self) -> Record {
        let svg = match &self.caption {
            Some(caption) => symlab_plot::with_accessible_name(&self.svg, caption),
            None => self.svg.clone(),
        };
        Record::Figure {
            svg,
            caption: self.caption.clone(),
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
