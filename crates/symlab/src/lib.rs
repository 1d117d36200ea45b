//! The one crate a book block uses: the prelude, the display macros and the output channel.
//!
//! Every chapter of a symlab book is compiled into one program whose blocks run in order and
//! share their variables. The program starts with `use symlab::prelude::*;` and shows its
//! results with [`show!`] (any [`Typeset`] value, a [`Table`] or a [`Figure`], still or
//! animated) and [`md!`]
//! (prose with computed values). Those macros write structured records to the output channel
//! (see [`report`]); the preprocessor turns them into HTML and PDF. Prose between blocks
//! shows values with `{{ expr }}`, which the preprocessor evaluates through [`inline`].
//!
//! ```
//! use symlab::prelude::*;
//!
//! let exact = 47;
//! let approximate = 0.25_f64;
//! assert_eq!(exact.typeset().latex, "47");
//! assert_eq!(approximate.typeset().typst, "0.25");
//! show!("n", exact);
//! md!("The value is {}.", math(approximate));
//! let mut table = Table::new(["quantity", "value"]);
//! table.row([cell("exact"), cell(exact)]);
//! show!(table);
//! ```

pub mod control;
mod engine;
mod figure;
mod fplot;
pub mod inline;
pub mod report;
mod table;
mod typeset;

pub use figure::Figure;
pub use fplot::{FPLOT_SAMPLES, FplotError, fplot, fplot_add};
pub use report::{
    BlockError, BlockResult, InlineMath, Show, math, show_check_line, show_entries,
    show_entries_labelled,
};
pub use symlab_outputs::{Cell, Formula, InlineContent};
pub use table::{IntoCell, Table, cell, code_cell};
pub use typeset::{Typeset, escape_latex_text, text_formula};

/// The whole engine, for what the prelude does not name.
pub use symlab_cas as cas;

/// The mechanics crate (rotations, frames, energies, Lagrange equations, linearisation), for
/// what the prelude does not name.
pub use symlab_mechanics as mechanics;

/// Everything a book block sees without writing `use` lines: the report API and the engine's
/// vocabulary (MATLAB names where symlab has them: `sym`, `syms!`, `diff`, `subs`, ...).
pub mod prelude {
    pub use crate::{
        BlockError, BlockResult, Figure, Formula, FplotError, Show, Table, Typeset, cell, checked,
        code_cell, fplot, fplot_add, math, md, show, show_entries, show_entries_labelled,
    };
    // Partial fractions and an ODE as a first-order system.
    pub use symlab_cas::{
        DiscriminantSign, DsolveError, DsolveOutcome, Eigenpair, Eigenvalue, Equation, Expr,
        LaplaceError, LinSolution, LinearSystemAnalysis, Matrix, MatrixError, OdeCase, OdeCases,
        OdeCheck, OdeSolution, Parsed, PolynomialRoots, Rational, Root, RootValue, RowEchelon,
        SignOutcome, SolveError, SolveOutcome, Stability, StateSpace, Verification, abs, atan,
        atan2, coord, cos, cosh, diff, diff_n, dirac, dsolve, dsolve_cases,
        dsolve_with_initial_values, dt, eq, exp, func, func_derivative, heaviside, ilaplace,
        in_closed, in_open, integer, jacobian, laplace, linear_coefficients, linsolve, log, matrix,
        negative, nonnegative, parse, parse_expr, pi, positive, rat, real, roots, sign, sign_of,
        sin, sinh, solve, sqrt, ss, sym, syms, tan, time,
    };
    pub use symlab_cas::{
        IntegrationError, SimplifyError, ZeroTest, cancel, factor, integrate, integrate_definite,
        is_zero, prove_equal, shortest_form, simplify, together,
    };
    pub use symlab_cas::{
        PartialFractionError, VectorField, VectorFieldError, ode_to_vector_field, partfrac,
    };
    // Results with the check they passed (`checked: …` for prose).
    pub use symlab_cas::{
        Check, CheckMethod, Verified, ilaplace_verified, integrate_definite_verified,
        integrate_verified, laplace_verified, linsolve_verified, solve_verified,
    };
    // Series, limits, vector calculus, coefficients, rewriting, vpa and z-transforms.
    pub use symlab_cas::{
        Approach, Limit, LimitError, RewriteTarget, SeriesError, SeriesExpansion, VpaError,
        VpaValue, coeffs, coeffs_with_terms, curl, divergence, gradient, hessian, limit,
        limit_directed, numden, rewrite, series, series_at_infinity, taylor, vpa,
    };
    pub use symlab_cas::{ZTransformError, iztrans, ztrans};
    // Fourier transforms (real and imaginary parts) and piecewise values.
    pub use symlab_cas::{
        Condition, FourierError, FourierTransform, Piecewise, PiecewiseError, Relation, fourier,
        ge, gt, ifourier, le, lt, piecewise,
    };
    pub use symlab_numeric::{
        CompiledFunction, DMatrix, LinearSystem, MassMatrixModel, NumericError, NumericMethod,
        NumericSolution, OdeMethod, OdeOptions, OdeStatistics, Trajectory, condition_number,
        eigenvalues_numeric, from_nalgebra, integrate_ode, ode23s, ode45, solve_by_inverse,
        solve_numeric, to_nalgebra,
    };
    // ODEs by class, polynomial systems and numeric roots of nonlinear systems.
    pub use symlab_cas::{
        ClassifiedOdeSolution, InitialValues, OdeClass, OdeSolutionForm, PolynomialSystem,
        SystemSolution, dsolve_classified,
    };
    pub use symlab_numeric::{NumericRoot, VpasolveOptions, vpasolve, vpasolve_with};
    // Rigid-body mechanics (Sections 1.5 and 1.6 of the lab sheet).
    pub use symlab_mechanics::{
        Accelerations, Axis, CartDrive, EquationsOfMotion, Frame, HoldingInput, JointFriction,
        LagrangeModel, LinearModel, LinkModel, LinkParameters, MechanicsError, NormalFormMethod,
        OperatingPoint, PendulumConfig, PendulumOnCart, RigidBody, RotationCheck,
        RotationConvention, SkewCheck, StateSpaceModel, ZeroCheck, angular_velocity,
        angular_velocity_matrix, compose, compose_angular_velocity, elementary_rotation,
        generalized_forces_of_force, generalized_forces_of_torque, holding_inputs,
        inertia_in_inertial_frame, inertia_tensor, inverse_rotation, is_rotation, linearise,
        pendulum_on_cart, potential_energy, rayleigh_of_coordinates, rayleigh_term,
        relative_angle_form, rotational_kinetic_energy, skew_symmetry, time_derivative,
        translational_kinetic_energy, translational_velocity, trig_normal_form, zero_check,
    };
    // Drawings of a model from its frames, and animations of them from a simulation.
    pub use symlab_mechanics::{
        AnimationOptions, DrawingError, ModelAnimation, ModelDrawing, Motion, Projection, Side,
    };
    pub use symlab_plot::{
        BodePlot, LinePlot, PhasePortraitPlot, PoleZeroPlot, Stroke, TrajectoryPlot3, plot, plot3,
    };
    // Control-engineering views (MATLAB's ss2tf, pzmap, step, impulse, bode).
    pub use crate::control::{
        ControlError, ControlModel, FrequencyResponse, PoleZeroMap, ResponseKind, TimeResponse,
        TransferFunction, bode, impulse, phase_portrait, pzmap, pzmap_channel, ss2tf, step,
    };
}

