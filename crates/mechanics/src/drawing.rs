//! Drawings of a model from its own geometry: bodies, joints, frames, angles and lengths as SVG.
//!
//! A [`ModelDrawing`] is a list of elements whose points are the model's own symbolic positions:
//! 3×1 columns in inertial coordinates, as [`Frame::point`], [`Frame::origin`], [`Frame::axis`]
//! and [`RigidBody::centre_position`](crate::RigidBody::centre_position) give them. The drawing
//! is made at one configuration — values for the parameters and the generalized coordinates —
//! by evaluating those expressions and projecting them orthographically ([`Projection`]). The
//! labels are the model's symbols: a length is labelled with its parameter (`l_1`, `h`), an angle
//! with its coordinate (`φ₁`), and coordinates are drawn in their own colour, so what the
//! equations call a coordinate is what the picture marks as one.
//!
//! ```
//! use symlab_cas::{coord, sym, Expr, Matrix};
//! use symlab_mechanics::*;
//!
//! let (phi, l) = (coord("phi_1"), sym("l_1"));
//! let turn = elementary_rotation(Axis::X, phi, RotationConvention::RightHanded);
//! let arm = Frame::inertial().child(&Matrix::zeros(3, 1), &turn)?;
//! let tip = arm.point(&Matrix::column([Expr::zero(), Expr::zero(), l]))?;
//! let drawing = ModelDrawing::new("A pendulum arm")
//!     .link(arm.origin(), &tip)
//!     .joint(arm.origin())
//!     .frame(&Frame::inertial(), "i", 0.1)
//!     .angle(arm.origin(), &Frame::inertial().axis(Axis::Z), &arm.axis(Axis::Z), phi)
//!     .length(arm.origin(), &tip, l, Side::Right);
//! let svg = drawing.to_svg(&[(phi, 0.4), (l, 0.3)])?;
//! assert!(svg.starts_with("<svg") && svg.contains("<title>A pendulum arm</title>"));
//! // The label φ₁ is the coordinate's own name, typeset with a subscript.
//! assert!(svg.contains(">φ</tspan><tspan font-size=\"11\" dy=\"4\">1</tspan>"));
//! // A value missing from the configuration is an error naming it, not a guess.
//! assert!(drawing.to_svg(&[(phi, 0.4)]).unwrap_err().to_string().contains("l_1"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! **Invariant:** a drawing is a function of its elements, the values and the projection only:
//! nothing is placed by hand in screen coordinates except the size of symbols and labels, and
//! the same input gives the same bytes (fixed number formatting, no clock, no randomness). The
//! SVG is a complete document with a `<title>` and an `aria-label`; ink is `currentColor`, so it
//! reads on light and dark pages, and every other colour is a mid tone that reads on both.

use std::collections::HashMap;
use std::fmt::Write as _;

use crate::drawing_svg::{Bounds, Ink, Page, Resolved, assign_angle_rings};

use symlab_cas::{Expr, Matrix, View, sym};
use symlab_outputs::escape_markup;

use crate::frames::Frame;
use crate::rotation::Axis;

/// Why a drawing or an animation could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DrawingError {
    /// A point of an element is not a 3×1 column.
    #[error(
        "drawing: the {element} needs a 3×1 column of inertial coordinates, not a {rows}×{cols} matrix"
    )]
    NotAPoint {
        /// Which element.
        element: &'static str,
        /// Rows of the given matrix.
        rows: usize,
        /// Columns of the given matrix.
        cols: usize,
    },
    /// A point could not be evaluated at the configuration.
    #[error("drawing: the {element} cannot be evaluated at the configuration: {reason}")]
    Evaluation {
        /// Which element.
        element: &'static str,
        /// Why (usually a symbol without a value).
        reason: String,
    },
    /// The drawing has no elements, or all of them are degenerate.
    #[error("drawing: nothing to draw (add a link, joint, mass or block first)")]
    Empty,
    /// A size or option is out of range.
    #[error("drawing: {what} must be {requirement}, not {value}")]
    BadOption {
        /// The option.
        what: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The given value.
        value: String,
    },
    /// A motion given to an animation does not fit its drawing.
    #[error("animation: {0}")]
    BadMotion(String),
}

