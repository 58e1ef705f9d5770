//! A contention-robust ratio of two step functions: blocks of A and B alternate, so both see the
//! same load on a shared machine, and the median of the block-by-block ratios is reported beside
//! criterion's medians (which are measured minutes apart).
#![allow(dead_code)]

use std::time::Instant;

/// Median over `rounds` of (time of `block` calls of `b`) / (time of `block` calls of `a`),
/// and the fastest block of each (ns per call).
pub fn paired_ratio(
    mut a: impl FnMut(),
    mut b: impl FnMut(),
    rounds: usize,
    block: usize,
) -> (f64, f64, f64) {
    let time = |f: &mut dyn FnMut()| {
        let started = Instant::now();
        for _ in 0..block {
            f();
        }
        started.elapsed().as_secs_f64() * 1e9 / block as f64
    };
    let (mut ratios, mut best_a, mut best_b) = (Vec::with_capacity(rounds), f64::MAX, f64::MAX);
    for _ in 0..rounds {
        let ta = time(&mut a);
        let tb = time(&mut b);
        best_a = best_a.min(ta);
        best_b = best_b.min(tb);
        ratios.push(tb / ta);
    }
    ratios.sort_by(f64::total_cmp);
    (ratios[rounds / 2], best_a, best_b)
}
