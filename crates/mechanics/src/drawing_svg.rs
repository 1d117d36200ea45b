//! The page side of a drawing: elements evaluated at one configuration, mapped onto the page
//! and written as SVG.
//!
//! **Invariant:** page coordinates are written with one decimal ([`num`]), text is escaped
//! ([`escape_markup`]), and everything is drawn with `currentColor` or one of the mid-tone colours
//! below, so a drawing reads on light and dark pages alike.

use std::collections::HashMap;
use std::fmt::Write as _;

use symlab_cas::Expr;
use symlab_outputs::escape_markup;

use crate::drawing::{DrawingError, Element, Label, LabelKind, Projection, Side, evaluate_point};

/// An element at one configuration: numeric 3-D points.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Resolved {
    element: Element,
    points: Vec<[f64; 3]>,
    /// For an angle: how many angles drawn before it share its vertex (its arc goes outside
    /// theirs, so the labels do not collide).
    ring: usize,
}

/// Sets the ring of every angle: the number of earlier angles at the same vertex.
pub(crate) fn assign_angle_rings(elements: &mut [Resolved]) {
    let mut vertices: Vec<[f64; 3]> = Vec::new();
    for element in elements.iter_mut() {
        if let Element::Angle { .. } = element.element {
            let vertex = element.points[0];
            let same = |other: &[f64; 3]| {
                (0..3).all(|axis| {
                    (other[axis] - vertex[axis]).abs() <= 1e-9 * (1.0 + vertex[axis].abs())
                })
            };
            element.ring = vertices.iter().filter(|other| same(other)).count();
            vertices.push(vertex);
        }
    }
}