/// An orthographic view: the model seen from a direction, with `z` up on the page.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projection {
    right: [f64; 3],
    up: [f64; 3],
    toward_viewer: [f64; 3],
}

impl Projection {
    /// The view from the direction with the given azimuth (about `z_i`, from `x_i` towards
    /// `y_i`) and elevation (above the `x_i y_i`-plane), in degrees. `view(0, 0)` looks along
    /// −x_i: y_i to the right, z_i up, x_i towards the viewer.
    pub fn view(azimuth_degrees: f64, elevation_degrees: f64) -> Projection {
        let (azimuth, elevation) = (azimuth_degrees.to_radians(), elevation_degrees.to_radians());
        let toward_viewer = [
            elevation.cos() * azimuth.cos(),
            elevation.cos() * azimuth.sin(),
            elevation.sin(),
        ];
        let right = [-azimuth.sin(), azimuth.cos(), 0.0];
        let up = [
            -elevation.sin() * azimuth.cos(),
            -elevation.sin() * azimuth.sin(),
            elevation.cos(),
        ];
        Projection {
            right,
            up,
            toward_viewer,
        }
    }

    /// The side view of a planar model in the `y_i z_i`-plane, `view(0, 0)`: y_i to the right,
    /// z_i up, as the lab sheet draws the double pendulum.
    pub fn side_view() -> Projection {
        Projection::view(0.0, 0.0)
    }

    /// The page coordinates (right, up) of a point, in the model's length unit.
    pub fn project(&self, point: [f64; 3]) -> [f64; 2] {
        [dot(self.right, point), dot(self.up, point)]
    }

    /// How much a direction points towards the viewer (the cosine of its angle with the line
    /// of sight, for a unit vector).
    pub(crate) fn depth(&self, direction: [f64; 3]) -> f64 {
        dot(self.toward_viewer, direction)
    }
}

/// Which side of a length, walking from its first point to its second on the page, its
/// dimension line is drawn on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// To the left.
    Left,
    /// To the right.
    Right,
}

/// What a label names, which decides its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LabelKind {
    /// A parameter of the model (a symbol such as `l_1`).
    Parameter,
    /// A generalized coordinate (`q(t)`, such as `φ₁`).
    Coordinate,
    /// Any other name (a frame, a point).
    Name,
}

/// A label typeset as the engine names symbols: `l_S1` is l with subscript S1, `phi_1` is φ
/// with subscript 1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    base: String,
    subscript: Option<String>,
    pub(crate) kind: LabelKind,
}

impl Label {
    /// A label from a name written like a symbol's (`"S_1"`, `"x_t"`).
    pub fn name(name: &str) -> Label {
        Label::split(name, LabelKind::Name)
    }

    /// The kind of name this label is.
    pub fn kind(&self) -> LabelKind {
        self.kind
    }

    /// The label as plain text: `l_S1`, `φ_1`.
    pub fn plain(&self) -> String {
        match &self.subscript {
            Some(subscript) => format!("{}_{subscript}", self.base),
            None => self.base.clone(),
        }
    }

    fn split(name: &str, kind: LabelKind) -> Label {
        let (base, subscript) = match name.split_once('_') {
            Some((base, subscript)) if !base.is_empty() && !subscript.is_empty() => {
                (base, Some(subscript.replace('_', "")))
            }
            _ => (name, None),
        };
        // The engine's plain printer turns `phi` into φ; a symbol of the base alone asks it.
        let base = sym(base).to_plain();
        Label {
            base,
            subscript,
            kind,
        }
    }

    /// The label as SVG text content: the base in italics, the subscript smaller and lower.
    pub(crate) fn svg_content(&self) -> String {
        let mut content = format!(
            "<tspan font-style=\"italic\">{}</tspan>",
            escape_markup(&self.base)
        );
        if let Some(subscript) = &self.subscript {
            let _ = write!(
                content,
                "<tspan font-size=\"11\" dy=\"4\">{}</tspan>",
                escape_markup(subscript)
            );
        }
        content
    }
}

