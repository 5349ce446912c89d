//! The Schur complement of the points (Triggs, McLauchlan, Hartley,
//! Fitzgibbon, "Bundle adjustment — a modern synthesis", 2000, §6.1): with
//! the unknowns split into the variables that stay (cameras, intrinsics,
//! any pose) and points that share no factor with each other,
//!
//! ```text
//! [B  E] [x_c]   [b_c]        S = B − E C⁻¹ Eᵀ
//! [Eᵀ C] [x_p] = [b_p],       S x_c = b_c − E C⁻¹ b_p
//!                             x_p = C⁻¹ (b_p − Eᵀ x_c)
//! ```
//!
//! where C is block diagonal (one 3x3 block per point), so C⁻¹ is exact
//! and cheap, and S (the reduced camera system) is small: one block per
//! pair of cameras that see a common point. S is factored by the same
//! solver as any system ([`Solver`]).
#![forbid(unsafe_code)]

use super::linear::{Layout, Solver};
use super::threads::{Job, run_all};
use crate::Mat3;

pub(super) struct Schur {
    /// The eliminated points (variable indices) and, per point, its
    /// neighbours (ascending): `kept[kept_ptr[i]..kept_ptr[i + 1]]`.
    points: Vec<usize>,
    kept_ptr: Vec<usize>,
    kept: Vec<usize>,
    /// The full system's columns and every variable's dimension.
    column: Vec<Option<usize>>,
    dims: Vec<usize>,
    /// The reduced system over the variables that stay, and its solver.
    reduced: Layout,
    inner: Solver,
    /// B's entries: (reduced entry, full entry).
    copy: Vec<(usize, usize)>,
    /// B's diagonal entries (reduced entry, full entry), and their values
    /// in the last factorization ([`Schur::refactor`]).
    diagonal: Vec<(usize, usize)>,
    diagonal_values: Vec<f64>,
    /// The diagonal of each point's block in the last factorization.
    point_diagonal: Vec<f64>,
    /// Whether `s` holds the last factorization's S (complete: no point
    /// block failed).
    assembled: bool,
    /// Per (point, neighbour) slot: where the block of the pair starts in
    /// the full layout's columns ([`Layout::pair_start`]).
    e_start: Vec<u32>,
    /// Per point, per pair of its neighbours a < b (in slot order): where
    /// S[b, a] starts in the reduced layout's columns, at
    /// `s_start[pair_ptr[i]..pair_ptr[i + 1]]`.
    pair_ptr: Vec<usize>,
    s_start: Vec<u32>,
    /// The full system's column starts (to read E in H's entries).
    full_cols: Vec<usize>,
    /// Of the last factorization: C⁻¹ per point. F = E·C⁻¹ is not kept:
    /// the solves read E from H and apply C⁻¹.
    cinv: Vec<Mat3>,
    /// The entries of S, and the reduced right-hand side.
    s: Vec<f64>,
    rhs: Vec<f64>,
    /// Per thread of the assembly, its scratch ([`Schur::set_threads`]).
    scratch: Vec<Scratch>,
    /// Whether S x_c = b is solved by conjugate gradients
    /// ([`Schur::set_iterative`]): then `s` holds B alone, `blocks` the
    /// diagonal blocks of S, and `preconditioner` their inverses, one per
    /// variable that stays, at `diagonal_blocks` (its reduced column, its
    /// dimension, where its entries are listed in `block_entries`).
    iterative: bool,
    blocks: Vec<f64>,
    diagonal_blocks: Vec<(usize, usize, usize)>,
    block_entries: Vec<usize>,
    preconditioner: Vec<f64>,
}

/// Below this many points a thread, one thread assembles S.
const POINTS_PER_THREAD: usize = 256;

/// One thread's scratch for the assembly of S.
struct Scratch {
    /// Where each of the current point's slots starts in its rows (and
    /// the end), and where each of its groups starts in its slots (and the
    /// end).
    offsets: Vec<usize>,
    groups: Vec<usize>,
    /// Per row of the current group: its slot and the rows of that slot's
    /// own block from there on.
    columns: Vec<(usize, usize)>,
    /// The current point's E and F (rows x 3, column-major).
    e: Vec<f64>,
    f: Vec<f64>,
    /// Its share of S (empty for the first thread, which adds to S
    /// itself).
    s: Vec<f64>,
}

impl Scratch {
    /// For points of at most `most` neighbours of `rows` rows in all, and
    /// a share of S of `len` entries.
    fn new(most: usize, rows: usize, len: usize) -> Scratch {
        Scratch {
            offsets: vec![0; most + 1],
            groups: Vec::with_capacity(most + 1),
            columns: vec![(0, 0); rows],
            e: vec![0.0; 3 * rows],
            f: vec![0.0; 3 * rows],
            s: vec![0.0; len],
        }
    }
}

/// What the assembly of S reads: the points, their neighbours and where
/// their blocks are (the fields of [`Schur`] of those names).
#[derive(Clone, Copy)]
struct Points<'a> {
    points: &'a [usize],
    kept_ptr: &'a [usize],
    kept: &'a [usize],
    column: &'a [Option<usize>],
    dims: &'a [usize],
    reduced: &'a Layout,
    e_start: &'a [u32],
    pair_ptr: &'a [usize],
    s_start: &'a [u32],
    full_cols: &'a [usize],
    /// Only the blocks of S within a group (the diagonal blocks of the
    /// iterative solve's preconditioner).
    diagonal_only: bool,
}

