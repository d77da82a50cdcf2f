//! Jacobi-preconditioned conjugate gradients (nalgebra has no iterative solvers; the
//! operator here is matrix-free, a closure).

/// Work vectors of [`pcg`]: residual, preconditioned residual, direction, `A p`.
#[derive(Clone, Default)]
pub(crate) struct CgScratch {
    pub(crate) r: Vec<f64>,
    pub(crate) z: Vec<f64>,
    pub(crate) p: Vec<f64>,
    pub(crate) q: Vec<f64>,
}

impl CgScratch {
    pub(crate) fn new(n: usize) -> CgScratch {
        CgScratch {
            r: vec![0.0; n],
            z: vec![0.0; n],
            p: vec![0.0; n],
            q: vec![0.0; n],
        }
    }
}

/// Solves `A x = b` for a symmetric positive definite operator `apply(x, out): out = A x`
/// with the preconditioner `diag(A)`, to `|r|_D^-1 <= tol |b|_D^-1`. `x` holds the initial
/// guess on entry. Returns the iteration count.
pub(crate) fn pcg(
    mut apply: impl FnMut(&[f64], &mut [f64]),
    diag: &[f64],
    b: &[f64],
    x: &mut [f64],
    tol: f64,
    maxit: usize,
    w: &mut CgScratch,
) -> Result<usize, String> {
    let n = b.len();
    let CgScratch { r, z, p, q } = w;
    apply(x, q);
    let mut bn = 0.0;
    for i in 0..n {
        r[i] = b[i] - q[i];
        bn += b[i] * b[i] / diag[i];
    }
    if bn == 0.0 {
        x.iter_mut().for_each(|v| *v = 0.0);
        return Ok(0);
    }
    let mut rz = 0.0;
    for i in 0..n {
        z[i] = r[i] / diag[i];
        p[i] = z[i];
        rz += r[i] * z[i];
    }
    let tol2 = tol * tol * bn;
    if rz <= tol2 {
        return Ok(0);
    }
    for it in 1..=maxit {
        apply(p, q);
        let pq: f64 = dot(p, q);
        check_curvature(pq)?;
        let alpha = rz / pq;
        let mut rz_new = 0.0;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
            z[i] = r[i] / diag[i];
            rz_new += r[i] * z[i];
        }
        if rz_new <= tol2 {
            return Ok(it);
        }
        let beta = rz_new / rz;
        rz = rz_new;
        for (pi, zi) in p.iter_mut().zip(z.iter()) {
            *pi = zi + beta * *pi;
        }
    }
    Err(format!(
        "conjugate gradients did not converge in {maxit} iterations"
    ))
}

/// `sum a_i b_i` in index order.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = 0.0;
    for (x, y) in a.iter().zip(b) {
        s += x * y;
    }
    s
}

/// `p.Ap` must be > 0; written `!(pq > 0.0)` so that NaN fails too.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
fn check_curvature(pq: f64) -> Result<(), String> {
    if !(pq > 0.0) {
        return Err(format!(
            "conjugate gradients broke down (p.Ap = {pq:e}): the system is not positive definite"
        ));
    }
    Ok(())
}
