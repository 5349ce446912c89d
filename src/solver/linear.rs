//! The normal equations of the solver: the unknowns of the free variables,
//! the pattern of the lower triangle of H in compressed columns, built once
//! per solve from the pairs of variables the factors join, and its Cholesky
//! factorization on a fill-reducing ordering of the variables' blocks (the
//! exact minimum degree up to 64 blocks, AMD above), the symbolic analysis
//! once per pattern: by variable blocks below [`BLOCKS_MAX`]
//! unknowns, faer's supernodal one above.
#![forbid(unsafe_code)]

use super::blocks::{BlockCholesky, Pattern};
use super::factor::Variables;
use super::schur::Schur;
use crate::se3::Mat6;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    CholeskySymbolicParams, LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::linalg::{SupernodalThreshold, amd};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, Par, Side};
use nalgebra::DMatrix;
use std::sync::OnceLock;

/// Systems below this many unknowns are factored by variable blocks (one
/// dense panel per variable's block column), above it by faer's
/// supernodes.
pub const BLOCKS_MAX: usize = 300;

/// Block graphs of at most this many blocks are ordered by [`min_degree`]
/// (one 64-bit word per block's neighbours).
const MIN_DEGREE_MAX: usize = 64;

/// The exact minimum-degree elimination order of a graph of at most 64
/// vertices, `adjacency[v]` the bit set of v's neighbours (v's own bit
/// clear; overwritten): each step eliminates the remaining vertex of
/// fewest remaining neighbours (the lowest index among equals) and joins
/// its neighbours into a clique, the fill its elimination makes. On the
/// few dozen blocks of a small problem the exact degrees cost less than
/// AMD's approximate ones take to set up.
fn min_degree(adjacency: &mut [u64]) -> Vec<usize> {
    let n = adjacency.len();
    debug_assert!(n <= MIN_DEGREE_MAX);
    let mut remaining = if n == 64 { u64::MAX } else { (1u64 << n) - 1 };
    let mut order = Vec::with_capacity(n);
    while remaining != 0 {
        let (mut best, mut fewest) = (0, u32::MAX);
        let mut m = remaining;
        while m != 0 {
            let v = m.trailing_zeros() as usize;
            m &= m - 1;
            let degree = (adjacency[v] & remaining).count_ones();
            if degree < fewest {
                (best, fewest) = (v, degree);
            }
        }
        remaining &= !(1u64 << best);
        let clique = adjacency[best] & remaining;
        let mut m = clique;
        while m != 0 {
            let u = m.trailing_zeros() as usize;
            m &= m - 1;
            adjacency[u] |= clique & !(1u64 << u);
        }
        order.push(best);
    }
    order
}

/// The pairs of a factor's variable slots, in the order of
/// [`Layout::new`]'s offsets: factor k's pair i is entry `k·3 + i`.
pub const SLOT_PAIRS: [(usize, usize); 3] = [(0, 1), (0, 2), (1, 2)];

/// The unknowns of a problem and the pattern of the lower triangle of H in
/// compressed columns: free variable k owns columns `column[k]..+dims[k]`;
/// the column of its local index j holds its own rows j.. first, then the
/// rows of each neighbour of higher index, in order.
pub(super) struct Layout {
    pub column: Vec<Option<usize>>,
    pub dims: Vec<usize>,
    pub dim: usize,
    /// H's lower triangle in compressed columns: each column's entries
    /// start at `col_ptr`, their rows in `row_idx` (32 bits: half the
    /// memory of a bundle adjustment's pattern).
    col_ptr: Vec<usize>,
    row_idx: Vec<u32>,
    /// The entry of each diagonal element of H.
    diag: Vec<usize>,
    /// Per factor and slot pair ([`SLOT_PAIRS`]; used when both its
    /// variables are free): the offset of the higher one's rows in the
    /// lower one's columns, after its own rows.
    offsets: Vec<u32>,
    /// Per variable: its free neighbours of higher index, ascending, and
    /// where each one's rows start after its own in its columns.
    /// (Compressed: variable v's at `nb_ptr[v]..nb_ptr[v + 1]`.)
    nb_ptr: Vec<usize>,
    neighbours: Vec<u32>,
    starts: Vec<u32>,
    /// The free variables, in column order.
    pub free: Vec<usize>,
    /// The pattern of the lower triangle of H by blocks, over the indices
    /// of `free`: the graph a fill-reducing ordering works on.
    blocks: SymbolicSparseColMat<usize>,
    /// Its fill-reducing ordering, once computed ([`Layout::block_ordering`]).
    order: OnceLock<Vec<usize>>,
}