impl From<Expr> for Label {
    /// A symbol is a parameter, a coordinate `q(t)` a coordinate; any other expression is
    /// labelled with its plain text.
    fn from(expression: Expr) -> Label {
        match expression.view() {
            View::Symbol(symbol) => Label::split(symbol.name(), LabelKind::Parameter),
            View::Applied {
                name,
                derivative_order: 0,
                argument,
            } if argument == symlab_cas::time() => Label::split(name, LabelKind::Coordinate),
            _ => Label {
                base: expression.to_plain(),
                subscript: None,
                kind: LabelKind::Name,
            },
        }
    }
}

impl From<&str> for Label {
    fn from(name: &str) -> Label {
        Label::name(name)
    }
}

/// One element of a drawing; its points are symbolic, in inertial coordinates.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Element {
    Link {
        from: Matrix,
        to: Matrix,
    },
    Rope {
        from: Matrix,
        to: Matrix,
    },
    Joint {
        at: Matrix,
    },
    Mass {
        at: Matrix,
        label: Option<Label>,
    },
    CentreOfGravity {
        at: Matrix,
        label: Option<Label>,
    },
    Block {
        at: Matrix,
        width: f64,
        height: f64,
    },
    Ground {
        from: Matrix,
        to: Matrix,
    },
    Reference {
        from: Matrix,
        to: Matrix,
    },
    Frame {
        origin: Matrix,
        axes: [Matrix; 3],
        name: String,
        length: f64,
    },
    Angle {
        vertex: Matrix,
        from: Matrix,
        to: Matrix,
        label: Label,
    },
    Length {
        from: Matrix,
        to: Matrix,
        label: Label,
        side: Side,
    },
}

impl Element {
    pub(crate) fn name(&self) -> &'static str {
        match self {
            Element::Link { .. } => "link",
            Element::Rope { .. } => "rope",
            Element::Joint { .. } => "joint",
            Element::Mass { .. } => "point mass",
            Element::CentreOfGravity { .. } => "centre of gravity",
            Element::Block { .. } => "block",
            Element::Ground { .. } => "ground",
            Element::Reference { .. } => "reference line",
            Element::Frame { .. } => "frame",
            Element::Angle { .. } => "angle",
            Element::Length { .. } => "length",
        }
    }

    /// The symbolic columns the element is drawn from.
    pub(crate) fn points(&self) -> Vec<&Matrix> {
        match self {
            Element::Link { from, to }
            | Element::Rope { from, to }
            | Element::Ground { from, to }
            | Element::Reference { from, to }
            | Element::Length { from, to, .. } => vec![from, to],
            Element::Joint { at }
            | Element::Mass { at, .. }
            | Element::CentreOfGravity { at, .. }
            | Element::Block { at, .. } => vec![at],
            Element::Frame { origin, axes, .. } => {
                let mut points = vec![origin];
                points.extend(axes.iter());
                points
            }
            Element::Angle {
                vertex, from, to, ..
            } => vec![vertex, from, to],
        }
    }

    /// Whether the element is a body (drawn in every frame of an animation) rather than an
    /// annotation (drawn in an animation only while it does not move).
    pub(crate) fn is_body(&self) -> bool {
        matches!(
            self,
            Element::Link { .. }
                | Element::Rope { .. }
                | Element::Joint { .. }
                | Element::Mass { .. }
                | Element::Block { .. }
        )
    }

    /// Whether any point depends on one of `coordinates`.
    pub(crate) fn moves_with(&self, coordinates: &[Expr]) -> bool {
        self.points().iter().any(|point| {
            point
                .entries()
                .iter()
                .any(|entry| coordinates.iter().any(|&q| entry.has(q)))
        })
    }
}

/// A drawing of a model from its symbolic geometry; see the module documentation.
///
/// Elements are drawn in the order they were added (later ones on top).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDrawing {
    title: String,
    projection: Projection,
    pub(crate) elements: Vec<Element>,
    pub(crate) trace: Option<Matrix>,
}

