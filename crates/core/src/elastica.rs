//! The exact plane elastic curve segment with tension σ.
//!
//! An elastic curve is an arc-length parametrised plane curve whose curvature
//! satisfies (Brunnett–Wendt 1994, eq. 3)
//!
//! ```text
//! κ''(s) + κ³(s)/2 − σ κ(s)/2 = 0 .
//! ```
//!
//! A segment is fixed by its start pose `(x0, y0, θ0)`, `σ`, `κ(0) = κ0`,
//! `κ'(0) = κ0'` and its length `L`. Everything is evaluated in closed form:
//!
//! * `κ_m² − σ = R = sqrt(4κ0'² + (κ0² − σ)²)` (BW Theorem 2 with eq. 8);
//! * inflectional (`κ_m² > 2σ`): `κ(s) = κ_m cn(α(s − s_m) | k²)`,
//!   `α = sqrt(R/2)`, `k² = κ_m²/(2R)` (BW eqs. 4–5);
//! * non-inflectional (`κ_m² ≤ 2σ`): `κ(s) = κ_m dn(κ_m(s − s_m)/2 | 1/k²)`
//!   (BW eq. 6), which contains the circle `κ_m² = σ` (parameter 0) and the
//!   borderline `κ_m² = 2σ` (parameter 1, `κ = κ_m sech`);
//! * the turning angle from BW eqs. 9 and 11 in half-angle form:
//!   `ψ − φ = 2 atan2(k sn, dn)` (inflectional), `ψ − φ = 2 am` (non-infl.),
//!   where `φ` is the tangent angle at a curvature maximum, BW eq. 7:
//!   `cos φ = (κ0² − σ)/R`, `sin φ = 2κ0'/R`;
//! * the point from the representation theorem, BW eq. 13, written as
//!   `x(s) − x(0) = I_c e + I_s n` with `e = C(ϑ + φ)`, `n = C'(ϑ + φ)` and
//!   `I_c = ∫cos(ψ − φ)`, `I_s = ∫sin(ψ − φ)`. BW eqs. 10 and 12 are
//!   `I_s = −2(κ(s) − κ0)/R` and `E(s) − σs = R·I_c`; we evaluate
//!   both integrals through `D(am u | m) = ∫sn²` and the addition theorems of
//!   `sn, cn, dn` and `D` (DLMF 22.8.1–3, 22.16.27) so that no factor `1/R`
//!   or `1/κ_m` multiplies a difference of nearly equal numbers: the near
//!   circle, the near straight line and the near borderline stay exact.
//!
//! Phases are never computed as `s − s_m`: the Jacobi values at `s = 0` come
//! algebraically from `κ0, κ0'`, and the values at `s` from the addition
//! theorem with the argument `u(s) − u(0)`, which is small when `s` is.

use crate::curve::{check_sample_count, ArcLengthCurve, BBox, CurveState, Extremum, Pose, MAX_LISTED};
use crate::error::{finite, Error};
use crate::jacobi::{JacobiParam, JacobiValues, MAX_HALF_PERIODS};
use std::f64::consts::{FRAC_PI_2, PI};

/// Bisection steps when locating a point of given tangent angle (bounding
/// box): 64 halvings of a bracket reach the spacing of doubles.
const MAX_BISECTION: usize = 64;

/// `sample` evaluates the Jacobi functions directly at every this many
/// points and steps by the addition theorem in between: each step rounds a
/// few ulp, so 32 steps stay below 1e-14 while costing a fifth of a direct
/// evaluation.
const SAMPLE_ANCHOR: usize = 32;

/// `length_to` returns a whole period T when the end data match the start
/// data to within this fraction of the period (Theorem 7: L ∈ (0, T], and
/// L = T when κ1 = κ0, κ1' = κ0'; rounding must not turn that into 0+).
const WHOLE_PERIOD_TOL: f64 = 1e-12;

/// Euler's classes of elastic curve segments, as in BW Theorem 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Regime {
    /// `κ ≡ 0`.
    Line,
    /// `κ ≡ ±sqrt(σ)`, `κ_m² = σ` (σ > 0).
    Circle,
    /// `σ < κ_m² < 2σ`: κ keeps its sign, `κ = κ_m dn`.
    NonInflectional,
    /// `κ_m² = 2σ`: `κ = κ_m sech(κ_m (s − s_m)/2)`, one loop, infinite period.
    Borderline,
    /// `κ_m² > 2σ`: κ changes sign, `κ = κ_m cn`. For σ = 0 this is Horn's
    /// rectangular elastica (`k² = 1/2`).
    Inflectional,
}

impl Regime {
    /// Stable lower-case name, used by the bindings and JSON output.
    pub fn name(self) -> &'static str {
        match self {
            Regime::Line => "line",
            Regime::Circle => "circle",
            Regime::NonInflectional => "non_inflectional",
            Regime::Borderline => "borderline",
            Regime::Inflectional => "inflectional",
        }
    }
}

/// A curve point and data in the start frame (start at the origin, tangent
/// along +x), in the frame where κ0 ≥ 0 for non-inflectional curves.
#[derive(Debug, Clone, Copy)]
struct Local {
    x: f64,
    y: f64,
    psi: f64,
    kappa: f64,
    dkappa: f64,
    energy: f64,
}

/// The closed-form description of κ and of the integrals, computed once.
#[derive(Debug, Clone, Copy)]
struct Shape {
    regime: Regime,
    /// Non-inflectional curves are evaluated for |κ0| and reflected back.
    sign: f64,
    /// `|κ_m|`.
    kappa_m: f64,
    /// `R = κ_m² − σ ≥ 0`.
    r: f64,
    /// `du/ds`: `α = sqrt(R/2)` (cn form) or `κ_m/2` (dn form).
    rate: f64,
    jac: JacobiParam,
    /// Jacobi argument and values at s = 0.
    u0: f64,
    s0: f64,
    c0: f64,
    d0: f64,
    /// Direction of a curvature maximum relative to the start tangent.
    cos_phi: f64,
    sin_phi: f64,
}

