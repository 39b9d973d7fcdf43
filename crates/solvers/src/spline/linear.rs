//! The knot-angle system of one Newton step: tridiagonal in the slot
//! angles, closed by a border for the wrap-around of a closed spline (slot
//! 0) and for σ where it is unknown. Solved by a pivoted tridiagonal LU of
//! the core and a Schur complement of at most 2×2 on the border
//! (bordering); written here because the crates that solve banded systems
//! (faer, nalgebra-sparse) bring a general sparse factorisation for what
//! is 40 lines of LAPACK's `dgttrf`/`dgttrs`.

/// A tridiagonal matrix factorised with partial pivoting (LAPACK
/// `dgttrf`): `dl` the multipliers, `d` and `du`, `du2` the rows of U.
#[derive(Debug, Clone)]
struct TriLu {
    dl: Vec<f64>,
    d: Vec<f64>,
    du: Vec<f64>,
    du2: Vec<f64>,
    swap: Vec<bool>,
}

impl TriLu {
    /// Factorise the matrix with sub-diagonal `sub[i] = A[i+1][i]`,
    /// diagonal `d` and super-diagonal `sup[i] = A[i][i+1]`; `None` if
    /// singular.
    fn new(mut sub: Vec<f64>, mut d: Vec<f64>, mut du: Vec<f64>) -> Option<TriLu> {
        let m = d.len();
        let mut du2 = vec![0.0; m.saturating_sub(2)];
        let mut swap = vec![false; m.saturating_sub(1)];
        for i in 0..m.saturating_sub(1) {
            if d[i].abs() >= sub[i].abs() {
                if d[i] == 0.0 {
                    return None;
                }
                let f = sub[i] / d[i];
                sub[i] = f;
                d[i + 1] -= f * du[i];
            } else {
                let f = d[i] / sub[i];
                d[i] = sub[i];
                sub[i] = f;
                let t = du[i];
                du[i] = d[i + 1];
                d[i + 1] = t - f * d[i + 1];
                if i + 2 < m {
                    du2[i] = du[i + 1];
                    du[i + 1] *= -f;
                }
                swap[i] = true;
            }
        }
        if d.iter().any(|v| !(v.abs() > 0.0) || !v.is_finite()) {
            return None;
        }
        Some(TriLu { dl: sub, d, du, du2, swap })
    }

    /// `A⁻¹ b`.
    fn solve(&self, mut b: Vec<f64>) -> Vec<f64> {
        let m = self.d.len();
        for i in 0..m.saturating_sub(1) {
            if self.swap[i] {
                b.swap(i, i + 1);
            }
            b[i + 1] -= self.dl[i] * b[i];
        }
        for i in (0..m).rev() {
            let mut v = b[i];
            if i + 1 < m {
                v -= self.du[i] * b[i + 1];
            }
            if i + 2 < m {
                v -= self.du2[i] * b[i + 2];
            }
            b[i] = v / self.d[i];
        }
        b
    }
}

/// Negative eigenvalues of a symmetric matrix, or degenerate (a pivot
/// numerically 0: the count is not decided).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Inertia {
    pub negative: usize,
    pub degenerate: bool,
}

/// The slot system `A δθ + c δσ = r` (rows per slot), with the side row
/// `wᵀ δθ + z δσ = q` where σ is unknown. Columns of clamped slots are
/// dropped (their rows are `δθ_k = 0`), which keeps the matrix the
/// symmetric reduced Hessian where σ is fixed.
#[derive(Debug, Clone)]
pub(super) struct Bordered {
    cyclic: bool,
    sigma: bool,
    fixed: Vec<bool>,
    lower: Vec<f64>,
    diag: Vec<f64>,
    upper: Vec<f64>,
    /// Column 0 (cyclic), every row.
    col0: Vec<f64>,
    /// Row 0 (cyclic), every column.
    row0: Vec<f64>,
    sigcol: Vec<f64>,
    side: Vec<f64>,
    side_sigma: f64,
    rhs: Vec<f64>,
    side_rhs: f64,
}

impl Bordered {
    pub(super) fn new(n: usize, cyclic: bool, sigma: bool, fixed: Vec<bool>) -> Self {
        let z = || vec![0.0; n];
        Bordered {
            cyclic,
            sigma,
            fixed,
            lower: z(),
            diag: z(),
            upper: z(),
            col0: z(),
            row0: z(),
            sigcol: z(),
            side: z(),
            side_sigma: 0.0,
            rhs: z(),
            side_rhs: 0.0,
        }
    }

