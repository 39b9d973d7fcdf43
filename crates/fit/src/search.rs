//! The knot search: insertion where the deviation is largest, then removal
//! of every knot the tolerance allows, each candidate spline solved exactly
//! (the spline solver's least-energy minimum through its knots).

use crate::deviation::{directed, Directed, End, Indexed};
use crate::track::{Track, SAG_SHARE};
use truespline_core::{wrap_angle, Error};
use truespline_solvers::{solve_spline, solve_spline_near, Model, Spline, SplineProblem, Status};

/// Continuity at the smooth knots of the fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Continuity {
    /// Curvature continuous (the spline's free knots).
    G2,
    /// Tangent continuous: each knot's tangent is the input's there, κ may jump.
    G1,
}

/// What to fit with.
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    /// The largest two-sided Hausdorff distance allowed.
    pub tol: f64,
    /// G2 or G1 at smooth knots.
    pub continuity: Continuity,
    /// The spline's energy.
    pub model: Model,
}

/// The largest deviation of one piece of the fit (knot `i` to `i + 1`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PieceError {
    /// The distance (both directions: input to spline and spline to input).
    pub distance: f64,
    /// Where: the point of the input or of the spline farthest from the other.
    pub point: [f64; 2],
}

/// A fitted spline and its certified deviation.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The spline through the chosen knots.
    pub spline: Spline,
    /// An upper bound of the two-sided Hausdorff distance between the
    /// input curve and the spline, `≤ tol` (see [`fit`]).
    pub error: f64,
    /// Per piece of the spline, the largest distance found.
    pub pieces: Vec<PieceError>,
    /// The knots' positions as chord length along the track.
    pub knots_t: Vec<f64>,
    /// Splines solved during the search.
    pub solves: usize,
}

/// Vertex distances above this share of `tol` ask for another knot: the
/// rest is the room for the certified bound between vertices.
const ACCEPT: f64 = 0.97;

/// The search measures the spline on its polyline within `COARSE · tol`
/// (the certificate within `SAG_SHARE · tol`).
const COARSE: f64 = 0.05;

/// Most insertion rounds (each adds at least one knot, so this is also a
/// bound on the knots the insertion adds per round trip).
const MAX_ROUNDS: usize = 400;

/// Most evaluations of the branch and bound per certificate.
const CERTIFY_BUDGET: usize = 200_000;

/// One knot set evaluated: its spline, the spline as a polyline, and per
/// span the largest vertex distance and where on the track it is.
struct Trial {
    spline: Spline,
    /// Per span: (distance, track position t of the worst, point).
    spans: Vec<(f64, f64, [f64; 2])>,
    /// Each track vertex with its distance to the spline's polyline.
    to_spline: Vec<End>,
    /// Each spline-polyline vertex with its distance to the track.
    to_track: Vec<End>,
    tree: Indexed,
    /// The spline polyline's distance from the spline.
    delta: f64,
}

struct Search<'a> {
    track: &'a Track,
    opts: FitOptions,
    tree: Indexed,
    corner_t: Vec<f64>,
    solves: usize,
    /// The last spline accepted and its knots: the first guess of the next solves.
    guide: Option<(Spline, Vec<f64>)>,
}

impl<'a> Search<'a> {
    fn is_corner(&self, t: f64) -> bool {
        self.corner_t.contains(&t)
    }

    /// The spline through the knots at `knots_t` (sorted, distinct).
    fn problem(&self, knots_t: &[f64]) -> Result<SplineProblem, Error> {
        let tr = self.track;
        let m = knots_t.len();
        let knots: Vec<[f64; 2]> = knots_t.iter().map(|&t| tr.point_at(t)).collect();
        let corners: Vec<usize> = (0..m).filter(|&k| self.is_corner(knots_t[k])).collect();
        let tangents = (0..m)
            .map(|k| {
                let end = !tr.closed && (k == 0 || k + 1 == m);
                let given = end || self.opts.continuity == Continuity::G1;
                (given && !self.is_corner(knots_t[k])).then(|| tr.tangent_at(knots_t[k]))
            })
            .collect();
        SplineProblem::new(knots, tr.closed, tangents, &corners, self.opts.model)
    }

