//! Animations of a model drawing from a simulated motion: one self-contained SVG that plays with
//! CSS, and still frames for print.
//!
//! [`ModelDrawing::animate`] evaluates the drawing's bodies along one or more [`Motion`]s (the
//! output of an ODE integration: times and states whose first entries are the coordinates) at
//! a stated frame rate, interpolating linearly between output points, so a fine output grid is
//! decimated to the frame rate. Annotations (frames, angles, lengths) are drawn only where they
//! do not move; the drawing's [`trace`](ModelDrawing::trace) point leaves its path behind, and
//! each frame shows its time.
//!
//! ```
//! use symlab_cas::{coord, sym, Expr, Matrix};
//! use symlab_mechanics::*;
//!
//! let (phi, l) = (coord("phi"), sym("l"));
//! let turn = elementary_rotation(Axis::X, phi, RotationConvention::RightHanded);
//! let arm = Frame::inertial().child(&Matrix::zeros(3, 1), &turn)?;
//! let tip = arm.point(&Matrix::column([Expr::zero(), Expr::zero(), l]))?;
//! let drawing = ModelDrawing::new("A swinging arm")
//!     .link(arm.origin(), &tip)
//!     .joint(arm.origin())
//!     .trace(&tip);
//! let times: Vec<f64> = (0..=40).map(|k| k as f64 * 0.05).collect();
//! let states: Vec<Vec<f64>> = times.iter().map(|t| vec![3.0 + 0.3 * (3.0 * t).sin()]).collect();
//! let motion = Motion { coordinates: &[phi], times: &times, states: &states, label: None };
//! let options = AnimationOptions { frames_per_second: 10.0, still_frames: 3 };
//! let animation = drawing.animate(&[(l, 1.0)], &[motion], &options)?;
//! assert_eq!(animation.n_frames, 21); // 2 s at 10 frames per second, both ends included
//! assert!(animation.svg.contains("@keyframes") && animation.svg.contains("prefers-reduced-motion"));
//! assert_eq!(animation.still_frames.len(), 3);
//! assert_eq!(animation.still_frames[2].label, "t = 2.00 s");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! **Invariant:** the animated SVG needs nothing outside itself: no script, no external file,
//! only CSS animations scoped to the SVG's own id (derived from its content, so two animations
//! on one page never share a rule). Every frame is a group that is visible for one frame
//! period of a loop of `n_frames / frames_per_second` seconds; pausing every animation of the
//! SVG (`animation-play-state: paused`) stops it on a frame, and under
//! `prefers-reduced-motion: reduce` nothing moves: the last frame is shown with the whole path.

use std::collections::HashMap;
use std::fmt::Write as _;

use symlab_cas::Expr;
use symlab_outputs::escape_markup;

use crate::drawing::{DrawingError, ModelDrawing, evaluate_point};
use crate::drawing_svg::{
    BODY_COLOUR, Bounds, COORDINATE_COLOUR, FRAME_COLOUR, Ink, Page, Resolved, assign_angle_rings,
    distance, num,
};

/// The colours of successive motions when several are overlaid.
const MOTION_COLOURS: [&str; 4] = [COORDINATE_COLOUR, FRAME_COLOUR, "#3a9d5d", "#a05fc0"];

/// The most frames an animation may have: beyond it the SVG grows past what a page should
/// carry; lower the frame rate instead.
pub const MAX_ANIMATION_FRAMES: usize = 1500;

/// The largest animated SVG, in bytes.
pub const MAX_ANIMATION_BYTES: usize = 450_000;

/// One simulated motion of the drawn model: `states[k]` at `times[k]`, whose first entries are
/// the values of `coordinates` (an ODE state `[q; q̇]` fits as it is).
#[derive(Clone, Copy, Debug)]
pub struct Motion<'a> {
    /// The generalized coordinates, in the order of the states' first entries.
    pub coordinates: &'a [Expr],
    /// The output times, increasing.
    pub times: &'a [f64],
    /// The states at those times.
    pub states: &'a [Vec<f64>],
    /// A name for the legend when several motions are overlaid.
    pub label: Option<&'a str>,
}