/// `(sqrt(R − a), sqrt(R + a))` for `R = hypot(t, a)`, `t = 2|κ0'|`,
/// without squaring `t`: `(R − a)(R + a) = t²`, so the smaller root is
/// `t / sqrt` of the larger. Squaring would underflow for
/// `|κ0'| ≲ 1e-154·R` and leave a sine and cosine that are not a pair (a
/// curve rotated by 90°).
#[inline(always)]
fn half_angle_roots(a: f64, t: f64, r: f64) -> (f64, f64) {
    if a >= 0.0 {
        let big = (r + a).sqrt();
        (t / big, big)
    } else {
        let big = (r - a).sqrt();
        (big, t / big)
    }
}

/// The binary exponent `j` that brings the larger of `|σ|`, `κ0²`, `|κ0'|`
/// near 1 under the exact similarity `(σ, κ0, κ0') → (4ʲσ, 2ʲκ0, 4ʲκ0')`
/// (the curve scaled by `2⁻ʲ`); 0 for data within `2^±200`, which need
/// none, and at most 1000. Data of magnitude `1e-300` would otherwise be
/// squared into the subnormal range.
#[inline(always)]
fn normalising_exponent(sigma: f64, kappa0: f64, dkappa0: f64) -> i32 {
    // Every construction comes here: ordinary data by comparisons alone.
    let top = sigma.abs().max(kappa0 * kappa0).max(dkappa0.abs());
    if (f64::powi(2.0, -200)..=f64::powi(2.0, 200)).contains(&top) {
        return 0;
    }
    let e = |v: f64| if v == 0.0 { f64::NEG_INFINITY } else { v.abs().log2() };
    let top = e(sigma).max(2.0 * e(kappa0)).max(e(dkappa0));
    if top.is_finite() && top.abs() > 200.0 {
        // At most 2¹⁰⁰⁰ (finite): a subnormal κ0 then still scales to 1e-23.
        (-(top / 2.0).round()).min(1000.0) as i32
    } else {
        0
    }
}

impl Shape {
    /// The shape of `(σ, κ0, κ0')`, computed for exactly rescaled data
    /// where they are very small or very large (see
    /// [`normalising_exponent`]): only `κ_m`, `R` and the rate carry a
    /// dimension, and they are scaled back exactly.
    #[inline(always)]
    fn new(sigma: f64, kappa0: f64, dkappa0: f64) -> Result<Shape, Error> {
        let j = normalising_exponent(sigma, kappa0, dkappa0);
        if j == 0 {
            return Self::unit(sigma, kappa0, dkappa0);
        }
        // 4ʲ as 2ʲ·2ʲ: for subnormal data 4ʲ itself would overflow.
        let f = 2f64.powi(j);
        Self::check_range(sigma, kappa0, dkappa0)?;
        let mut shape = Self::unit(sigma * f * f, kappa0 * f, dkappa0 * f * f)?;
        shape.kappa_m /= f;
        shape.r = shape.r / f / f;
        shape.rate /= f;
        Ok(shape)
    }

    /// Refuses data whose `R` or `N` overflow (see [`Shape::unit`]).
    fn check_range(sigma: f64, kappa0: f64, dkappa0: f64) -> Result<(), Error> {
        let k2 = kappa0 * kappa0;
        let r = (2.0 * dkappa0).hypot(k2 - sigma);
        let n = 4.0 * dkappa0 * dkappa0 + k2 * (k2 - 2.0 * sigma);
        if r.is_finite() && n.is_finite() && (sigma.abs() + r).is_finite() {
            Ok(())
        } else {
            Err(Error::OutOfRange {
                name: "kappa0",
                value: kappa0,
                expected: "curvature data with kappa0^2, dkappa0 and sigma below 1e150 in magnitude",
            })
        }
    }