    /// The spline through the knots at `knots_t` solved, and measured on
    /// its polyline within `COARSE · tol`.
    fn evaluate(&mut self, knots_t: &[f64]) -> Result<Option<Trial>, Error> {
        let problem = self.problem(knots_t)?;
        let guided = self.guide.as_ref().map(|(g, gt)| {
            let starts = cumulative_lengths(g);
            let at: Vec<f64> = knots_t.iter().map(|&t| self.arc_length(g, gt, &starts, t)).collect();
            solve_spline_near(&problem, g, &at)
        });
        self.solves += 1;
        // A guided minimum may carry the guide's loop along: where a segment
        // is far longer than its stretch of the track, the least-energy
        // minimum from the cold starts instead.
        let spline = match guided {
            Some(g) if !self.loops(&g, knots_t) => g,
            _ => {
                self.solves += 1;
                solve_spline(&problem)
            }
        };
        if spline.status == Status::NoSolution {
            return Ok(None);
        }
        Ok(self.measure(spline, knots_t, COARSE * self.opts.tol))
    }

    /// Whether a segment of `spline` is longer than twice its stretch of
    /// the track plus `4·tol` (a loop the track does not make).
    fn loops(&self, spline: &Spline, knots_t: &[f64]) -> bool {
        let total = self.track.total();
        spline.segments.iter().enumerate().any(|(k, c)| {
            let (a, b) = (knots_t[k], knots_t.get(k + 1).copied().unwrap_or(knots_t[0] + total));
            c.length() > 2.0 * (b - a) + 4.0 * self.opts.tol
        })
    }

    /// The arc length along `guide` (through the knots at `guide_t`, its
    /// segments starting at arc lengths `starts`) of track position `t`:
    /// linear in `t` between the guide's knots.
    fn arc_length(&self, guide: &Spline, guide_t: &[f64], starts: &[f64], t: f64) -> f64 {
        let total = self.track.total();
        let k = span_of(guide_t, self.track.closed, t).min(guide.segments.len() - 1);
        let (a, b) = (guide_t[k], if k + 1 < guide_t.len() { guide_t[k + 1] } else { guide_t[0] + total });
        let t = if t < a { t + total } else { t };
        starts[k] + if b > a { (t - a) / (b - a) * guide.segments[k].length() } else { 0.0 }
    }

    /// Per span the largest vertex distance either way (plus the sags),
    /// with the spline as a polyline within `delta`.
    fn measure(&self, spline: Spline, knots_t: &[f64], delta: f64) -> Option<Trial> {
        let Ok(states) = spline.sample_within(delta) else { return None };
        let poly: Vec<[f64; 2]> = states.iter().map(|s| [s.x, s.y]).collect();
        let tree = Indexed::new(&poly, false);
        let tr = self.track;
        let m = spline.segments.len();
        let mut spans = vec![(0.0, 0.0, [0.0; 2]); m];
        let slack = tr.sag + delta;
        let to_spline: Vec<End> = tr.points.iter().map(|&p| tree.end(p)).collect();
        for (j, e) in to_spline.iter().enumerate() {
            let (k, d) = (span_of(knots_t, tr.closed, tr.t[j]), e.d);
            if d + slack > spans[k].0 {
                spans[k] = (d + slack, tr.t[j], tr.points[j]);
            }
        }
        // Spline vertices: the span by arc length at the knots.
        let ends = cumulative_lengths(&spline);
        let mut to_track = Vec::with_capacity(poly.len());
        for (st, &q) in states.iter().zip(&poly) {
            let (d, e, f) = self.tree.nearest(q);
            to_track.push(End { p: q, d, edge: e });
            let k = ends.partition_point(|&s| s <= st.s).saturating_sub(1).min(m - 1);
            if d + slack > spans[k].0 {
                let t = tr.t[e] + f * (tr.t[e + 1] - tr.t[e]);
                spans[k] = (d + slack, t, q);
            }
        }
        Some(Trial { spline, spans, to_spline, to_track, tree, delta })
    }