impl Schur {
    /// The elimination of the free variables flagged in `eliminate` (each
    /// of dimension 3) that share no factor with another eliminated one
    /// (first come, first eliminated); None when there is none, or when
    /// the reduced system's symbolic analysis fails.
    pub fn new(layout: &Layout, eliminate: &[bool]) -> Option<Schur> {
        if !eliminate.contains(&true) {
            return None;
        }
        let n = layout.dims.len();
        let free = |v: usize| layout.column[v].is_some();
        let candidate: Vec<bool> =
            (0..n).map(|v| free(v) && eliminate.get(v) == Some(&true) && layout.dims[v] == 3).collect();
        // The candidates' neighbours, flat: the lower ones (ascending), then
        // the higher ones (ascending), so each list is sorted and distinct.
        let mut adj_ptr = vec![0usize; n + 1];
        for lo in 0..n {
            for hi in layout.higher_neighbours(lo) {
                adj_ptr[lo + 1] += usize::from(candidate[lo]);
                adj_ptr[hi + 1] += usize::from(candidate[hi]);
            }
        }
        for v in 0..n {
            adj_ptr[v + 1] += adj_ptr[v];
        }
        let mut adjacent = vec![0usize; adj_ptr[n]];
        let mut fill = adj_ptr.clone();
        for lo in 0..n {
            for hi in layout.higher_neighbours(lo).filter(|&hi| candidate[hi]) {
                adjacent[fill[hi]] = lo;
                fill[hi] += 1;
            }
        }
        for lo in (0..n).filter(|&v| candidate[v]) {
            for hi in layout.higher_neighbours(lo) {
                adjacent[fill[lo]] = hi;
                fill[lo] += 1;
            }
        }
        let adjacent_of = |v: usize| &adjacent[adj_ptr[v]..adj_ptr[v + 1]];
        let mut eliminated = vec![false; n];
        for v in 0..n {
            if candidate[v] && adjacent_of(v).iter().all(|&u| !eliminated[u]) {
                eliminated[v] = true;
            }
        }
        let points: Vec<usize> = (0..n).filter(|&v| eliminated[v]).collect();
        if points.is_empty() {
            return None;
        }
        let (mut kept_ptr, mut kept) = (vec![0], Vec::new());
        for &p in &points {
            kept.extend_from_slice(adjacent_of(p));
            kept_ptr.push(kept.len());
        }
        // Per variable that stays, the (point, slot) where it is a point's
        // neighbour.
        let mut seen_ptr = vec![0usize; n + 1];
        for &a in &kept {
            seen_ptr[a + 1] += 1;
        }
        for v in 0..n {
            seen_ptr[v + 1] += seen_ptr[v];
        }
        let mut seen = vec![(0usize, 0usize); kept.len()];
        let mut fill = seen_ptr.clone();
        for i in 0..points.len() {
            for (k, &a) in kept[kept_ptr[i]..kept_ptr[i + 1]].iter().enumerate() {
                seen[fill[a]] = (i, k);
                fill[a] += 1;
            }
        }
        let seen_of = |a: usize| &seen[seen_ptr[a]..seen_ptr[a + 1]];
        // The reduced pattern: B's blocks, and every pair of a point's
        // neighbours (the fill of its elimination), distinct by a marker
        // per lower variable; `pairs[pairs_ptr[a]..pairs_ptr[a + 1]]` are
        // a's, ascending.
        let stays = |v: usize| free(v) && !eliminated[v];
        let (mut pairs, mut pairs_ptr, mut mark) = (Vec::new(), vec![0usize; n + 1], vec![usize::MAX; n]);
        for a in 0..n {
            if stays(a) {
                let first = pairs.len();
                let mut add = |b: usize| {
                    if mark[b] != a {
                        mark[b] = a;
                        pairs.push((a, b));
                    }
                };
                layout.higher_neighbours(a).filter(|&hi| !eliminated[hi]).for_each(&mut add);
                for &(i, k) in seen_of(a) {
                    kept[kept_ptr[i] + k + 1..kept_ptr[i + 1]].iter().for_each(|&b| add(b));
                }
                pairs[first..].sort_unstable();
            }
            pairs_ptr[a + 1] = pairs.len();
        }
        let factors: Vec<_> = pairs.iter().map(|&(a, b)| [Some(a), Some(b), None]).collect();
        let fixed: Vec<bool> = (0..n).map(|v| !stays(v)).collect();
        let reduced = Layout::new(layout.dims.clone(), &fixed, &factors);
        let inner = Solver::new(&reduced, &[])?;
        let (mut copy, mut diagonal) = (Vec::new(), Vec::new());
        for v in (0..n).filter(|&v| stays(v)) {
            let d = layout.dims[v];
            for c in 0..d {
                diagonal.push((reduced.entry(v, v, c, c)?, layout.entry(v, v, c, c)?));
                for r in c..d {
                    copy.push((reduced.entry(v, v, r, c)?, layout.entry(v, v, r, c)?));
                }
            }
            for hi in layout.higher_neighbours(v).filter(|&hi| !eliminated[hi]) {
                for c in 0..d {
                    for r in 0..layout.dims[hi] {
                        copy.push((reduced.entry(hi, v, r, c)?, layout.entry(hi, v, r, c)?));
                    }
                }
            }
        }
        // The preconditioner's blocks: runs of variables that stay, follow
        // each other in S's columns and share a factor (a camera's pose
        // and intrinsics), with their entries' places (column-major).
        let (mut diagonal_blocks, mut block_entries) = (Vec::new(), Vec::new());
        let kept_vars: Vec<usize> = (0..n).filter(|&v| stays(v)).collect();
        let mut j = 0;
        while j < kept_vars.len() {
            let mut end = j + 1;
            while end < kept_vars.len() && {
                let (u, v) = (kept_vars[end - 1], kept_vars[end]);
                v == u + 1
                    && reduced.column[v]? == reduced.column[u]? + layout.dims[u]
                    && layout.higher_neighbours(u).any(|w| w == v)
            } {
                end += 1;
            }
            let run = &kept_vars[j..end];
            let d: usize = run.iter().map(|&v| layout.dims[v]).sum();
            diagonal_blocks.push((reduced.column[run[0]]?, d, block_entries.len()));
            // Block coordinate → (variable, its row).
            let at: Vec<(usize, usize)> = run.iter().flat_map(|&v| (0..layout.dims[v]).map(move |r| (v, r))).collect();
            for &(b, c) in &at {
                for &(a, r) in &at {
                    let entry = if (a, r) >= (b, c) { reduced.entry(a, b, r, c) } else { reduced.entry(b, a, c, r) };
                    block_entries.push(entry?);
                }
            }
            j = end;
        }
        // E's blocks: a point's higher neighbours are its own list's tail,
        // in the order of their rows; a lower one's by search.
        let mut e_start = Vec::with_capacity(kept.len());
        for (i, &p) in points.iter().enumerate() {
            let list = &kept[kept_ptr[i]..kept_ptr[i + 1]];
            let lower = list.partition_point(|&a| a < p);
            for &a in &list[..lower] {
                e_start.push(u32::try_from(layout.pair_start(a, p)?).ok()?);
            }
            for start in layout.higher_starts(p) {
                e_start.push(u32::try_from(start).ok()?);
            }
        }
        if e_start.len() != kept.len() {
            return None;
        }
        // S's blocks, per point in slot order (a = slot k, b = slot l > k
        // at k·(2m − k − 1)/2 + l − k − 1 of its m(m − 1)/2), filled per a
        // from the start of each of a's pairs.
        let mut pair_ptr = vec![0usize];
        for i in 0..points.len() {
            let m = kept_ptr[i + 1] - kept_ptr[i];
            pair_ptr.push(pair_ptr[i] + m * m.saturating_sub(1) / 2);
        }
        let mut s_start = vec![0u32; pair_ptr[points.len()]];
        let mut start_of = vec![0u32; n];
        for a in (0..n).filter(|&v| stays(v)) {
            for &(_, b) in &pairs[pairs_ptr[a]..pairs_ptr[a + 1]] {
                start_of[b] = u32::try_from(reduced.pair_start(a, b)?).ok()?;
            }
            for &(i, k) in seen_of(a) {
                let m = kept_ptr[i + 1] - kept_ptr[i];
                let row = pair_ptr[i] + k * (2 * m - k - 1) / 2;
                for (l, &b) in kept[kept_ptr[i] + k + 1..kept_ptr[i + 1]].iter().enumerate() {
                    s_start[row + l] = start_of[b];
                }
            }
        }
        let block = |i: usize| kept[kept_ptr[i]..kept_ptr[i + 1]].iter().map(|&a| 3 * layout.dims[a]).sum::<usize>();
        let widest = (0..points.len()).map(block).max().unwrap_or(0);
        let most = (0..points.len()).map(|i| kept_ptr[i + 1] - kept_ptr[i]).max().unwrap_or(0);
        let (s, rhs) = reduced.zeros();
        Some(Schur {
            cinv: vec![Mat3::zeros(); points.len()],
            diagonal_values: vec![0.0; diagonal.len()],
            diagonal,
            point_diagonal: vec![0.0; 3 * points.len()],
            assembled: false,
            points,
            kept_ptr,
            kept,
            column: layout.column.clone(),
            dims: layout.dims.clone(),
            full_cols: layout.col_ptr().to_vec(),
            reduced,
            inner,
            copy,
            e_start,
            pair_ptr,
            s_start,
            s,
            rhs,
            scratch: vec![Scratch::new(most, widest / 3, 0)],
            iterative: false,
            blocks: Vec::new(),
            preconditioner: vec![0.0; block_entries.len()],
            diagonal_blocks,
            block_entries,
        })
    }

