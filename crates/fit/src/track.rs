//! The curve to fit as a polyline: vertices within a known `sag` of the
//! input, the cumulative chord length `t` that places a knot on it, the
//! tangent at every vertex and the corners (tangent breaks).

use truespline_core::{wrap_angle, Error};

/// A cubic Bézier segment: its four control points.
pub type Cubic = [[f64; 2]; 4];

/// Most vertices a track may have (the fit's memory and time are linear
/// in it; a finer tolerance than this allows is refused, not attempted).
pub const MAX_TRACK_POINTS: usize = 1_000_000;

/// Share of the tolerance given to flattening the input (and to sampling
/// the spline): each polyline is within `tol · SAG_SHARE` of its curve.
pub const SAG_SHARE: f64 = 0.01;

/// The input as a polyline (see the module doc).
#[derive(Debug, Clone)]
pub struct Track {
    /// Vertices in order (a closed track does not repeat its first).
    pub points: Vec<[f64; 2]>,
    /// Cumulative chord length at each vertex, and at the end: `n + 1`
    /// values when closed (the last after the closing chord), else `n`.
    pub t: Vec<f64>,
    /// Tangent angles (radians) at the start and end of each edge (edge
    /// `j` from vertex `j` to the next), from the input piece it lies on.
    pub edge_tangent: Vec<[f64; 2]>,
    /// Vertices where the input's tangent breaks by more than the corner angle.
    pub corners: Vec<usize>,
    /// Whether the last vertex joins the first.
    pub closed: bool,
    /// The polyline is within this distance of the input curve (0: the
    /// points are the input).
    pub sag: f64,
    /// Pieces of the input (cubics; points count as one).
    pub source_pieces: usize,
}

fn check_tol(tol: f64) -> Result<(), Error> {
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(Error::OutOfRange { name: "tol", value: tol, expected: "a finite tol > 0" });
    }
    Ok(())
}