    /// `A[r][c] += v`; the structure allows `|r − c| ≤ 1` and, when
    /// cyclic, row or column 0.
    pub(super) fn add(&mut self, r: usize, c: usize, v: f64) {
        if r != c && self.fixed[c] {
            return;
        }
        if self.cyclic && c == 0 {
            self.col0[r] += v;
        } else if self.cyclic && r == 0 {
            self.row0[c] += v;
        } else if c + 1 == r {
            self.lower[r] += v;
        } else if c == r {
            self.diag[r] += v;
        } else {
            debug_assert_eq!(c, r + 1, "slot system entry outside the band");
            self.upper[r] += v;
        }
    }
    pub(super) fn add_sigma(&mut self, r: usize, v: f64) {
        self.sigcol[r] += v;
    }
    pub(super) fn add_rhs(&mut self, r: usize, v: f64) {
        self.rhs[r] += v;
    }
    pub(super) fn add_side(&mut self, c: usize, v: f64) {
        if !self.fixed[c] {
            self.side[c] += v;
        }
    }
    pub(super) fn add_side_sigma(&mut self, v: f64) {
        self.side_sigma += v;
    }
    pub(super) fn add_side_rhs(&mut self, v: f64) {
        self.side_rhs += v;
    }

    fn offset(&self) -> usize {
        self.cyclic as usize
    }

    /// The core (slots `offset..n`) factorised; `sym` averages it with its
    /// transpose.
    fn core(&self, sym: bool) -> Option<TriLu> {
        let o = self.offset();
        let n = self.diag.len();
        let sub: Vec<f64> = (o..n.saturating_sub(1))
            .map(|i| if sym { 0.5 * (self.lower[i + 1] + self.upper[i]) } else { self.lower[i + 1] })
            .collect();
        let sup: Vec<f64> = (o..n)
            .map(|i| if sym && i + 1 < n { 0.5 * (self.lower[i + 1] + self.upper[i]) } else { self.upper[i] })
            .collect();
        TriLu::new(sub, self.diag[o..].to_vec(), sup)
    }