    /// Assembles S over `threads` threads (1 or more), each with its own
    /// share of S, summed after.
    pub fn set_threads(&mut self, threads: usize) {
        let first = &self.scratch[0];
        let (most, rows, len) = (first.offsets.len() - 1, first.columns.len(), self.s.len());
        self.scratch.truncate(threads.max(1));
        while self.scratch.len() < threads {
            self.scratch.push(Scratch::new(most, rows, len));
        }
    }

    /// Solves the reduced system by conjugate gradients preconditioned by
    /// its diagonal blocks (Schur–Jacobi, as Ceres's ITERATIVE_SCHUR),
    /// with products by S formed from B, E and C⁻¹ (S is never assembled),
    /// or (false) by the Cholesky factor of S.
    pub fn set_iterative(&mut self, iterative: bool) {
        self.iterative = iterative;
        self.blocks = if iterative { vec![0.0; self.s.len()] } else { Vec::new() };
        self.assembled = false;
    }

    /// The entries of the last factorization: the reduced system's factor
    /// and C⁻¹.
    pub fn len(&self) -> usize {
        self.inner.factor_entries() + 9 * self.points.len()
    }

    /// Factors the full system of entries `values` (of the layout it was
    /// made for): S, then
    /// its Cholesky factor; false when a point's block or S is not
    /// positive definite.
    pub fn factor(&mut self, values: &[f64]) -> bool {
        let Schur {
            points,
            kept_ptr,
            kept,
            column,
            dims,
            reduced,
            inner,
            copy,
            e_start,
            pair_ptr,
            s_start,
            full_cols,
            cinv,
            s,
            scratch,
            diagonal,
            diagonal_values,
            point_diagonal,
            assembled,
            iterative: self_iterative,
            blocks,
            diagonal_blocks,
            block_entries,
            preconditioner,
            ..
        } = self;
        let iterative = *self_iterative;
        let pattern = Points {
            points,
            kept_ptr,
            kept,
            column,
            dims,
            reduced,
            e_start,
            pair_ptr,
            s_start,
            full_cols,
            diagonal_only: iterative,
        };
        *assembled = false;
        s.fill(0.0);
        for &(to, from) in copy.iter() {
            s[to] = values[from];
        }
        // Iterative: S's diagonal blocks into `blocks`, B stays in `s`.
        if iterative {
            blocks.copy_from_slice(s);
        }
        let s = if iterative { &mut *blocks } else { &mut *s };
        let n = points.len();
        let threads = scratch.len().min(n / POINTS_PER_THREAD).max(1);
        let ok = if threads == 1 {
            pattern.assemble(0..n, values, s, cinv, point_diagonal, &mut scratch[0])
        } else {
            // Points split evenly: thread j takes bounds(j)..bounds(j + 1).
            let bounds = |j: usize| j * n / threads;
            let (mut rest_c, mut rest_d) = (&mut cinv[..], &mut point_diagonal[..]);
            let mut parts = Vec::with_capacity(threads);
            for j in 0..threads {
                let len = bounds(j + 1) - bounds(j);
                let (c, c_rest) = std::mem::take(&mut rest_c).split_at_mut(len);
                let (d, d_rest) = std::mem::take(&mut rest_d).split_at_mut(3 * len);
                (rest_c, rest_d) = (c_rest, d_rest);
                parts.push((bounds(j)..bounds(j + 1), c, d));
            }
            let (first, others) = scratch.split_first_mut().unwrap_or_else(|| unreachable!());
            let mut parts = parts.into_iter();
            let mut jobs: Vec<Job<'_, bool>> = Vec::with_capacity(threads);
            if let Some((range, c, d)) = parts.next() {
                let s = &mut **s;
                jobs.push(Box::new(move || pattern.assemble(range, values, s, c, d, first)));
            }
            for (mine, (range, c, d)) in others.iter_mut().zip(parts) {
                jobs.push(Box::new(move || {
                    let mut share = std::mem::take(&mut mine.s);
                    share.fill(0.0);
                    let ok = pattern.assemble(range, values, &mut share, c, d, mine);
                    mine.s = share;
                    ok
                }));
            }
            let ok = run_all(jobs).into_iter().all(|ok| ok);
            for mine in &scratch[1..threads] {
                s.iter_mut().zip(&mine.s).for_each(|(a, b)| *a += b);
            }
            ok
        };
        if !ok {
            return false;
        }
        for (value, &(_, from)) in diagonal_values.iter_mut().zip(diagonal.iter()) {
            *value = values[from];
        }
        *assembled = true;
        if iterative {
            invert_blocks(blocks, diagonal_blocks, block_entries, preconditioner)
        } else {
            inner.factor(s).is_some()
        }
    }

