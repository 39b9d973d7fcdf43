//! The spline through N knots, one thread: from scratch and warm (one knot
//! moved, `solve_spline_from`), next to libspiro on the same knots with G2
//! (`c`) points, `{` `}` open ends: the C library FontForge and Inkscape
//! link (Debian's libspiro1, `run_spiro`: set-up and solve, without the
//! Bézier output), loaded at run time, and the `spiro` crate, its Rust
//! translation (`setup_path` + `solve_spiro`; it panics on G4 `o` points).
//! Best of 5. Run: `cargo bench -p truespline-solvers --bench spline`.

use spiro::{setup_path, solve_spiro, SpiroCP};
use std::ffi::{c_char, c_int, c_void};
use std::hint::black_box;
use std::time::Instant;
use truespline_solvers::{solve_spline, solve_spline_from, Model, SplineProblem, Status};

/// Knots on a smooth curve: a wave (open) or a three-lobed loop (closed),
/// spaced about 0.5 apart whatever their number.
fn knots(n: usize, closed: bool) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            if closed {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let r = (1.0 + 0.2 * (3.0 * t).cos()) * n as f64 / 12.0;
                [r * t.cos(), r * t.sin()]
            } else {
                let t = 0.5 * i as f64;
                [t, 0.4 * (1.3 * t).sin()]
            }
        })
        .collect()
}

/// libspiro's control point (`spiro_cp` of spiroentrypoints.h).
#[repr(C)]
struct CSpiroCp {
    x: f64,
    y: f64,
    ty: c_char,
}

/// `run_spiro` and `free_spiro` of the C library.
struct LibSpiro {
    run: unsafe extern "C" fn(*const CSpiroCp, c_int) -> *mut c_void,
    free: unsafe extern "C" fn(*mut c_void),
    _lib: libloading::Library,
}

impl LibSpiro {
    /// Debian's libspiro1 (`make libspiro` installs it), if installed.
    fn load() -> Option<Self> {
        // SAFETY: loading a C library runs its initialisers; libspiro has none
        // beyond the C runtime's, and the two symbols have these signatures.
        unsafe {
            let lib = libloading::Library::new("libspiro.so.1").ok()?;
            let run = *lib.get(b"run_spiro\0").ok()?;
            let free = *lib.get(b"free_spiro\0").ok()?;
            Some(LibSpiro { run, free, _lib: lib })
        }
    }
    /// One `run_spiro` of `cps` (segments freed); whether it solved.
    fn solve(&self, cps: &[CSpiroCp]) -> bool {
        // SAFETY: `cps` is a valid array of `cps.len()` points; the result is
        // freed once, by the library's own `free_spiro`.
        unsafe {
            let segs = (self.run)(cps.as_ptr(), cps.len() as c_int);
            let ok = !segs.is_null();
            if ok {
                (self.free)(segs);
            }
            ok
        }
    }
}

/// Seconds per call, best of 5 runs of `reps` calls.
fn best(reps: usize, f: &mut dyn FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() / reps as f64
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let c = LibSpiro::load();
    if c.is_none() {
        eprintln!("libspiro.so.1 not found (`make libspiro` installs Debian's libspiro1): its columns are NaN");
    }
    println!(
        "{:<7} {:>6} {:>12} {:>12} {:>12} {:>12} {:>8} {:>8} {:>9} {:>9}",
        "spline",
        "knots",
        "cold µs/knot",
        "warm µs/knot",
        "C spiro µs/k",
        "crate µs/k",
        "cold/C",
        "warm/C",
        "cold ms",
        "C ms"
    );
    for closed in [false, true] {
        for n in [10usize, 100, 1000, 10_000] {
            let pts = knots(n, closed);
            let reps = (2000 / n).max(1);
            let model = Model::Tension { sigma: 0.5 };
            let p = SplineProblem::new(pts.clone(), closed, vec![], &[], model).expect("valid knots");
            let first = solve_spline(&p);
            assert_eq!(first.status, Status::Ok, "{}", first.message());
            let cold = best(reps, &mut || {
                black_box(solve_spline(black_box(&p)));
            });
            let mut moved = pts.clone();
            moved[n / 2][0] += 0.01;
            moved[n / 2][1] += 0.01;
            let q = SplineProblem::new(moved, closed, vec![], &[], model).expect("valid knots");
            let warm = best(reps, &mut || {
                black_box(solve_spline_from(black_box(&q), &first));
            });
            let cps: Vec<SpiroCP> = pts
                .iter()
                .enumerate()
                .map(|(i, k)| {
                    let ty = match (closed, i) {
                        (false, 0) => '{',
                        (false, i) if i + 1 == n => '}',
                        _ => 'c',
                    };
                    SpiroCP { x: k[0], y: k[1], ty }
                })
                .collect();
            let crate_spiro = best(reps, &mut || {
                let mut segs = setup_path(black_box(&cps));
                solve_spiro(&mut segs);
                black_box(segs);
            });
            let ccps: Vec<CSpiroCp> = cps.iter().map(|p| CSpiroCp { x: p.x, y: p.y, ty: p.ty as c_char }).collect();
            let c_spiro = c.as_ref().map_or(f64::NAN, |lib| {
                assert!(lib.solve(&ccps), "libspiro solves the knots");
                best(reps, &mut || {
                    black_box(lib.solve(black_box(&ccps)));
                })
            });
            let per = |t: f64| t / n as f64 * 1e6;
            println!(
                "{:<7} {:>6} {:>12.2} {:>12.2} {:>12.2} {:>12.2} {:>8.2} {:>8.2} {:>9.3} {:>9.3}",
                if closed { "closed" } else { "open" },
                n,
                per(cold),
                per(warm),
                per(c_spiro),
                per(crate_spiro),
                cold / c_spiro,
                warm / c_spiro,
                cold * 1e3,
                c_spiro * 1e3
            );
        }
    }
}