impl Resolved {
    pub(crate) fn of(
        element: &Element,
        values: &HashMap<Expr, f64>,
    ) -> Result<Resolved, DrawingError> {
        let points = element
            .points()
            .into_iter()
            .map(|point| evaluate_point(point, values, element.name()))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Resolved {
            element: element.clone(),
            points,
            ring: 0,
        })
    }

    /// Adds the page points the element covers (frame axes to their tips, blocks to their
    /// corners) to `bounds`.
    pub(crate) fn extend_bounds(&self, projection: &Projection, bounds: &mut Bounds) {
        let projected: Vec<[f64; 2]> = self.points.iter().map(|p| projection.project(*p)).collect();
        match &self.element {
            Element::Frame { length, .. } => {
                bounds.add(projected[0]);
                for axis in &self.points[1..] {
                    let tip = add(self.points[0], scale(unit(*axis), *length));
                    bounds.add(projection.project(tip));
                }
            }
            Element::Block { width, height, .. } => {
                let [x, y] = projected[0];
                bounds.add([x - width / 2.0, y - height / 2.0]);
                bounds.add([x + width / 2.0, y + height / 2.0]);
            }
            // Directions are not positions; only the vertex is a point of the picture.
            Element::Angle { .. } => bounds.add(projected[0]),
            _ => projected.iter().for_each(|point| bounds.add(*point)),
        }
    }

    /// Writes the element in page coordinates.
    pub(crate) fn write(&self, page: &Page, ink: &Ink, out: &mut String) {
        let to_page = |point: [f64; 3]| page.map(point);
        match &self.element {
            Element::Link { .. } => write_line(
                out,
                to_page(self.points[0]),
                to_page(self.points[1]),
                &ink.link(),
            ),
            Element::Rope { .. } => write_line(
                out,
                to_page(self.points[0]),
                to_page(self.points[1]),
                &ink.rope(),
            ),
            Element::Joint { .. } => write_circle(out, to_page(self.points[0]), ink.joint()),
            Element::Mass { label, .. } => {
                let a = to_page(self.points[0]);
                write_circle(out, a, ink.mass());
                if let Some(label) = label {
                    write_label(out, [a[0] + 16.0, a[1]], label, "start");
                }
            }
            Element::CentreOfGravity { label, .. } => {
                let a = to_page(self.points[0]);
                let (x, y) = (num(a[0]), num(a[1]));
                let _ = write!(
                    out,
                    "<g fill=\"currentColor\" stroke=\"currentColor\" stroke-width=\"1.2\">\
                     <circle cx=\"{x}\" cy=\"{y}\" r=\"5.5\" fill=\"{BACKGROUND_SAFE}\"/>\
                     <path d=\"M{x} {y}h5.5A5.5 5.5 0 0 0 {x} {}ZM{x} {y}h-5.5A5.5 5.5 0 0 0 {x} {}Z\"/></g>",
                    num(a[1] - 5.5),
                    num(a[1] + 5.5),
                );
                if let Some(label) = label {
                    write_label(out, [a[0] + 12.0, a[1] - 10.0], label, "start");
                }
            }
            Element::Block { width, height, .. } => {
                let a = to_page(self.points[0]);
                let (w, h) = (width * page.scale, height * page.scale);
                let _ = write!(
                    out,
                    "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" rx=\"3\"{}/>",
                    num(a[0] - w / 2.0),
                    num(a[1] - h / 2.0),
                    num(w),
                    num(h),
                    ink.block()
                );
            }
            Element::Ground { .. } => {
                let (a, b) = (to_page(self.points[0]), to_page(self.points[1]));
                out.push_str("<g stroke=\"currentColor\" stroke-width=\"1.2\">");
                write_line(out, a, b, " stroke-width=\"2\"");
                let length = distance(a, b);
                let n_hatches = (length / 12.0).floor() as usize;
                for index in 0..=n_hatches {
                    let along = if n_hatches == 0 {
                        0.0
                    } else {
                        index as f64 / n_hatches as f64
                    };
                    let start = lerp(a, b, along);
                    write_line(out, start, [start[0] - 7.0, start[1] + 7.0], "");
                }
                out.push_str("</g>");
            }
            Element::Reference { .. } => {
                write_line(
                    out,
                    to_page(self.points[0]),
                    to_page(self.points[1]),
                    " stroke=\"currentColor\" stroke-width=\"1\" stroke-dasharray=\"5 4\"",
                );
            }
            Element::Frame { name, length, .. } => self.write_frame(page, name, *length, out),
            Element::Angle { label, .. } => self.write_angle(page, label, out),
            Element::Length { label, side, .. } => {
                let (a, b) = (to_page(self.points[0]), to_page(self.points[1]));
                write_dimension(out, a, b, label, *side);
            }
        }
    }

    fn write_frame(&self, page: &Page, name: &str, length: f64, out: &mut String) {
        let origin = self.points[0];
        let o = page.map(origin);
        let _ = write!(
            out,
            "<g stroke=\"{FRAME_COLOUR}\" fill=\"{FRAME_COLOUR}\" stroke-width=\"1.5\">"
        );
        let mut labels = String::new();
        for (axis, letter) in self.points[1..].iter().zip(["x", "y", "z"]) {
            let direction = unit(*axis);
            let tip = page.map(add(origin, scale(direction, length)));
            let on_page = [tip[0] - o[0], tip[1] - o[1]];
            let page_length = (on_page[0].powi(2) + on_page[1].powi(2)).sqrt();
            let label = Label::name(&format!("{letter}_{name}"));
            if page_length < 0.2 * length * page.scale {
                // Along the line of sight: ⊙ towards the viewer, ⊗ away.
                write_circle(out, o, " r=\"6\" fill=\"none\"");
                if page.projection.depth(direction) > 0.0 {
                    write_circle(out, o, " r=\"1.8\" stroke=\"none\"");
                } else {
                    let _ = write!(
                        out,
                        "<path d=\"M{} {}l8.4 8.4M{} {}l-8.4 8.4\" fill=\"none\"/>",
                        num(o[0] - 4.2),
                        num(o[1] - 4.2),
                        num(o[0] + 4.2),
                        num(o[1] - 4.2)
                    );
                }
                write_label_coloured(
                    &mut labels,
                    [o[0] - 12.0, o[1] + 14.0],
                    &label,
                    "end",
                    FRAME_COLOUR,
                );
                continue;
            }
            write_line(out, o, tip, "");
            write_arrowhead(
                out,
                tip,
                [on_page[0] / page_length, on_page[1] / page_length],
            );
            let beyond = [
                tip[0] + 12.0 * on_page[0] / page_length,
                tip[1] + 12.0 * on_page[1] / page_length,
            ];
            write_label_coloured(&mut labels, beyond, &label, "middle", FRAME_COLOUR);
        }
        out.push_str("</g>");
        out.push_str(&labels);
    }

    fn write_angle(&self, page: &Page, label: &Label, out: &mut String) {
        let vertex = page.map(self.points[0]);
        let direction_on_page = |direction: [f64; 3]| {
            let tip = page.map(add(self.points[0], scale(unit(direction), 1.0)));
            let d = [tip[0] - vertex[0], tip[1] - vertex[1]];
            let n = (d[0].powi(2) + d[1].powi(2)).sqrt();
            (n > 1e-9 * page.scale).then(|| [d[0] / n, d[1] / n])
        };
        let (Some(from), Some(to)) = (
            direction_on_page(self.points[1]),
            direction_on_page(self.points[2]),
        ) else {
            return;
        };
        let start_angle = from[1].atan2(from[0]);
        let mut sweep = to[1].atan2(to[0]) - start_angle;
        while sweep > std::f64::consts::PI {
            sweep -= 2.0 * std::f64::consts::PI;
        }
        while sweep <= -std::f64::consts::PI {
            sweep += 2.0 * std::f64::consts::PI;
        }
        let radius = ANGLE_RADIUS + 18.0 * self.ring as f64;
        let colour = label_colour(label);
        let start = [vertex[0] + radius * from[0], vertex[1] + radius * from[1]];
        let end = [vertex[0] + radius * to[0], vertex[1] + radius * to[1]];
        let reference_end = [
            vertex[0] + (radius + 16.0) * from[0],
            vertex[1] + (radius + 16.0) * from[1],
        ];
        let _ = write!(
            out,
            "<g stroke=\"{colour}\" fill=\"{colour}\" stroke-width=\"1.3\">\
             <line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke-dasharray=\"4 3\"/>\
             <path d=\"M{} {}A{radius} {radius} 0 0 {} {} {}\" fill=\"none\"/>",
            num(vertex[0]),
            num(vertex[1]),
            num(reference_end[0]),
            num(reference_end[1]),
            num(start[0]),
            num(start[1]),
            // In page coordinates (y down) a positive sweep turns clockwise: SVG's sweep flag 1.
            u8::from(sweep > 0.0),
            num(end[0]),
            num(end[1]),
        );
        if sweep.abs() * radius > 9.0 {
            let tangent = if sweep > 0.0 {
                [-to[1], to[0]]
            } else {
                [to[1], -to[0]]
            };
            write_arrowhead(out, end, tangent);
        }
        out.push_str("</g>");
        let middle = start_angle + sweep / 2.0;
        let at = [
            vertex[0] + (radius + 13.0) * middle.cos(),
            vertex[1] + (radius + 13.0) * middle.sin(),
        ];
        write_label(out, at, label, "middle");
    }
}

