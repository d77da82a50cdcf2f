//! Linear algebra of the model that nalgebra does not provide as such: a sparse matrix
//! (stored as nalgebra-sparse's [`nalgebra_sparse::CsrMatrix`]) with the product in a
//! fixed summation order, and Jacobi-preconditioned conjugate gradients for the
//! matrix-free path. Dense factorisations (Cholesky, symmetric eigenproblem) are
//! nalgebra's own. docs/tunnel-model.md says why the product is not nalgebra-sparse's.

mod cg;
mod sparse;

pub(crate) use cg::{pcg, CgScratch};
pub(crate) use sparse::Csr;
