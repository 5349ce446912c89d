//! A Cholesky factorization LLᵀ = PAPᵀ by variable blocks, for the small
//! and mid-sized systems of the solver: P orders whole blocks (a variable's
//! unknowns stay together), and each block column of L is one dense panel,
//! its diagonal block on top and the blocks of its rows below, so every
//! operation is a small dense kernel and the pattern's symbolic analysis is
//! done once, on the graph of the blocks. Left-looking: block column j
//! gathers the updates of the columns k < j that reach row j, then factors
//! its diagonal block and solves its rows.
#![forbid(unsafe_code)]

/// The symbolic and numeric factor of one pattern.
pub(super) struct BlockCholesky {
    /// Per elimination position: the block's dimension and its first
    /// unknown in the caller's order.
    dims: Vec<usize>,
    first: Vec<usize>,
    /// Per position: its first unknown in elimination order.
    ys: Vec<usize>,
    /// The row blocks of position j (positions > j, ascending):
    /// `rows[rows_ptr[j]..rows_ptr[j + 1]]`, each at row `offset` of j's
    /// panel (the diagonal block occupies rows 0..dims[j]).
    rows_ptr: Vec<usize>,
    rows: Vec<usize>,
    offset: Vec<usize>,
    /// Panel j: `height[j]` x dims[j], column-major, at `l[panel[j]..]`.
    panel: Vec<usize>,
    height: Vec<usize>,
    /// The columns k < j whose panel has a row block j: (k, the index of
    /// that row block in k's list), `users[users_ptr[j]..users_ptr[j + 1]]`.
    users_ptr: Vec<usize>,
    users: Vec<(usize, usize)>,
    /// Where each entry of the input's lower-triangle pattern goes in `l`.
    scatter: Vec<u32>,
    l: Vec<f64>,
    /// Per position: the row of that block in the panel being factored.
    at: Vec<usize>,
    /// The right-hand side in elimination order.
    y: Vec<f64>,
    /// Scratch: the largest panel.
    w: Vec<f64>,
    /// Scratch: a block's diagonal before its updates.
    diagonal: Vec<f64>,
}

/// A pivot at most this fraction of its diagonal entry in A is taken as
/// zero: its column is a combination of the others to within rounding
/// (a singular matrix's pivots are the rounding errors of the others,
/// of either sign).
const PIVOT: f64 = 1e-13;

/// The input of [`BlockCholesky::new`]: blocks of `dims` unknowns
/// (consecutive in the caller's order), the elimination order `order` of
/// the blocks, the pattern of the blocks (compressed columns; either
/// triangle, the diagonal optional) and the caller's lower-triangle pattern
/// of the unknowns in compressed columns.
pub(super) struct Pattern<'a> {
    pub dims: &'a [usize],
    pub order: &'a [usize],
    pub block_ptr: &'a [usize],
    pub block_rows: &'a [usize],
    pub col_ptr: &'a [usize],
    pub row_idx: &'a [u32],
}