    /// Solve the core with border columns `cols`, rows `rows`, corner `d`.
    fn bordered(
        lu: &TriLu,
        cols: &[Vec<f64>],
        rows: &[Vec<f64>],
        d: &[[f64; 2]; 2],
        r: Vec<f64>,
        q: &[f64],
    ) -> Option<(Vec<f64>, Vec<f64>)> {
        let k = cols.len();
        let x0 = lu.solve(r);
        let xs: Vec<Vec<f64>> = cols.iter().map(|c| lu.solve(c.clone())).collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(u, v)| u * v).sum::<f64>();
        let mut s = [[0.0; 2]; 2];
        let mut t = [0.0; 2];
        for i in 0..k {
            t[i] = q[i] - dot(&rows[i], &x0);
            for j in 0..k {
                s[i][j] = d[i][j] - dot(&rows[i], &xs[j]);
            }
        }
        let y = match k {
            0 => vec![],
            1 => vec![t[0] / s[0][0]],
            _ => {
                let det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
                vec![(t[0] * s[1][1] - s[0][1] * t[1]) / det, (s[0][0] * t[1] - s[1][0] * t[0]) / det]
            }
        };
        if y.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let mut x = x0;
        for (j, xj) in xs.iter().enumerate() {
            for (xi, v) in x.iter_mut().zip(xj) {
                *xi -= y[j] * v;
            }
        }
        Some((x, y))
    }

    /// The full solve with right side `rhs` (and `side_rhs`), σ included
    /// when `with_sigma`: `(δθ per slot, δσ)`.
    fn solve_rhs(&self, rhs: &[f64], side_rhs: f64, with_sigma: bool) -> Option<(Vec<f64>, f64)> {
        let o = self.offset();
        let lu = self.core(false)?;
        let mut cols = Vec::new();
        let mut rows = Vec::new();
        let mut q = Vec::new();
        let mut d = [[0.0; 2]; 2];
        if self.cyclic {
            cols.push(self.col0[o..].to_vec());
            rows.push(self.row0[o..].to_vec());
            q.push(rhs[0]);
        }
        if with_sigma {
            cols.push(self.sigcol[o..].to_vec());
            rows.push(self.side[o..].to_vec());
            q.push(side_rhs);
        }
        match (self.cyclic, with_sigma) {
            (true, true) => {
                d = [[self.col0[0], self.sigcol[0]], [self.side[0], self.side_sigma]];
            }
            (true, false) => d[0][0] = self.col0[0],
            (false, true) => d[0][0] = self.side_sigma,
            (false, false) => {}
        }
        let (core, border) = Self::bordered(&lu, &cols, &rows, &d, rhs[o..].to_vec(), &q)?;
        let mut x = Vec::with_capacity(rhs.len());
        if self.cyclic {
            x.push(border[0]);
        }
        x.extend(core);
        let ds = if with_sigma { *border.last().expect("sigma border") } else { 0.0 };
        x.iter().all(|v| v.is_finite()).then_some((x, ds))
    }

    /// The Newton step `(δθ, δσ)`.
    pub(super) fn solve(&self) -> Option<(Vec<f64>, f64)> {
        self.solve_rhs(&self.rhs, self.side_rhs, self.sigma)
    }

    /// `dθ/dσ` along the branch with σ as a parameter: `A x = −c`.
    pub(super) fn solve_sigma_column(&self) -> Option<Vec<f64>> {
        let minus: Vec<f64> = self.sigcol.iter().map(|v| -v).collect();
        Some(self.solve_rhs(&minus, 0.0, false)?.0)
    }

    /// The symmetric part of `A` (σ fixed, border dropped) with `λ` added
    /// to the diagonal of every free slot: `sym(A) + λI` of the
    /// trust-region subproblem (clamped rows stay `δθ_k = 0`).
    pub(super) fn sym_shifted(&self, lambda: f64) -> Bordered {
        let n = self.diag.len();
        let mut m = Bordered::new(n, self.cyclic, false, self.fixed.clone());
        for i in 0..n {
            let shift = if self.fixed[i] { 0.0 } else { lambda };
            if self.cyclic {
                let v = 0.5 * (self.col0[i] + self.row0[i]);
                m.col0[i] = if i == 0 { self.col0[0] + shift } else { v };
                m.row0[i] = if i == 0 { self.col0[0] + shift } else { v };
            }
            if !(self.cyclic && i == 0) {
                m.diag[i] = self.diag[i] + shift;
            }
            if i + 1 < n && !(self.cyclic && i == 0) {
                let v = 0.5 * (self.lower[i + 1] + self.upper[i]);
                (m.lower[i + 1], m.upper[i]) = (v, v);
            }
        }
        m
    }

    /// Whether slot `k` is clamped.
    pub(super) fn is_fixed(&self, k: usize) -> bool {
        self.fixed[k]
    }

    /// `A x` (σ fixed).
    pub(super) fn mul(&self, x: &[f64]) -> Vec<f64> {
        let o = self.offset();
        let n = self.diag.len();
        let mut y = vec![0.0; n];
        for r in o..n {
            y[r] = self.diag[r] * x[r];
            if r > o {
                y[r] += self.lower[r] * x[r - 1];
            }
            if r + 1 < n {
                y[r] += self.upper[r] * x[r + 1];
            }
        }
        if self.cyclic {
            for (yr, c) in y.iter_mut().zip(&self.col0) {
                *yr += c * x[0];
            }
            y[0] += (1..n).map(|c| self.row0[c] * x[c]).sum::<f64>();
        }
        y
    }

    /// Largest row sum of `|A|`: every eigenvalue of `sym(A)` lies in
    /// `[−g, g]` (Gershgorin).
    pub(super) fn gershgorin(&self) -> f64 {
        let n = self.diag.len();
        let ones = vec![1.0; n];
        let abs = Bordered {
            lower: self.lower.iter().map(|v| v.abs()).collect(),
            diag: self.diag.iter().map(|v| v.abs()).collect(),
            upper: self.upper.iter().map(|v| v.abs()).collect(),
            col0: self.col0.iter().map(|v| v.abs()).collect(),
            row0: self.row0.iter().map(|v| v.abs()).collect(),
            ..self.clone()
        };
        abs.mul(&ones).into_iter().fold(0.0, f64::max)
    }

    /// `A⁻¹ b` with σ fixed.
    pub(super) fn solve_for(&self, b: &[f64]) -> Option<Vec<f64>> {
        Some(self.solve_rhs(b, 0.0, false)?.0)
    }

    /// Inertia of the symmetric part of `A` (σ fixed): `LDLᵀ` of the
    /// tridiagonal core (Sylvester), plus the sign of the Schur complement
    /// of slot 0 when cyclic (Haynsworth). A pivot within `tol` of the
    /// matrix's largest entry is degenerate.
    pub(super) fn symmetric_inertia(&self, tol: f64) -> Inertia {
        let o = self.offset();
        let n = self.diag.len();
        let off = |i: usize| 0.5 * (self.lower[i + 1] + self.upper[i]);
        let scale = (0..n).fold(0.0f64, |m, i| {
            m.max(self.diag[i].abs()).max(self.col0[i].abs()).max(self.row0[i].abs()).max(if i + 1 < n {
                off(i).abs()
            } else {
                0.0
            })
        });
        let degenerate = Inertia { negative: 0, degenerate: true };
        let mut negative = 0;
        let mut prev = f64::NAN;
        for i in o..n {
            let p = if i == o { self.diag[i] } else { self.diag[i] - off(i - 1).powi(2) / prev };
            if !(p.abs() > tol * scale) {
                return degenerate;
            }
            negative += (p < 0.0) as usize;
            prev = p;
        }
        if self.cyclic {
            let Some(lu) = self.core(true) else { return degenerate };
            let b: Vec<f64> = (o..n).map(|i| 0.5 * (self.col0[i] + self.row0[i])).collect();
            let x = lu.solve(b.clone());
            let s = self.col0[0] - b.iter().zip(&x).map(|(u, v)| u * v).sum::<f64>();
            if !(s.abs() > tol * scale) {
                return degenerate;
            }
            negative += (s < 0.0) as usize;
        }
        Inertia { negative, degenerate: false }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pivoted tridiagonal solve against the product with the matrix.
    #[test]
    fn tridiagonal_lu_solves() {
        let sub = vec![1.0, -3.0, 0.5, 2.0];
        let d = vec![1e-3, 2.0, 0.1, -1.0, 4.0];
        let sup = vec![2.0, 1.0, -2.0, 0.25, 0.0];
        let lu = TriLu::new(sub.clone(), d.clone(), sup.clone()).unwrap();
        let b = vec![1.0, -2.0, 3.0, 0.5, 1.5];
        let x = lu.solve(b.clone());
        for i in 0..5 {
            let mut v = d[i] * x[i];
            if i > 0 {
                v += sub[i - 1] * x[i - 1];
            }
            if i + 1 < 5 {
                v += sup[i] * x[i + 1];
            }
            assert!((v - b[i]).abs() < 1e-12, "row {i}: {v} vs {}", b[i]);
        }
    }

    /// A cyclic system with σ border solved, checked by the residual of
    /// the dense equations; inertia against the eigenvalue signs of a
    /// matrix with known spectrum (circulant: 2 − 2cos(2πj/n) − 0.5).
    #[test]
    #[allow(clippy::needless_range_loop)]
    fn cyclic_bordered_solve_and_inertia() {
        let n = 6;
        let mut s = Bordered::new(n, true, true, vec![false; n]);
        let mut dense = vec![vec![0.0; n + 1]; n + 1];
        for i in 0..n {
            for (j, v) in [((i + n - 1) % n, -1.0), (i, 1.5), ((i + 1) % n, -1.0)] {
                s.add(i, j, v);
                dense[i][j] += v;
            }
            s.add_sigma(i, 0.1 * i as f64);
            dense[i][n] = 0.1 * i as f64;
            s.add_rhs(i, 1.0 + i as f64);
            s.add_side(i, 1.0);
            dense[n][i] = 1.0;
        }
        s.add_side_sigma(2.0);
        dense[n][n] = 2.0;
        s.add_side_rhs(-1.0);
        let (x, ds) = s.solve().unwrap();
        let mut full = x.clone();
        full.push(ds);
        for (i, row) in dense.iter().enumerate() {
            let v: f64 = row.iter().zip(&full).map(|(a, b)| a * b).sum();
            let want = if i < n { 1.0 + i as f64 } else { -1.0 };
            assert!((v - want).abs() < 1e-12, "row {i}");
        }
        // Eigenvalues 1.5 − 2cos(2πj/6): j = 0, ±1 negative (−0.5, 0.5?), count them.
        let want = (0..n).filter(|j| 1.5 - 2.0 * (std::f64::consts::TAU * *j as f64 / n as f64).cos() < 0.0).count();
        assert_eq!(s.symmetric_inertia(1e-12), Inertia { negative: want, degenerate: false });
    }
}