/// Displays a value below the block: `show!(value)` or `show!("label", value)`.
///
/// The value may be anything that implements [`Show`]: every [`Typeset`] value (shown as a
/// formula), a string (shown as text), a [`Table`], a [`Figure`] or the `Check` of a
/// `*_verified` result (shown as a "checked: …" line, like [`checked!`]). With a label the formula is
/// shown as `label = value`.
///
/// A last argument `label = "eq-name"` numbers the display within its chapter, so that prose
/// refers to it as `@eq-name` (Quarto's labels: `eq-` for a formula, `fig-` for a figure,
/// `tbl-` for a table):
///
/// ```
/// use symlab::prelude::*;
///
/// let x = sym("x");
/// show!("f", x * x, label = "eq-square");
/// ```
#[macro_export]
macro_rules! show {
    ($value:expr $(,)?) => {
        $crate::report::show_value(None, &$value)
    };
    ($value:expr, label = $reference:expr $(,)?) => {
        $crate::report::show_labelled_value(None, &$value, $reference)
    };
    ($label:expr, $value:expr, label = $reference:expr $(,)?) => {
        $crate::report::show_labelled_value(Some(&$label), &$value, $reference)
    };
    ($label:expr, $value:expr $(,)?) => {
        $crate::report::show_value(Some(&$label), &$value)
    };
}

/// Adds prose below the block: `md!("y(10) = {}", math(y_10))`, with `format!` syntax.
///
/// The text is Markdown and may contain author-written `$...$` math. Values wrapped in
/// [`math`] are typeset by the engine's own printers.
#[macro_export]
macro_rules! md {
    ($($argument:tt)*) => {{
        // The arguments are evaluated here, in the block, so `?` works inside them.
        let collecting = $crate::report::InlineMathCollector::start();
        let markdown = ::std::format!($($argument)*);
        collecting.finish(markdown);
    }};
}

/// A self-check that shows what it compared: `checked!(condition, "what was compared with
/// what", args…)`.
///
/// The condition is asserted (a false one fails the build at the block's line, like
/// `assert!`), and the message, Markdown with `format!` syntax and [`math`] values as in
/// [`md!`], is shown below the block as a line "checked: …" set apart from the prose, in HTML
/// and in the PDF. Say what was compared with what, not only that it holds:
///
/// ```
/// use symlab::prelude::*;
///
/// let x = rat(47, 31);
/// checked!(5 * x + 3 * rat(25, 31) == Expr::from(10), "5·x₁ + 3·x₂ = 10 with the exact {}", math(x));
/// ```
#[macro_export]
macro_rules! checked {
    ($condition:expr, $($argument:tt)+) => {{
        let holds: bool = $condition;
        if !holds {
            $crate::report::check_failed(::std::format!($($argument)+));
        }
        let collecting = $crate::report::InlineMathCollector::start();
        let what = ::std::format!($($argument)+);
        collecting.finish_check(what);
    }};
}