impl BlockCholesky {
    /// The symbolic analysis: the elimination tree of the blocks and the
    /// structure of every block column of L. None when the factor's memory
    /// cannot be had.
    pub fn new(p: &Pattern) -> Option<BlockCholesky> {
        let nb = p.dims.len();
        let mut pos = vec![0; nb];
        for (j, &b) in p.order.iter().enumerate() {
            pos[b] = j;
        }
        let dims: Vec<usize> = p.order.iter().map(|&b| p.dims[b]).collect();
        let mut start = Vec::with_capacity(nb);
        let mut acc = 0;
        for &d in p.dims {
            start.push(acc);
            acc += d;
        }
        let first: Vec<usize> = p.order.iter().map(|&b| start[b]).collect();
        let ys: Vec<usize> = dims.iter().scan(0, |acc, &d| Some(std::mem::replace(acc, *acc + d))).collect();
        // The lower structure of A by positions.
        let mut lower: Vec<Vec<usize>> = vec![Vec::new(); nb];
        for b in 0..nb {
            for &c in &p.block_rows[p.block_ptr[b]..p.block_ptr[b + 1]] {
                let (lo, hi) = (pos[b].min(pos[c]), pos[b].max(pos[c]));
                if lo != hi {
                    lower[lo].push(hi);
                }
            }
        }
        // struct(j) = A's rows of j ∪ the structs of j's children, minus j;
        // parent(j) = its smallest row.
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); nb];
        let mut mark = vec![usize::MAX; nb];
        let (mut rows_ptr, mut rows) = (vec![0], Vec::new());
        for j in 0..nb {
            let begin = rows.len();
            mark[j] = j;
            for &q in &lower[j] {
                if mark[q] != j {
                    mark[q] = j;
                    rows.push(q);
                }
            }
            for &c in &children[j] {
                for i in rows_ptr[c]..rows_ptr[c + 1] {
                    let q = rows[i];
                    if mark[q] != j {
                        mark[q] = j;
                        rows.push(q);
                    }
                }
            }
            rows[begin..].sort_unstable();
            if let Some(&parent) = rows.get(begin) {
                children[parent].push(j);
            }
            rows_ptr.push(rows.len());
        }
        let (mut panel, mut height, mut offset) = (Vec::with_capacity(nb), Vec::with_capacity(nb), Vec::new());
        offset.try_reserve_exact(rows.len()).ok()?;
        let (mut len, mut widest) = (0usize, 0);
        for j in 0..nb {
            let mut h = dims[j];
            for &q in &rows[rows_ptr[j]..rows_ptr[j + 1]] {
                offset.push(h);
                h += dims[q];
            }
            panel.push(len);
            height.push(h);
            len = len.checked_add(h.checked_mul(dims[j])?)?;
            widest = widest.max(h * dims.iter().max().copied().unwrap_or(0));
        }
        let mut count = vec![0usize; nb + 1];
        for &q in &rows {
            count[q + 1] += 1;
        }
        for j in 0..nb {
            count[j + 1] += count[j];
        }
        let users_ptr = count.clone();
        let mut users = vec![(0, 0); rows.len()];
        for k in 0..nb {
            for (i, &q) in rows.iter().enumerate().take(rows_ptr[k + 1]).skip(rows_ptr[k]) {
                users[count[q]] = (k, i);
                count[q] += 1;
            }
        }
        // Where each input entry (r, c), r ≥ c, lands in L.
        let mut block_of = Vec::with_capacity(acc);
        for (b, &d) in p.dims.iter().enumerate() {
            block_of.extend(std::iter::repeat_n(b, d));
        }
        // L's entries are indexed in 32 bits (a system of fewer than
        // BLOCKS_MAX unknowns has far fewer).
        u32::try_from(len).ok()?;
        let mut scatter = Vec::new();
        scatter.try_reserve_exact(p.row_idx.len()).ok()?;
        // A column's rows come in runs of one block: the run's block of L is
        // found once, and its entries are a linear function of the row there
        // (consecutive rows of one panel column, or in the transposed block,
        // one panel height apart).
        for c in 0..acc {
            let (bc, list) = (block_of[c], &p.row_idx[p.col_ptr[c]..p.col_ptr[c + 1]]);
            let mut i = 0;
            while i < list.len() {
                let r = list[i] as usize;
                let br = block_of[r];
                let (pj, pq) = (pos[bc].min(pos[br]), pos[bc].max(pos[br]));
                let base = if pj == pq {
                    0
                } else {
                    let below = &rows[rows_ptr[pj]..rows_ptr[pj + 1]];
                    offset[rows_ptr[pj] + below.binary_search(&pq).ok()?]
                };
                // In elimination order the entry is (row ≥ column) or its
                // transpose.
                let (first, stride) = if pos[br] >= pos[bc] {
                    (panel[pj] + (c - start[bc]) * height[pj] + base + (r - start[br]), 1)
                } else {
                    (panel[pj] + (r - start[br]) * height[pj] + base + (c - start[bc]), height[pj])
                };
                let rows_of_br = start[br] as u32..(start[br] + p.dims[br]) as u32;
                for &q in list[i..].iter().take_while(|q| rows_of_br.contains(q)) {
                    scatter.push((first + (q as usize - r) * stride) as u32);
                    i += 1;
                }
            }
        }
        let widest_block = dims.iter().max().copied().unwrap_or(0);
        let mut l = Vec::new();
        l.try_reserve_exact(len).ok()?;
        l.resize(len, 0.0);
        Some(BlockCholesky {
            dims,
            first,
            ys,
            rows_ptr,
            rows,
            offset,
            panel,
            height,
            users_ptr,
            users,
            scatter,
            l,
            at: vec![0; nb],
            y: vec![0.0; acc],
            w: vec![0.0; widest],
            diagonal: vec![0.0; widest_block],
        })
    }

    /// The entries of L.
    pub fn len(&self) -> usize {
        self.l.len()
    }

    /// Factors the matrix whose lower-triangle entries (in the pattern
    /// given to [`BlockCholesky::new`]) are `values`; false when it is not
    /// positive definite (a pivot that is not finite, or at most
    /// [`PIVOT`] times its diagonal entry).
    pub fn factor(&mut self, values: &[f64]) -> bool {
        let BlockCholesky {
            dims,
            rows_ptr,
            rows,
            offset,
            panel,
            height,
            users_ptr,
            users,
            scatter,
            l,
            at,
            w,
            diagonal,
            ..
        } = self;
        l.fill(0.0);
        for (&s, &v) in scatter.iter().zip(values) {
            l[s as usize] += v;
        }
        for j in 0..dims.len() {
            let (dj, hj, pj) = (dims[j], height[j], panel[j]);
            // A's diagonal, against which a pivot's cancellation is judged.
            for (c, d) in diagonal[..dj].iter_mut().enumerate() {
                *d = l[pj + c * hj + c];
            }
            at[j] = 0;
            for i in rows_ptr[j]..rows_ptr[j + 1] {
                at[rows[i]] = offset[i];
            }
            // Panel j −= L[rows ≥ j, k] · L[j, k]ᵀ for each k reaching row j:
            // directly where k's rows from j on are the leading rows of
            // panel j, else the product into `w` (contiguous rows), then
            // subtracted block by block at the rows those blocks have in j.
            for &(k, i) in &users[users_ptr[j]..users_ptr[j + 1]] {
                let (dk, hk, pk) = (dims[k], height[k], panel[k]);
                let row_j = offset[i];
                let m = hk - row_j;
                let (before, after) = l.split_at_mut(pj);
                let src = &before[pk..pk + hk * dk];
                let target = &mut after[..hj * dj];
                let direct = (i..rows_ptr[k + 1]).all(|ii| at[rows[ii]] == offset[ii] - row_j);
                let (out, ld) = if direct { (&mut target[..], hj) } else { (&mut w[..m * dj], m) };
                if !direct {
                    out.fill(0.0);
                }
                let sign = if direct { -1.0 } else { 1.0 };
                match dk {
                    6 => update::<6>(out, ld, src, hk, row_j, dj, sign),
                    3 => update::<3>(out, ld, src, hk, row_j, dj, sign),
                    _ => update_any(out, ld, src, hk, row_j, dk, dj, sign),
                }
                if direct {
                    continue;
                }
                for ii in i..rows_ptr[k + 1] {
                    let (q, from, to) = (rows[ii], offset[ii] - row_j, at[rows[ii]]);
                    for c in 0..dj {
                        let out = &mut target[c * hj + to..c * hj + to + dims[q]];
                        for (o, &v) in out.iter_mut().zip(&w[c * m + from..]) {
                            *o -= v;
                        }
                    }
                }
            }
            let target = &mut l[pj..pj + hj * dj];
            // The diagonal block: L_jj L_jjᵀ, in place (lower triangle).
            for c in 0..dj {
                let mut pivot = target[c * hj + c];
                for t in 0..c {
                    pivot -= target[t * hj + c] * target[t * hj + c];
                }
                if !(pivot > PIVOT * diagonal[c] && pivot.is_finite()) {
                    return false;
                }
                let pivot = pivot.sqrt();
                target[c * hj + c] = pivot;
                for r in c + 1..dj {
                    let mut v = target[c * hj + r];
                    for t in 0..c {
                        v -= target[t * hj + r] * target[t * hj + c];
                    }
                    target[c * hj + r] = v / pivot;
                }
            }
            // The rows below: X L_jjᵀ = B, column by column.
            for c in 0..dj {
                let pivot = target[c * hj + c];
                for t in 0..c {
                    let f = target[t * hj + c];
                    let (left, right) = target.split_at_mut(c * hj);
                    for (o, &s) in right[dj..hj].iter_mut().zip(&left[t * hj + dj..t * hj + hj]) {
                        *o -= s * f;
                    }
                }
                for o in &mut target[c * hj + dj..c * hj + hj] {
                    *o /= pivot;
                }
            }
        }
        true
    }

    /// x = A⁻¹x with the last successful factorization, in place.
    pub fn solve(&mut self, x: &mut [f64]) {
        let BlockCholesky { dims, first, ys, rows_ptr, rows, offset, panel, height, l, y, w, .. } = self;
        for j in 0..dims.len() {
            y[ys[j]..ys[j] + dims[j]].copy_from_slice(&x[first[j]..first[j] + dims[j]]);
        }
        // Forward: L y' = y.
        for j in 0..dims.len() {
            let (dj, hj, pj, yj) = (dims[j], height[j], panel[j], ys[j]);
            let lj = &l[pj..pj + hj * dj];
            for c in 0..dj {
                let mut v = y[yj + c];
                for t in 0..c {
                    v -= lj[t * hj + c] * y[yj + t];
                }
                y[yj + c] = v / lj[c * hj + c];
            }
            let m = hj - dj;
            let w = &mut w[..m];
            match dj {
                6 => below::<6>(w, lj, hj, &y[yj..yj + 6]),
                3 => below::<3>(w, lj, hj, &y[yj..yj + 3]),
                _ => {
                    w.fill(0.0);
                    for c in 0..dj {
                        let f = y[yj + c];
                        for (o, &v) in w.iter_mut().zip(&lj[c * hj + dj..c * hj + hj]) {
                            *o += v * f;
                        }
                    }
                }
            }
            for i in rows_ptr[j]..rows_ptr[j + 1] {
                let (q, o) = (rows[i], offset[i] - dj);
                for (t, &v) in y[ys[q]..ys[q] + dims[q]].iter_mut().zip(&w[o..]) {
                    *t -= v;
                }
            }
        }
        // Backward: Lᵀ x' = y'.
        for j in (0..dims.len()).rev() {
            let (dj, hj, pj, yj) = (dims[j], height[j], panel[j], ys[j]);
            let lj = &l[pj..pj + hj * dj];
            let m = hj - dj;
            let w = &mut w[..m];
            for i in rows_ptr[j]..rows_ptr[j + 1] {
                let (q, o) = (rows[i], offset[i] - dj);
                w[o..o + dims[q]].copy_from_slice(&y[ys[q]..ys[q] + dims[q]]);
            }
            match dj {
                6 => transposed::<6>(&mut y[yj..yj + 6], lj, hj, w),
                3 => transposed::<3>(&mut y[yj..yj + 3], lj, hj, w),
                _ => {
                    for c in 0..dj {
                        let below: f64 = w.iter().zip(&lj[c * hj + dj..c * hj + hj]).map(|(a, b)| a * b).sum();
                        y[yj + c] -= below;
                    }
                }
            }
            for c in (0..dj).rev() {
                let mut v = y[yj + c];
                for r in c + 1..dj {
                    v -= lj[c * hj + r] * y[yj + r];
                }
                y[yj + c] = v / lj[c * hj + c];
            }
        }
        for j in 0..dims.len() {
            x[first[j]..first[j] + dims[j]].copy_from_slice(&y[ys[j]..ys[j] + dims[j]]);
        }
    }
}