/// The colours of the elements a drawing or a frame of an animation uses.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Ink {
    /// Classes instead of presentation attributes (inside an animation, whose own style sheet
    /// defines them, to keep the many frames small).
    pub(crate) classes: bool,
    /// The colour of links and ropes, if not the usual.
    pub(crate) body_colour: Option<&'static str>,
}

impl Ink {
    fn body(&self) -> &'static str {
        self.body_colour.unwrap_or(BODY_COLOUR)
    }

    fn link(&self) -> String {
        match (self.classes, self.body_colour) {
            (true, None) => " class=\"l\"".to_string(),
            (true, Some(colour)) => format!(" class=\"l\" style=\"stroke:{colour}\""),
            (false, _) => format!(
                " stroke=\"{}\" stroke-width=\"{LINK_WIDTH}\" stroke-linecap=\"round\"",
                self.body()
            ),
        }
    }

    fn rope(&self) -> String {
        match (self.classes, self.body_colour) {
            (true, None) => " class=\"r\"".to_string(),
            (true, Some(colour)) => format!(" class=\"r\" style=\"stroke:{colour}\""),
            (false, _) => " stroke=\"currentColor\" stroke-width=\"1.6\"".to_string(),
        }
    }

    fn joint(&self) -> &'static str {
        if self.classes {
            " class=\"j\" r=\"4.5\""
        } else {
            " r=\"4.5\" fill=\"currentColor\""
        }
    }

    fn mass(&self) -> &'static str {
        if self.classes {
            " class=\"m\" r=\"10\""
        } else {
            " r=\"10\" fill=\"currentColor\""
        }
    }

    fn block(&self) -> String {
        match (self.classes, self.body_colour) {
            (true, None) => " class=\"b\"".to_string(),
            (true, Some(colour)) => format!(" class=\"b\" style=\"stroke:{colour};fill:{colour}\""),
            (false, _) => format!(
                " fill=\"{}\" fill-opacity=\"0.35\" stroke=\"{}\" stroke-width=\"1.5\"",
                self.body(),
                self.body()
            ),
        }
    }

    /// The style sheet rules for the classes, scoped to the element with id `scope`.
    pub(crate) fn class_rules(scope: &str) -> String {
        format!(
            "#{scope} .l{{stroke:{BODY_COLOUR};stroke-width:{LINK_WIDTH};stroke-linecap:round}}\
             #{scope} .r{{stroke:currentColor;stroke-width:1.6}}\
             #{scope} .j,#{scope} .m{{fill:currentColor}}\
             #{scope} .b{{fill:{BODY_COLOUR};fill-opacity:0.35;stroke:{BODY_COLOUR};stroke-width:1.5}}"
        )
    }
}