/// How an animation is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimationOptions {
    /// Frames per second of simulated time (the animation plays in real time).
    pub frames_per_second: f64,
    /// How many still frames, evenly spaced from the first frame to the last, are made for
    /// print.
    pub still_frames: usize,
}

impl Default for AnimationOptions {
    /// 12.5 frames per second (a frame every 80 ms) and 6 still frames.
    fn default() -> AnimationOptions {
        AnimationOptions {
            frames_per_second: 12.5,
            still_frames: 6,
        }
    }
}

/// One still frame of an animation: an ordinary SVG drawing of the model at one time, with
/// the path traced so far.
#[derive(Clone, Debug, PartialEq)]
pub struct StillFrame {
    /// The simulated time.
    pub time: f64,
    /// The time as shown, `t = 1.20 s`.
    pub label: String,
    /// The SVG document.
    pub svg: String,
}

/// An animation: the animated SVG for screens and still frames for print.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelAnimation {
    /// The self-contained animated SVG document.
    pub svg: String,
    /// Still frames, first to last.
    pub still_frames: Vec<StillFrame>,
    /// The number of frames of the animated SVG.
    pub n_frames: usize,
    /// The frame rate it was sampled at.
    pub frames_per_second: f64,
}

impl ModelDrawing {
    /// The animation of this drawing along `motions` (overlaid, each in its own colour when
    /// there are several), with the parameter values `values`; see the module documentation.
    /// The frames run from the latest start to the earliest end of the motions.
    pub fn animate(
        &self,
        values: &[(Expr, f64)],
        motions: &[Motion<'_>],
        options: &AnimationOptions,
    ) -> Result<ModelAnimation, DrawingError> {
        let fps = options.frames_per_second;
        if !(fps.is_finite() && fps > 0.0) {
            return Err(DrawingError::BadOption {
                what: "the frame rate",
                requirement: "a positive number",
                value: fps.to_string(),
            });
        }
        if options.still_frames == 0 {
            return Err(DrawingError::BadOption {
                what: "the number of still frames",
                requirement: "at least 1",
                value: "0".to_string(),
            });
        }
        if motions.is_empty() {
            return Err(DrawingError::BadMotion("give at least one motion".into()));
        }
        for (index, motion) in motions.iter().enumerate() {
            check_motion(index, motion)?;
        }
        let start = motions
            .iter()
            .map(|motion| motion.times[0])
            .fold(f64::NEG_INFINITY, f64::max);
        let end = motions
            .iter()
            .map(|motion| motion.times[motion.times.len() - 1])
            .fold(f64::INFINITY, f64::min);
        if end < start {
            return Err(DrawingError::BadMotion(format!(
                "the motions do not overlap in time (one starts at {start}, another ends at {end})"
            )));
        }
        let n_frames = ((end - start) * fps + 1e-9).floor() as usize + 1;
        if n_frames > MAX_ANIMATION_FRAMES {
            return Err(DrawingError::BadOption {
                what: "the number of frames (duration × frame rate + 1)",
                requirement: "at most 1500; lower the frame rate",
                value: n_frames.to_string(),
            });
        }
        let frame_times: Vec<f64> = (0..n_frames).map(|k| start + k as f64 / fps).collect();

        let base: HashMap<Expr, f64> = values.iter().copied().collect();
        let all_coordinates: Vec<Expr> = motions
            .iter()
            .flat_map(|motion| motion.coordinates.iter().copied())
            .collect();
        let mut static_layer =
            self.resolve(&base, |element| !element.moves_with(&all_coordinates))?;
        assign_angle_rings(&mut static_layer);
        let mut frames: Vec<Vec<Vec<Resolved>>> = Vec::with_capacity(n_frames);
        let mut traces: Vec<Vec<[f64; 3]>> = vec![Vec::new(); motions.len()];
        for &time in &frame_times {
            let mut in_frame = Vec::with_capacity(motions.len());
            for (motion, trace) in motions.iter().zip(&mut traces) {
                let mut at_time = base.clone();
                let state = interpolate(motion, time);
                for (&coordinate, &value) in motion.coordinates.iter().zip(&state) {
                    at_time.insert(coordinate, value);
                }
                in_frame.push(self.resolve(&at_time, |element| {
                    element.is_body() && element.moves_with(&all_coordinates)
                })?);
                if let Some(point) = &self.trace {
                    trace.push(evaluate_point(point, &at_time, "traced point")?);
                }
            }
            frames.push(in_frame);
        }

        let projection = self.view();
        let mut bounds = Bounds::default();
        for element in static_layer.iter().chain(frames.iter().flatten().flatten()) {
            element.extend_bounds(&projection, &mut bounds);
        }
        for point in traces.iter().flatten() {
            bounds.add(projection.project(*point));
        }
        let page = Page::fit(&bounds, projection)?;
        let traces: Vec<Vec<[f64; 2]>> = traces
            .iter()
            .map(|trace| trace.iter().map(|point| page.map(*point)).collect())
            .collect();
        let colours: Vec<Option<&'static str>> = (0..motions.len())
            .map(|index| (motions.len() > 1).then(|| MOTION_COLOURS[index % MOTION_COLOURS.len()]))
            .collect();
        let trace_colour = |index: usize| colours[index].unwrap_or(COORDINATE_COLOUR);

        let mut still_layer = String::new();
        for element in &static_layer {
            element.write(&page, &Ink::default(), &mut still_layer);
        }
        write_legend(&mut still_layer, &page, motions, &colours);

        // The animated document: static layer, traces revealed frame by frame, the frames.
        let period = n_frames as f64 / fps;
        let mut body = still_layer.clone();
        let mut trace_keyframes = String::new();
        for (index, trace) in traces.iter().enumerate() {
            if trace.len() < 2 {
                continue;
            }
            let mut along = vec![0.0];
            for pair in trace.windows(2) {
                along.push(along[along.len() - 1] + distance(pair[0], pair[1]));
            }
            let total = along[along.len() - 1].max(0.1);
            let _ = write!(
                body,
                "\n<path class=\"t{index}\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" stroke-dasharray=\"{t} {t}\" stroke-dashoffset=\"0\"/>",
                polyline(trace),
                trace_colour(index),
                t = num(total + 1.0),
            );
            let _ = write!(trace_keyframes, "@keyframes {{id}}-t{index}{{");
            for (k, length) in along.iter().enumerate() {
                let _ = write!(
                    trace_keyframes,
                    "{}%{{stroke-dashoffset:{}}}",
                    percent(k, n_frames),
                    num(total + 1.0 - length)
                );
            }
            trace_keyframes.push('}');
        }
        for (k, in_frame) in frames.iter().enumerate() {
            let poster = if k + 1 == n_frames { " p" } else { "" };
            let _ = write!(
                body,
                "\n<g class=\"f{poster}\" style=\"animation-delay:{}s\">",
                seconds(k as f64 / fps)
            );
            for (index, elements) in in_frame.iter().enumerate() {
                let ink = Ink {
                    classes: true,
                    body_colour: colours[index],
                };
                for element in elements {
                    element.write(&page, &ink, &mut body);
                }
            }
            write_time(&mut body, frame_times[k]);
            body.push_str("</g>");
        }
        let id = format!("symlab-animation-{:016x}", fnv1a(body.as_bytes()));
        let n_traces = traces.len();
        let trace_classes: Vec<String> = (0..n_traces)
            .map(|index| format!("#{id} .t{index}"))
            .collect();
        let mut style = format!(
            "<style>{}#{id} .f{{visibility:hidden;animation:{id}-f {p}s step-end infinite}}\
             @keyframes {id}-f{{0%{{visibility:visible}}{}%{{visibility:hidden}}100%{{visibility:hidden}}}}",
            Ink::class_rules(&id),
            percent(1, n_frames),
            p = seconds(period),
        );
        for (index, class) in trace_classes.iter().enumerate() {
            let _ = write!(
                style,
                "{class}{{animation:{id}-t{index} {}s step-end infinite}}",
                seconds(period)
            );
        }
        style.push_str(&trace_keyframes.replace("{id}", &id));
        let every_animated = std::iter::once(format!("#{id} .f"))
            .chain(trace_classes.iter().cloned())
            .collect::<Vec<_>>()
            .join(",");
        let _ = write!(
            style,
            "@media (prefers-reduced-motion:reduce){{{every_animated}{{animation:none}}#{id} .p{{visibility:visible}}{}}}</style>",
            if trace_classes.is_empty() {
                String::new()
            } else {
                format!("{}{{stroke-dasharray:none}}", trace_classes.join(","))
            }
        );
        let title = format!(
            "{} (animation, {} frames at {} per second)",
            self.title(),
            n_frames,
            fps
        );
        let svg = page.document(
            &title,
            &format!(" id=\"{id}\" class=\"symlab-animation\""),
            &format!("{style}\n{body}"),
        );
        if svg.len() > MAX_ANIMATION_BYTES {
            return Err(DrawingError::BadOption {
                what: "the animated SVG's size in bytes",
                requirement: "at most 450000; lower the frame rate",
                value: svg.len().to_string(),
            });
        }

        let n_still = options.still_frames.min(n_frames);
        let mut still_frames = Vec::with_capacity(n_still);
        for still in 0..n_still {
            let k = if n_still == 1 {
                n_frames - 1
            } else {
                (still as f64 * (n_frames - 1) as f64 / (n_still - 1) as f64).round() as usize
            };
            let mut body = still_layer.clone();
            for (index, trace) in traces.iter().enumerate() {
                if k >= 1 && trace.len() > k {
                    let _ = write!(
                        body,
                        "<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\"/>",
                        polyline(&trace[..=k]),
                        trace_colour(index)
                    );
                }
            }
            for (index, elements) in frames[k].iter().enumerate() {
                let ink = Ink {
                    classes: false,
                    body_colour: colours[index],
                };
                for element in elements {
                    element.write(&page, &ink, &mut body);
                }
            }
            write_time(&mut body, frame_times[k]);
            let label = time_label(frame_times[k]);
            still_frames.push(StillFrame {
                time: frame_times[k],
                svg: page.document(&format!("{}, {label}", self.title()), "", &body),
                label,
            });
        }
        Ok(ModelAnimation {
            svg,
            still_frames,
            n_frames,
            frames_per_second: fps,
        })
    }
}

fn check_motion(index: usize, motion: &Motion<'_>) -> Result<(), DrawingError> {
    let fail = |reason: String| {
        Err(DrawingError::BadMotion(format!(
            "motion {}: {reason}",
            index + 1
        )))
    };
    if motion.coordinates.is_empty() {
        return fail("no coordinates are given".into());
    }
    if motion.times.is_empty() || motion.times.len() != motion.states.len() {
        return fail(format!(
            "{} times but {} states (both must be the same, at least one)",
            motion.times.len(),
            motion.states.len()
        ));
    }
    if motion.times.windows(2).any(|pair| pair[1] <= pair[0])
        || !motion.times.iter().all(|t| t.is_finite())
    {
        return fail("the times must be finite and increasing".into());
    }
    for (k, state) in motion.states.iter().enumerate() {
        if state.len() < motion.coordinates.len() {
            return fail(format!(
                "state {k} has {} entries, fewer than the {} coordinates",
                state.len(),
                motion.coordinates.len()
            ));
        }
        if !state[..motion.coordinates.len()]
            .iter()
            .all(|value| value.is_finite())
        {
            return fail(format!(
                "state {k} has a coordinate that is not a finite number"
            ));
        }
    }
    Ok(())
}

/// The coordinates of a motion at `time` (inside its interval), interpolated linearly.
fn interpolate(motion: &Motion<'_>, time: f64) -> Vec<f64> {
    let n = motion.coordinates.len();
    let upper = motion
        .times
        .partition_point(|sample| *sample < time)
        .min(motion.times.len() - 1);
    if upper == 0 || motion.times[upper] == time {
        return motion.states[upper][..n].to_vec();
    }
    let lower = upper - 1;
    let weight = (time - motion.times[lower]) / (motion.times[upper] - motion.times[lower]);
    motion.states[lower][..n]
        .iter()
        .zip(&motion.states[upper][..n])
        .map(|(a, b)| a + weight * (b - a))
        .collect()
}

fn polyline(points: &[[f64; 2]]) -> String {
    let mut d = String::new();
    for (index, point) in points.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if index == 0 { "M" } else { " " },
            num(point[0]),
            num(point[1])
        );
        if index == 0 {
            d.push('L');
        }
    }
    d
}