impl ModelDrawing {
    /// An empty drawing; `title` is its accessible name (`<title>`, `aria-label`).
    pub fn new(title: impl Into<String>) -> ModelDrawing {
        ModelDrawing {
            title: title.into(),
            projection: Projection::side_view(),
            elements: Vec::new(),
            trace: None,
        }
    }

    /// The view the drawing is made in (the side view unless set).
    pub fn projection(mut self, projection: Projection) -> ModelDrawing {
        self.projection = projection;
        self
    }

    /// The drawing's title.
    pub fn title(&self) -> &str {
        &self.title
    }

    /// The view the drawing is made in.
    pub fn view(&self) -> Projection {
        self.projection
    }

    /// A rigid link (an arm, a tower, a jib) from one point to another, drawn as a bar.
    pub fn link(mut self, from: &Matrix, to: &Matrix) -> ModelDrawing {
        self.elements.push(Element::Link {
            from: from.clone(),
            to: to.clone(),
        });
        self
    }

    /// A rope or massless rod, drawn as a thin line.
    pub fn rope(mut self, from: &Matrix, to: &Matrix) -> ModelDrawing {
        self.elements.push(Element::Rope {
            from: from.clone(),
            to: to.clone(),
        });
        self
    }

    /// A revolute joint.
    pub fn joint(mut self, at: &Matrix) -> ModelDrawing {
        self.elements.push(Element::Joint { at: at.clone() });
        self
    }

    /// A point mass, labelled (with its mass parameter, say).
    pub fn mass(mut self, at: &Matrix, label: impl Into<Label>) -> ModelDrawing {
        self.elements.push(Element::Mass {
            at: at.clone(),
            label: Some(label.into()),
        });
        self
    }

    /// The centre of gravity of a body, drawn with the usual quartered circle, labelled.
    pub fn centre_of_gravity(mut self, at: &Matrix, label: impl Into<Label>) -> ModelDrawing {
        self.elements.push(Element::CentreOfGravity {
            at: at.clone(),
            label: Some(label.into()),
        });
        self
    }

    /// A block (a carriage, a cart) centred on a point, `width` × `height` in the model's
    /// length unit, upright on the page.
    pub fn block(mut self, at: &Matrix, width: f64, height: f64) -> ModelDrawing {
        self.elements.push(Element::Block {
            at: at.clone(),
            width,
            height,
        });
        self
    }

    /// Fixed ground (a track, a foundation) along a line, hatched below.
    pub fn ground(mut self, from: &Matrix, to: &Matrix) -> ModelDrawing {
        self.elements.push(Element::Ground {
            from: from.clone(),
            to: to.clone(),
        });
        self
    }

    /// A dashed reference line (a rest position, a vertical).
    pub fn reference(mut self, from: &Matrix, to: &Matrix) -> ModelDrawing {
        self.elements.push(Element::Reference {
            from: from.clone(),
            to: to.clone(),
        });
        self
    }

    /// The axes of a frame, each `length` long, labelled `x_name`, `y_name`, `z_name`. An axis
    /// along the line of sight is drawn as ⊙ (towards the viewer) or ⊗ (away).
    pub fn frame(mut self, frame: &Frame, name: &str, length: f64) -> ModelDrawing {
        self.elements.push(Element::Frame {
            origin: frame.origin().clone(),
            axes: [
                frame.axis(Axis::X),
                frame.axis(Axis::Y),
                frame.axis(Axis::Z),
            ],
            name: name.to_string(),
            length,
        });
        self
    }

    /// An angle at `vertex` from the direction `from` to the direction `to` (3×1 columns,
    /// inertial coordinates), labelled. The arc runs in the sense the angle is measured, with
    /// its arrow at `to`, so a positive angle shows its positive sense.
    pub fn angle(
        mut self,
        vertex: &Matrix,
        from: &Matrix,
        to: &Matrix,
        label: impl Into<Label>,
    ) -> ModelDrawing {
        self.elements.push(Element::Angle {
            vertex: vertex.clone(),
            from: from.clone(),
            to: to.clone(),
            label: label.into(),
        });
        self
    }

