//! Phase portraits of planar autonomous systems given symbolically, such as a second-order
//! ODE written as a vector field by `ode_to_vector_field`.
//!
//! **Invariant:** the field is compiled from its exact expressions in the two states only; a
//! field that depends on time or on a symbol without a value is refused, because its arrows
//! would change with t or with the missing value.

use symlab_cas::VectorField;
use symlab_numeric::CompiledFunction;
use symlab_plot::PhasePortraitPlot;

use super::ControlError;

/// The direction field of a two-state autonomous `field` over the window `x_range` ×
/// `y_range`, with the states' meanings (y, ẏ) as axis labels; add trajectories with
/// [`PhasePortraitPlot::trajectory`].
///
/// ```
/// use symlab::prelude::*;
/// let t = time();
/// // ÿ + ẏ + 4y = 0.
/// let ode = eq(func_derivative("y", 2, t) + func_derivative("y", 1, t) + 4 * func("y", t), 0);
/// let field = ode_to_vector_field(&ode, "y", t).unwrap();
/// let portrait = phase_portrait(&field, (-2.0, 2.0), (-4.0, 4.0)).unwrap();
/// show!(portrait.title("ÿ + ẏ + 4y = 0"));
/// ```
pub fn phase_portrait(
    field: &VectorField,
    x_range: (f64, f64),
    y_range: (f64, f64),
) -> Result<PhasePortraitPlot, ControlError> {
    if field.states.len() != 2 || field.field.len() != 2 {
        return Err(ControlError::NotPlanar {
            reason: format!(
                "the system has {} states; a phase portrait needs exactly two",
                field.states.len()
            ),
        });
    }
    for component in &field.field {
        if let Some(symbol) = component
            .free_symbols()
            .into_iter()
            .find(|symbol| !field.states.contains(symbol))
        {
            return Err(ControlError::NotPlanar {
                reason: format!(
                    "the field {} depends on {}, which is not a state; substitute its value (time-dependent fields have no fixed portrait)",
                    component.to_plain(),
                    symbol.to_plain()
                ),
            });
        }
    }
    let compiled = CompiledFunction::compile(&field.field, &field.states).map_err(|source| {
        ControlError::Numeric {
            operation: "phase_portrait",
            source,
        }
    })?;
    let labels: Vec<String> = field
        .substitutions
        .iter()
        .map(|state| state.to_plain())
        .collect();
    let plot = PhasePortraitPlot::new(x_range, y_range)
        .axis_labels(labels[0].clone(), labels[1].clone())
        .field(|x, y| match compiled.eval(&[x, y]) {
            Ok(values) => (values[0], values[1]),
            Err(_) => (f64::NAN, f64::NAN),
        });
    Ok(plot)
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{eq, func, func_derivative, ode_to_vector_field, sym, time};

    #[test]
    fn a_field_with_time_or_a_parameter_is_refused() {
        let t = time();
        let k = sym("k");
        let ode = eq(func_derivative("y", 2, t) + k * func("y", t), 0);
        let field = ode_to_vector_field(&ode, "y", t).unwrap();
        let error = phase_portrait(&field, (-1.0, 1.0), (-1.0, 1.0)).unwrap_err();
        assert!(error.to_string().contains("depends on k"), "{error}");
        let forced = eq(func_derivative("y", 2, t) + func("y", t), t);
        let field = ode_to_vector_field(&forced, "y", t).unwrap();
        assert!(phase_portrait(&field, (-1.0, 1.0), (-1.0, 1.0)).is_err());
        let first_order = eq(func_derivative("y", 1, t) + func("y", t), 0);
        let field = ode_to_vector_field(&first_order, "y", t).unwrap();
        let error = phase_portrait(&field, (-1.0, 1.0), (-1.0, 1.0)).unwrap_err();
        assert!(error.to_string().contains("1 states"), "{error}");
    }

    #[test]
    fn the_portrait_of_an_oscillator_is_drawn_with_its_state_names() {
        let t = time();
        let ode = eq(func_derivative("y", 2, t) + 4 * func("y", t), 0);
        let field = ode_to_vector_field(&ode, "y", t).unwrap();
        let svg = phase_portrait(&field, (-1.0, 1.0), (-2.0, 2.0))
            .unwrap()
            .to_svg()
            .unwrap();
        assert!(
            svg.contains("phase portrait of y\u{307} against y"),
            "the states' names label the axes and name the figure"
        );
    }
}
