//! The computer-algebra engine: exact symbolic expressions, simplification, calculus and typeset output.
//!
//! An [`Expr`] is a `Copy` handle into a process-wide hash-consed arena:
//! expressions are built with ordinary operators on values, are canonical on
//! construction (like terms combined, numbers folded, a run-independent term
//! order), and print as LaTeX, Typst math, plain Unicode or a parseable ASCII
//! input form.
//!
//! ```
//! use symlab_cas::{coord, cos, diff, dt, eq, in_open, parse, rat, sign_of, sym, syms, Parsed, SignOutcome};
//!
//! // Exact arithmetic with canonical forms.
//! let [x1, x2] = syms!(x1, x2);
//! let e = 5 * x1 + 3 * x2 - x1.pow(2) / 2;
//! assert_eq!(e, 3 * x2 - rat(1, 2) * x1 * x1 + 5 * x1);
//! assert_eq!(e.to_latex(), "-\\frac{1}{2} x_{1}^{2} + 5 x_{1} + 3 x_{2}");
//! assert_eq!(e.to_input(), "-1/2*x1^2 + 5*x1 + 3*x2");
//!
//! // Equations parse from text.
//! assert_eq!(parse("5*x1 + 3*x2 = 10"), Ok(Parsed::Equation(eq(5 * x1 + 3 * x2, 10))));
//!
//! // Assumptions answer sign questions.
//! let alpha = sym("alpha").assume(in_open(0, 1));
//! assert_eq!(sign_of(8 - 4 * alpha.pow(2)), SignOutcome::Positive);
//!
//! // Generalized coordinates and time derivatives.
//! let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
//! let energy = phi_1.dot() * phi_2.dot() * cos(phi_2 - phi_1);
//! assert_eq!(energy.to_latex(), "\\dot{\\varphi}_{1} \\dot{\\varphi}_{2} \\cos(\\varphi_{1} - \\varphi_{2})");
//! assert_eq!(diff(energy, phi_1.dot()).unwrap(), phi_2.dot() * cos(phi_1 - phi_2));
//! assert!(dt(energy).unwrap().has(phi_1.ddot()));
//! ```
//!
//! Layout of the crate, one folder per concept: `expression/` (the handle, the arena, numbers,
//! assumptions and signs, the canonical rules in `canonical.rs` as numbered steps, order,
//! operators, parsing, errors), `simplification/` (substitution and expansion, the bridge to
//! polynomials in `kernels.rs`, rational forms, `simplify`, trigonometry, the trig normal form, partial fractions),
//! `calculus/` (derivatives, integrals, limits, series, vector calculus), `solve/` (algebraic
//! equations, `dsolve/`, `vector_field.rs`), `transforms/` (Laplace, Fourier and z), `matrix/` (linear
//! algebra, `expm`, state-space models), `evaluation/` (numbers, `vpa`, the checks every result
//! passes) and `print/` (one layout step, four back ends).

mod calculus;
mod evaluation;
mod expression;
mod matrix;
mod print;
mod simplification;
mod solve;
mod transforms;

// The crate root names every module directly, so that paths inside the crate stay short
// (`crate::expr`, `crate::laplace`) whatever folder a module lives in.
use calculus::{integrate, limit, series, vector_calculus};
use evaluation::{spot_check, verify, vpa};
use expression::{
    arena, assume, canonical, constant, equation, error, expr, number, ops, order, parse,
    piecewise, rebuild, sign, stack,
};
use matrix::state_space;
use simplification::{
    angle_addition, kernels, partial_fractions, polynomial_parts, rational_function, rewrite,
    shortest_form, simplify, transform, trig, trig_normal_form,
};
use solve::{dsolve, vector_field};
use transforms::{fourier, laplace, ztransform};

pub use crate::transform::{MAX_EXPANDED_TERMS, expanded_power_terms};

pub use crate::assume::{
    Assumption, Assumptions, Bound, in_closed, in_open, integer, negative, nonnegative, positive,
    real, sym,
};
pub use crate::calculus::{CalculusError, coord, diff, diff_n, dt, func, func_derivative, time};
pub use crate::constant::pi;
pub use crate::equation::{Equation, eq};
pub use crate::error::{AssumptionError, EvalError, MathError, ParseError};
pub use crate::expr::{Constant, Expr, FunctionKind, Pair, Symbol, View};
pub use crate::number::{Float, Number};
pub use crate::ops::{
    abs, atan, atan2, cos, cosh, dirac, exp, heaviside, log, rat, sign, sin, sinh, sqrt, tan,
    try_function, try_product, try_rat, try_sum,
};
pub use crate::parse::{MAX_DEPTH, Parsed, parse, parse_expr, parse_with};
pub use crate::print::{
    DISPLAY_LINE_WIDTH, print_input, print_latex, print_latex_aligned_equations,
    print_latex_display, print_plain, print_typst, print_typst_aligned_equations,
    print_typst_display,
};
pub use crate::sign::{SignOutcome, is_real, sign_of};
pub use crate::spot_check::SpotCheck;
pub use symlab_poly::Rational;

