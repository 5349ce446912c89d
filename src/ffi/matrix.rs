//! Exports for the matrix calculus of tutorial §7: vec, Kronecker product and
//! the transposition permutation, on caller-sized row-major arrays. These take
//! sizes, so their output may not overlap an input (INVALID_ARGUMENT if it does).

use super::guard::{guard, input, output, required};
use super::status::rigid_status;
use super::status::rigid_status::*;

/// Largest number of entries of any matrix these functions write (2²⁴).
///
/// \ingroup matrix
pub const RIGID_MAX_MATRIX_ENTRIES: usize = 1 << 24;

fn entries(dims: &[usize]) -> Result<usize, rigid_status> {
    dims.iter()
        .try_fold(1usize, |acc, &d| if d == 0 { None } else { acc.checked_mul(d) })
        .filter(|&n| n <= RIGID_MAX_MATRIX_ENTRIES)
        .ok_or(RIGID_STATUS_INVALID_ARGUMENT)
}

fn disjoint(a: *const f64, na: usize, b: *const f64, nb: usize) -> Result<(), rigid_status> {
    let (a0, b0) = (a as usize, b as usize);
    let (a1, b1) = (a0 + na * 8, b0 + nb * 8);
    if a1 <= b0 || b1 <= a0 { Ok(()) } else { Err(RIGID_STATUS_INVALID_ARGUMENT) }
}

fn all_finite(p: *const f64, n: usize) -> Result<(), rigid_status> {
    for i in 0..n {
        if !input!(p.add(i).read_unaligned()).is_finite() {
            return Err(RIGID_STATUS_NON_FINITE);
        }
    }
    Ok(())
}

/// `out` (rows·cols) = vec(M), the columns of the row-major `rows`×`cols` `m`
/// stacked (tutorial eq. 7.1). Statuses: OK, NULL_ARGUMENT, NON_FINITE,
/// INVALID_ARGUMENT (a zero size, more than 2²⁴ entries, `out` overlapping `m`).
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_vec(m: *const f64, rows: usize, cols: usize, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        if m.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        let n = entries(&[rows, cols])?;
        disjoint(m, n, out, n)?;
        all_finite(m, n)?;
        for c in 0..cols {
            for r in 0..rows {
                // SAFETY: pointers NULL (rejected) or valid (ffi contract 1); the inputs are copied before the write (2).
                unsafe { out.add(c * rows + r).write_unaligned(m.add(r * cols + c).read_unaligned()) };
            }
        }
        Ok(())
    })
}

/// `out` ((ra·rb)×(ca·cb), row-major) = A ⊗ B for row-major A (ra×ca) and B
/// (rb×cb) (tutorial eq. 7.2). Statuses: OK, NULL_ARGUMENT, NON_FINITE, INVALID_ARGUMENT,
/// NOT_REPRESENTABLE.
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_kronecker(
    a: *const f64,
    ra: usize,
    ca: usize,
    b: *const f64,
    rb: usize,
    cb: usize,
    out: *mut f64,
) -> rigid_status {
    guard(|| {
        required(out)?;
        if a.is_null() || b.is_null() {
            return Err(RIGID_STATUS_NULL_ARGUMENT);
        }
        let (na, nb, n) = (entries(&[ra, ca])?, entries(&[rb, cb])?, entries(&[ra, ca, rb, cb])?);
        disjoint(a, na, out, n)?;
        disjoint(b, nb, out, n)?;
        all_finite(a, na)?;
        all_finite(b, nb)?;
        // The largest product is that of the largest magnitudes.
        let max_abs =
            |p: *const f64, n: usize| (0..n).fold(0.0f64, |m, i| m.max(input!(p.add(i).read_unaligned()).abs()));
        if !(max_abs(a, na) * max_abs(b, nb)).is_finite() {
            return Err(RIGID_STATUS_NOT_REPRESENTABLE);
        }
        let cols = ca * cb;
        for i in 0..ra {
            for j in 0..ca {
                let aij = input!(a.add(i * ca + j).read_unaligned());
                for k in 0..rb {
                    for l in 0..cb {
                        let v = aij * input!(b.add(k * cb + l).read_unaligned());
                        output!(out.add((i * rb + k) * cols + j * cb + l).write_unaligned(v));
                    }
                }
            }
        }
        Ok(())
    })
}

/// `out` ((mn)×(mn), row-major) = T(m,n), the permutation with vec(Aᵀ) =
/// T(m,n)·vec(A) for any m×n A (tutorial eq. 7.3). Statuses: OK, NULL_ARGUMENT,
/// INVALID_ARGUMENT (a zero size or more than 2²⁴ entries).
///
/// \ingroup matrix
#[must_use]
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rigid_transposition_permutation(m: usize, n: usize, out: *mut f64) -> rigid_status {
    guard(|| {
        required(out)?;
        let k = entries(&[m, n])?;
        entries(&[k, k])?;
        for i in 0..k * k {
            output!(out.add(i).write_unaligned(0.0));
        }
        for r in 0..m {
            for c in 0..n {
                output!(out.add((r * n + c) * k + c * m + r).write_unaligned(1.0));
            }
        }
        Ok(())
    })
}