    /// [`Shape::new`] for data of moderate size.
    #[inline(always)]
    fn unit(sigma: f64, kappa0: f64, dkappa0: f64) -> Result<Shape, Error> {
        let line = |jac| Shape {
            regime: Regime::Line,
            sign: 1.0,
            kappa_m: 0.0,
            r: 0.0,
            rate: 0.0,
            jac,
            u0: 0.0,
            s0: 0.0,
            c0: 1.0,
            d0: 1.0,
            cos_phi: 1.0,
            sin_phi: 0.0,
        };
        if kappa0 == 0.0 && dkappa0 == 0.0 {
            return Ok(line(JacobiParam::new(0.0, 1.0)?));
        }
        let k2 = kappa0 * kappa0;
        let a = k2 - sigma;
        let r = (2.0 * dkappa0).hypot(a);
        // N = (R − σ)(R + σ) = 4κ0'² + κ0²(κ0² − 2σ): its sign decides Theorem 2 (iii)/(iv).
        let n = 4.0 * dkappa0 * dkappa0 + k2 * (k2 - 2.0 * sigma);
        if !(r.is_finite() && n.is_finite() && (sigma.abs() + r).is_finite()) {
            Self::check_range(sigma, kappa0, dkappa0)?;
        }
        // sqrt(R − a) and sqrt(R + a) without cancellation or underflow.
        let (root_minus, root_plus) = half_angle_roots(a, 2.0 * dkappa0.abs(), r);
        if sigma <= 0.0 || n > 0.0 {
            // Inflectional, BW eqs. 4–5.
            let r_minus_sigma = if sigma > 0.0 { n / (r + sigma) } else { r - sigma };
            let km2 = if sigma >= 0.0 { sigma + r } else { n / r_minus_sigma };
            let kappa_m = km2.sqrt();
            if !(kappa_m > 0.0 && r > 0.0) {
                // κ_m² underflowed: |κ| < 1e-154 everywhere, a line to all digits.
                return Ok(line(JacobiParam::new(0.0, 1.0)?));
            }
            let m = (km2 / (2.0 * r)).min(1.0);
            let mc = (r_minus_sigma / (2.0 * r)).clamp(0.0, 1.0);
            let jac = JacobiParam::new(m, mc)?;
            let c0 = (kappa0 / kappa_m).clamp(-1.0, 1.0);
            let s0 = ((root_minus / kappa_m).min(1.0)).copysign(-dkappa0);
            let d0 = (mc + m * c0 * c0).sqrt();
            Ok(Shape {
                regime: Regime::Inflectional,
                sign: 1.0,
                kappa_m,
                r,
                rate: (0.5 * r).sqrt(),
                jac,
                u0: jac.arg_from(s0, c0),
                s0,
                c0,
                d0,
                cos_phi: a / r,
                sin_phi: 2.0 * dkappa0 / r,
            })
        } else {
            // Non-inflectional, BW eq. 6, in the frame where κ0 > 0.
            let sign = kappa0.signum();
            let dk = sign * dkappa0;
            let km2 = sigma + r;
            let kappa_m = km2.sqrt();
            if r == 0.0 {
                let jac = JacobiParam::new(0.0, 1.0)?;
                return Ok(Shape { regime: Regime::Circle, sign, kappa_m, r, rate: 0.5 * kappa_m, jac, ..line(jac) });
            }
            let m = (2.0 * r / km2).min(1.0);
            let mc = (-n / (km2 * km2)).clamp(0.0, 1.0);
            let jac = JacobiParam::new(m, mc)?;
            let root_2r = (2.0 * r).sqrt();
            let s0 = ((root_minus / root_2r).min(1.0)).copysign(-dk);
            let c0 = (root_plus / root_2r).min(1.0);
            Ok(Shape {
                regime: if mc == 0.0 { Regime::Borderline } else { Regime::NonInflectional },
                sign,
                kappa_m,
                r,
                rate: 0.5 * kappa_m,
                jac,
                u0: jac.arg_from(s0, c0),
                s0,
                c0,
                d0: (kappa0.abs() / kappa_m).min(1.0),
                cos_phi: a / r,
                sin_phi: 2.0 * dk / r,
            })
        }
    }

    fn inflectional(&self) -> bool {
        self.regime == Regime::Inflectional
    }

    /// Closed-form evaluation at arc length `s`, start frame; the tangent
    /// angle only where `angle` (else NaN: it costs two `atan2`).
    #[inline]
    fn local(&self, s: f64, angle: bool) -> Result<Local, Error> {
        Ok(self.local_from(s, &self.jac.eval_reduced(self.rate * s)?.0, angle))
    }

    /// As [`local`](Self::local), given the Jacobi values at `v = rate·s`
    /// (their amplitude is not used).
    #[inline]
    fn local_from(&self, s: f64, j: &JacobiValues, angle: bool) -> Local {
        if self.regime == Regime::Line {
            return Local { x: s, y: 0.0, psi: 0.0, kappa: 0.0, dkappa: 0.0, energy: 0.0 };
        }
        let (m, km) = (self.jac.m(), self.kappa_m);
        let (s0, c0, d0) = (self.s0, self.c0, self.d0);
        let v = self.rate * s;
        let (sn, cn, dn) = (j.sn, j.cn, j.dn);
        // Addition theorem DLMF 22.8.1–3 for u0 + v; the denominator
        // 1 − m s0² sn² written as mc + m (c0² + s0² cn²), free of cancellation.
        let den = self.jac.mc() + m * (c0 * c0 + s0 * s0 * cn * cn);
        let sn1 = (s0 * cn * dn + sn * c0 * d0) / den;
        let cn1 = (c0 * cn - s0 * sn * d0 * dn) / den;
        let dn1 = (d0 * dn - m * s0 * sn * c0 * cn) / den;
        // D(u0 + v) − D(u0) = D(v) + sn(u0) sn(v) sn(u0 + v), from the
        // addition theorem of Jacobi's epsilon function (DLMF 22.16.27).
        let dd = j.d + s0 * sn * sn1;
        let (i_c, i_s, psi, kappa, dkappa, energy);
        if self.inflectional() {
            let alpha = self.rate;
            // cn(u0 + v) − cn(u0), each term O(v): cn v − 1 = −sn²/(1 + cn).
            let cm1 = if cn > 0.0 { -sn * sn / (1.0 + cn) } else { cn - 1.0 };
            let dcn = (c0 * cm1 + m * c0 * s0 * s0 * sn * sn - s0 * d0 * sn * dn) / den;
            let k = m.sqrt();
            psi = if angle { 2.0 * angle_difference(k * sn1, dn1, k * s0, d0) } else { f64::NAN };
            kappa = km * cn1;
            dkappa = -km * alpha * sn1 * dn1;
            // (dd/α first: 1/α overflows for curvatures below 1e-308.)
            i_c = s - 2.0 * m * (dd / alpha);
            // κ_m/α is O(1); α² alone underflows for curvatures below 1e-154.
            let km_alpha = km / alpha;
            i_s = -km_alpha * (dcn / alpha);
            energy = km_alpha * km * (v - dd);
        } else {
            // (dn(u0 + v) − dn(u0)) / m, each term O(v): (dn v − 1)/m = −sn²/(1 + dn).
            let ddn_m = (-d0 * sn * sn / (1.0 + dn) + d0 * s0 * s0 * sn * sn - s0 * c0 * sn * cn) / den;
            psi = if angle {
                let big_k = self.jac.quarter_period();
                let q = if big_k.is_finite() { ((self.u0 + v) / (2.0 * big_k)).round() } else { 0.0 };
                let flip = if q.rem_euclid(2.0) == 1.0 { -1.0 } else { 1.0 };
                2.0 * (q * PI + angle_difference(flip * sn1, flip * cn1, s0, c0))
            } else {
                f64::NAN
            };
            kappa = km * dn1;
            dkappa = -self.r * sn1 * cn1;
            i_c = s - 4.0 * (dd / km);
            i_s = -4.0 * (ddn_m / km);
            energy = km * km * s - 2.0 * km * m * dd;
        }
        let (cp, sp) = (self.cos_phi, self.sin_phi);
        let g = self.sign;
        Local {
            x: i_c * cp - i_s * sp,
            y: g * (i_c * sp + i_s * cp),
            psi: g * psi,
            kappa: g * kappa,
            dkappa: g * dkappa,
            // ∫κ² ≥ 0: near the saddle κ ≡ 0 both forms above cancel to
            // rounding (~1e-16·κ_m²s), which can fall below zero.
            energy: energy.max(0.0),
        }
    }

