//! Numbers from expressions and the checks built on them: `f64` evaluation, `vpa` to N digits,
//! the labelled numeric zero test, and `Check`/`Verified`, the record of how a result was
//! confirmed.
//!
//! Invariant: a numeric answer is never passed off as an exact one; a check that relied on
//! sampling says so in its method.

pub(crate) mod eval;
pub(crate) mod spot_check;
pub(crate) mod verify;
pub(crate) mod vpa;