    /// [`Schur::factor`] of entries `values` that differ from the last
    /// call's only on the diagonal of the variables that stay (a damping
    /// of the reduced system): S changes by the same amounts, and is
    /// factored without being assembled again. Where a point's diagonal
    /// changed, or the last S is not complete, S is assembled anew.
    pub fn refactor(&mut self, values: &[f64]) -> bool {
        let same_points = self.points.iter().enumerate().all(|(i, &p)| {
            let c = self.column[p].unwrap_or(0);
            (0..3).all(|k| values[self.full_cols[c + k]] == self.point_diagonal[3 * i + k])
        });
        if !(self.assembled && same_points) {
            return self.factor(values);
        }
        for (old, &(to, from)) in self.diagonal_values.iter_mut().zip(&self.diagonal) {
            let change = values[from] - *old;
            self.s[to] += change;
            if self.iterative {
                self.blocks[to] += change;
            }
            *old = values[from];
        }
        if self.iterative {
            invert_blocks(&self.blocks, &self.diagonal_blocks, &self.block_entries, &mut self.preconditioner)
        } else {
            self.inner.factor(&self.s).is_some()
        }
    }

    /// Whether the last factorization assembled S (no point block failed).
    pub fn assembled(&self) -> bool {
        self.assembled
    }

    /// Whether variable `v` is eliminated.
    pub fn eliminates(&self, v: usize) -> bool {
        self.points.binary_search(&v).is_ok()
    }

    /// x = H⁻¹x with the last successful factorization (C⁻¹ and S's
    /// factor) and the point blocks E of the entries `values`, in place;
    /// false when the result is not finite.
    pub fn solve(&mut self, values: &[f64], x: &mut [f64]) -> bool {
        let Schur {
            points,
            kept_ptr,
            kept,
            column,
            dims,
            full_cols,
            reduced,
            inner,
            cinv,
            e_start,
            pair_ptr,
            s_start,
            s,
            rhs,
            scratch,
            iterative,
            diagonal_blocks,
            preconditioner,
            ..
        } = self;
        let pattern = Points {
            points,
            kept_ptr,
            kept,
            column,
            dims,
            reduced,
            e_start,
            pair_ptr,
            s_start,
            full_cols,
            diagonal_only: false,
        };
        let e = &mut scratch[0].e;
        for v in 0..dims.len() {
            if let (Some(cf), Some(cr)) = (column[v], reduced.column[v]) {
                rhs[cr..cr + dims[v]].copy_from_slice(&x[cf..cf + dims[v]]);
            }
        }
        let col = |v: usize| column[v].unwrap_or(0);
        let point_rhs = |x: &[f64], p: usize| {
            let c = col(p);
            [x[c], x[c + 1], x[c + 2]]
        };
        let times =
            |m: &Mat3, v: &[f64; 3]| -> [f64; 3] { std::array::from_fn(|k| (0..3).map(|j| m[(k, j)] * v[j]).sum()) };
        // b_c − E (C⁻¹ b_p).
        for (i, &p) in points.iter().enumerate() {
            let w = times(&cinv[i], &point_rhs(x, p));
            let t = pattern.gather_point(values, i, e);
            pattern.sub_e_times(i, (e, t), w, rhs);
        }
        let xc = if *iterative {
            let product = Product { pattern, values, cinv, b: s };
            conjugate_gradients(&product, diagonal_blocks, preconditioner, rhs, e)
        } else {
            inner.last(s).and_then(|mut c| c.solve(rhs))
        };
        let Some(xc) = xc else { return false };
        // x_p = C⁻¹ (b_p − Eᵀ x_c), before x_c overwrites the cameras' b.
        for (i, &p) in points.iter().enumerate() {
            let mut t_p = point_rhs(x, p);
            let t = pattern.gather_point(values, i, e);
            pattern.add_et_times(i, (e, t), &xc, -1.0, &mut t_p);
            let c = col(p);
            x[c..c + 3].copy_from_slice(&times(&cinv[i], &t_p));
        }
        for v in 0..dims.len() {
            if let (Some(cf), Some(cr)) = (column[v], reduced.column[v]) {
                x[cf..cf + dims[v]].copy_from_slice(&xc[cr..cr + dims[v]]);
            }
        }
        x.iter().all(|v| v.is_finite())
    }
}