/// Symbols named after the identifiers: `let [x1, x2] = syms!(x1, x2);`.
///
/// ```
/// let [x, y] = symlab_cas::syms!(x, y);
/// assert_eq!((x + y).to_input(), "x + y");
/// ```
#[macro_export]
macro_rules! syms {
    ($($name:ident),+ $(,)?) => {
        [$($crate::sym(stringify!($name))),+]
    };
}

// linear algebra and solving
pub use crate::matrix::{
    Eigenpair, Eigenvalue, MAX_MINOR_EXPANSION_SIZE, Matrix, MatrixError, PivotStructure,
    RowEchelon, jacobian,
};
pub use crate::solve::{
    LinSolution, LinearSystemAnalysis, PolynomialRoots, Root, RootValue, RootsError, SolveError,
    SolveOutcome, Target, Verification, linear_coefficients, linsolve, linsolve_verified, roots,
    roots_of_coefficients, solve, solve_verified,
};
pub use crate::solve::{PolynomialSystem, SystemSolution};

// ordinary differential equations
pub use crate::dsolve::{
    ClassifiedOdeSolution, InitialValues, OdeClass, OdeSolutionForm, dsolve_classified,
};
pub use crate::dsolve::{
    DiscriminantSign, DsolveError, DsolveOutcome, OdeCase, OdeCases, OdeCheck, OdeSolution,
    Stability, dsolve, dsolve_cases, dsolve_with_initial_values,
};

// Laplace transforms
pub use crate::laplace::{LaplaceError, ilaplace, ilaplace_verified, laplace, laplace_verified};

// results that carry the check they passed
pub use crate::verify::{Check, CheckMethod, Verified};

// state-space models
pub use crate::state_space::{StateSpace, ss};

// an ODE as a first-order system
pub use crate::vector_field::{VectorField, VectorFieldError, ode_to_vector_field};

// rational functions and simplification
pub use crate::integrate::{
    IntegrationError, integrate, integrate_definite, integrate_definite_verified,
    integrate_verified,
};
pub use crate::kernels::{KernelRing, PolyFraction, SimplifyError};
pub use crate::partial_fractions::{PartialFractionError, partfrac};
pub use crate::rational_function::{cancel, denom, factor, numer, numer_denom, together};
pub use crate::shortest_form::{operation_count, shortest_form};
pub use crate::simplify::{
    MAX_AUTOMATIC_FACTOR_DEGREE, MAX_EXPANSION_GROWTH, MAX_GROWTH_RATIO, SIMPLIFY_TERM_BUDGET,
    ZeroTest, expression_size, is_zero, prove_equal, simplify,
};

// the trig normal form and its polynomial representation
pub use crate::trig_normal_form::{
    MAX_ANGLE_MULTIPLE, TrigKernelId, TrigKernelTable, TrigMonomial, TrigNormaliser,
    TrigPolynomial, trig_normal_form,
};

// series and limits
pub use crate::limit::{Approach, Limit, LimitError, limit, limit_directed};
pub use crate::series::{
    MAX_ORDER, SeriesCheck, SeriesError, SeriesExpansion, series, series_at_infinity, taylor,
};

// vector calculus, coefficients and rewriting
pub use crate::polynomial_parts::{CoefficientsError, coeffs, coeffs_with_terms, numden};
pub use crate::rewrite::{RewriteError, RewriteTarget, rewrite};
pub use crate::vector_calculus::{curl, divergence, gradient, hessian};

// arbitrary-precision numbers
pub use crate::vpa::{MAX_VPA_DIGITS, VpaError, VpaValue, vpa};

// Fourier transforms, as real and imaginary parts
pub use crate::fourier::{
    FourierError, FourierTransform, fourier, fourier_verified, ifourier, ifourier_verified,
};

// piecewise values
pub use crate::piecewise::{
    Condition, Piecewise, PiecewiseError, Relation, ge, gt, le, lt, piecewise,
};

// z-transforms
pub use crate::ztransform::{ZTransformError, iztrans, ztrans};