    /// Jacobi argument at arc length s (for locating extrema and zeros).
    fn arg(&self, s: f64) -> f64 {
        self.u0 + self.rate * s
    }

    /// The Jacobi argument, in the range used for `u0`, of the point of the
    /// curvature orbit with curvature `kappa` and derivative `dkappa` (the
    /// same algebra as for the start values in [`Shape::new`]).
    fn arg_of(&self, kappa: f64, dkappa: f64) -> f64 {
        let km = self.kappa_m;
        if self.inflectional() {
            let c = (kappa / km).clamp(-1.0, 1.0);
            let s = (1.0 - c * c).max(0.0).sqrt().copysign(-dkappa);
            self.jac.arg_from(s, c)
        } else {
            let (k, dk) = (self.sign * kappa, self.sign * dkappa);
            let a = k * k - (km * km - self.r);
            let (root_minus, root_plus) = half_angle_roots(a, 2.0 * dk.abs(), self.r);
            let root_2r = (2.0 * self.r).sqrt();
            let s = (root_minus / root_2r).min(1.0).copysign(-dk);
            let c = (root_plus / root_2r).min(1.0);
            self.jac.arg_from(s, c)
        }
    }
}

/// `atan2(a, b) − atan2(c, d)` for `b, d ≥ 0` (both angles in
/// `[−π/2, π/2]`): where the difference is within `π/2` (the scalar
/// product is positive) one `atan2` of it, `atan2(ad − bc, bd + ac)`,
/// else the two (the difference near `±π` is on the branch cut of the
/// one).
#[inline]
fn angle_difference(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let dot = b * d + a * c;
    if dot > 0.0 {
        (a * d - b * c).atan2(dot)
    } else {
        a.atan2(b) - c.atan2(d)
    }
}

/// One plane elastic curve segment with tension σ, in closed form.
///
/// Defined by its start pose, σ, κ(0), κ'(0) and length L ≥ 0; satisfies
/// `κ'' + κ³/2 − σκ/2 = 0` (BW eq. 3) exactly. See the module text for the
/// formulas. Any real σ is allowed; scaling the curve by λ maps σ to σ/λ².
#[derive(Debug, Clone, Copy)]
pub struct Elastica {
    start: Pose,
    /// `(sin θ0, cos θ0)`.
    start_dir: (f64, f64),
    sigma: f64,
    kappa0: f64,
    dkappa0: f64,
    length: f64,
    shape: Shape,
}

impl PartialEq for Elastica {
    fn eq(&self, o: &Self) -> bool {
        self.start == o.start
            && self.sigma == o.sigma
            && self.kappa0 == o.kappa0
            && self.dkappa0 == o.dkappa0
            && self.length == o.length
    }
}

impl Elastica {
    /// [`Elastica::new`] for data from outside (the Python constructor):
    /// also refuses a curve whose end pose or energy is not finite in
    /// double precision, which [`Elastica::new`] (on the solvers' hot
    /// path) does not evaluate.
    ///
    /// # Errors
    /// As [`Elastica::new`]; [`Error::OutOfRange`] (`length`) where the end
    /// or the energy overflows.
    pub fn new_checked(start: Pose, sigma: f64, kappa0: f64, dkappa0: f64, length: f64) -> Result<Self, Error> {
        let c = Self::new(start, sigma, kappa0, dkappa0, length)?;
        let e = c.end();
        if [e.x, e.y, e.theta, e.kappa, e.dkappa, e.energy, c.total_energy()].iter().all(|v| v.is_finite()) {
            Ok(c)
        } else {
            Err(Error::OutOfRange {
                name: "length",
                value: length,
                expected: "a curve whose end pose and energy are finite in double precision \
                           (smaller curvature data or a shorter length)",
            })
        }
    }

    /// The segment with start pose `start`, tension `sigma`, `κ(0) = kappa0`,
    /// `κ'(0) = dkappa0` and length `length`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf arguments (named), and
    /// [`Error::OutOfRange`] for `length < 0`, curvature data so large that
    /// `κ_m²` overflows, or a length of more than 10¹³ half periods.
    // Always inlined, with `Shape::new` and `JacobiParam::new`: the struct is
    // 450 bytes (the Landen arrays), and moving it through the `Result`s
    // cost 12 % of the tension search.
    #[inline(always)]
    pub fn new(start: Pose, sigma: f64, kappa0: f64, dkappa0: f64, length: f64) -> Result<Self, Error> {
        finite("x0", start.x)?;
        finite("y0", start.y)?;
        finite("theta0", start.theta)?;
        finite("sigma", sigma)?;
        finite("kappa0", kappa0)?;
        finite("dkappa0", dkappa0)?;
        finite("length", length)?;
        if length < 0.0 {
            return Err(Error::OutOfRange { name: "length", value: length, expected: "length >= 0" });
        }
        let shape = Shape::new(sigma, kappa0, dkappa0)?;
        let half_periods = shape.rate * length / (2.0 * shape.jac.quarter_period());
        if half_periods > MAX_HALF_PERIODS {
            return Err(Error::OutOfRange {
                name: "length",
                value: length,
                expected: "a length of at most 1e13 half periods of the curvature",
            });
        }
        Ok(Elastica { start, start_dir: start.theta.sin_cos(), sigma, kappa0, dkappa0, length, shape })
    }