impl Points<'_> {
    /// E_i = H[kept, p] of point i (t x 3, column-major, t the rows of its
    /// neighbours) into `e`, from whichever triangle holds each block;
    /// returns t.
    fn gather_point(&self, values: &[f64], i: usize, e: &mut [f64]) -> usize {
        let (p, base) = (self.points[i], self.kept_ptr[i]);
        let list = &self.kept[base..self.kept_ptr[i + 1]];
        let t = list.iter().map(|&a| self.dims[a]).sum();
        let col = |v: usize| self.column[v].unwrap_or(0);
        let mut o = 0;
        for (k, &a) in list.iter().enumerate() {
            let (d, start) = (self.dims[a], self.e_start[base + k] as usize);
            gather(values, self.full_cols, (col(a), col(p)), d, start, a < p, (&mut *e, t, o));
            o += d;
        }
        t
    }

    /// y −= E_i·w on the reduced rows of point i's neighbours (E_i of t
    /// rows from [`Points::gather_point`]).
    fn sub_e_times(&self, i: usize, (e, t): (&[f64], usize), w: [f64; 3], y: &mut [f64]) {
        let mut o = 0;
        for &a in &self.kept[self.kept_ptr[i]..self.kept_ptr[i + 1]] {
            let (d, ca) = (self.dims[a], self.reduced.column[a].unwrap_or(0));
            for r in 0..d {
                y[ca + r] -= e[o + r] * w[0] + e[t + o + r] * w[1] + e[2 * t + o + r] * w[2];
            }
            o += d;
        }
    }

    /// out += scale·E_iᵀ·x, neighbour by neighbour, x over the reduced
    /// columns.
    fn add_et_times(&self, i: usize, (e, t): (&[f64], usize), x: &[f64], scale: f64, out: &mut [f64; 3]) {
        let mut o = 0;
        for &a in &self.kept[self.kept_ptr[i]..self.kept_ptr[i + 1]] {
            let (d, ca) = (self.dims[a], self.reduced.column[a].unwrap_or(0));
            for (q, w) in out.iter_mut().enumerate() {
                *w += scale * (0..d).map(|r| e[q * t + o + r] * x[ca + r]).sum::<f64>();
            }
            o += d;
        }
    }

    /// S −= E_i C_i⁻¹ E_iᵀ into `s` for the points i in `range`, with their
    /// C⁻¹ into `cinv` and their blocks' diagonals into `point_diagonal`
    /// (both from the range's start); false when a point's block is not
    /// positive definite.
    fn assemble(
        &self,
        range: std::ops::Range<usize>,
        values: &[f64],
        s: &mut [f64],
        cinv: &mut [Mat3],
        point_diagonal: &mut [f64],
        scratch: &mut Scratch,
    ) -> bool {
        let Points {
            points,
            kept_ptr,
            kept,
            column,
            dims,
            reduced,
            e_start: _,
            pair_ptr,
            s_start,
            full_cols,
            diagonal_only,
        } = *self;
        let Scratch { offsets, groups, columns, e, f, .. } = scratch;
        let reduced_cols = reduced.col_ptr();
        let col = |v: usize| column[v].unwrap_or(0);
        let rcol = |v: usize| reduced.column[v].unwrap_or(0);
        let first = range.start;
        for i in range {
            let (p, local) = (points[i], i - first);
            let cp = col(p);
            let at = |r: usize, q: usize| values[full_cols[cp + q] + r - q];
            point_diagonal[3 * local..3 * local + 3].copy_from_slice(&[at(0, 0), at(1, 1), at(2, 2)]);
            let Some(inverse) = spd_inverse3([at(0, 0), at(1, 0), at(2, 0), at(1, 1), at(2, 1), at(2, 2)]) else {
                return false;
            };
            cinv[local] = inverse;
            let base = kept_ptr[i];
            let list = &kept[base..kept_ptr[i + 1]];
            let m = list.len();
            offsets[0] = 0;
            for (k, &a) in list.iter().enumerate() {
                offsets[k + 1] = offsets[k] + dims[a];
            }
            // E (t x 3, column-major); F = E·C⁻¹.
            let t = self.gather_point(values, i, e);
            let (e, f) = (&mut e[..3 * t], &mut f[..3 * t]);
            for q in 0..3 {
                let (c0, c1, c2) = (inverse[(0, q)], inverse[(1, q)], inverse[(2, q)]);
                for r in 0..t {
                    f[q * t + r] = e[r] * c0 + e[t + r] * c1 + e[2 * t + r] * c2;
                }
            }
            // Groups: runs of neighbours that follow each other in S's
            // columns (a camera's pose and intrinsics), whose rows then
            // follow each other in every column of S (its neighbours are
            // sorted): one block each.
            groups.clear();
            for k in 0..m {
                let joined =
                    k > 0 && list[k] == list[k - 1] + 1 && rcol(list[k]) == rcol(list[k - 1]) + dims[list[k - 1]];
                if !joined {
                    groups.push(k);
                }
            }
            groups.push(m);
            // Slot pair (k, l), k < l: at pair_ptr[i] + k·(2m − k − 1)/2 + l − k − 1.
            let pair_at = |k: usize, l: usize| pair_ptr[i] + k * (2 * m - k - 1) / 2 + l - k - 1;
            // S[b, a] −= F_b·E_aᵀ for the groups a ≤ b.
            for ga in 0..groups.len() - 1 {
                let (ka, ka_end) = (groups[ga], groups[ga + 1]);
                let (oa, da, ra) = (offsets[ka], offsets[ka_end] - offsets[ka], rcol(list[ka]));
                for k in ka..ka_end {
                    for c in offsets[k]..offsets[k + 1] {
                        columns[c - oa] = (k, offsets[k + 1] - c);
                    }
                }
                let ea = [&e[oa..oa + da], &e[t + oa..t + oa + da], &e[2 * t + oa..2 * t + oa + da]];
                let last = if diagonal_only { ga + 1 } else { groups.len() - 1 };
                for gb in ga..last {
                    let (kb, ob) = (groups[gb], offsets[groups[gb]]);
                    let db = offsets[groups[gb + 1]] - ob;
                    let fb = [&f[ob..ob + db], &f[t + ob..t + ob + db], &f[2 * t + ob..2 * t + ob + db]];
                    let diagonal = ga == gb;
                    let columns = &columns[..da];
                    let at = |c: usize| {
                        if diagonal {
                            reduced_cols[ra + c] - c
                        } else {
                            let (k, own) = columns[c];
                            reduced_cols[ra + c] + own + s_start[pair_at(k, kb)] as usize
                        }
                    };
                    match (da, db) {
                        (9, 9) => subtract::<9, 9>(s, at, fb, ea, diagonal),
                        (6, 6) => subtract::<6, 6>(s, at, fb, ea, diagonal),
                        (6, 3) => subtract::<6, 3>(s, at, fb, ea, diagonal),
                        (3, 6) => subtract::<3, 6>(s, at, fb, ea, diagonal),
                        (3, 3) => subtract::<3, 3>(s, at, fb, ea, diagonal),
                        _ => subtract_any(s, at, fb, ea, da, db, diagonal),
                    }
                }
            }
        }
        true
    }
}