/// Links are drawn this wide (page units).
const LINK_WIDTH: f64 = 7.0;
/// Radius of an angle's arc (page units).
const ANGLE_RADIUS: f64 = 40.0;
/// Links and blocks: a slate grey that reads on white and on dark backgrounds.
pub(crate) const BODY_COLOUR: &str = "#8796ab";
/// Frames: a mid blue.
pub(crate) const FRAME_COLOUR: &str = "#3d85c6";
/// Generalized coordinates: a mid orange.
pub(crate) const COORDINATE_COLOUR: &str = "#e0702a";
/// The fill of the white quarters of a centre-of-gravity symbol: grey, visible on both.
const BACKGROUND_SAFE: &str = "#b8c2cf";
/// Margin around the drawing, room for labels (page units).
const MARGIN: f64 = 44.0;
/// The largest width and height of a drawing (page units, CSS pixels at 100 %).
const MAX_WIDTH: f64 = 620.0;
const MAX_HEIGHT: f64 = 520.0;

fn label_colour(label: &Label) -> &'static str {
    match label.kind {
        LabelKind::Coordinate => COORDINATE_COLOUR,
        LabelKind::Parameter => "currentColor",
        LabelKind::Name => FRAME_COLOUR,
    }
}

fn write_label(out: &mut String, at: [f64; 2], label: &Label, anchor: &str) {
    write_label_coloured(out, at, label, anchor, label_colour(label));
}

fn write_label_coloured(out: &mut String, at: [f64; 2], label: &Label, anchor: &str, colour: &str) {
    let _ = write!(
        out,
        "<text x=\"{}\" y=\"{}\" dy=\"0.35em\" text-anchor=\"{anchor}\" fill=\"{colour}\" stroke=\"none\">{}</text>",
        num(at[0]),
        num(at[1]),
        label.svg_content()
    );
}

/// A straight line from `a` to `b` with further attributes (each with a leading space).
fn write_line(out: &mut String, a: [f64; 2], b: [f64; 2], attributes: &str) {
    let _ = write!(
        out,
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{attributes}/>",
        num(a[0]),
        num(a[1]),
        num(b[0]),
        num(b[1])
    );
}

/// A circle around `centre` with further attributes (the radius among them, each with a
/// leading space).
fn write_circle(out: &mut String, centre: [f64; 2], attributes: &str) {
    let _ = write!(
        out,
        "<circle cx=\"{}\" cy=\"{}\"{attributes}/>",
        num(centre[0]),
        num(centre[1])
    );
}

/// A filled arrowhead with its tip at `tip`, pointing along the unit vector `direction`.
fn write_arrowhead(out: &mut String, tip: [f64; 2], direction: [f64; 2]) {
    let (length, half_width) = (9.0, 3.5);
    let base = [
        tip[0] - length * direction[0],
        tip[1] - length * direction[1],
    ];
    let normal = [-direction[1], direction[0]];
    let _ = write!(
        out,
        "<path d=\"M{} {}L{} {}L{} {}Z\" stroke=\"none\"/>",
        num(tip[0]),
        num(tip[1]),
        num(base[0] + half_width * normal[0]),
        num(base[1] + half_width * normal[1]),
        num(base[0] - half_width * normal[0]),
        num(base[1] - half_width * normal[1])
    );
}

/// A dimension line beside a–b with arrows at both ends, extension lines and the label.
fn write_dimension(out: &mut String, a: [f64; 2], b: [f64; 2], label: &Label, side: Side) {
    let length = distance(a, b);
    if length < 1e-6 {
        return;
    }
    let along = [(b[0] - a[0]) / length, (b[1] - a[1]) / length];
    // With y down on the page, (−y, x) is the right-hand side of the walk from a to b.
    let right = [-along[1], along[0]];
    let normal = match side {
        Side::Right => right,
        Side::Left => [-right[0], -right[1]],
    };
    let offset = 18.0;
    let shifted = |p: [f64; 2], by: f64| [p[0] + by * normal[0], p[1] + by * normal[1]];
    let (a1, b1) = (shifted(a, offset), shifted(b, offset));
    let colour = label_colour(label);
    let _ = write!(
        out,
        "<g stroke=\"{colour}\" fill=\"{colour}\" stroke-width=\"1\">\
         <path d=\"M{} {}L{} {}M{} {}L{} {}\" fill=\"none\" stroke-width=\"0.8\"/>\
         <line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>",
        num(shifted(a, 5.0)[0]),
        num(shifted(a, 5.0)[1]),
        num(shifted(a, offset + 4.0)[0]),
        num(shifted(a, offset + 4.0)[1]),
        num(shifted(b, 5.0)[0]),
        num(shifted(b, 5.0)[1]),
        num(shifted(b, offset + 4.0)[0]),
        num(shifted(b, offset + 4.0)[1]),
        num(a1[0]),
        num(a1[1]),
        num(b1[0]),
        num(b1[1]),
    );
    write_arrowhead(out, b1, along);
    write_arrowhead(out, a1, [-along[0], -along[1]]);
    out.push_str("</g>");
    let middle = shifted(lerp(a, b, 0.5), offset + 13.0);
    write_label(out, middle, label, "middle");
}

