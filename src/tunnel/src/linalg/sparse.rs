//! A sparse symmetric matrix made from a dense one by dropping the entries that are zero
//! up to round-off, stored as a [`CsrMatrix`], with its own product `y = A x`.
//!
//! The product keeps two running sums per row (even and odd stored entries, added at the
//! end). That order is part of the model's results: nalgebra-sparse's product sums each
//! row in one running sum, which rounds differently, so only the storage is the library's.

use nalgebra::DMatrix;
use nalgebra_sparse::CsrMatrix;

/// Entries with `|a_ij| <= DROP_TOL sqrt(|a_ii a_jj|)` are dropped (the diagonal is kept).
const DROP_TOL: f64 = 1e-13;

#[derive(Clone, Debug)]
pub(crate) struct Csr(CsrMatrix<f64>);

impl Csr {
    /// The entries of `a` that are not zero up to round-off.
    pub(crate) fn from_dense(a: &DMatrix<f64>) -> Csr {
        let n = a.nrows();
        let mut rowptr = vec![0];
        let mut col = Vec::new();
        let mut val = Vec::new();
        for i in 0..n {
            for j in 0..n {
                let v = a[(i, j)];
                let scale = (a[(i, i)] * a[(j, j)]).abs().sqrt();
                if v != 0.0 && (i == j || v.abs() > DROP_TOL * scale) {
                    col.push(j);
                    val.push(v);
                }
            }
            rowptr.push(col.len());
        }
        let m = CsrMatrix::try_from_csr_data(n, a.ncols(), rowptr, col, val)
            .expect("rows in order with sorted, distinct columns by construction");
        Csr(m)
    }

    /// A dense copy that keeps the dropped entries out (for the implicit matrix). The
    /// stored values are nonzero, so the copy holds exactly the stored bits.
    pub(crate) fn to_dense(&self) -> DMatrix<f64> {
        nalgebra_sparse::convert::serial::convert_csr_dense(&self.0)
    }

    /// `y = A x` (two running sums per row, see the module docs).
    #[inline]
    pub(crate) fn matvec(&self, x: &[f64], y: &mut [f64]) {
        let m = &self.0;
        let (rowptr, cols, vals) = (m.row_offsets(), m.col_indices(), m.values());
        for (yi, w) in y.iter_mut().zip(rowptr.windows(2)) {
            let (val, col) = (&vals[w[0]..w[1]], &cols[w[0]..w[1]]);
            let (mut s0, mut s1) = (0.0, 0.0);
            let mut k = 0;
            while k + 2 <= val.len() {
                s0 += val[k] * x[col[k]];
                s1 += val[k + 1] * x[col[k + 1]];
                k += 2;
            }
            if k < val.len() {
                s0 += val[k] * x[col[k]];
            }
            *yi = s0 + s1;
        }
    }
}