    /// A dimension line for the distance between two points, labelled (with the length's
    /// parameter or coordinate), on the given side.
    pub fn length(
        mut self,
        from: &Matrix,
        to: &Matrix,
        label: impl Into<Label>,
        side: Side,
    ) -> ModelDrawing {
        self.elements.push(Element::Length {
            from: from.clone(),
            to: to.clone(),
            label: label.into(),
            side,
        });
        self
    }

    /// The point whose path an animation traces (the load, the tip of the last arm).
    pub fn trace(mut self, point: &Matrix) -> ModelDrawing {
        self.trace = Some(point.clone());
        self
    }

    /// The drawing at the configuration `values` (every parameter and coordinate the points
    /// depend on), as a complete SVG document.
    pub fn to_svg(&self, values: &[(Expr, f64)]) -> Result<String, DrawingError> {
        let values: HashMap<Expr, f64> = values.iter().copied().collect();
        let mut resolved = self.resolve(&values, |_| true)?;
        assign_angle_rings(&mut resolved);
        let mut bounds = Bounds::default();
        for element in &resolved {
            element.extend_bounds(&self.projection, &mut bounds);
        }
        let page = Page::fit(&bounds, self.projection)?;
        let mut body = String::new();
        for element in &resolved {
            element.write(&page, &Ink::default(), &mut body);
        }
        Ok(page.document(&self.title, "", &body))
    }

    /// The elements `keep` selects, evaluated at `values`.
    pub(crate) fn resolve(
        &self,
        values: &HashMap<Expr, f64>,
        keep: impl Fn(&Element) -> bool,
    ) -> Result<Vec<Resolved>, DrawingError> {
        self.elements
            .iter()
            .filter(|element| keep(element))
            .map(|element| Resolved::of(element, values))
            .collect()
    }
}