    /// The same curve (start, σ, κ0, κ0') with another length; reuses the
    /// closed-form set-up, so it costs far less than [`new`](Self::new).
    ///
    /// # Errors
    /// As [`new`](Self::new) for the length.
    pub fn with_length(&self, length: f64) -> Result<Self, Error> {
        finite("length", length)?;
        if length < 0.0 {
            return Err(Error::OutOfRange { name: "length", value: length, expected: "length >= 0" });
        }
        if self.shape.rate * length / (2.0 * self.shape.jac.quarter_period()) > MAX_HALF_PERIODS {
            return Err(Error::OutOfRange {
                name: "length",
                value: length,
                expected: "a length of at most 1e13 half periods of the curvature",
            });
        }
        Ok(Elastica { length, ..*self })
    }

    /// Start pose.
    pub fn start(&self) -> Pose {
        self.start
    }
    /// Tension σ.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }
    /// `κ(0)`.
    pub fn kappa0(&self) -> f64 {
        self.kappa0
    }
    /// `κ'(0)`.
    pub fn dkappa0(&self) -> f64 {
        self.dkappa0
    }
    /// Length L.
    pub fn length(&self) -> f64 {
        self.length
    }
    /// Euler class of the curve (BW Theorem 2).
    pub fn regime(&self) -> Regime {
        self.shape.regime
    }
    /// Whether κ changes sign on the extended curve: `κ_m² > 2σ` (BW Thm 2 iii).
    pub fn is_inflectional(&self) -> bool {
        self.shape.inflectional()
    }

    /// `κ_m`, the extremal curvature of the extended curve (BW Thm 2 i):
    /// `κ_m² = σ + sqrt(4κ0'² + (κ0² − σ)²)` (supplement to BW Thm 7).
    /// Signed like κ for non-inflectional curves, `≥ 0` otherwise; 0 for a line.
    pub fn kappa_m(&self) -> f64 {
        self.shape.sign * self.shape.kappa_m
    }

    /// The Jacobi parameter `m` of the closed form: `k² = κ_m²/(2(κ_m² − σ))`
    /// for the cn form (BW eq. 5), `1/k²` for the dn form (BW eq. 6); 0 for
    /// line and circle, 1 on the borderline.
    pub fn parameter(&self) -> f64 {
        self.shape.jac.m()
    }

    /// The elliptic modulus `sqrt(parameter())`.
    pub fn modulus(&self) -> f64 {
        self.shape.jac.m().sqrt()
    }

    /// Period T of κ: `4K(k²)/sqrt((κ_m² − σ)/2)` (inflectional) or
    /// `4K(1/k²)/|κ_m|` (non-inflectional; the circumference for a circle),
    /// BW appendix. `+inf` for the borderline and the line.
    pub fn period(&self) -> f64 {
        match self.shape.regime {
            Regime::Line | Regime::Borderline => f64::INFINITY,
            // cn has period 4K in u, dn has period 2K.
            Regime::Inflectional => 4.0 * self.shape.jac.quarter_period() / self.shape.rate,
            _ => 2.0 * self.shape.jac.quarter_period() / self.shape.rate,
        }
    }

    /// The arc length `L ∈ (0, T]` at which the curvature first takes the
    /// values `κ(L) = kappa1`, `κ'(L) = dkappa1` (Brunnett–Wendt Theorem 7
    /// and its supplement), or `None` where Theorem 7 (ii) says there is
    /// none: the data are off the curvature orbit (eq. 30,
    /// `4κ1'² = (κ_m² − σ)² − (κ1² − σ)²`, violated by more than `tol`
    /// relative to `(κ_m² − σ)²`), have the wrong sign for a
    /// non-inflectional curve, or the curve is a line or circle (κ constant,
    /// L not unique). On the borderline (T = ∞) the one `L > 0` is returned.
    ///
    /// Computed as the difference of Jacobi arguments `u(L) − u(0)` reduced
    /// modulo the period of κ in `u`. The supplement's own case table with
    /// `int_i = el2(...)` is `truespline_solvers::supplement_length`; the
    /// tests check that both agree.
    pub fn length_to(&self, kappa1: f64, dkappa1: f64, tol: f64) -> Option<f64> {
        let sh = &self.shape;
        if matches!(sh.regime, Regime::Line | Regime::Circle) || !kappa1.is_finite() || !dkappa1.is_finite() {
            return None;
        }
        let r = sh.r;
        let on_orbit = 4.0 * dkappa1 * dkappa1 - (r * r - (kappa1 * kappa1 - self.sigma).powi(2));
        if on_orbit.abs() > tol * r * r || (!sh.inflectional() && sh.sign * kappa1 <= 0.0) {
            return None;
        }
        let du = sh.arg_of(kappa1, dkappa1) - sh.u0;
        let k = sh.jac.quarter_period();
        let period_u = if sh.inflectional() { 4.0 * k } else { 2.0 * k };
        let du = if period_u.is_finite() {
            let w = du - period_u * (du / period_u).floor();
            // κ1, κ1' equal to κ0, κ0' up to rounding: a whole period, not 0+.
            let whole = WHOLE_PERIOD_TOL * period_u;
            if w > whole && w < period_u - whole {
                w
            } else {
                period_u
            }
        } else if du > 0.0 {
            du
        } else {
            return None;
        };
        Some(du / sh.rate)
    }

