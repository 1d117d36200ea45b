//! Rebuilding an expression from transformed children, through the
//! canonical constructors.
//!
//! Invariant: the node produced has the same kind and parameters as the
//! original (the same function, the same undefined-function name and order)
//! with each child replaced; canonicalisation may then simplify it.

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, Node};

impl Expr {
    /// `self` with every direct child replaced by `transform(child)` and the
    /// node rebuilt canonically: the tool for writing recursive rewrites
    /// (such as replacing kernels by generators) outside the engine core.
    /// The children are those of [`Expr::children`]: for sums and products,
    /// each pair's rest and coefficient.
    pub fn map_children(
        self,
        transform: impl FnMut(Expr) -> Result<Expr, MathError>,
    ) -> Result<Expr, MathError> {
        map_children(self, transform)
    }
}

/// `value` with every direct child replaced by `transform(child)`.
pub(crate) fn map_children<E>(
    value: Expr,
    mut transform: impl FnMut(Expr) -> Result<Expr, E>,
) -> Result<Expr, E>
where
    E: From<MathError>,
{
    Ok(match value.node() {
        Node::Number(_) | Node::Symbol(_) => value,
        Node::Applied(applied) => canonical::applied(
            &applied.name,
            applied.derivative_order,
            transform(applied.argument)?,
        ),
        Node::Function(kind, args) => {
            let new_args = args
                .iter()
                .map(|&arg| transform(arg))
                .collect::<Result<Vec<_>, E>>()?;
            canonical::function(*kind, &new_args)?
        }
        Node::Pow(base, exponent) => canonical::pow(transform(*base)?, transform(*exponent)?)?,
        Node::Mul(seq) => {
            let mut factors = Vec::with_capacity(seq.pairs.len() + 1);
            factors.push(Expr::number(seq.number.clone()));
            for pair in seq.pairs.iter() {
                let base = transform(pair.rest)?;
                let exponent = transform(pair.coefficient)?;
                factors.push(canonical::pow(base, exponent)?);
            }
            canonical::mul(&factors)?
        }
        Node::Add(seq) => {
            let mut terms = Vec::with_capacity(seq.pairs.len() + 1);
            terms.push(Expr::number(seq.number.clone()));
            for pair in seq.pairs.iter() {
                let rest = transform(pair.rest)?;
                terms.push(canonical::mul(&[pair.coefficient, rest])?);
            }
            canonical::add(&terms)?
        }
    })
}