impl Layout {
    /// The layout of variables of dimensions `dims` (each at most 6), the
    /// `fixed` ones left out, joined by factors of the variables `factors`
    /// (each factor's slots, unused ones None).
    pub fn new(dims: Vec<usize>, fixed: &[bool], factors: &[Variables]) -> Layout {
        let n = dims.len();
        let mut column = vec![None; n];
        let mut dim = 0;
        for k in 0..n {
            if !fixed[k] {
                column[k] = Some(dim);
                dim += dims[k];
            }
        }
        let pair = |vars: &Variables, (s, t): (usize, usize)| match (vars[s], vars[t]) {
            (Some(a), Some(b)) if column[a].is_some() && column[b].is_some() => Some((a.min(b), a.max(b))),
            _ => None,
        };
        let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n];
        for vars in factors {
            for (lo, hi) in SLOT_PAIRS.iter().filter_map(|&st| pair(vars, st)) {
                neighbours[lo].push(hi);
            }
        }
        for v in &mut neighbours {
            v.sort_unstable();
            v.dedup();
        }
        // Flat: lo's neighbours at nb_ptr[lo]..nb_ptr[lo + 1], and where
        // each one's rows start after lo's own.
        let mut nb_ptr = Vec::with_capacity(n + 1);
        nb_ptr.push(0);
        for v in &neighbours {
            nb_ptr.push(nb_ptr[nb_ptr.len() - 1] + v.len());
        }
        let flat: Vec<u32> = neighbours.iter().flatten().map(|&v| v as u32).collect();
        let mut starts = Vec::with_capacity(flat.len());
        for v in &neighbours {
            let mut acc = 0u32;
            for &hi in v {
                starts.push(acc);
                acc += dims[hi] as u32;
            }
        }
        let start_of = |lo: usize, hi: usize| {
            let span = nb_ptr[lo]..nb_ptr[lo + 1];
            flat[span.clone()].binary_search(&(hi as u32)).map_or(0, |i| starts[span.start + i])
        };
        let offsets = factors
            .iter()
            .flat_map(|vars| SLOT_PAIRS.map(|st| pair(vars, st)))
            .map(|p| p.map_or(0, |(lo, hi)| start_of(lo, hi)))
            .collect();
        let mut col_ptr = Vec::with_capacity(dim + 1);
        let entries: usize = (0..n)
            .filter(|&k| column[k].is_some())
            .map(|k| dims[k] * (dims[k] + 1) / 2 + dims[k] * neighbours[k].iter().map(|&hi| dims[hi]).sum::<usize>())
            .sum();
        let mut row_idx = Vec::with_capacity(entries);
        let mut diag = Vec::with_capacity(dim);
        // The rows of k's neighbours, the same in each of k's columns.
        let mut below = Vec::new();
        col_ptr.push(0);
        for k in 0..n {
            let Some(c0) = column[k] else { continue };
            below.clear();
            for &hi in &neighbours[k] {
                let r0 = column[hi].unwrap_or(0);
                below.extend((r0..r0 + dims[hi]).map(|r| r as u32));
            }
            for j in 0..dims[k] {
                diag.push(row_idx.len());
                row_idx.extend((c0 + j..c0 + dims[k]).map(|r| r as u32));
                row_idx.extend_from_slice(&below);
                col_ptr.push(row_idx.len());
            }
        }
        let free: Vec<usize> = (0..n).filter(|&k| column[k].is_some()).collect();
        let mut block_of = vec![0; n];
        for (b, &k) in free.iter().enumerate() {
            block_of[k] = b;
        }
        let (mut block_ptr, mut block_rows) = (vec![0], Vec::new());
        for &k in &free {
            block_rows.push(block_of[k]);
            block_rows.extend(neighbours[k].iter().map(|&hi| block_of[hi]));
            block_ptr.push(block_rows.len());
        }
        let blocks = SymbolicSparseColMat::new_checked(free.len(), free.len(), block_ptr, None, block_rows);
        let neighbours = flat;
        let order = OnceLock::new();
        Layout { column, dims, dim, col_ptr, row_idx, diag, offsets, nb_ptr, neighbours, starts, free, blocks, order }
    }

    /// Takes `other`'s block ordering when it has one and the same free
    /// variables joined the same way (the chordal start's layout of a pose
    /// graph and the problem's: one ordering for both).
    pub fn adopt_ordering(&self, other: &Layout) {
        if let Some(order) = other.order.get()
            && self.free == other.free
            && self.blocks.col_ptr() == other.blocks.col_ptr()
            && self.blocks.row_idx() == other.blocks.row_idx()
        {
            let _ = self.order.set(order.clone());
        }
    }

    /// Zeroed entries of H's lower triangle, and of g.
    pub fn zeros(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0; self.row_idx.len()], vec![0.0; self.dim])
    }

    /// The fill-reducing ordering of the free variables on the graph of
    /// the blocks (a variable's unknowns stay together, and the graph is
    /// up to 36 times smaller than the scalar one), as indices of `free`:
    /// the exact minimum degree up to [`MIN_DEGREE_MAX`] blocks
    /// ([`min_degree`]), AMD above; None when its memory cannot be had.
    fn block_ordering(&self) -> Option<Vec<usize>> {
        if let Some(order) = self.order.get() {
            return Some(order.clone());
        }
        let nb = self.free.len();
        let order = if nb <= MIN_DEGREE_MAX {
            let mut adjacency = [0u64; MIN_DEGREE_MAX];
            for b in 0..nb {
                for &c in &self.blocks.row_idx()[self.blocks.col_ptr()[b]..self.blocks.col_ptr()[b + 1]] {
                    if c != b {
                        adjacency[b] |= 1 << c;
                        adjacency[c] |= 1 << b;
                    }
                }
            }
            min_degree(&mut adjacency[..nb])
        } else {
            let mut bperm = vec![0; nb];
            let mut bperm_inv = vec![0; nb];
            let nnz = self.blocks.row_idx().len();
            let mut mem = MemBuffer::try_new(amd::order_maybe_unsorted_scratch::<usize>(nb, nnz)).ok()?;
            amd::order_maybe_unsorted(
                &mut bperm,
                &mut bperm_inv,
                self.blocks.as_ref(),
                Default::default(),
                MemStack::new(&mut mem),
            )
            .ok()?;
            bperm
        };
        let _ = self.order.set(order.clone());
        Some(order)
    }

    /// The block ordering as one of the unknowns, each block's unknowns in
    /// order: (forward, inverse).
    fn ordering(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        let mut perm = Vec::with_capacity(self.dim);
        for b in self.block_ordering()? {
            let k = self.free[b];
            let c = self.column[k].unwrap_or(0);
            perm.extend(c..c + self.dims[k]);
        }
        let mut perm_inv = vec![0; self.dim];
        for (new, &old) in perm.iter().enumerate() {
            perm_inv[old] = new;
        }
        Some((perm, perm_inv))
    }

    /// H[v, v] += the lower triangle of `block`'s leading dims[v] square,
    /// for a free `v`.
    pub fn add_diagonal(&self, h: &mut [f64], v: usize, block: &Mat6) {
        self.add_diagonal_with((h, 0), v, |ii, jj| block[(ii, jj)]);
    }

    /// H[v, v](ii, jj) += `block(ii, jj)` for ii ≥ jj, for a free `v`.
    #[inline(always)]
    pub fn add_diagonal_with(&self, (h, at): (&mut [f64], usize), v: usize, block: impl Fn(usize, usize) -> f64) {
        let Some(c) = self.column[v] else { return };
        let d = self.dims[v];
        for jj in 0..d {
            let p = self.col_ptr[c + jj] - at;
            for ii in jj..d {
                h[p + ii - jj] += block(ii, jj);
            }
        }
    }

    /// H[hi, lo] += `block` (rows of `hi`, columns of `lo`), for the pair
    /// `pair` of free variables `lo` < `hi`.
    pub fn add_lower(&self, h: &mut [f64], pair: usize, lo: usize, hi: usize, block: &Mat6) {
        self.add_lower_with((h, 0), pair, lo, hi, |ii, jj| block[(ii, jj)]);
    }

    /// H[hi, lo](ii, jj) += `block(ii, jj)`, for the pair `pair` of free
    /// variables `lo` < `hi`.
    #[inline(always)]
    pub fn add_lower_with(
        &self,
        (h, at): (&mut [f64], usize),
        pair: usize,
        lo: usize,
        hi: usize,
        block: impl Fn(usize, usize) -> f64,
    ) {
        let (Some(clo), Some(_)) = (self.column[lo], self.column[hi]) else { return };
        let (dlo, dhi) = (self.dims[lo], self.dims[hi]);
        for jj in 0..dlo {
            let p = self.col_ptr[clo + jj] + (dlo - jj) + self.offsets[pair] as usize - at;
            for ii in 0..dhi {
                h[p + ii] += block(ii, jj);
            }
        }
    }

    /// The entry of element (r, c) of block H[hi, lo] in the lower
    /// triangle's entries, for free variables `lo` ≤ `hi` that share a
    /// factor (r ≥ c on the diagonal, lo = hi); None when they share none.
    pub fn entry(&self, hi: usize, lo: usize, r: usize, c: usize) -> Option<usize> {
        let clo = self.column[lo]?;
        let col = self.col_ptr[clo + c];
        if hi == lo {
            return Some(col + r - c);
        }
        Some(col + (self.dims[lo] - c) + self.pair_start(lo, hi)? + r)
    }

    /// Where block H[hi, lo]'s rows start in each of lo's columns, after
    /// lo's own rows, for free neighbours `lo` < `hi`: element (r, c) is
    /// entry `col_ptr()[column[lo] + c] + (dims[lo] − c) + start + r`.
    pub fn pair_start(&self, lo: usize, hi: usize) -> Option<usize> {
        let span = self.nb_ptr[lo]..self.nb_ptr[lo + 1];
        let i = self.neighbours[span.clone()].binary_search(&u32::try_from(hi).ok()?).ok()?;
        Some(self.starts[span.start + i] as usize)
    }

    /// Where the blocks of `v`'s higher neighbours start after its own rows
    /// ([`Layout::pair_start`]), in their order.
    pub fn higher_starts(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.starts[self.nb_ptr[v]..self.nb_ptr[v + 1]].iter().map(|&s| s as usize)
    }

    /// Where each column's entries start (and the end), in compressed columns.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// The free neighbours of variable `v` (of higher index), ascending.
    pub fn higher_neighbours(&self, v: usize) -> impl Iterator<Item = usize> + '_ {
        self.neighbours[self.nb_ptr[v]..self.nb_ptr[v + 1]].iter().map(|&hi| hi as usize)
    }

    /// D = diag(H) clamped to [1e-6, 1e32], of the entries `h` of H.
    pub fn damping_diagonal(&self, h: &[f64]) -> Vec<f64> {
        self.diag.iter().map(|&k| h[k].clamp(1e-6, 1e32)).collect()
    }

    /// Whether a diagonal entry of the entries `h` is zero.
    pub fn zero_diagonal(&self, h: &[f64]) -> bool {
        self.diag.iter().any(|&k| h[k] == 0.0)
    }

    /// Adds `dlambda`·D to the diagonal of the entries `a`.
    pub fn damp(&self, a: &mut [f64], d: &[f64], dlambda: f64) {
        if dlambda != 0.0 {
            for (&k, &dk) in self.diag.iter().zip(d) {
                a[k] += dlambda * dk;
            }
        }
    }

    /// H·x from the lower-triangle entries `h`.
    pub fn multiply(&self, h: &[f64], x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.dim];
        let (cp, ri) = (&self.col_ptr, &self.row_idx);
        for c in 0..self.dim {
            // Each column's first entry is its diagonal (`Layout::new`).
            let (span, xc) = (cp[c]..cp[c + 1], x[c]);
            y[c] += h[span.start] * xc;
            let mut sum = 0.0;
            for (&r, &v) in ri[span.start + 1..span.end].iter().zip(&h[span.start + 1..span.end]) {
                let r = r as usize;
                y[r] += v * xc;
                sum += v * x[r];
            }
            y[c] += sum;
        }
        y
    }
}