    /// Length measured in periods of κ, `L/T` (0 when T is infinite).
    pub fn periods(&self) -> f64 {
        let t = self.period();
        if t.is_finite() {
            self.length / t
        } else {
            0.0
        }
    }

    /// State at arc length `s` (any finite `s`; outside `[0, L]` this is the
    /// analytic extension of the segment).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf `s`, [`Error::OutOfRange`] when `s`
    /// is more than 10¹³ half periods away.
    pub fn state(&self, s: f64) -> Result<CurveState, Error> {
        finite("s", s)?;
        if s == 0.0 {
            return Ok(self.start_state());
        }
        Ok(self.place(s, &self.shape.local(s, true)?))
    }

    /// Position `(x(s), y(s))` at arc length `s`: as [`state`](Self::state)
    /// without the tangent angle, which saves its two `atan2` (the solvers'
    /// searches need only the end point).
    ///
    /// # Errors
    /// As [`state`](Self::state).
    pub fn point(&self, s: f64) -> Result<(f64, f64), Error> {
        finite("s", s)?;
        if s == 0.0 {
            return Ok((self.start.x, self.start.y));
        }
        let c = self.place(s, &self.shape.local(s, false)?);
        Ok((c.x, c.y))
    }

    /// The defining data at s = 0, exactly as given.
    fn start_state(&self) -> CurveState {
        let p = self.start;
        CurveState { s: 0.0, x: p.x, y: p.y, theta: p.theta, kappa: self.kappa0, dkappa: self.dkappa0, energy: 0.0 }
    }

    /// Start-frame data to the caller's frame.
    #[inline]
    fn place(&self, s: f64, l: &Local) -> CurveState {
        let (sin_t, cos_t) = self.start_dir;
        CurveState {
            s,
            x: self.start.x + l.x * cos_t - l.y * sin_t,
            y: self.start.y + l.x * sin_t + l.y * cos_t,
            theta: self.start.theta + l.psi,
            kappa: l.kappa,
            dkappa: l.dkappa,
            energy: l.energy,
        }
    }

    /// State at the end, `s = L`.
    pub fn end(&self) -> CurveState {
        // L was checked against the period bound in `new`.
        self.state(self.length).unwrap_or_default()
    }

    /// `n ≥ 2` states uniformly spaced in arc length, `s_i = iL/(n − 1)`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `n < 2`.
    pub fn sample(&self, n: usize) -> Result<Vec<CurveState>, Error> {
        self.sample_range(n, 0..n)
    }

    /// The samples with indices in `range` of [`sample`](Self::sample)`(n)`,
    /// identical to those of the full call (for splitting work across threads).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for `n < 2` or a range beyond `n`.
    pub fn sample_range(&self, n: usize, range: std::ops::Range<usize>) -> Result<Vec<CurveState>, Error> {
        check_sample_count(n)?;
        if range.end > n || range.start > range.end {
            return Err(Error::OutOfRange { name: "range", value: range.end as f64, expected: "a range within 0..n" });
        }
        let h = self.length / (n - 1) as f64;
        let sh = &self.shape;
        let step = sh.jac.eval(sh.rate * h)?;
        let mut out = Vec::with_capacity(range.len());
        let mut j = step;
        // Stepping needs a step of at most K (and is pointless for a line).
        let direct = sh.regime == Regime::Line || !(sh.rate * h <= 0.5 * sh.jac.quarter_period());
        let first = range.start;
        for i in range {
            let s = if i + 1 == n { self.length } else { i as f64 * h };
            // Re-anchor every SAMPLE_ANCHOR points; step by the addition theorem between.
            j = if direct || i == first || i % SAMPLE_ANCHOR == 0 || i + 1 == n {
                sh.jac.eval(sh.rate * s)?
            } else {
                sh.jac.add(&j, &step)
            };
            out.push(if i == 0 { self.start_state() } else { self.place(s, &sh.local_from(s, &j, true)) });
        }
        Ok(out)
    }

    /// Bending energy `∫₀ᴸ κ² ds` (BW eq. 1 without the tension term).
    pub fn bending_energy(&self) -> f64 {
        self.end().energy
    }

    /// Total energy `∫₀ᴸ (κ² + σ) ds` (BW eq. 1).
    pub fn total_energy(&self) -> f64 {
        self.bending_energy() + self.sigma * self.length
    }

    /// Arc lengths in `[0, L]` where κ changes sign: zeros of `cn`, i.e.
    /// `u(s) = (2j + 1) K`. Empty unless inflectional.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when more than [`MAX_LISTED`] would be listed.
    pub fn inflection_points(&self) -> Result<Vec<f64>, Error> {
        if !self.is_inflectional() {
            return Ok(Vec::new());
        }
        let k = self.shape.jac.quarter_period();
        // u = (2j + 1)K  ⇔  j = (u/K − 1)/2.
        self.lattice(2.0 * k, k).map(|v| v.into_iter().map(|(s, _)| s).collect())
    }

    /// Curvature extrema (`κ' = 0`) in `[0, L]`: `u(s) = 2jK` for the cn form,
    /// `u(s) = jK` for the dn form. Empty for line and circle (κ constant).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when more than [`MAX_LISTED`] would be listed.
    pub fn curvature_extrema(&self) -> Result<Vec<Extremum>, Error> {
        let sh = &self.shape;
        let k = sh.jac.quarter_period();
        let points = match sh.regime {
            Regime::Line | Regime::Circle => return Ok(Vec::new()),
            Regime::Inflectional => self.lattice(2.0 * k, 0.0)?,
            Regime::Borderline => self.lattice(f64::INFINITY, 0.0)?,
            Regime::NonInflectional => self.lattice(k, 0.0)?,
        };
        points
            .into_iter()
            .map(|(s, j)| {
                let is_max = sh.inflectional() || j.rem_euclid(2.0) == 0.0;
                Ok(Extremum { s, kappa: self.state(s)?.kappa, is_max })
            })
            .collect()
    }