/// The numeric point of a symbolic 3×1 column at `values`.
pub(crate) fn evaluate_point(
    point: &Matrix,
    values: &HashMap<Expr, f64>,
    element: &'static str,
) -> Result<[f64; 3], DrawingError> {
    if point.shape() != (3, 1) {
        let (rows, cols) = point.shape();
        return Err(DrawingError::NotAPoint {
            element,
            rows,
            cols,
        });
    }
    let mut coordinates = [0.0; 3];
    for (index, coordinate) in coordinates.iter_mut().enumerate() {
        *coordinate =
            point[(index, 0)]
                .eval_f64(values)
                .map_err(|error| DrawingError::Evaluation {
                    element,
                    reason: error.to_string(),
                })?;
    }
    Ok(coordinates)
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{RotationConvention, elementary_rotation};
    use symlab_cas::coord;

    /// The numbers of the first `<line …/>` of an SVG: x1, y1, x2, y2.
    fn first_line(svg: &str) -> [f64; 4] {
        let start = svg.find("<line ").expect("a line");
        let element = &svg[start..start + svg[start..].find("/>").unwrap()];
        ["x1", "y1", "x2", "y2"].map(|name| {
            let from = element.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
            let to = from + element[from..].find('"').unwrap();
            element[from..to].parse().unwrap()
        })
    }

    fn one_arm() -> (Expr, Expr, Frame, Matrix) {
        let (phi, l) = (coord("phi"), sym("l"));
        let turn = elementary_rotation(Axis::X, phi, RotationConvention::RightHanded);
        let arm = Frame::inertial()
            .child(&Matrix::zeros(3, 1), &turn)
            .unwrap();
        let tip = arm
            .point(&Matrix::column([Expr::zero(), Expr::zero(), l]))
            .unwrap();
        (phi, l, arm, tip)
    }

    #[test]
    fn the_side_view_puts_y_right_and_z_up() {
        assert_eq!(Projection::side_view().project([1.0, 2.0, 3.0]), [2.0, 3.0]);
        // Seen from +y (azimuth 90°), x_i points to the left.
        let from_y = Projection::view(90.0, 0.0).project([1.0, 2.0, 3.0]);
        assert!((from_y[0] + 1.0).abs() < 1e-12 && (from_y[1] - 3.0).abs() < 1e-12);
        // Seen from above (elevation 90°, azimuth 0), y_i is right and x_i down the page.
        let from_above = Projection::view(0.0, 90.0).project([1.0, 2.0, 3.0]);
        assert!((from_above[0] - 2.0).abs() < 1e-12 && (from_above[1] + 1.0).abs() < 1e-12);
    }

    #[test]
    fn an_arm_turned_by_a_quarter_turn_lies_left_of_its_joint_with_a_counter_clockwise_arc() {
        // R_x(π/2)·(0, 0, l) = (0, −l, 0): in the side view, l to the left at the joint's height.
        let (phi, l, arm, tip) = one_arm();
        let drawing = ModelDrawing::new("arm").link(arm.origin(), &tip).angle(
            arm.origin(),
            &Frame::inertial().axis(Axis::Z),
            &arm.axis(Axis::Z),
            phi,
        );
        let svg = drawing
            .to_svg(&[(phi, std::f64::consts::FRAC_PI_2), (l, 1.0)])
            .unwrap();
        let [x1, y1, x2, y2] = first_line(&svg);
        assert!(x2 < x1 - 100.0, "{x1} → {x2}");
        assert_eq!(y1, y2);
        // From up to left is counter-clockwise on the page: SVG sweep flag 0, arrow at the arm.
        assert!(svg.contains("A40 40 0 0 0 "), "{svg}");
        // A negative angle turns the other way.
        let svg = drawing
            .to_svg(&[(phi, -std::f64::consts::FRAC_PI_2), (l, 1.0)])
            .unwrap();
        assert!(svg.contains("A40 40 0 0 1 "), "{svg}");
    }

    #[test]
    fn a_second_angle_at_the_same_vertex_goes_outside_the_first() {
        let (phi, l, arm, tip) = one_arm();
        let up = Frame::inertial().axis(Axis::Z);
        let svg = ModelDrawing::new("two angles")
            .link(arm.origin(), &tip)
            .angle(arm.origin(), &up, &arm.axis(Axis::Z), phi)
            .angle(arm.origin(), &up, &arm.axis(Axis::Y), sym("psi"))
            .to_svg(&[(phi, 0.5), (l, 1.0)])
            .unwrap();
        assert!(svg.contains("A40 40 ") && svg.contains("A58 58 "), "{svg}");
    }

    #[test]
    fn an_axis_along_the_line_of_sight_is_a_dot_towards_the_viewer_and_a_cross_away() {
        let (_, l, _, tip) = one_arm();
        let base = ModelDrawing::new("frame")
            .link(&Matrix::zeros(3, 1), &tip)
            .frame(&Frame::inertial(), "i", 0.2);
        let values = [(coord("phi"), 0.3), (l, 1.0)];
        let front = base.to_svg(&values).unwrap();
        assert!(front.contains("r=\"1.8\"") && !front.contains("l8.4 8.4"));
        let back = base
            .projection(Projection::view(180.0, 0.0))
            .to_svg(&values)
            .unwrap();
        assert!(back.contains("l8.4 8.4") && !back.contains("r=\"1.8\""));
    }

    #[test]
    fn labels_are_the_models_names_and_say_what_they_name() {
        let length = Label::from(sym("l_S1"));
        assert_eq!(
            (length.plain(), length.kind()),
            ("l_S1".into(), LabelKind::Parameter)
        );
        let angle = Label::from(coord("phi_zi"));
        assert_eq!(
            (angle.plain(), angle.kind()),
            ("φ_zi".into(), LabelKind::Coordinate)
        );
        assert_eq!(Label::name("x_t").plain(), "x_t");
    }

    #[test]
    fn what_cannot_be_drawn_is_an_error() {
        let not_a_point = ModelDrawing::new("bad").joint(&Matrix::zeros(2, 1));
        assert!(matches!(
            not_a_point.to_svg(&[]),
            Err(DrawingError::NotAPoint {
                rows: 2,
                cols: 1,
                ..
            })
        ));
        assert_eq!(
            ModelDrawing::new("empty").to_svg(&[]),
            Err(DrawingError::Empty)
        );
    }
}
