//! Integral transforms: Laplace (`laplace`, `ilaplace`) and z (`ztrans`, `iztrans`).
//!
//! Invariant: every transform is checked against its inverse (or the series of its image)
//! before it is returned.

pub(crate) mod laplace;
pub(crate) mod ztransform;
