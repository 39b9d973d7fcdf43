//! kurbo's curve traits for the elastic segment (feature `kurbo`), so that
//! Rust code built on kurbo takes an elastica like any of its curves:
//! [`KurboElastica`] implements `ParamCurve`, `ParamCurveDeriv`,
//! `ParamCurveArclen` (exact), `ParamCurveCurvature`, `ParamCurveNearest`
//! (global, `truespline-geometry`) and `ParamCurveFit`, so
//! `kurbo::fit_to_bezpath` works on it; [`KurboElastica::to_bezpath`] is
//! kurbo's optimising fit.
//!
//! kurbo's parameter is `t = s/L ∈ [0, 1]`, so its derivatives are `L·t̂`
//! and `L²κ n̂`; its curvature follows kurbo's sign convention
//! (`d'' × d'/|d'|³`, the opposite of the elastica's κ, as for kurbo's own
//! cubics).
//!
//! Which fitter: [`crate::fit_bezier`] guarantees the distance tolerance
//! by measuring it on the exact curve and puts knots of a spline at piece
//! ends; kurbo's `fit_to_bezpath_opt` minimises the piece count for an
//! accuracy measured on its own samples (usually fewer pieces).

use kurbo::{BezPath, CurveFitSample, ParamCurve, ParamCurveArclen, ParamCurveDeriv, ParamCurveFit, Point, Vec2};
use std::ops::Range;
use truespline_core::{ArcLengthCurve, Elastica, Error};
use truespline_geometry::{nearest, CurvatureBounds};

/// An elastic segment seen by kurbo (parameter `t = s/L`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KurboElastica(pub Elastica);

/// The derivative of a [`KurboElastica`]: `L·(cos θ, sin θ)` at `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KurboTangent(pub Elastica);

/// The second derivative: `L²κ·(−sin θ, cos θ)` at `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KurboNormal(pub Elastica);

fn state(c: &Elastica, t: f64) -> truespline_core::CurveState {
    // t outside [0, 1] (kurbo probes the ends) is clamped; an evaluation
    // inside the segment cannot fail.
    let s = (t * c.length()).clamp(0.0, c.length());
    c.state(s).expect("a state inside the segment")
}

fn sub(c: &Elastica, range: Range<f64>) -> Elastica {
    let l = c.length();
    c.subsegment((range.start * l).clamp(0.0, l), (range.end * l).clamp(0.0, l)).unwrap_or(*c)
}

impl ParamCurve for KurboElastica {
    fn eval(&self, t: f64) -> Point {
        let st = state(&self.0, t);
        Point::new(st.x, st.y)
    }
    fn subsegment(&self, range: Range<f64>) -> Self {
        KurboElastica(sub(&self.0, range))
    }
}

impl ParamCurve for KurboTangent {
    fn eval(&self, t: f64) -> Point {
        let st = state(&self.0, t);
        let l = self.0.length();
        Point::new(l * st.theta.cos(), l * st.theta.sin())
    }
    fn subsegment(&self, range: Range<f64>) -> Self {
        KurboTangent(sub(&self.0, range))
    }
}

impl ParamCurve for KurboNormal {
    fn eval(&self, t: f64) -> Point {
        let st = state(&self.0, t);
        let l = self.0.length();
        Point::new(-l * l * st.kappa * st.theta.sin(), l * l * st.kappa * st.theta.cos())
    }
    fn subsegment(&self, range: Range<f64>) -> Self {
        KurboNormal(sub(&self.0, range))
    }
}

impl ParamCurveDeriv for KurboElastica {
    type DerivResult = KurboTangent;
    fn deriv(&self) -> KurboTangent {
        KurboTangent(self.0)
    }
}

impl ParamCurveDeriv for KurboTangent {
    type DerivResult = KurboNormal;
    fn deriv(&self) -> KurboNormal {
        KurboNormal(self.0)
    }
}

impl ParamCurveArclen for KurboElastica {
    /// Exact: the segment is parametrised by arc length.
    fn arclen(&self, _accuracy: f64) -> f64 {
        self.0.length()
    }
    fn inv_arclen(&self, arclen: f64, _accuracy: f64) -> f64 {
        let l = self.0.length();
        if l > 0.0 {
            (arclen / l).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }
}

impl kurbo::ParamCurveCurvature for KurboElastica {}

impl kurbo::ParamCurveNearest for KurboElastica {
    /// The globally nearest point ([`truespline_geometry::nearest`]).
    fn nearest(&self, p: Point, accuracy: f64) -> kurbo::Nearest {
        let c = &self.0;
        let b = CurvatureBounds::of_elastica([c]);
        let tol = accuracy.max(1e-15 * c.length().max(1.0));
        match nearest(c, [p.x, p.y], b, tol) {
            Ok(n) => {
                kurbo::Nearest { distance_sq: n.distance * n.distance, t: n.s / c.length().max(f64::MIN_POSITIVE) }
            }
            Err(_) => kurbo::Nearest { distance_sq: f64::INFINITY, t: 0.0 },
        }
    }
}

impl ParamCurveFit for KurboElastica {
    fn sample_pt_tangent(&self, t: f64, _sign: f64) -> CurveFitSample {
        let (p, d) = self.sample_pt_deriv(t);
        CurveFitSample { p, tangent: d }
    }
    fn sample_pt_deriv(&self, t: f64) -> (Point, Vec2) {
        let st = state(&self.0, t);
        let l = self.0.length();
        (Point::new(st.x, st.y), Vec2::new(l * st.theta.cos(), l * st.theta.sin()))
    }
    /// An elastica is smooth: no cusps or corners.
    fn break_cusp(&self, _range: Range<f64>) -> Option<f64> {
        None
    }
}

impl KurboElastica {
    /// kurbo's optimising Bézier fit (`fit_to_bezpath_opt`) within `accuracy`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `accuracy` not finite and > 0.
    pub fn to_bezpath(&self, accuracy: f64) -> Result<BezPath, Error> {
        if !(accuracy > 0.0 && accuracy.is_finite()) {
            return Err(Error::OutOfRange { name: "accuracy", value: accuracy, expected: "accuracy > 0" });
        }
        Ok(kurbo::fit_to_bezpath_opt(self, accuracy))
    }

    /// Its arc length (exact).
    pub fn length(&self) -> f64 {
        ArcLengthCurve::length(&self.0)
    }
}