/// `out[:, c] += sign · L_k[row_j.., :] · L_k[row_j + c, :]ᵀ` for the dj
/// columns c of one update, `L_k` the hk x DK panel `src`: the DK columns'
/// products summed in registers, one pass over each output column.
fn update<const DK: usize>(out: &mut [f64], ld: usize, src: &[f64], hk: usize, row_j: usize, dj: usize, sign: f64) {
    let m = hk - row_j;
    let cols: [&[f64]; DK] = std::array::from_fn(|t| &src[t * hk + row_j..t * hk + hk]);
    for c in 0..dj {
        let f: [f64; DK] = std::array::from_fn(|t| sign * cols[t][c]);
        let o = &mut out[c * ld..c * ld + m];
        for (r, o) in o.iter_mut().enumerate() {
            let mut s = 0.0;
            for t in 0..DK {
                s += cols[t][r] * f[t];
            }
            *o += s;
        }
    }
}

/// `w = L_j[below the diagonal block, :] · y`, `L_j` the hj x D panel `lj`.
fn below<const D: usize>(w: &mut [f64], lj: &[f64], hj: usize, y: &[f64]) {
    let cols: [&[f64]; D] = std::array::from_fn(|c| &lj[c * hj + D..c * hj + hj]);
    for (r, o) in w.iter_mut().enumerate() {
        let mut s = 0.0;
        for c in 0..D {
            s += cols[c][r] * y[c];
        }
        *o = s;
    }
}

