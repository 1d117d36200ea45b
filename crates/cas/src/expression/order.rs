//! The canonical total order of expressions.
//!
//! Invariant: the order depends only on structure — an explicit rank per node
//! kind (the table in [`kind_rank`]), then the parts of the nodes compared
//! recursively — never on hashes, arena indices or creation order. Sums and
//! products sort their pairs with it, so the stored form, and everything
//! printed from it, is the same on every run and machine.

use std::cmp::Ordering;

use crate::expr::{Expr, Node, Pair};
use crate::number::Number;

/// The rank of each node kind: numbers sort first, sums last.
///
/// | kind | rank |
/// |---|---|
/// | number | 0 |
/// | symbol | 1 |
/// | undefined function value (`y(t)`, `ẏ(0)`) | 2 |
/// | known function (`sin`, …, in [`crate::FunctionKind`] order) | 3 |
/// | power | 4 |
/// | product | 5 |
/// | sum | 6 |
fn kind_rank(node: &Node) -> u8 {
    match node {
        Node::Number(_) => 0,
        Node::Symbol(_) => 1,
        Node::Applied(_) => 2,
        Node::Function(..) => 3,
        Node::Pow(..) => 4,
        Node::Mul(_) => 5,
        Node::Add(_) => 6,
    }
}

/// Compares two expressions in the canonical order.
pub(crate) fn compare(left: Expr, right: Expr) -> Ordering {
    if left == right {
        return Ordering::Equal;
    }
    crate::stack::deep(|| compare_nodes(left, right))
}

/// [`compare`] of two different expressions, one level of the recursion.
fn compare_nodes(left: Expr, right: Expr) -> Ordering {
    if left == right {
        return Ordering::Equal;
    }
    let (left_node, right_node) = (left.node(), right.node());
    kind_rank(left_node)
        .cmp(&kind_rank(right_node))
        .then_with(|| match (left_node, right_node) {
            (Node::Number(a), Node::Number(b)) => compare_numbers(a, b),
            (Node::Symbol(a), Node::Symbol(b)) => a.cmp(b),
            (Node::Applied(a), Node::Applied(b)) => a
                .name
                .cmp(&b.name)
                .then(a.derivative_order.cmp(&b.derivative_order))
                .then_with(|| compare(a.argument, b.argument)),
            (Node::Function(kind_a, args_a), Node::Function(kind_b, args_b)) => kind_a
                .cmp(kind_b)
                .then_with(|| compare_slices(args_a, args_b)),
            (Node::Pow(base_a, exp_a), Node::Pow(base_b, exp_b)) => {
                compare(*base_a, *base_b).then_with(|| compare(*exp_a, *exp_b))
            }
            (Node::Mul(a), Node::Mul(b)) | (Node::Add(a), Node::Add(b)) => {
                compare_pairs(&a.pairs, &b.pairs)
                    .then_with(|| compare_numbers(&a.number, &b.number))
            }
            // Different kinds were already separated by their rank.
            _ => Ordering::Equal,
        })
}

/// Exact numbers before floats; each by value.
pub(crate) fn compare_numbers(left: &Number, right: &Number) -> Ordering {
    match (left, right) {
        (Number::Exact(a), Number::Exact(b)) => a.cmp(b),
        (Number::Float(a), Number::Float(b)) => a.cmp(b),
        (Number::Exact(_), Number::Float(_)) => Ordering::Less,
        (Number::Float(_), Number::Exact(_)) => Ordering::Greater,
    }
}

fn compare_slices(left: &[Expr], right: &[Expr]) -> Ordering {
    for (a, b) in left.iter().zip(right) {
        let ordering = compare(*a, *b);
        if ordering != Ordering::Equal {
            return ordering;
        }
    }
    left.len().cmp(&right.len())
}

fn compare_pairs(left: &[Pair], right: &[Pair]) -> Ordering {
    for (a, b) in left.iter().zip(right) {
        let ordering = compare(a.rest, b.rest).then_with(|| compare(a.coefficient, b.coefficient));
        if ordering != Ordering::Equal {
            return ordering;
        }
    }
    left.len().cmp(&right.len())
}

impl Ord for Expr {
    /// The canonical structural order (see the module `order.rs`).
    fn cmp(&self, other: &Expr) -> Ordering {
        compare(*self, *other)
    }
}

impl PartialOrd for Expr {
    fn partial_cmp(&self, other: &Expr) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