    /// Arc lengths in `[0, L]` where `u(s) = offset + j·step`, with j.
    fn lattice(&self, step: f64, offset: f64) -> Result<Vec<(f64, f64)>, Error> {
        let sh = &self.shape;
        let (ua, ub) = (sh.arg(0.0), sh.arg(self.length));
        if !step.is_finite() {
            // Only j = 0 exists.
            return Ok(if ua <= offset && offset <= ub { vec![((offset - sh.u0) / sh.rate, 0.0)] } else { vec![] });
        }
        let (ja, jb) = (((ua - offset) / step).ceil(), ((ub - offset) / step).floor());
        if jb - ja + 1.0 > MAX_LISTED as f64 {
            return Err(Error::OutOfRange {
                name: "length",
                value: self.length,
                expected: "a segment with at most 2^20 critical points to list",
            });
        }
        let mut out = Vec::new();
        let mut j = ja;
        while j <= jb {
            let s = ((offset + j * step - sh.u0) / sh.rate).clamp(0.0, self.length);
            out.push((s, j));
            j += 1.0;
        }
        Ok(out)
    }

    /// Exact axis-aligned bounding box: the end points and every point where
    /// the tangent is axis-parallel. θ is monotone between inflection points,
    /// so each `θ = jπ/2` there is bracketed and found by bisection. Over
    /// `k ≥ 2` whole periods T the curve is one period's box `B` repeated by
    /// the translation `d = x(T) − x(0)`, and `⋃_{j<k} (B + j d)` is `B`
    /// stretched by `(k − 1) d` (each axis separately); the rest, `[kT, L]`,
    /// is `[0, L − kT]` moved by `k d`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] when one period turns more than
    /// [`MAX_LISTED`] quarter turns.
    pub fn bounding_box(&self) -> Result<BBox, Error> {
        let t = self.period();
        let copies = if t.is_finite() { (self.length / t).floor() } else { 0.0 };
        if copies < 2.0 {
            return self.bounding_box_direct();
        }
        let one = self.with_length(t)?.bounding_box_direct()?;
        let shift = |j: f64| -> Result<(f64, f64), Error> {
            let (x, y) = self.point(j * t)?;
            Ok((x - self.start.x, y - self.start.y))
        };
        let (dx, dy) = shift(copies - 1.0)?;
        let rest = self.with_length((self.length - copies * t).max(0.0))?.bounding_box_direct()?;
        let (rx, ry) = shift(copies)?;
        Ok(BBox {
            x_min: one.x_min.min(one.x_min + dx).min(rest.x_min + rx),
            y_min: one.y_min.min(one.y_min + dy).min(rest.y_min + ry),
            x_max: one.x_max.max(one.x_max + dx).max(rest.x_max + rx),
            y_max: one.y_max.max(one.y_max + dy).max(rest.y_max + ry),
        })
    }

    /// [`bounding_box`](Self::bounding_box) by listing every axis-parallel tangent.
    fn bounding_box_direct(&self) -> Result<BBox, Error> {
        let mut bb =
            BBox { x_min: f64::INFINITY, y_min: f64::INFINITY, x_max: f64::NEG_INFINITY, y_max: f64::NEG_INFINITY };
        let mut add = |st: &CurveState| {
            bb.x_min = bb.x_min.min(st.x);
            bb.x_max = bb.x_max.max(st.x);
            bb.y_min = bb.y_min.min(st.y);
            bb.y_max = bb.y_max.max(st.y);
        };
        // Tangent angles from the start direction as the positions use it,
        // φ0 = atan2(sin θ0, cos θ0), plus the turn ψ(s): exact for any θ0
        // (θ0 + ψ would lose ψ, and the count of quarter turns, for |θ0| ≫ 1).
        let phi0 = self.start_dir.0.atan2(self.start_dir.1);
        let angle =
            |s: f64| -> Result<f64, Error> { Ok(if s == 0.0 { phi0 } else { phi0 + self.shape.local(s, true)?.psi }) };
        let mut knots = vec![0.0];
        knots.extend(self.inflection_points()?);
        knots.push(self.length);
        let mut listed = 0usize;
        for w in knots.windows(2) {
            let (a, b) = (self.state(w[0])?, self.state(w[1])?);
            add(&a);
            add(&b);
            let (ta, tb) = (angle(w[0])?, angle(w[1])?);
            let (lo, hi) = (ta.min(tb), ta.max(tb));
            let (ja, jb) = ((lo / FRAC_PI_2).ceil(), (hi / FRAC_PI_2).floor());
            if ja > jb {
                continue;
            }
            listed += (jb - ja + 1.0) as usize;
            if listed > MAX_LISTED {
                return Err(Error::OutOfRange {
                    name: "length",
                    value: self.length,
                    expected: "a curve turning at most 2^20 quarter turns",
                });
            }
            let increasing = tb >= ta;
            let mut j = ja;
            while j <= jb {
                let target = j * FRAC_PI_2;
                let (mut lo_s, mut hi_s) = (w[0], w[1]);
                for _ in 0..MAX_BISECTION {
                    let mid = 0.5 * (lo_s + hi_s);
                    if mid <= lo_s || mid >= hi_s {
                        break;
                    }
                    if (angle(mid)? < target) == increasing {
                        lo_s = mid;
                    } else {
                        hi_s = mid;
                    }
                }
                add(&self.state(0.5 * (lo_s + hi_s))?);
                j += 1.0;
            }
        }
        Ok(bb)
    }

