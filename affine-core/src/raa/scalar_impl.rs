//! `impl Scalar for Raa`: the same routing as the sparse form's
//! (`affine/scalar_impl.rs`), to the approximations both carriers share.

use super::Raa;

crate::affine::scalar_impl::scalar_via_form!(Raa, correlated: false);