    /// The certified two-sided bound of a trial's spline (measured again
    /// within `SAG_SHARE · tol`), where it is attained, and that measure.
    fn certify(&self, trial: &Trial, knots_t: &[f64]) -> Option<(f64, Directed, Trial)> {
        let tr = self.track;
        let slack = 1e-3 * self.opts.tol;
        let trial = self.measure(trial.spline.clone(), knots_t, SAG_SHARE * self.opts.tol)?;
        let a = directed(&trial.to_spline, tr.closed, &trial.tree, slack, CERTIFY_BUDGET);
        let b = directed(&trial.to_track, false, &self.tree, slack, CERTIFY_BUDGET);
        let worst = if a.bound >= b.bound { a } else { b };
        Some((worst.bound + tr.sag + trial.delta, worst, trial))
    }

    fn worst(trial: &Trial) -> f64 {
        trial.spans.iter().fold(0.0, |m, s| m.max(s.0))
    }
}

/// `Σ_{j<i} L_j` for `i = 0..m`: the arc length where each segment starts.
fn cumulative_lengths(spline: &Spline) -> Vec<f64> {
    spline.segments.iter().scan(0.0, |s, c| Some(std::mem::replace(s, *s + c.length()))).collect()
}

/// Turning of the track between two first knots.
const FIRST_TURN: f64 = std::f64::consts::FRAC_PI_4;

/// The first knots: the ends (open), every corner, and one knot each time
/// the track has turned by `FIRST_TURN` since the last (so that the first
/// spline already follows the track), the turning measured between chords
/// of `4·tol` (shorter wiggles, noise included, are below the tolerance's
/// concern); a closed track has at least three, evenly spaced where it
/// turns too little.
fn initial(track: &Track, tol: f64) -> Vec<f64> {
    let total = track.total();
    let corners_t: Vec<f64> = track.corners.iter().map(|&j| track.t[j]).collect();
    let mut t = corners_t.clone();
    if !track.closed {
        t.extend([0.0, total]);
    }
    let steps = ((total / (4.0 * tol)).ceil() as usize).clamp(2, MAX_FIRST_STEPS);
    let h = total / steps as f64;
    let chord = |i: usize| {
        let (p, q) = (track.point_at(i as f64 * h), track.point_at((i + 1) as f64 * h));
        (q[1] - p[1]).atan2(q[0] - p[0])
    };
    let (mut turned, mut previous) = (0.0, chord(0));
    for i in 1..steps {
        let next = chord(i);
        turned += wrap_angle(next - previous).abs();
        previous = next;
        if turned >= FIRST_TURN {
            // A corner within a chord is the knot of this turn.
            let at = i as f64 * h;
            if !corners_t.iter().any(|&c| (c - at).abs() <= h) {
                t.push(at);
            }
            turned = 0.0;
        }
    }
    if track.closed && t.len() < 3 {
        let first = t.first().copied().unwrap_or(0.0);
        t.extend((1..3).map(|k| (first + k as f64 * total / 3.0) % total));
    }
    t.sort_by(f64::total_cmp);
    // Knots closer than a tenth of tol merge, a corner winning.
    let corner = |v: f64| corners_t.contains(&v);
    let mut kept: Vec<f64> = Vec::with_capacity(t.len());
    for v in t {
        match kept.last_mut() {
            Some(last) if v - *last < 0.1 * tol => {
                if corner(v) && !corner(*last) {
                    *last = v;
                }
            }
            _ => kept.push(v),
        }
    }
    if track.closed && kept.len() > 1 && kept[0] + total - kept[kept.len() - 1] < 0.1 * tol {
        let last = kept.pop().expect("two or more");
        if corner(last) && !corner(kept[0]) {
            kept[0] = last;
            kept.sort_by(f64::total_cmp);
        }
    }
    kept
}

/// Most chords of the first knots' turning measure.
const MAX_FIRST_STEPS: usize = 100_000;