/// The inverses of the diagonal blocks (`blocks`: reduced column,
/// dimension d, where its d x d entries' places are in `entries` and its
/// inverse goes in `out`) of the entries `s`; false unless each is positive
/// definite.
fn invert_blocks(s: &[f64], blocks: &[(usize, usize, usize)], entries: &[usize], out: &mut [f64]) -> bool {
    for &(_, d, at) in blocks {
        let m = nalgebra::DMatrix::from_fn(d, d, |r, c| s[entries[at + c * d + r]]);
        let Some(chol) = m.cholesky() else { return false };
        out[at..at + d * d].copy_from_slice(chol.inverse().as_slice());
    }
    true
}

/// What a product by S = B − E C⁻¹ Eᵀ reads: the points' pattern, H's
/// entries `values`, C⁻¹, and B's entries in the reduced layout.
struct Product<'a> {
    pattern: Points<'a>,
    values: &'a [f64],
    cinv: &'a [Mat3],
    b: &'a [f64],
}

impl Product<'_> {
    /// S·x; `e` scratch.
    fn times(&self, x: &[f64], e: &mut [f64]) -> Vec<f64> {
        let Product { pattern, values, cinv, b } = self;
        let mut y = pattern.reduced.multiply(b, x);
        for (i, c) in cinv.iter().enumerate() {
            let t = pattern.gather_point(values, i, e);
            let mut w = [0.0; 3];
            pattern.add_et_times(i, (e, t), x, 1.0, &mut w);
            let w: [f64; 3] = std::array::from_fn(|k| c[(k, 0)] * w[0] + c[(k, 1)] * w[1] + c[(k, 2)] * w[2]);
            pattern.sub_e_times(i, (e, t), w, &mut y);
        }
        y
    }
}

/// The relative residual ‖S x − b‖ / ‖b‖ at which the conjugate gradients
/// stop: an inexact Newton step, as Ceres's ITERATIVE_SCHUR takes (its η
/// is 0.1); the outer method's ratio ρ measures the step it gets. They
/// take at most as many iterations as there are unknowns (the bound of
/// exact arithmetic) and this many more.
const CG_TOLERANCE: f64 = 1e-2;
const CG_SLACK: usize = 10;

/// x with S x = b by conjugate gradients from 0, preconditioned by the
/// inverses of S's diagonal blocks; None when S·p is not positive along a
/// search direction, the result is not finite, or the residual stays above
/// the tolerance.
fn conjugate_gradients(
    s: &Product<'_>,
    blocks: &[(usize, usize, usize)],
    inverses: &[f64],
    b: &[f64],
    e: &mut [f64],
) -> Option<Vec<f64>> {
    let precondition = |r: &[f64]| {
        let mut z = vec![0.0; r.len()];
        for &(c, d, at) in blocks {
            let m = &inverses[at..at + d * d];
            for i in 0..d {
                z[c + i] = (0..d).map(|j| m[j * d + i] * r[c + j]).sum();
            }
        }
        z
    };
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let n = b.len();
    let target = CG_TOLERANCE * dot(b, b).sqrt();
    let (mut x, mut r): (Vec<f64>, Vec<f64>) = (vec![0.0; n], b.to_vec());
    let mut z = precondition(&r);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    for _ in 0..n + CG_SLACK {
        if dot(&r, &r).sqrt() <= target {
            return x.iter().all(|v| v.is_finite()).then_some(x);
        }
        let q = s.times(&p, e);
        let pq = dot(&p, &q);
        if pq.is_nan() || pq <= 0.0 {
            return None;
        }
        let alpha = rz / pq;
        x.iter_mut().zip(&p).for_each(|(x, p)| *x += alpha * p);
        r.iter_mut().zip(&q).for_each(|(r, q)| *r -= alpha * q);
        z = precondition(&r);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        p.iter_mut().zip(&z).for_each(|(p, z)| *p = z + beta * *p);
    }
    None
}

/// E_a = H[a, p] (d x 3) into rows o..o + d of `e` (column-major, ld
/// rows per column), from the entries `values` whose columns start at
/// `cols`: in a's columns when a comes first (`before`), else in p's;
/// `(ca, cp)` their first columns, `start` the pair's rows' start
/// ([`Layout::pair_start`]).
#[inline(always)]
fn gather(
    values: &[f64],
    cols: &[usize],
    at: (usize, usize),
    d: usize,
    start: usize,
    before: bool,
    e: (&mut [f64], usize, usize),
) {
    match d {
        6 => gather_fixed::<6>(values, cols, at, start, before, e),
        3 => gather_fixed::<3>(values, cols, at, start, before, e),
        _ => gather_any(values, cols, at, d, start, before, e),
    }
}

/// [`gather`] for d = D: copies of a known length (inlined, not a call to
/// `memcpy` per column).
#[inline(always)]
fn gather_fixed<const D: usize>(
    values: &[f64],
    cols: &[usize],
    (ca, cp): (usize, usize),
    start: usize,
    before: bool,
    (e, ld, o): (&mut [f64], usize, usize),
) {
    if before {
        for r in 0..D {
            let at = cols[ca + r] + (D - r) + start;
            let from = &values[at..at + 3];
            for q in 0..3 {
                e[q * ld + o + r] = from[q];
            }
        }
    } else {
        for q in 0..3 {
            let at = cols[cp + q] + (3 - q) + start;
            e[q * ld + o..q * ld + o + D].copy_from_slice(&values[at..at + D]);
        }
    }
}

