//! Points per second of closed-form evaluation, single thread, best of 5.
//! Run: `cargo bench -p truespline-core --bench eval`.

use std::hint::black_box;
use std::time::Instant;
use truespline_core::{Elastica, Pose};

fn main() {
    let cases = [
        ("inflectional sigma=0", 0.0, 0.0, 1.0, 10.0),
        ("inflectional sigma=5", 5.0, 1.0, 3.0, 10.0),
        ("non-inflectional", 4.0, 1.9, 0.3, 10.0),
        ("near borderline", 2.0, 2.0 - 1e-9, 0.0, 10.0),
        ("sigma<0", -3.0, 1.0, 2.0, 10.0),
    ];
    const N: usize = 1_000_000;
    println!("{:<24} {:>14} {:>14}", "curve", "state(s) pts/s", "sample(n) pts/s");
    // Best of 5 runs: the figure least disturbed by other load on the machine.
    let best = |f: &dyn Fn()| {
        (0..5)
            .map(|_| {
                let t = Instant::now();
                f();
                t.elapsed().as_secs_f64()
            })
            .fold(f64::INFINITY, f64::min)
    };
    for (name, sig, k0, dk0, l) in cases {
        let c = Elastica::new(Pose::default(), sig, k0, dk0, l).unwrap();
        let direct = N as f64
            / best(&|| {
                let mut acc = 0.0;
                for i in 0..N {
                    let st = c.state(black_box(l * i as f64 / N as f64)).unwrap();
                    acc += st.x + st.y;
                }
                black_box(acc);
            });
        let sampled = N as f64
            / best(&|| {
                black_box(c.sample(N).unwrap());
            });
        println!("{name:<24} {direct:>14.3e} {sampled:>14.3e}");
    }
}
