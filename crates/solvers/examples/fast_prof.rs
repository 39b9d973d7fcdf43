use truespline_solvers::{first_minimizer, Cost};
fn main() {
    let n: usize = std::env::var("N").ok().and_then(|v| v.parse().ok()).unwrap_or(20000);
    let t = std::time::Instant::now();
    let mut c = 0.0;
    for i in 0..n {
        let a = -1.2 + 2.4 * (i as f64 * 0.618).fract();
        let b = -1.2 + 2.4 * (i as f64 * 0.377).fract();
        c += first_minimizer(100, a, b, &Cost::ScaleInvariant).unwrap().map_or(0.0, |t| t.cost);
    }
    println!("100: {:.1} us ({c})", t.elapsed().as_secs_f64() / n as f64 * 1e6);
}
