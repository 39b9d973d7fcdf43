//! A solved spline as a plane curve: similarity transforms, reversal, the
//! part between two arc lengths, bounding box and sampling within a
//! distance. Each result is again a [`Spline`], the solution of the problem
//! transformed alike, so every query and format works on it.
//!
//! Why the transforms are exact solutions: the energies are invariant under
//! rigid motions and reversal, and under `x → λx` a tension spline's
//! `Σ∫(κ² + σ)` becomes `λ⁻¹ Σ∫(κ̃² + σ/λ²)` (BW section 4), so the scaled
//! curve is the spline of the scaled knots at tension `σ/λ²` (fixed length:
//! `λL`; free and scale-invariant: unchanged). The part on `[a, b]` is
//! stationary for the knots inside with its end poses clamped: every
//! variation of the part fixing its ends extends by zero to a variation of
//! the whole fixing the knots, and for the same reason a strict minimum
//! stays one (the second variation restricted to a subspace).

use super::{Spline, SplineProblem};
use crate::model::{Model, Status};
use truespline_core::{BBox, CurveState, Elastica, Error};

impl Spline {
    /// The spline with its problem's knots mapped by `point`, its tangents
    /// by `angle` (plus `π` when `reverse`), its model by `model` and each
    /// segment by `segment`; knot order reversed when `reverse`.
    fn mapped(
        &self,
        point: impl Fn([f64; 2]) -> [f64; 2],
        angle: impl Fn(f64) -> f64,
        model: Model,
        sigma: f64,
        segment: impl Fn(&Elastica) -> Result<Elastica, Error>,
        reverse: bool,
    ) -> Result<Spline, Error> {
        let p = &self.problem;
        let n = p.knots.len();
        // Reversed knot order keeps knot 0 first on a closed spline: k'_j = k_{(n−j) mod n}.
        let from = |j: usize| match (reverse, p.closed) {
            (false, _) => j,
            (true, true) => (n - j) % n,
            (true, false) => n - 1 - j,
        };
        let turn = if reverse { std::f64::consts::PI } else { 0.0 };
        let knots = (0..n).map(|j| point(p.knots[from(j)])).collect();
        let tangents = (0..n).map(|j| p.tangents[from(j)].map(|t| angle(t) + turn)).collect();
        let corners: Vec<usize> = (0..n).filter(|&j| p.corners[from(j)]).collect();
        let problem = SplineProblem::new(knots, p.closed, tangents, &corners, model)?;
        let mut segments = self.segments.iter().map(segment).collect::<Result<Vec<_>, _>>()?;
        if reverse {
            segments.reverse();
        }
        Ok(Spline {
            problem,
            segments,
            sigma,
            warm: Default::default(),
            index: Default::default(),
            switched: false,
            ..self.clone()
        })
    }

    /// The spline moved by `(dx, dy)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite shift.
    pub fn translated(&self, dx: f64, dy: f64) -> Result<Spline, Error> {
        let m = self.problem.model;
        self.mapped(|[x, y]| [x + dx, y + dy], |t| t, m, self.sigma, |c| c.translated(dx, dy), false)
    }

    /// The spline rotated by `angle` radians (counter-clockwise) about `(cx, cy)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for non-finite arguments.
    pub fn rotated(&self, angle: f64, cx: f64, cy: f64) -> Result<Spline, Error> {
        let (sa, ca) = angle.sin_cos();
        let point = |[x, y]: [f64; 2]| [cx + ca * (x - cx) - sa * (y - cy), cy + sa * (x - cx) + ca * (y - cy)];
        let m = self.problem.model;
        self.mapped(point, |t| t + angle, m, self.sigma, |c| c.rotated(angle, cx, cy), false)
    }