fn angle(d: [f64; 2]) -> f64 {
    d[1].atan2(d[0])
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl Track {
    /// The points themselves as the input: consecutive duplicates dropped,
    /// closed when asked or (`closed = None`) when the ends are within
    /// `tol` or two mean spacings; tangents by chords over `tol` either side; corners (for
    /// `corner_angle`, radians, `None`: none) where the turn between the
    /// chords over `4·tol` either side exceeds it and the turn over `2·tol`
    /// is most of it (a bend of curvature κ turns half as much over half
    /// the chord; a corner turns as much).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf; [`Error::OutOfBounds`] for fewer
    /// than 2 distinct points (3 closed) or more than [`MAX_TRACK_POINTS`];
    /// [`Error::OutOfRange`] for `tol`.
    pub fn from_points(
        points: &[[f64; 2]],
        closed: Option<bool>,
        corner_angle: Option<f64>,
        tol: f64,
    ) -> Result<Track, Error> {
        check_tol(tol)?;
        if points.len() > MAX_TRACK_POINTS {
            return Err(too_many(points.len()));
        }
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { name: "points" });
        }
        let size = extent(points);
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(points.len());
        for &p in points {
            if pts.last().is_none_or(|&q| dist(p, q) > 1e-12 * size) {
                pts.push(p);
            }
        }
        // Ends within tol, or within two mean spacings of the trace: closed.
        let gap = pts.last().map_or(0.0, |&q| dist(pts[0], q));
        let spacing = pts.windows(2).map(|w| dist(w[0], w[1])).sum::<f64>() / pts.len().max(2) as f64;
        let ends_meet = pts.len() > 3 && gap <= tol.max(2.0 * spacing);
        let closed = closed.unwrap_or(ends_meet);
        if closed && pts.len() > 1 && dist(pts[0], *pts.last().expect("non-empty")) <= 1e-12 * size {
            pts.pop();
        }
        enough_points(pts.len(), closed)?;
        let t = cumulative(&pts, closed);
        let n = pts.len();
        let mut track =
            Track { points: pts, t, edge_tangent: Vec::new(), corners: Vec::new(), closed, sag: 0.0, source_pieces: 1 };
        let at: Vec<f64> = (0..n).map(|j| angle(track.chord(j, tol))).collect();
        let edges = if closed { n } else { n - 1 };
        track.edge_tangent = (0..edges).map(|e| [at[e], at[(e + 1) % n]]).collect();
        if let Some(limit) = corner_angle {
            let turns: Vec<(f64, f64)> =
                (0..n).map(|j| (track.turn_at(j, 4.0 * tol), track.turn_at(j, 2.0 * tol))).collect();
            let interior = |j: usize| closed || (j > 0 && j + 1 < n);
            // A corner is the largest turn within its window.
            track.corners = (0..n)
                .filter(|&j| {
                    let (wide, half) = turns[j];
                    interior(j)
                        && wide > limit
                        && half > 0.75 * wide
                        && track.window(j, 4.0 * tol).all(|k| turns[k].0 < wide || (turns[k].0 == wide && k >= j))
                })
                .collect();
        }
        Ok(track)
    }

    /// A chain of cubic Béziers (one contour) flattened to within
    /// `SAG_SHARE · tol`: cubic `i` into `⌈sqrt(0.75 M / δ)⌉` equal
    /// parameter steps, `M = max(|P0 − 2P1 + P2|, |P1 − 2P2 + P3|)` (the
    /// chord of a step `h` deviates by at most `|B''| h²/8 ≤ 6M h²/8`);
    /// tangents exact; corners at the joins whose tangents differ by more
    /// than `corner_angle`. Closed as asked, or (`None`) when the chain ends
    /// where it starts (within `tol`). Degenerate cubics (one point) are
    /// dropped.
    ///
    /// # Errors
    /// As [`Track::from_points`]; [`Error::OutOfBounds`] where the
    /// flattening needs more than [`MAX_TRACK_POINTS`] vertices.
    pub fn from_cubics(
        cubics: &[Cubic],
        closed: Option<bool>,
        corner_angle: Option<f64>,
        tol: f64,
    ) -> Result<Track, Error> {
        check_tol(tol)?;
        if cubics.iter().flatten().flatten().any(|v| !v.is_finite()) {
            return Err(Error::NonFinite { name: "control points" });
        }
        let all: Vec<[f64; 2]> = cubics.iter().flatten().copied().collect();
        let size = extent(&all);
        let live: Vec<&Cubic> = cubics.iter().filter(|c| c.iter().any(|&p| dist(p, c[0]) > 1e-12 * size)).collect();
        if live.is_empty() {
            enough_points(1, false)?;
        }
        let delta = SAG_SHARE * tol;
        let steps: Vec<usize> = live
            .iter()
            .map(|c| {
                let m = dist(sub(c[0], c[1]), sub(c[1], c[2])).max(dist(sub(c[1], c[2]), sub(c[2], c[3])));
                (0.75 * m / delta).sqrt().ceil().clamp(1.0, 1e12) as usize
            })
            .collect();
        let total: usize = steps.iter().sum::<usize>() + 1;
        if total > MAX_TRACK_POINTS {
            return Err(too_many(total));
        }
        let (first, last) = (live[0][0], live[live.len() - 1][3]);
        let closed = closed.unwrap_or(dist(first, last) <= tol);
        let mut pts = Vec::with_capacity(total);
        let mut edge_tangent = Vec::with_capacity(total);
        let mut joins = Vec::with_capacity(live.len());
        let mut previous_end: Option<f64> = None;
        for (c, &m) in live.iter().zip(&steps) {
            let start_tangent = angle(derivative(c, 0.0));
            if let (Some(e), Some(limit)) = (previous_end, corner_angle) {
                if wrap_angle(start_tangent - e).abs() > limit {
                    joins.push(pts.len());
                }
            }
            for j in 0..m {
                let (u, v) = (j as f64 / m as f64, (j + 1) as f64 / m as f64);
                pts.push(point(c, u));
                edge_tangent.push([angle(derivative(c, u)), angle(derivative(c, v))]);
            }
            previous_end = Some(angle(derivative(c, 1.0)));
        }
        pts.push(last);
        if closed {
            if dist(first, last) > 1e-12 * size {
                // Ends apart: a closing chord, with a corner at each end.
                let ch = angle(sub(first, last));
                edge_tangent.push([ch, ch]);
                if corner_angle.is_some() {
                    joins.push(pts.len() - 1);
                    joins.push(0);
                }
            } else {
                // The last edge ends at the first vertex: the closing join.
                pts.pop();
                let (end, start) = (edge_tangent[edge_tangent.len() - 1][1], edge_tangent[0][0]);
                if corner_angle.is_some_and(|l| wrap_angle(start - end).abs() > l) {
                    joins.push(0);
                }
            }
        }
        // Flattened steps shorter than the rounding collapse: the vertex and
        // the zero-length edge into it are dropped.
        let mut keep = vec![true; pts.len()];
        for j in 1..pts.len() {
            keep[j] = dist(pts[j], pts[j - 1]) > 1e-12 * size;
        }
        let index: Vec<usize> = keep
            .iter()
            .scan(0usize, |k, &v| {
                let i = *k;
                *k += v as usize;
                Some(i)
            })
            .collect();
        let corners: Vec<usize> = {
            let mut c: Vec<usize> = joins.iter().map(|&j| index[j.min(pts.len() - 1)]).collect();
            c.sort_unstable();
            c.dedup();
            c
        };
        let edge_tangent: Vec<[f64; 2]> = edge_tangent
            .into_iter()
            .enumerate()
            .filter(|(e, _)| keep.get(e + 1).is_none_or(|&k| k))
            .map(|(_, t)| t)
            .collect();
        let pts: Vec<[f64; 2]> = pts.into_iter().zip(&keep).filter(|(_, &k)| k).map(|(p, _)| p).collect();
        enough_points(pts.len(), closed)?;
        let n = pts.len();
        let corners = corners.into_iter().filter(|&j| closed || (j > 0 && j + 1 < n)).collect();
        let t = cumulative(&pts, closed);
        Ok(Track { points: pts, t, edge_tangent, corners, closed, sag: delta, source_pieces: live.len() })
    }

    /// Number of vertices.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there are no vertices (never, for a built track).
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Total length of the polyline (closed: with the closing chord).
    pub fn total(&self) -> f64 {
        *self.t.last().expect("a track has vertices")
    }

    /// Vertex `j`, cyclically for a closed track.
    pub fn vertex(&self, j: usize) -> [f64; 2] {
        self.points[j % self.points.len()]
    }

    /// The edge holding `t` (`t` in `[0, total]`) and the fraction along it.
    pub fn locate(&self, t: f64) -> (usize, f64) {
        let t = t.clamp(0.0, self.total());
        let e = self.t.partition_point(|&v| v <= t).saturating_sub(1).min(self.t.len() - 2);
        let len = self.t[e + 1] - self.t[e];
        (e, if len > 0.0 { ((t - self.t[e]) / len).clamp(0.0, 1.0) } else { 0.0 })
    }

    /// The point at chord length `t` along the polyline.
    pub fn point_at(&self, t: f64) -> [f64; 2] {
        let (e, f) = self.locate(t);
        let (a, b) = (self.vertex(e), self.vertex(e + 1));
        [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
    }

    /// The tangent at `t`: interpolated along its edge between the input
    /// piece's tangents at the edge's ends.
    pub fn tangent_at(&self, t: f64) -> f64 {
        let (e, f) = self.locate(t);
        let [a, b] = self.edge_tangent[e];
        a + f * wrap_angle(b - a)
    }

    /// Vertices within chord length `w` of vertex `j` (cyclic when closed).
    fn window(&self, j: usize, w: f64) -> impl Iterator<Item = usize> + '_ {
        let (a, b) = self.reach(j, w);
        let n = self.points.len() as isize;
        (a..=b).map(move |k| k.rem_euclid(n) as usize)
    }

    /// The farthest vertex offsets `a ≤ j ≤ b` (unwrapped indices) within
    /// `w` either side of `j`, at least one step where there is one.
    fn reach(&self, j: usize, w: f64) -> (isize, isize) {
        let n = self.points.len() as isize;
        let at = |k: isize| -> f64 {
            let (q, r) = (k.div_euclid(n), k.rem_euclid(n) as usize);
            self.t[r] + q as f64 * self.total()
        };
        let (j, limit) = (j as isize, if self.closed { n / 2 } else { n });
        let lo_end = if self.closed { j - limit } else { 0 };
        let hi_end = if self.closed { j + limit } else { n - 1 };
        let mut a = j;
        while a > lo_end && (a == j || at(j) - at(a - 1) <= w) {
            a -= 1;
        }
        let mut b = j;
        while b < hi_end && (b == j || at(b + 1) - at(j) <= w) {
            b += 1;
        }
        (a, b)
    }

    /// The chord across vertex `j` over `w` either side (one-sided at an open end).
    fn chord(&self, j: usize, w: f64) -> [f64; 2] {
        let (a, b) = self.reach(j, w);
        let n = self.points.len() as isize;
        sub(self.points[b.rem_euclid(n) as usize], self.points[a.rem_euclid(n) as usize])
    }

    /// `|turn|` between the chords into and out of vertex `j` over `w`.
    fn turn_at(&self, j: usize, w: f64) -> f64 {
        let (a, b) = self.reach(j, w);
        let n = self.points.len() as isize;
        let p = self.points[j];
        let (pa, pb) = (self.points[a.rem_euclid(n) as usize], self.points[b.rem_euclid(n) as usize]);
        if a == j as isize || b == j as isize {
            return 0.0;
        }
        wrap_angle(angle(sub(pb, p)) - angle(sub(p, pa))).abs()
    }
}