/// The fewest-knots spline within `tol` of the track that this search
/// finds (see the crate doc for the method and its guarantee).
///
/// # Errors
/// [`Error::OutOfRange`] for `tol` not finite and > 0, or at or below the
/// track's own rounding; [`Error::NoCurve`] where no spline within `tol`
/// was found within the bounds on knots and rounds, with the reason.
pub fn fit(track: &Track, opts: FitOptions) -> Result<Fit, Error> {
    let tol = opts.tol;
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(Error::OutOfRange { name: "tol", value: tol, expected: "a finite tol > 0" });
    }
    let size = track.points.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
    if tol <= 1e-9 * size {
        return Err(Error::OutOfRange {
            name: "tol",
            value: tol,
            expected: "a tol above 1e-9 of the coordinates' size (below it the distances are rounding)",
        });
    }
    let corner_t = track.corners.iter().map(|&j| track.t[j]).collect();
    let mut s =
        Search { track, opts, tree: Indexed::new(&track.points, track.closed), corner_t, solves: 0, guide: None };
    let min_gap = (1e-3 * tol).max(1e-9 * track.total());
    let mut knots = initial(track, tol);
    let mut removed_once = false;
    for _ in 0..MAX_ROUNDS {
        let trial = s.evaluate(&knots)?;
        if let Some(t) = &trial {
            s.guide = Some((t.spline.clone(), knots.clone()));
        }
        let failing: Vec<(usize, f64)> = match &trial {
            None => (0..knots.len().saturating_sub(usize::from(!track.closed))).map(|k| (k, f64::NAN)).collect(),
            Some(tl) => {
                let over: Vec<(usize, f64)> =
                    tl.spans.iter().enumerate().filter(|(_, v)| v.0 > ACCEPT * tol).map(|(k, v)| (k, v.1)).collect();
                if over.is_empty() && !removed_once {
                    removed_once = true;
                    knots = remove_knots(&mut s, knots)?;
                    continue;
                }
                if over.is_empty() {
                    let Some((bound, at, fine)) = s.certify(tl, &knots) else {
                        return Err(Error::NoCurve(
                            "the fitted spline cannot be sampled within tol (too long or curled)",
                        ));
                    };
                    if bound <= tol {
                        return Ok(finish(&s, &knots, &fine, bound));
                    }
                    // The bound between vertices: the worst point's span.
                    let (_, e, f) = s.tree.nearest(at.at);
                    let t = track.t[e] + f * (track.t[e + 1] - track.t[e]);
                    vec![(span_of(&knots, track.closed, t), t)]
                } else {
                    over
                }
            }
        };
        let before = knots.len();
        knots = insert(track, &knots, &failing, min_gap);
        if knots.len() == before {
            return Err(Error::NoCurve(
                "no spline within tol was found: the pieces that miss it cannot be split further (a tol at the \
                 input's own detail or noise: give a larger tol)",
            ));
        }
        if knots.len() > truespline_solvers::MAX_KNOTS {
            return Err(Error::NoCurve("no spline within tol was found within the most knots a spline may have"));
        }
    }
    Err(Error::NoCurve("no spline within tol was found within the rounds of the knot search"))
}

/// The span of the knots at `knots` (sorted) holding track position `t`:
/// the last one (closing) for `t` before the first knot of a closed track.
fn span_of(knots: &[f64], closed: bool, t: f64) -> usize {
    let spans = if closed { knots.len() } else { knots.len() - 1 };
    match knots.partition_point(|&k| k <= t) {
        0 if closed => spans - 1,
        i => i.saturating_sub(1).min(spans - 1),
    }
}

/// Knots with one more inside each failing span: at its worst point, or
/// its middle where that is too near an end.
fn insert(track: &Track, knots: &[f64], failing: &[(usize, f64)], min_gap: f64) -> Vec<f64> {
    let total = track.total();
    let m = knots.len();
    let mut out = knots.to_vec();
    for &(k, at) in failing {
        let a = knots[k];
        let b = if k + 1 < m { knots[k + 1] } else { total + if track.closed { knots[0] } else { 0.0 } };
        if b - a < 2.0 * min_gap {
            continue;
        }
        // At the worst point, kept a tenth of the span from its ends (a
        // knot next to another makes a tiny, stiff segment).
        let margin = (0.1 * (b - a)).max(min_gap);
        let t = if at.is_finite() { at.clamp(a + margin, b - margin) } else { 0.5 * (a + b) };
        out.push(if t >= total { t - total } else { t });
    }
    out.sort_by(f64::total_cmp);
    out.dedup();
    out
}