/// [`gather`] for any d.
fn gather_any(
    values: &[f64],
    cols: &[usize],
    (ca, cp): (usize, usize),
    d: usize,
    start: usize,
    before: bool,
    (e, ld, o): (&mut [f64], usize, usize),
) {
    if before {
        for r in 0..d {
            let at = cols[ca + r] + (d - r) + start;
            for q in 0..3 {
                e[q * ld + o + r] = values[at + q];
            }
        }
    } else {
        for q in 0..3 {
            let at = cols[cp + q] + (3 - q) + start;
            e[q * ld + o..q * ld + o + d].copy_from_slice(&values[at..at + d]);
        }
    }
}

/// The inverse of the symmetric 3x3 matrix of lower entries `[c00, c10,
/// c20, c11, c21, c22]` by its cofactors; None unless it is positive
/// definite (positive leading minors) with a finite inverse.
fn spd_inverse3([a, b, c, d, e, f]: [f64; 6]) -> Option<Mat3> {
    let (m00, m01, m02) = (d * f - e * e, c * e - b * f, b * e - c * d);
    let det = a * m00 + b * m01 + c * m02;
    if !(a > 0.0 && a * d - b * b > 0.0 && det > 0.0) {
        return None;
    }
    let (m11, m12, m22) = (a * f - c * c, b * c - a * e, a * d - b * b);
    let inv = Mat3::new(m00, m01, m02, m01, m11, m12, m02, m12, m22) / det;
    inv.iter().all(|v| v.is_finite()).then_some(inv)
}

/// S[b, a] −= F_b·E_aᵀ, F_b (DB x 3) and E_a (DA x 3) by columns, column
/// c of the block at entry `at(c)` + row (rows from c on, on the diagonal).
#[inline(always)]
fn subtract<const DA: usize, const DB: usize>(
    s: &mut [f64],
    at: impl Fn(usize) -> usize,
    fb: [&[f64]; 3],
    ea: [&[f64]; 3],
    diagonal: bool,
) {
    let (f0, f1, f2) = (&fb[0][..DB], &fb[1][..DB], &fb[2][..DB]);
    let (a0, a1, a2) = (&ea[0][..DA], &ea[1][..DA], &ea[2][..DA]);
    for c in 0..DA {
        let (e0, e1, e2) = (a0[c], a1[c], a2[c]);
        let out = &mut s[at(c)..at(c) + DB];
        if diagonal {
            for r in c..DB {
                out[r] -= f0[r] * e0 + f1[r] * e1 + f2[r] * e2;
            }
        } else {
            for (((o, a), b), d) in out.iter_mut().zip(f0).zip(f1).zip(f2) {
                *o -= a * e0 + b * e1 + d * e2;
            }
        }
    }
}