/// At least 2 distinct points (3 closed).
fn enough_points(n: usize, closed: bool) -> Result<(), Error> {
    let least = if closed { 3 } else { 2 };
    if n < least {
        return Err(Error::OutOfBounds {
            name: "distinct points",
            value: n as f64,
            lo: least as f64,
            hi: MAX_TRACK_POINTS as f64,
        });
    }
    Ok(())
}

fn too_many(n: usize) -> Error {
    Error::OutOfBounds { name: "track points", value: n as f64, lo: 2.0, hi: MAX_TRACK_POINTS as f64 }
}

fn extent(points: &[[f64; 2]]) -> f64 {
    points.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE)
}

fn cumulative(pts: &[[f64; 2]], closed: bool) -> Vec<f64> {
    let n = pts.len();
    let edges = if closed { n } else { n - 1 };
    let mut t = Vec::with_capacity(edges + 1);
    t.push(0.0);
    for i in 0..edges {
        t.push(t[i] + dist(pts[i], pts[(i + 1) % n]));
    }
    t
}

/// `B(u)` by de Casteljau.
fn point(c: &Cubic, u: f64) -> [f64; 2] {
    let v = 1.0 - u;
    let (b0, b1, b2, b3) = (v * v * v, 3.0 * u * v * v, 3.0 * u * u * v, u * u * u);
    [
        b0 * c[0][0] + b1 * c[1][0] + b2 * c[2][0] + b3 * c[3][0],
        b0 * c[0][1] + b1 * c[1][1] + b2 * c[2][1] + b3 * c[3][1],
    ]
}

/// A nonzero tangent vector at `u`: `B'(u)`, or where it vanishes (a
/// control point on an end) the next control difference.
fn derivative(c: &Cubic, u: f64) -> [f64; 2] {
    let v = 1.0 - u;
    let d = [sub(c[1], c[0]), sub(c[2], c[1]), sub(c[3], c[2])];
    let b = [v * v, 2.0 * u * v, u * u];
    let g = [b[0] * d[0][0] + b[1] * d[1][0] + b[2] * d[2][0], b[0] * d[0][1] + b[1] * d[1][1] + b[2] * d[2][1]];
    let scale = d.iter().map(|e| e[0].hypot(e[1])).fold(0.0, f64::max);
    if g[0].hypot(g[1]) > 1e-9 * scale {
        return g;
    }
    // At an end whose control point coincides with it: the chord to the next distinct one.
    let order: [usize; 3] = if u < 0.5 { [0, 1, 2] } else { [2, 1, 0] };
    order.iter().map(|&i| d[i]).find(|e| e[0].hypot(e[1]) > 1e-12 * scale).unwrap_or(d[0])
}