    /// The same curve moved by `(dx, dy)`.
    pub fn translated(&self, dx: f64, dy: f64) -> Result<Self, Error> {
        let p = Pose::new(self.start.x + finite("dx", dx)?, self.start.y + finite("dy", dy)?, self.start.theta);
        Elastica::new(p, self.sigma, self.kappa0, self.dkappa0, self.length)
    }

    /// The curve rotated by `angle` (radians, counter-clockwise) about `(cx, cy)`.
    pub fn rotated(&self, angle: f64, cx: f64, cy: f64) -> Result<Self, Error> {
        let (sa, ca) = finite("angle", angle)?.sin_cos();
        let (dx, dy) = (self.start.x - finite("cx", cx)?, self.start.y - finite("cy", cy)?);
        let p = Pose::new(cx + ca * dx - sa * dy, cy + sa * dx + ca * dy, self.start.theta + angle);
        Elastica::new(p, self.sigma, self.kappa0, self.dkappa0, self.length)
    }

    /// The curve scaled by `factor > 0` about the origin: lengths × λ,
    /// κ / λ, κ' / λ², σ / λ² (BW section 4).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] where a scaled value over- or underflows, so
    /// that the scale-free data `σL², κ0 L, κ0' L²` would change.
    pub fn scaled(&self, factor: f64) -> Result<Self, Error> {
        if !(finite("factor", factor)? > 0.0) {
            return Err(Error::OutOfRange { name: "factor", value: factor, expected: "factor > 0" });
        }
        let l = factor;
        let p = Pose::new(self.start.x * l, self.start.y * l, self.start.theta);
        let (sigma, k0, dk0, len) = (self.sigma / (l * l), self.kappa0 / l, self.dkappa0 / (l * l), self.length * l);
        let kept = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs() || a.abs() < f64::MIN_POSITIVE;
        let scale_free = |c: (f64, f64, f64, f64)| (c.0 * c.3 * c.3, c.1 * c.3, c.2 * c.3 * c.3);
        let (old, new) =
            (scale_free((self.sigma, self.kappa0, self.dkappa0, self.length)), scale_free((sigma, k0, dk0, len)));
        let finite_pose = [p.x, p.y, len, sigma, k0, dk0].iter().all(|v| v.is_finite());
        if !(finite_pose && kept(old.0, new.0) && kept(old.1, new.1) && kept(old.2, new.2)) {
            return Err(Error::OutOfRange {
                name: "factor",
                value: factor,
                expected: "a factor for which the scaled data neither overflow nor underflow",
            });
        }
        Elastica::new(p, sigma, k0, dk0, len)
    }

    /// The mirror image in the x axis: `y → −y`, `θ → −θ`, `κ → −κ`.
    pub fn mirrored(&self) -> Result<Self, Error> {
        let p = Pose::new(self.start.x, -self.start.y, -self.start.theta);
        Elastica::new(p, self.sigma, -self.kappa0, -self.dkappa0, self.length)
    }

    /// The same point set traversed from the end: start at `x(L)` with
    /// tangent `θ(L) + π`, `κ̃(t) = −κ(L − t)`, so `κ̃(0) = −κ(L)`,
    /// `κ̃'(0) = κ'(L)`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] where the end data, rounded to doubles, define
    /// another curve (long curves near the saddle orbit κ ≡ 0, whose shape
    /// depends exponentially on the data): the reversed curve must end at
    /// this curve's start, tangent reversed, with the same energy, to 1e-8.
    pub fn reversed(&self) -> Result<Self, Error> {
        let e = self.end();
        let r = Elastica::new(Pose::new(e.x, e.y, e.theta + PI), self.sigma, -e.kappa, e.dkappa, self.length)?;
        let back = r.end();
        let size = self.length + self.start.x.abs().max(self.start.y.abs());
        let turn = 1.0 + (e.theta - self.start.theta).abs();
        let energy = r.bending_energy() - self.bending_energy();
        if (back.x - self.start.x).hypot(back.y - self.start.y) <= 1e-8 * size
            && (back.theta - PI - self.start.theta).abs() <= 1e-8 * turn
            && energy.abs() <= 1e-8 * (self.bending_energy() + f64::MIN_POSITIVE)
        {
            Ok(r)
        } else {
            Err(Error::OutOfRange {
                name: "length",
                value: self.length,
                expected: "a curve that its end data determine in double precision (shorter, or farther from \
                           the saddle orbit kappa = 0)",
            })
        }
    }

    /// The part on `[a, b]` (`0 ≤ a ≤ b ≤ L`) as its own segment.
    pub fn subsegment(&self, a: f64, b: f64) -> Result<Self, Error> {
        if !(finite("a", a)? >= 0.0 && finite("b", b)? >= a && b <= self.length) {
            return Err(Error::OutOfRange { name: "a", value: a, expected: "0 <= a <= b <= length" });
        }
        let st = self.state(a)?;
        Elastica::new(Pose::new(st.x, st.y, st.theta), self.sigma, st.kappa, st.dkappa, b - a)
    }

    /// Split at `s ∈ [0, L]` into `[0, s]` and `[s, L]`.
    pub fn split(&self, s: f64) -> Result<(Self, Self), Error> {
        Ok((self.subsegment(0.0, s)?, self.subsegment(s, self.length)?))
    }
}

impl ArcLengthCurve for Elastica {
    fn length(&self) -> f64 {
        self.length
    }
    fn state_at(&self, s: f64) -> Result<CurveState, Error> {
        self.state(s)
    }
    /// The period of κ: θ = ∫κ is a pendulum's angle, which over one period
    /// of κ swings back (inflectional) or turns once (non-inflectional,
    /// circle), so the curve repeats by a translation.
    fn translation_period(&self) -> Option<f64> {
        let t = self.period();
        (t.is_finite() && t > 0.0).then_some(t)
    }
}