/// [`subtract`] for any dimensions.
fn subtract_any(
    s: &mut [f64],
    at: impl Fn(usize) -> usize,
    fb: [&[f64]; 3],
    ea: [&[f64]; 3],
    da: usize,
    db: usize,
    diagonal: bool,
) {
    let columns = ea[0][..da].iter().zip(&ea[1][..da]).zip(&ea[2][..da]);
    for (c, ((&e0, &e1), &e2)) in columns.enumerate() {
        let first = if diagonal { c } else { 0 };
        let at = at(c);
        let rows = fb[0][first..db].iter().zip(&fb[1][first..db]).zip(&fb[2][first..db]);
        for (o, ((a, b), d)) in s[at + first..at + db].iter_mut().zip(rows) {
            *o -= a * e0 + b * e1 + d * e2;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::se3::Mat6;

    /// The full system's solution and the Schur path's, of a random
    /// diagonally dominant H on the pattern of `factors`.
    fn both(dims: Vec<usize>, fixed: &[bool], factors: &[[Option<usize>; 3]]) -> (Vec<f64>, Vec<f64>, usize) {
        let layout = Layout::new(dims.clone(), fixed, factors);
        let (mut h, _) = layout.zeros();
        let mut seed = 1u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for (k, f) in factors.iter().enumerate() {
            let (a, b) = (f[0].unwrap(), f[1].unwrap());
            let (lo, hi) = (a.min(b), a.max(b));
            let m = Mat6::from_fn(|_, _| next());
            layout.add_lower(&mut h, 3 * k, lo, hi, &m);
        }
        for v in 0..dims.len() {
            layout.add_diagonal(&mut h, v, &(Mat6::identity() * 20.0 + Mat6::from_fn(|r, c| 0.1 * (r + c) as f64)));
        }
        let b: Vec<f64> = (0..layout.dim).map(|_| next()).collect();
        let mut full = Solver::new(&layout, &[]).unwrap();
        let expected = full.factor(&h).unwrap().solve(&b).unwrap();
        let eliminate: Vec<bool> = dims.iter().map(|&d| d == 3).collect();
        let mut schur = Schur::new(&layout, &eliminate).unwrap();
        assert!(schur.factor(&h));
        let mut x = b.clone();
        assert!(schur.solve(&h, &mut x));
        (expected, x, schur.points.len())
    }

    /// A damping of the cameras' diagonal factored from the last S, and a
    /// change of a point's diagonal (assembled anew), solve as a fresh
    /// factorization of the same entries.
    #[test]
    fn refactors_as_a_fresh_factorization() {
        let dims = vec![6, 6, 3, 3, 3, 6];
        let fixed = vec![true, false, false, false, false, false];
        let factors: Vec<_> = [(0, 2), (1, 2), (1, 3), (5, 3), (5, 4), (0, 4), (1, 5)]
            .iter()
            .map(|&(a, b)| [Some(a), Some(b), None])
            .collect();
        let layout = Layout::new(dims.clone(), &fixed, &factors);
        let (mut h, _) = layout.zeros();
        for (k, f) in factors.iter().enumerate() {
            let (a, b) = (f[0].unwrap(), f[1].unwrap());
            let m = Mat6::from_fn(|r, c| ((7 * k + 3 * r + c) % 11) as f64 * 0.1 - 0.5);
            layout.add_lower(&mut h, 3 * k, a.min(b), a.max(b), &m);
        }
        for v in 0..dims.len() {
            layout.add_diagonal(&mut h, v, &(Mat6::identity() * 20.0));
        }
        let b: Vec<f64> = (0..layout.dim).map(|i| (i as f64 * 0.37).sin()).collect();
        let eliminate: Vec<bool> = dims.iter().map(|&d| d == 3).collect();
        let mut schur = Schur::new(&layout, &eliminate).unwrap();
        assert!(schur.factor(&h));
        let mut d = vec![0.0; layout.dim];
        for v in [1, 5] {
            let c = layout.column[v].unwrap();
            d[c..c + 6].iter_mut().enumerate().for_each(|(k, x)| *x = 1.0 + k as f64);
        }
        let point = layout.column[3].unwrap();
        for change in [d.clone(), (0..layout.dim).map(|c| if c == point + 1 { 2.0 } else { 0.0 }).collect()] {
            layout.damp(&mut h, &change, 1.5);
            assert!(schur.refactor(&h));
            let mut x = b.clone();
            assert!(schur.solve(&h, &mut x));
            let mut fresh = Schur::new(&layout, &eliminate).unwrap();
            assert!(fresh.factor(&h));
            let mut y = b.clone();
            assert!(fresh.solve(&h, &mut y));
            let err = x.iter().zip(&y).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(err < 1e-14, "{err:e}");
        }
        // A point block that is not positive definite stops the assembly.
        let c = layout.column[2].unwrap();
        h[layout.col_ptr()[c]] = -1.0;
        assert!(!schur.refactor(&h));
        assert!(!schur.assembled());
    }

    /// The conjugate gradients solve to their tolerance: the full system's
    /// residual (the points' rows are exact) within it of the reduced
    /// right-hand side's norm, and the solution near the direct one.
    #[test]
    fn conjugate_gradients_solve_to_their_tolerance() {
        let dims = vec![6, 3, 6, 3, 6, 3, 3, 3, 3, 3];
        let fixed = vec![true, true, false, false, false, false, false, false, false, false];
        let mut factors = Vec::new();
        for p in 6..10 {
            for c in [0, 2, 4] {
                factors.push([Some(c), Some(p), Some(c + 1)]);
            }
        }
        let layout = Layout::new(dims.clone(), &fixed, &factors);
        let (mut h, _) = layout.zeros();
        let mut seed = 7u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for (k, f) in factors.iter().enumerate() {
            for (pair, (a, b)) in super::super::linear::SLOT_PAIRS.into_iter().enumerate() {
                let (u, v) = (f[a].unwrap(), f[b].unwrap());
                if layout.column[u].is_some() && layout.column[v].is_some() {
                    let m = Mat6::from_fn(|_, _| next());
                    layout.add_lower(&mut h, 3 * k + pair, u.min(v), u.max(v), &m);
                }
            }
        }
        for v in 2..dims.len() {
            layout.add_diagonal(&mut h, v, &(Mat6::identity() * 12.0));
        }
        let b: Vec<f64> = (0..layout.dim).map(|_| next()).collect();
        let eliminate: Vec<bool> = (0..dims.len()).map(|v| v >= 6).collect();
        let mut direct = Schur::new(&layout, &eliminate).unwrap();
        assert!(direct.factor(&h));
        let mut expected = b.clone();
        assert!(direct.solve(&h, &mut expected));
        let mut cg = Schur::new(&layout, &eliminate).unwrap();
        cg.set_iterative(true);
        // Cameras 1 and 2 (pose and intrinsics each): two blocks of 9.
        assert_eq!(cg.diagonal_blocks.iter().map(|b| b.1).collect::<Vec<_>>(), vec![9, 9]);
        assert!(cg.factor(&h));
        let mut x = b.clone();
        assert!(cg.solve(&h, &mut x));
        let hx = layout.multiply(&h, &x);
        let residual = hx.iter().zip(&b).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!(residual <= CG_TOLERANCE * norm(&b) * 2.0, "{residual:e}");
        let error = x.iter().zip(&expected).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
        // Near the direct solution, and not it (an inexact solve).
        assert!(error <= 0.1 * norm(&expected) && error > 1e-12 * norm(&expected), "{error:e}");
        // A damping of the cameras' diagonal: the blocks follow.
        let d = vec![1.0; layout.dim];
        layout.damp(&mut h, &d, 3.0);
        assert!(cg.refactor(&h) && direct.refactor(&h));
        let (mut x, mut y) = (b.clone(), b.clone());
        assert!(cg.solve(&h, &mut x) && direct.solve(&h, &mut y));
        let error = x.iter().zip(&y).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt();
        assert!(error <= 0.1 * norm(&y), "{error:e}");
    }

    #[test]
    fn solves_as_the_full_system() {
        // Poses 0..4 (0 fixed), points 4..10, each point seen by 2-3 poses,
        // plus pose-pose factors.
        let dims = vec![6, 6, 6, 6, 3, 3, 3, 3, 3, 3];
        let mut fixed = vec![false; 10];
        fixed[0] = true;
        let mut factors = vec![[Some(0), Some(1), None], [Some(1), Some(2), None], [Some(2), Some(3), None]];
        for p in 4..10 {
            factors.push([Some(1 + p % 3), Some(p), None]);
            factors.push([Some(p), Some(1 + (p + 1) % 3), None]);
            if p % 2 == 0 {
                factors.push([Some(0), Some(p), None]);
            }
        }
        let cases = [
            (dims, fixed, factors),
            // Two factors on one pair, a fixed point, points before poses.
            (
                vec![6, 6, 3, 3, 3],
                vec![true, false, false, true, false],
                vec![
                    [Some(0), Some(2), None],
                    [Some(1), Some(2), None],
                    [Some(0), Some(2), None],
                    [Some(2), Some(1), None],
                    [Some(1), Some(3), None],
                    [Some(1), Some(4), None],
                ],
            ),
            (
                vec![3, 6, 3, 6],
                vec![false; 4],
                vec![[Some(0), Some(1), None], [Some(3), Some(0), None], [Some(2), Some(3), None]],
            ),
        ];
        for (dims, fixed, factors) in cases {
            let (expected, x, eliminated) = both(dims, &fixed, &factors);
            assert!(eliminated > 0);
            let err = x.iter().zip(&expected).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(err < 1e-13, "{err:e}");
        }
    }
}