    /// The spline scaled by `factor > 0` about the origin: knots × λ,
    /// σ → σ/λ², a fixed total length × λ.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `factor ≤ 0` or one that over- or
    /// underflows the data ([`Elastica::scaled`]).
    pub fn scaled(&self, factor: f64) -> Result<Spline, Error> {
        if !(factor > 0.0 && factor.is_finite()) {
            return Err(Error::OutOfRange { name: "factor", value: factor, expected: "a finite factor > 0" });
        }
        let l2 = factor * factor;
        let model = match self.problem.model {
            Model::Tension { sigma } => Model::Tension { sigma: sigma / l2 },
            Model::FixedLength { length } => Model::FixedLength { length: length * factor },
            m => m,
        };
        let point = |[x, y]: [f64; 2]| [x * factor, y * factor];
        self.mapped(point, |t| t, model, self.sigma / l2, |c| c.scaled(factor), false)
    }

    /// The mirror image in the x axis (`y → −y`, `θ → −θ`).
    ///
    /// # Errors
    /// None in practice (the segments' own checks).
    pub fn mirrored(&self) -> Result<Spline, Error> {
        let m = self.problem.model;
        self.mapped(|[x, y]| [x, -y], |t| -t, m, self.sigma, Elastica::mirrored, false)
    }

    /// The same curve traversed from its end: knots in reverse order
    /// (knot 0 stays first on a closed spline), tangents turned by π.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] where a segment's end data do not determine it
    /// in double precision ([`Elastica::reversed`]).
    pub fn reversed(&self) -> Result<Spline, Error> {
        let m = self.problem.model;
        self.mapped(|p| p, |t| t, m, self.sigma, Elastica::reversed, true)
    }

    /// The part on `[a, b]` (`0 ≤ a < b ≤ L`, arc length from knot 0) as an
    /// open spline: knots `x(a)`, the knots strictly inside, `x(b)`; its end
    /// tangents clamped to `θ(a)`, `θ(b)`; the same σ. Its energy is the
    /// tension energy at that σ (`"free"` for σ = 0 of the free length; a
    /// fixed length `b − a`), of which it is a stationary point, a strict
    /// minimum where this spline is one (see the module doc).
    ///
    /// # Errors
    /// [`Error::NoCurve`] without a spline; [`Error::OutOfRange`] for `a`,
    /// `b` outside `0 ≤ a < b ≤ L`.
    pub fn subsegment(&self, a: f64, b: f64) -> Result<Spline, Error> {
        if self.segments.is_empty() {
            return Err(Error::NoCurve("no spline was found, so it has no parts"));
        }
        let total = self.length();
        if !(a >= 0.0 && b > a && b <= total * (1.0 + 1e-15)) {
            return Err(Error::OutOfRange { name: "a", value: a, expected: "0 <= a < b <= the spline's length" });
        }
        let (mut ia, mut sa, _) = self.locate(a)?;
        let (mut ib, mut sb, _) = self.locate(b)?;
        // A cut within a rounding of a knot is that knot: no zero-length segment.
        let len = |i: usize| self.segments[i].length();
        if ia < ib && sa >= len(ia) * (1.0 - 1e-12) {
            (ia, sa) = (ia + 1, 0.0);
        }
        if ib > ia && sb <= len(ib) * 1e-12 {
            (ib, sb) = (ib - 1, len(ib - 1));
        }
        let (start, end) = (self.state(a)?, self.state(b)?);
        let p = &self.problem;
        let n = p.knots.len();
        let mut knots = vec![[start.x, start.y]];
        let mut tangents = vec![Some(start.theta)];
        let mut corners = Vec::new();
        let mut segments = Vec::with_capacity(ib - ia + 1);
        for i in ia..=ib {
            let (from, to) = (if i == ia { sa } else { 0.0 }, if i == ib { sb } else { len(i) });
            segments.push(self.segments[i].subsegment(from, to.min(len(i)))?);
            if i < ib {
                let k = (i + 1) % n;
                knots.push(p.knots[k]);
                tangents.push(p.tangents[k]);
                if p.corners[k] {
                    corners.push(knots.len() - 1);
                }
            }
        }
        knots.push([end.x, end.y]);
        tangents.push(Some(end.theta));
        let model = match p.model {
            Model::FixedLength { .. } => Model::FixedLength { length: b - a },
            Model::Free if self.alternative.is_none() => Model::Free,
            _ => Model::Tension { sigma: self.sigma },
        };
        let problem = SplineProblem::new(knots, false, tangents, &corners, model)?;
        Ok(Spline {
            problem,
            segments,
            sigma: self.sigma,
            stable: (self.stable == Some(true)).then_some(true),
            status: Status::Ok,
            iterations: 0,
            residual: self.residual,
            switched: false,
            alternative: None,
            budget_spent: false,
            warm: Default::default(),
            index: Default::default(),
        })
    }