/// The factorization of a pattern: by variable blocks ([`BlockCholesky`])
/// below [`BLOCKS_MAX`] unknowns, else faer's supernodal one, both on the
/// ordering of the blocks ([`Layout::block_ordering`]); the symbolic analysis once, with the
/// factor's entries and the scratch memory kept for every numeric
/// factorization of the solve.
pub(super) struct Solver {
    kind: Kind,
    /// The numeric factorizations so far, failed ones included.
    pub factorizations: usize,
    /// The factor holds the last call's factorization, which succeeded.
    factored: bool,
}

enum Kind {
    Blocks(Box<BlockCholesky>),
    Sparse(Box<Sparse>),
    Schur(Box<Schur>),
}

pub(super) struct Sparse {
    /// H's pattern in faer's form (its row indices as usize).
    pattern: SymbolicSparseColMat<usize>,
    symbolic: SymbolicCholesky<usize>,
    l: Vec<f64>,
    scratch: MemBuffer,
}

pub(super) enum Factorization<'a> {
    Blocks(&'a mut BlockCholesky),
    /// With the entries of H whose point blocks E the solves read.
    Schur(&'a mut Schur, &'a [f64]),
    Sparse(&'a SymbolicCholesky<usize>, &'a [f64], &'a mut MemBuffer),
}

impl Solver {
    /// None when the symbolic analysis fails (the factor does not fit in
    /// memory). The free variables flagged in `eliminate` (points) are
    /// eliminated by the Schur complement ([`Schur`]).
    pub fn new(layout: &Layout, eliminate: &[bool]) -> Option<Solver> {
        // Rows are 32-bit (never reached: H's pattern would not fit in memory).
        if layout.dim > u32::MAX as usize {
            return None;
        }
        let kind = if let Some(schur) = Schur::new(layout, eliminate) {
            Kind::Schur(Box::new(schur))
        } else if layout.dim < BLOCKS_MAX {
            let order = layout.block_ordering()?;
            let dims: Vec<usize> = layout.free.iter().map(|&k| layout.dims[k]).collect();
            let pattern = Pattern {
                dims: &dims,
                order: &order,
                block_ptr: layout.blocks.col_ptr(),
                block_rows: layout.blocks.row_idx(),
                col_ptr: &layout.col_ptr,
                row_idx: &layout.row_idx,
            };
            Kind::Blocks(Box::new(BlockCholesky::new(&pattern)?))
        } else {
            let (perm, perm_inv) = layout.ordering()?;
            let mut rows = Vec::new();
            rows.try_reserve_exact(layout.row_idx.len()).ok()?;
            rows.extend(layout.row_idx.iter().map(|&r| r as usize));
            let pattern = SymbolicSparseColMat::new_checked(layout.dim, layout.dim, layout.col_ptr.clone(), None, rows);
            let symbolic = factorize_symbolic_cholesky(
                pattern.as_ref(),
                Side::Lower,
                SymmetricOrdering::Custom(PermRef::new_checked(&perm, &perm_inv, layout.dim)),
                CholeskySymbolicParams {
                    supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SUPERNODAL,
                    ..Default::default()
                },
            )
            .ok()?;
            let mut l = Vec::new();
            l.try_reserve_exact(symbolic.len_val()).ok()?;
            l.resize(symbolic.len_val(), 0.0);
            let scratch = MemBuffer::try_new(
                symbolic
                    .factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default())
                    .or(symbolic.solve_in_place_scratch::<f64>(6, Par::Seq)),
            )
            .ok()?;
            Kind::Sparse(Box::new(Sparse { pattern, symbolic, l, scratch }))
        };
        Some(Solver { kind, factorizations: 0, factored: false })
    }

    pub fn factor_entries(&self) -> usize {
        match &self.kind {
            Kind::Blocks(b) => b.len(),
            Kind::Sparse(s) => s.l.len(),
            Kind::Schur(s) => s.len(),
        }
    }

    /// The Cholesky factor of the lower-triangle entries `values`; None when
    /// not positive definite.
    pub fn factor<'a>(&'a mut self, values: &'a [f64]) -> Option<Factorization<'a>> {
        self.factorizations += 1;
        self.factored = match &mut self.kind {
            Kind::Blocks(b) => b.factor(values),
            Kind::Schur(s) => s.factor(values),
            Kind::Sparse(s) => {
                let Sparse { pattern, symbolic, l, scratch } = &mut **s;
                let a = SparseColMatRef::new(pattern.as_ref(), values);
                symbolic
                    .factorize_numeric_llt(
                        l,
                        a,
                        Side::Lower,
                        Default::default(),
                        Par::Seq,
                        MemStack::new(scratch),
                        Default::default(),
                    )
                    .is_ok()
            }
        };
        self.last(values)
    }

    /// [`Solver::factor`] of entries `values` that differ from the last
    /// call's only on the diagonal of variables that are not eliminated:
    /// the Schur complement reuses its S ([`Schur::refactor`]); the other
    /// solvers factor anew.
    pub fn refactor<'a>(&'a mut self, values: &'a [f64]) -> Option<Factorization<'a>> {
        let Kind::Schur(s) = &mut self.kind else { return self.factor(values) };
        self.factorizations += 1;
        self.factored = s.refactor(values);
        self.last(values)
    }

    /// Spreads the Schur complement's assembly over `threads` threads
    /// ([`Schur::set_threads`]); the other solvers use one.
    pub fn set_threads(&mut self, threads: usize) {
        if let Kind::Schur(s) = &mut self.kind {
            s.set_threads(threads);
        }
    }

    /// Solves the Schur complement's reduced system by conjugate gradients
    /// ([`Schur::set_iterative`]); the other solvers are direct.
    pub fn set_iterative(&mut self, iterative: bool) {
        if let Kind::Schur(s) = &mut self.kind {
            s.set_iterative(iterative);
        }
    }

    /// Whether the free variable `v` is eliminated (by the Schur
    /// complement).
    pub fn eliminates(&self, v: usize) -> bool {
        matches!(&self.kind, Kind::Schur(s) if s.eliminates(v))
    }

    /// Whether the last factorization failed on an eliminated point's
    /// block (the reduced system was not reached).
    pub fn points_failed(&self) -> bool {
        matches!(&self.kind, Kind::Schur(s) if !self.factored && !s.assembled())
    }

    /// The factorization of the last call to [`Solver::factor`], with the
    /// entries `values` of the current H (the Schur complement's solves
    /// read its point blocks E there: after a new linearization, the last
    /// factors of S and C with the new E, the inverse of an approximation
    /// of the new H as the old factor is); None when it failed or there
    /// was none.
    pub fn last<'a>(&'a mut self, values: &'a [f64]) -> Option<Factorization<'a>> {
        if !self.factored {
            return None;
        }
        Some(match &mut self.kind {
            Kind::Blocks(b) => Factorization::Blocks(b),
            Kind::Schur(s) => Factorization::Schur(s, values),
            Kind::Sparse(s) => {
                let Sparse { symbolic, l, scratch, .. } = &mut **s;
                Factorization::Sparse(symbolic, l, scratch)
            }
        })
    }
}