/// Every knot whose removal keeps the fit within tol, removed (one sweep,
/// knots of the lowest neighbouring deviation first).
fn remove_knots(s: &mut Search<'_>, mut knots: Vec<f64>) -> Result<Vec<f64>, Error> {
    let tol = s.opts.tol;
    let fixed = |s: &Search<'_>, knots: &[f64], k: usize| {
        s.is_corner(knots[k])
            || (!s.track.closed && (k == 0 || k + 1 == knots.len()))
            || (s.track.closed && knots.len() <= 3)
    };
    let mut k = 0;
    while k < knots.len() {
        if fixed(s, &knots, k) {
            k += 1;
            continue;
        }
        let mut trial_knots = knots.clone();
        trial_knots.remove(k);
        let mut trial = s.evaluate(&trial_knots)?;
        let near_miss = trial.as_ref().is_some_and(|t| Search::worst(t) <= SLIDE_WITHIN * tol);
        if near_miss && trial.as_ref().is_some_and(|t| Search::worst(t) > ACCEPT * tol) {
            // Slide the two knots beside the merged span along the track.
            for j in [k.wrapping_sub(1), k] {
                if j < trial_knots.len() && !fixed(s, &trial_knots, j) && (!s.track.closed || j > 0) {
                    if let Some((t, better)) = slide(s, &trial_knots, j)? {
                        trial_knots[j] = t;
                        trial = Some(better);
                    }
                }
            }
        }
        let ok = trial.as_ref().is_some_and(|t| Search::worst(t) <= ACCEPT * tol);
        if let (true, Some(t)) = (ok, &trial) {
            s.guide = Some((t.spline.clone(), trial_knots.clone()));
        }
        if ok {
            knots = trial_knots;
        } else {
            k += 1;
        }
    }
    Ok(knots)
}

/// A removal whose spline misses tol by at most this factor is retried
/// with its neighbouring knots slid along the track.
const SLIDE_WITHIN: f64 = 2.0;

/// Golden-section steps of one slide.
const SLIDE_STEPS: usize = 6;

/// Knot `j` moved within its neighbours to the position of least largest
/// deviation by golden section (`SLIDE_STEPS` evaluations), if that
/// lowers it: the position and its trial.
fn slide(s: &mut Search<'_>, knots: &[f64], j: usize) -> Result<Option<(f64, Trial)>, Error> {
    let total = s.track.total();
    let lo = knots[j - 1];
    let hi = knots.get(j + 1).copied().unwrap_or(total);
    let (mut a, mut b) = (lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo));
    let current = knots[j];
    let mut best: Option<(f64, f64, Trial)> = None;
    let at = |s: &mut Search<'_>, t: f64, best: &mut Option<(f64, f64, Trial)>| -> Result<f64, Error> {
        let mut trial_knots = knots.to_vec();
        trial_knots[j] = t;
        Ok(match s.evaluate(&trial_knots)? {
            Some(tr) => {
                let w = Search::worst(&tr);
                if best.as_ref().is_none_or(|b| w < b.1) {
                    *best = Some((t, w, tr));
                }
                w
            }
            None => f64::INFINITY,
        })
    };
    const G: f64 = 0.618_033_988_749_895;
    let (mut x1, mut x2) = (b - G * (b - a), a + G * (b - a));
    let (mut f1, mut f2) = (at(s, x1, &mut best)?, at(s, x2, &mut best)?);
    for _ in 2..SLIDE_STEPS {
        if f1 <= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - G * (b - a);
            f1 = at(s, x1, &mut best)?;
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + G * (b - a);
            f2 = at(s, x2, &mut best)?;
        }
    }
    Ok(best.filter(|b| b.0 != current).map(|(t, _, tr)| (t, tr)))
}

fn finish(s: &Search<'_>, knots: &[f64], trial: &Trial, bound: f64) -> Fit {
    let pieces = trial.spans.iter().map(|&(d, _, p)| PieceError { distance: d, point: p }).collect();
    Fit { spline: trial.spline.clone(), error: bound, pieces, knots_t: knots.to_vec(), solves: s.solves }
}