    /// Split at arc length `s` (`0 < s < L`) into the parts on `[0, s]`
    /// and `[s, L]` (see [`Spline::subsegment`]).
    ///
    /// # Errors
    /// Those of [`Spline::subsegment`].
    pub fn split(&self, s: f64) -> Result<(Spline, Spline), Error> {
        let total = self.length();
        Ok((self.subsegment(0.0, s)?, self.subsegment(s, total)?))
    }

    /// The exact bounding box: the union of the segments' boxes.
    ///
    /// # Errors
    /// [`Error::NoCurve`] without a spline.
    pub fn bounding_box(&self) -> Result<BBox, Error> {
        let mut boxes = self.segments.iter().map(Elastica::bounding_box);
        let first = boxes.next().ok_or(Error::NoCurve("no spline was found, so it has no bounding box"))??;
        boxes.try_fold(first, |u, b| {
            let b = b?;
            Ok(BBox {
                x_min: u.x_min.min(b.x_min),
                y_min: u.y_min.min(b.y_min),
                x_max: u.x_max.max(b.x_max),
                y_max: u.y_max.max(b.y_max),
            })
        })
    }

    /// States along the spline, every knot among them, such that the
    /// polyline through their points is within `tol` of the curve: on a
    /// segment with `|κ| ≤ K` a chord of arc length `h ≤ π/K` deviates
    /// from its arc by at most `(1 − cos(Kh/2))/K ≤ K h²/8`, so each
    /// segment gets `⌈L·sqrt(K/(8 tol))⌉` equal steps (`K = |κ_m|`, BW Thm 2).
    ///
    /// # Errors
    /// [`Error::NoCurve`] without a spline; [`Error::OutOfRange`] for `tol`
    /// not finite and > 0 or more than `MAX_SAMPLES` states.
    pub fn sample_within(&self, tol: f64) -> Result<Vec<CurveState>, Error> {
        if self.segments.is_empty() {
            return Err(Error::NoCurve("no spline was found, so there is nothing to sample"));
        }
        if !(tol > 0.0 && tol.is_finite()) {
            return Err(Error::OutOfRange { name: "tol", value: tol, expected: "a finite tol > 0" });
        }
        let steps: Vec<f64> = self
            .segments
            .iter()
            .map(|c| {
                let k = c.kappa_m().abs();
                let by_sag = c.length() * (k / (8.0 * tol)).sqrt();
                let by_turn = c.length() * k / std::f64::consts::PI;
                by_sag.max(by_turn).ceil().max(1.0)
            })
            .collect();
        let total: f64 = steps.iter().sum::<f64>() + 1.0;
        truespline_core::check_sample_count(if total > usize::MAX as f64 { usize::MAX } else { total as usize })?;
        let mut out = Vec::with_capacity(total as usize);
        let (mut s0, mut e0) = (0.0, 0.0);
        let mut shifted = |mut st: CurveState, s0: f64, e0: f64| {
            (st.s, st.energy) = (st.s + s0, st.energy + e0);
            out.push(st);
        };
        for (c, &m) in self.segments.iter().zip(&steps) {
            let m = m as usize;
            for j in 0..m {
                shifted(c.state(c.length() * j as f64 / m as f64)?, s0, e0);
            }
            (s0, e0) = (s0 + c.length(), e0 + c.bending_energy());
        }
        let last = self.segments.last().expect("checked above");
        shifted(last.end(), s0 - last.length(), e0 - last.bending_energy());
        Ok(out)
    }
}