impl Factorization<'_> {
    /// The columns of `x` (n x k), each replaced by H⁻¹ times it (not
    /// finite where the solve fails).
    fn solve_in_place(&mut self, x: &mut DMatrix<f64>) {
        match self {
            Factorization::Schur(s, values) => {
                for mut c in x.column_iter_mut() {
                    if !s.solve(values, c.as_mut_slice()) {
                        c.fill(f64::NAN);
                    }
                }
            }
            Factorization::Blocks(b) => {
                for mut c in x.column_iter_mut() {
                    b.solve(c.as_mut_slice());
                }
            }
            Factorization::Sparse(symbolic, l, scratch) => {
                let mut rhs = faer::Mat::from_fn(x.nrows(), x.ncols(), |r, k| x[(r, k)]);
                LltRef::new(symbolic, l).solve_in_place_with_conj(
                    Conj::No,
                    rhs.as_mut(),
                    Par::Seq,
                    MemStack::new(scratch),
                );
                let n = x.nrows();
                x.iter_mut().enumerate().for_each(|(i, v)| *v = rhs[(i % n, i / n)]);
            }
        }
    }

    /// H⁻¹·b; None when the solution is not finite.
    pub fn solve(&mut self, b: &[f64]) -> Option<Vec<f64>> {
        let mut x = DMatrix::from_column_slice(b.len(), 1, b);
        self.solve_in_place(&mut x);
        x.iter().all(|v| v.is_finite()).then(|| x.data.into())
    }

    /// The columns a..a+d of H⁻¹ (n x d).
    pub fn solve_block(&mut self, n: usize, a: usize, d: usize) -> DMatrix<f64> {
        let mut x = DMatrix::from_fn(n, d, |r, k| if r == a + k { 1.0 } else { 0.0 });
        self.solve_in_place(&mut x);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The entries an elimination in `order` adds to the graph `adjacency`,
    /// and whether `order` is a permutation of its vertices.
    fn fill(adjacency: &[u64], order: &[usize]) -> (u32, bool) {
        let mut adj = adjacency.to_vec();
        let (mut remaining, mut added) = (if adj.len() == 64 { u64::MAX } else { (1u64 << adj.len()) - 1 }, 0);
        for &v in order {
            if remaining & (1 << v) == 0 {
                return (added, false);
            }
            remaining &= !(1 << v);
            let clique = adj[v] & remaining;
            for (u, a) in adj.iter_mut().enumerate() {
                if clique & (1 << u) != 0 {
                    added += (clique & !*a & !(1 << u)).count_ones();
                    *a |= clique & !(1 << u);
                }
            }
        }
        (added / 2, remaining == 0 && order.len() == adj.len())
    }

    fn graph(n: usize, edges: impl IntoIterator<Item = (usize, usize)>) -> Vec<u64> {
        let mut adj = vec![0u64; n];
        for (a, b) in edges {
            adj[a] |= 1 << b;
            adj[b] |= 1 << a;
        }
        adj
    }

    #[test]
    fn min_degree_eliminates_a_tree_without_fill() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        for n in [1, 2, 3, 10, 33, 63, 64] {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            let parent = |b: usize| ((state >> 17) as usize).wrapping_mul(b + 7) % b;
            let adj = graph(n, (1..n).map(|b| (parent(b), b)));
            let order = min_degree(&mut adj.clone());
            assert_eq!(fill(&adj, &order), (0, true), "n = {n}");
        }
        // A star: the centre once at most one leaf is left.
        let star = graph(9, (1..9).map(|b| (0, b)));
        assert!(min_degree(&mut star.clone()).iter().position(|&v| v == 0).unwrap() >= 7);
    }

    #[test]
    fn min_degree_fills_grids_about_as_amd() {
        // k x k grids and the 3x3x3 grid of pose3example-grid: the fill of
        // the exact minimum degree within 5 % of faer's AMD on the same graph
        // (less on 6x6 and 7x7, 3 % more on 8x8).
        let grid2 = |k: usize| {
            let e = (0..k * k).flat_map(move |v| {
                let (r, c) = (v / k, v % k);
                [(c + 1 < k).then(|| (v, v + 1)), (r + 1 < k).then(|| (v, v + k))].into_iter().flatten()
            });
            graph(k * k, e)
        };
        let grid3 = graph(
            27,
            (0..27usize).flat_map(|v| {
                let (x, y, z) = (v % 3, v / 3 % 3, v / 9);
                [(x < 2).then(|| (v, v + 1)), (y < 2).then(|| (v, v + 3)), (z < 2).then(|| (v, v + 9))]
                    .into_iter()
                    .flatten()
            }),
        );
        for adj in (2..=8).map(grid2).chain([grid3]) {
            let n = adj.len();
            let (mut ptr, mut rows) = (vec![0], Vec::new());
            for (v, &a) in adj.iter().enumerate() {
                rows.push(v);
                rows.extend((v + 1..n).filter(|&u| a & (1 << u) != 0));
                ptr.push(rows.len());
            }
            let pattern = SymbolicSparseColMat::new_checked(n, n, ptr, None, rows);
            let (mut perm, mut perm_inv) = (vec![0; n], vec![0; n]);
            let mut mem = MemBuffer::new(amd::order_maybe_unsorted_scratch::<usize>(n, pattern.row_idx().len()));
            amd::order_maybe_unsorted(
                &mut perm,
                &mut perm_inv,
                pattern.as_ref(),
                Default::default(),
                MemStack::new(&mut mem),
            )
            .unwrap();
            let (ours, ok) = fill(&adj, &min_degree(&mut adj.clone()));
            assert!(ok);
            let theirs = fill(&adj, &perm).0;
            assert!(20 * ours <= 21 * theirs, "{n} blocks: {ours} against AMD's {theirs}");
        }
    }
}