/// `y −= L_j[below the diagonal block, :]ᵀ · w`, `L_j` the hj x D panel
/// `lj`: one pass over the rows, D sums side by side.
fn transposed<const D: usize>(y: &mut [f64], lj: &[f64], hj: usize, w: &[f64]) {
    let cols: [&[f64]; D] = std::array::from_fn(|c| &lj[c * hj + D..c * hj + hj]);
    let mut sums = [0.0; D];
    for (r, &v) in w.iter().enumerate() {
        for c in 0..D {
            sums[c] += cols[c][r] * v;
        }
    }
    for (y, s) in y.iter_mut().zip(sums) {
        *y -= s;
    }
}

/// [`update`] for a panel of any width.
#[allow(clippy::too_many_arguments)]
fn update_any(out: &mut [f64], ld: usize, src: &[f64], hk: usize, row_j: usize, dk: usize, dj: usize, sign: f64) {
    let m = hk - row_j;
    for c in 0..dj {
        let o = &mut out[c * ld..c * ld + m];
        for t in 0..dk {
            let col = &src[t * hk + row_j..t * hk + hk];
            let f = sign * col[c];
            o.iter_mut().zip(col).for_each(|(o, &v)| *o += v * f);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// xorshift64*: uniform in [0, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() * n as f64) as usize
        }
    }

    /// A random symmetric positive definite matrix on a random graph of
    /// blocks, as the solver's layout gives it: the blocks' pattern, the
    /// lower triangle of the unknowns' pattern, its entries, and the dense
    /// matrix.
    struct Case {
        dims: Vec<usize>,
        block_ptr: Vec<usize>,
        block_rows: Vec<usize>,
        col_ptr: Vec<usize>,
        row_idx: Vec<u32>,
        values: Vec<f64>,
        dense: DMatrix<f64>,
    }

    fn case(rng: &mut Rng, nb: usize) -> Case {
        let dims: Vec<usize> = (0..nb).map(|_| [1, 2, 3, 6][rng.below(4)]).collect();
        case_of(rng, dims)
    }

    fn case_of(rng: &mut Rng, dims: Vec<usize>) -> Case {
        let nb = dims.len();
        let mut neighbours: Vec<Vec<usize>> = (0..nb).map(|b| vec![b]).collect();
        for b in 1..nb {
            // A chain keeps it connected; random chords make fill.
            neighbours[b - 1].push(b);
            for _ in 0..2 {
                let a = rng.below(b);
                neighbours[a].push(b);
            }
        }
        for v in &mut neighbours {
            v.sort_unstable();
            v.dedup();
        }
        let start: Vec<usize> = dims.iter().scan(0, |a, &d| Some(std::mem::replace(a, *a + d))).collect();
        let n: usize = dims.iter().sum();
        let mut dense = DMatrix::zeros(n, n);
        for (a, list) in neighbours.iter().enumerate() {
            for &b in list {
                for r in 0..dims[b] {
                    for c in 0..dims[a] {
                        let v = rng.next() - 0.5;
                        dense[(start[b] + r, start[a] + c)] = v;
                        dense[(start[a] + c, start[b] + r)] = v;
                    }
                }
            }
        }
        for i in 0..n {
            dense[(i, i)] = dense.row(i).iter().map(|v| v.abs()).sum::<f64>() + 0.5;
        }
        let (mut col_ptr, mut row_idx, mut values) = (vec![0], Vec::new(), Vec::new());
        for (a, list) in neighbours.iter().enumerate() {
            for c in 0..dims[a] {
                for &b in list {
                    let rows = if b == a { c..dims[a] } else { 0..dims[b] };
                    for r in rows {
                        row_idx.push((start[b] + r) as u32);
                        values.push(dense[(start[b] + r, start[a] + c)]);
                    }
                }
                col_ptr.push(row_idx.len());
            }
        }
        let block_ptr = neighbours.iter().scan(0, |a, v| Some(std::mem::replace(a, *a + v.len()) + v.len())).collect();
        let block_ptr = [vec![0], block_ptr].concat();
        let block_rows = neighbours.concat();
        Case { dims, block_ptr, block_rows, col_ptr, row_idx, values, dense }
    }

    fn factor(c: &Case, order: &[usize]) -> BlockCholesky {
        let p = Pattern {
            dims: &c.dims,
            order,
            block_ptr: &c.block_ptr,
            block_rows: &c.block_rows,
            col_ptr: &c.col_ptr,
            row_idx: &c.row_idx,
        };
        BlockCholesky::new(&p).unwrap()
    }

    #[test]
    fn solves_as_the_dense_cholesky_in_any_block_order() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        for nb in [1, 2, 5, 17, 40] {
            let c = case(&mut rng, nb);
            let n = c.dense.nrows();
            let dense = c.dense.clone().cholesky().unwrap();
            let b = DVector::from_fn(n, |_, _| rng.next() - 0.5);
            let expected = dense.solve(&b);
            let mut shuffled: Vec<usize> = (0..nb).collect();
            for i in (1..nb).rev() {
                shuffled.swap(i, rng.below(i + 1));
            }
            for order in [(0..nb).collect::<Vec<_>>(), (0..nb).rev().collect(), shuffled] {
                let mut f = factor(&c, &order);
                // Twice: the second factorization reuses the buffers.
                for _ in 0..2 {
                    assert!(f.factor(&c.values));
                    let mut x = b.as_slice().to_vec();
                    f.solve(&mut x);
                    let err = (DVector::from_vec(x) - &expected).amax() / expected.amax();
                    assert!(err < 1e-13, "{nb} blocks, order {order:?}: {err:e}");
                }
                // L has the entries of the dense factor's blocks (the
                // panels hold whole blocks, their diagonal's upper part
                // unused).
                assert!(f.len() >= n);
            }
        }
    }

    #[test]
    fn refuses_a_matrix_that_is_not_positive_definite() {
        let mut rng = Rng(7);
        let c = case(&mut rng, 12);
        let order: Vec<usize> = (0..12).collect();
        let mut f = factor(&c, &order);
        for (k, bad) in [(0, -1.0), (3, 0.0), (5, f64::NAN), (1, f64::INFINITY)] {
            let mut values = c.values.clone();
            // The first entry of column k is its diagonal.
            values[c.col_ptr[k]] = bad;
            assert!(!f.factor(&values), "diagonal {bad} at {k}");
        }
        // A positive diagonal, but a tiny first pivot against its nonzero
        // neighbours: indefinite.
        let mut values = c.values.clone();
        values[c.col_ptr[0]] = 1e-9;
        assert!(!f.factor(&values));
        assert!(f.factor(&c.values));
    }

    /// A weighted graph Laplacian ⊗ I₆ on the case's graph (singular: each
    /// component of a constant vector is in its kernel), whatever the sign
    /// its last pivot's rounding takes; and the same plus 10⁻⁶·I, factored.
    #[test]
    fn refuses_a_singular_matrix() {
        let mut rng = Rng(11);
        for nb in [2, 5, 17, 40] {
            let mut c = case_of(&mut rng, vec![6; nb]);
            let n = 6 * nb;
            let mut dense = DMatrix::<f64>::zeros(n, n);
            for a in 0..nb {
                for &b in &c.block_rows[c.block_ptr[a]..c.block_ptr[a + 1]] {
                    if b == a {
                        continue;
                    }
                    let w = 0.1 + 10.0 * rng.next();
                    for i in 0..6 {
                        let (p, q) = (6 * a + i, 6 * b + i);
                        dense[(p, p)] += w;
                        dense[(q, q)] += w;
                        dense[(p, q)] -= w;
                        dense[(q, p)] -= w;
                    }
                }
            }
            let order: Vec<usize> = (0..nb).collect();
            let mut f = factor(&c, &order);
            for shift in [0.0, 1e-6] {
                let mut k = 0;
                for col in 0..n {
                    for &r in &c.row_idx[c.col_ptr[col]..c.col_ptr[col + 1]] {
                        c.values[k] = dense[(r as usize, col)] + if r as usize == col { shift } else { 0.0 };
                        k += 1;
                    }
                }
                assert_eq!(f.factor(&c.values), shift > 0.0, "{nb} blocks, shift {shift}");
            }
        }
    }
}