/// The extent of a drawing on the page, in the model's length unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds {
    low: [f64; 2],
    high: [f64; 2],
}

impl Default for Bounds {
    fn default() -> Bounds {
        Bounds {
            low: [f64::INFINITY; 2],
            high: [f64::NEG_INFINITY; 2],
        }
    }
}

impl Bounds {
    pub(crate) fn add(&mut self, point: [f64; 2]) {
        for (axis, &value) in point.iter().enumerate() {
            if value.is_finite() {
                self.low[axis] = self.low[axis].min(value);
                self.high[axis] = self.high[axis].max(value);
            }
        }
    }
}

/// The mapping from the model to the page: scale (page units per model length unit), offset
/// and the page size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Page {
    pub(crate) projection: Projection,
    pub(crate) scale: f64,
    low: [f64; 2],
    high: [f64; 2],
    pub(crate) width: f64,
    pub(crate) height: f64,
}

impl Page {
    /// The largest scale at which `bounds` fit in the maximum size, with the margin.
    pub(crate) fn fit(bounds: &Bounds, projection: Projection) -> Result<Page, DrawingError> {
        if !(bounds.low[0].is_finite() && bounds.high[0].is_finite()) {
            return Err(DrawingError::Empty);
        }
        let span = [
            bounds.high[0] - bounds.low[0],
            bounds.high[1] - bounds.low[1],
        ];
        let largest = span[0].max(span[1]);
        if largest <= 0.0 {
            return Err(DrawingError::Empty);
        }
        let fit = |span: f64, room: f64| {
            if span > 1e-12 * largest {
                (room - 2.0 * MARGIN) / span
            } else {
                f64::INFINITY
            }
        };
        let scale = fit(span[0], MAX_WIDTH).min(fit(span[1], MAX_HEIGHT));
        Ok(Page {
            projection,
            scale,
            low: bounds.low,
            high: bounds.high,
            width: (span[0] * scale + 2.0 * MARGIN).ceil(),
            height: (span[1] * scale + 2.0 * MARGIN).ceil(),
        })
    }

    /// The page coordinates (y down) of a model point.
    pub(crate) fn map(&self, point: [f64; 3]) -> [f64; 2] {
        let [right, up] = self.projection.project(point);
        [
            MARGIN + (right - self.low[0]) * self.scale,
            MARGIN + (self.high[1] - up) * self.scale,
        ]
    }

    /// A complete SVG document of this size around `body`, with `head` (a style sheet, say)
    /// first and the title as its accessible name.
    pub(crate) fn document(&self, title: &str, attributes: &str, body: &str) -> String {
        let title = escape_markup(title);
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {h}\" width=\"{w}\" height=\"{h}\" \
             role=\"img\" aria-label=\"{title}\" font-family=\"sans-serif\" font-size=\"15\"{attributes}>\n\
             <title>{title}</title>\n{body}\n</svg>\n",
            w = num(self.width),
            h = num(self.height),
        )
    }
}

/// A page coordinate with one decimal, without `-0` or trailing zeros.
pub(crate) fn num(value: f64) -> String {
    let rounded = (value * 10.0).round() / 10.0;
    if rounded == 0.0 {
        "0".to_string()
    } else {
        format!("{rounded}")
    }
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    crate::drawing::dot(a, b)
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: [f64; 3], factor: f64) -> [f64; 3] {
    [a[0] * factor, a[1] * factor, a[2] * factor]
}

fn unit(a: [f64; 3]) -> [f64; 3] {
    let norm = dot(a, a).sqrt();
    if norm > 0.0 { scale(a, 1.0 / norm) } else { a }
}

pub(crate) fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt()
}

fn lerp(a: [f64; 2], b: [f64; 2], along: f64) -> [f64; 2] {
    [a[0] + along * (b[0] - a[0]), a[1] + along * (b[1] - a[1])]
}
