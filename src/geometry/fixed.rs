//! Fixed-size matrices from slices and blocks without nalgebra's iterator
//! constructors (`from_row_slice`, `from_column_slice`, a view's
//! `into_owned`), which the release build (`codegen-units = 1`) leaves out of
//! line in the value functions: one call per read of a pose.

use nalgebra::{ArrayStorage, SMatrix};
use std::ops::Index;

/// The R×C matrix of the first R·C entries of `a`, row-major.
#[inline(always)]
pub(crate) fn from_rows<const R: usize, const C: usize>(a: &[f64]) -> SMatrix<f64, R, C> {
    let a = &a[..R * C];
    let mut m = [[0.0; R]; C];
    for (c, col) in m.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = a[r * C + c];
        }
    }
    SMatrix::from_data(ArrayStorage(m))
}

/// The R×C matrix of the first R·C entries of `a`, column-major.
#[inline(always)]
pub(crate) fn from_cols<const R: usize, const C: usize>(a: &[f64]) -> SMatrix<f64, R, C> {
    let a = &a[..R * C];
    let mut m = [[0.0; R]; C];
    for (c, col) in m.iter_mut().enumerate() {
        col.copy_from_slice(&a[c * R..(c + 1) * R]);
    }
    SMatrix::from_data(ArrayStorage(m))
}

/// The R×C block of `m` whose first entry is `m[(r0, c0)]`.
#[inline(always)]
pub(crate) fn block<const R: usize, const C: usize>(
    m: &impl Index<(usize, usize), Output = f64>,
    r0: usize,
    c0: usize,
) -> SMatrix<f64, R, C> {
    let mut b = [[0.0; R]; C];
    for (c, col) in b.iter_mut().enumerate() {
        for (r, v) in col.iter_mut().enumerate() {
            *v = m[(r0 + r, c0 + c)];
        }
    }
    SMatrix::from_data(ArrayStorage(b))
}

/// Column `c` of a matrix with R rows.
#[inline(always)]
pub(crate) fn column<const R: usize>(m: &impl Index<(usize, usize), Output = f64>, c: usize) -> SMatrix<f64, R, 1> {
    block::<R, 1>(m, 0, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_nalgebras_constructors() {
        let a: Vec<f64> = (0..24).map(|k| f64::from(k) * 0.5 - 3.0).collect();
        assert_eq!(from_rows::<4, 6>(&a), SMatrix::<f64, 4, 6>::from_row_slice(&a));
        assert_eq!(from_cols::<4, 6>(&a), SMatrix::<f64, 4, 6>::from_column_slice(&a));
        let m = SMatrix::<f64, 4, 6>::from_row_slice(&a);
        assert_eq!(block::<2, 3>(&m, 1, 2), m.fixed_view::<2, 3>(1, 2).into_owned());
    }
}
