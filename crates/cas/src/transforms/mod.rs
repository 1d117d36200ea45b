//! Integral transforms: Laplace (`laplace`, `ilaplace`), Fourier (`fourier`, `ifourier`) and z
//! (`ztrans`, `iztrans`).
//!
//! Invariant: every transform is checked against its inverse (or the series of its image, or a
//! numeric quadrature of its defining integral) before it is returned.

pub(crate) mod fourier;
pub(crate) mod laplace;
pub(crate) mod ztransform;
