//! Shared by the brute-force completeness tests: a small deterministic RNG,
//! fixed-step RK4 shooting of the elastica ODE with its variational
//! equations, and a 3×3 solve. Independent of the closed forms under test.

#![allow(dead_code)]

pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The end state y = (x, y, θ, κ, κ') of κ'' = −κ³/2 + σκ/2 from
/// (0, 0, θ0, κ0, κ0') over length L, and its Jacobian ∂y_i/∂p_j with
/// p = (κ0, κ0', σ, L): 5 + 20 numbers integrated on τ ∈ [0, 1], s = Lτ.
pub fn shoot(theta0: f64, sigma: f64, k0: f64, dk0: f64, l: f64, steps: usize) -> ([f64; 5], [[f64; 4]; 5]) {
    const N: usize = 25;
    let rhs = |z: &[f64; N]| -> [f64; N] {
        let (th, k, dk) = (z[2], z[3], z[4]);
        let f = [th.cos(), th.sin(), k, dk, -0.5 * k * k * k + 0.5 * sigma * k];
        let mut out = [0.0; N];
        for i in 0..5 {
            out[i] = l * f[i];
        }
        // d/dτ J = L·(∂f/∂y)·J + ∂(L f)/∂p_j.
        for j in 0..4 {
            let (jt, jk, jdk) = (z[5 + 8 + j], z[5 + 12 + j], z[5 + 16 + j]);
            let d = [-th.sin() * jt, th.cos() * jt, jk, jdk, (-1.5 * k * k + 0.5 * sigma) * jk];
            for i in 0..5 {
                let direct = match j {
                    2 if i == 4 => 0.5 * l * k,
                    3 => f[i],
                    _ => 0.0,
                };
                out[5 + 4 * i + j] = l * d[i] + direct;
            }
        }
        out
    };
    let mut z = [0.0; N];
    (z[2], z[3], z[4]) = (theta0, k0, dk0);
    z[5 + 12] = 1.0; // ∂κ/∂κ0
    z[5 + 16 + 1] = 1.0; // ∂κ'/∂κ0'
    let h = 1.0 / steps as f64;
    let axpy = |z: &[f64; N], a: &[f64; N], c: f64| -> [f64; N] { std::array::from_fn(|i| z[i] + c * a[i]) };
    for _ in 0..steps {
        let a = rhs(&z);
        let b = rhs(&axpy(&z, &a, 0.5 * h));
        let c = rhs(&axpy(&z, &b, 0.5 * h));
        let d = rhs(&axpy(&z, &c, h));
        for i in 0..N {
            z[i] += h / 6.0 * (a[i] + 2.0 * b[i] + 2.0 * c[i] + d[i]);
        }
    }
    let jac = std::array::from_fn(|i| std::array::from_fn(|j| z[5 + 4 * i + j]));
    ([z[0], z[1], z[2], z[3], z[4]], jac)
}

/// Cramer's rule; `None` for a singular or non-finite system.
pub fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if d.abs() < 1e-300 || !d.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for k in 0..3 {
        let mut m = a;
        for i in 0..3 {
            m[i][k] = b[i];
        }
        x[k] = det(m) / d;
    }
    Some(x)
}

/// A campaign's size: `full` under `make test-full` (`TRUESPLINE_FULL`
/// set), else `quick` (tests/sizes.py is the same rule for Python).
pub fn size(quick: u64, full: u64) -> u64 {
    if std::env::var_os("TRUESPLINE_FULL").is_some() {
        full
    } else {
        quick
    }
}