fn write_time(out: &mut String, time: f64) {
    let _ = write!(
        out,
        "<text x=\"12\" y=\"24\" fill=\"currentColor\">{}</text>",
        escape_markup(&time_label(time))
    );
}

fn write_legend(
    out: &mut String,
    page: &Page,
    motions: &[Motion<'_>],
    colours: &[Option<&'static str>],
) {
    let mut row = 0;
    for (motion, colour) in motions.iter().zip(colours) {
        let Some(label) = motion.label else {
            continue;
        };
        let colour = colour.unwrap_or(BODY_COLOUR);
        let y = 22.0 + 20.0 * row as f64;
        let x = page.width - 12.0;
        let _ = write!(
            out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{colour}\" stroke-width=\"5\" stroke-linecap=\"round\"/>\
             <text x=\"{}\" y=\"{}\" dy=\"0.35em\" text-anchor=\"end\" fill=\"currentColor\">{}</text>",
            num(x - 20.0),
            num(y),
            num(x),
            num(y),
            num(x - 28.0),
            num(y),
            escape_markup(label)
        );
        row += 1;
    }
}

/// The time as the frames show it.
fn time_label(time: f64) -> String {
    let time = if time.abs() < 0.005 { 0.0 } else { time };
    format!("t = {time:.2} s")
}

/// `k / n` as a percentage with three decimals, trailing zeros dropped.
fn percent(k: usize, n: usize) -> String {
    let value = (k as f64 * 100.0 / n as f64 * 1000.0).round() / 1000.0;
    format!("{value}")
}

/// Seconds with up to three decimals.
fn seconds(value: f64) -> String {
    let value = (value * 1000.0).round() / 1000.0;
    format!("{value}")
}

/// The 64-bit FNV-1a hash (Fowler, Noll, Vo), for an id that depends on the content only.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for &byte in bytes {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    hash
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::drawing::DrawingError;
    use crate::frames::Frame;
    use crate::rotation::{Axis, RotationConvention, elementary_rotation};
    use symlab_cas::{Matrix, coord, sym};

    fn swinging_arm() -> (Expr, Expr, ModelDrawing) {
        let (phi, l) = (coord("phi"), sym("l"));
        let turn = elementary_rotation(Axis::X, phi, RotationConvention::RightHanded);
        let arm = Frame::inertial()
            .child(&Matrix::zeros(3, 1), &turn)
            .unwrap();
        let tip = arm
            .point(&Matrix::column([Expr::zero(), Expr::zero(), l]))
            .unwrap();
        let drawing = ModelDrawing::new("arm")
            .ground(
                &Matrix::zeros(3, 1),
                &Matrix::column([Expr::zero(), l, Expr::zero()]),
            )
            .link(arm.origin(), &tip)
            .trace(&tip);
        (phi, l, drawing)
    }

    #[test]
    fn frames_are_taken_at_the_frame_rate_between_output_points() {
        let (phi, l, drawing) = swinging_arm();
        // Three output points; at 4 frames per second the frames fall at 0, 0.25, …, 1 s and
        // the one at 0.25 s is halfway between the first two states.
        let times = [0.0, 0.5, 1.0];
        let states = [vec![3.0, 0.0], vec![3.2, 0.0], vec![3.0, 0.0]];
        let motion = Motion {
            coordinates: &[phi],
            times: &times,
            states: &states,
            label: None,
        };
        let options = AnimationOptions {
            frames_per_second: 4.0,
            still_frames: 5,
        };
        let animation = drawing.animate(&[(l, 1.0)], &[motion], &options).unwrap();
        assert_eq!(animation.n_frames, 5);
        assert_eq!(animation.svg.matches("<g class=\"f").count(), 5);
        // Each frame is visible for 1/5 of the 1.25 s loop, the trace revealed in 5 steps.
        assert!(animation.svg.contains("1.25s step-end infinite"));
        assert!(
            animation
                .svg
                .contains("0%{visibility:visible}20%{visibility:hidden}")
        );
        assert_eq!(animation.svg.matches("{stroke-dashoffset:").count(), 5);
        let at_quarter = &animation.still_frames[1];
        assert_eq!(at_quarter.label, "t = 0.25 s");
        // The link of that frame points along R_x(3.1)·e_z = (0, −sin 3.1, cos 3.1): on the
        // page (right, up) = (−sin 3.1, cos 3.1), with y down in SVG.
        let svg = &at_quarter.svg;
        let start = svg.find("<line x1=\"").unwrap();
        let start = start + svg[start..].find("stroke-width=\"7\"").unwrap();
        let start = svg[..start].rfind("<line").unwrap();
        let numbers: Vec<f64> = svg[start..start + svg[start..].find(" stroke=").unwrap()]
            .split('"')
            .skip(1)
            .step_by(2)
            .map(|number| number.parse().unwrap())
            .collect();
        let drawn = (numbers[2] - numbers[0]).atan2(-(numbers[3] - numbers[1]));
        let expected = (-3.1_f64.sin()).atan2(3.1_f64.cos());
        assert!(
            (drawn - expected).abs() < 2e-3,
            "{drawn} against {expected}"
        );
        assert!(animation.svg.contains("prefers-reduced-motion:reduce"));
        assert!(!animation.svg.contains("<script"));
    }

    #[test]
    fn bad_motions_and_options_are_refused_with_the_reason() {
        let (phi, l, drawing) = swinging_arm();
        let times = [0.0, 1.0];
        let states = [vec![0.0], vec![0.1]];
        let good = Motion {
            coordinates: &[phi],
            times: &times,
            states: &states,
            label: None,
        };
        let values = [(l, 1.0)];
        let zero_rate = AnimationOptions {
            frames_per_second: 0.0,
            still_frames: 1,
        };
        assert!(matches!(
            drawing.animate(&values, &[good], &zero_rate),
            Err(DrawingError::BadOption { .. })
        ));
        let short_states = [vec![0.0]];
        let mismatched = Motion {
            states: &short_states,
            ..good
        };
        let error = drawing
            .animate(&values, &[mismatched], &AnimationOptions::default())
            .unwrap_err();
        assert_eq!(
            error.to_string(),
            "animation: motion 1: 2 times but 1 states (both must be the same, at least one)"
        );
        let backwards_times = [1.0, 0.0];
        let backwards = Motion {
            times: &backwards_times,
            ..good
        };
        assert!(
            drawing
                .animate(&values, &[backwards], &AnimationOptions::default())
                .is_err()
        );
        let too_many = AnimationOptions {
            frames_per_second: 5000.0,
            still_frames: 1,
        };
        assert!(drawing.animate(&values, &[good], &too_many).is_err());
    }

    #[test]
    fn two_animations_of_different_motions_have_different_ids() {
        let (phi, l, drawing) = swinging_arm();
        let times = [0.0, 1.0];
        let (first, second) = ([vec![0.0], vec![0.1]], [vec![0.0], vec![0.2]]);
        let animate = |states: &[Vec<f64>]| {
            let motion = Motion {
                coordinates: &[phi],
                times: &times,
                states,
                label: None,
            };
            drawing
                .animate(&[(l, 1.0)], &[motion], &AnimationOptions::default())
                .unwrap()
                .svg
        };
        let id = |svg: &str| svg[svg.find(" id=\"").unwrap()..][..40].to_string();
        assert_ne!(id(&animate(&first)), id(&animate(&second)));
        assert_eq!(animate(&first), animate(&first), "reproducible");
    }
}
