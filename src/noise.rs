//! Portable, seeded, indexable Gaussian white noise: the same bits on every platform.
//!
//! **Uniforms.** SplitMix64 (G. L. Steele, D. Lea, C. H. Flood, "Fast splittable pseudorandom
//! number generators", OOPSLA 2014): its k-th output is `mix(key + k * GAMMA)` (wrapping u64
//! arithmetic), with `GAMMA` = 0x9e3779b97f4a7c15 and `mix` the finaliser below. Being a
//! function of the index, the stream needs no state of its own: the noise of grid interval `n`
//! is a function of (seed, n) alone, so an FMU state restores it by restoring `n`, and no step
//! partition can make it skip or repeat a number. The key is the first SplitMix64 output of the
//! seed, so that neighbouring seeds start at unrelated places of the sequence.
//!
//! **Normals.** Box-Muller: with u1 in (0, 1] and u2 in [0, 1) from outputs 2n and 2n + 1,
//! z = sqrt(-2 ln u1) cos(2 pi u2) is standard normal. Only integer operations, exact
//! conversions of 53-bit integers, IEEE `*` and `libm`'s `log`, `sqrt` and `cos` (Rust code, the
//! same on every target, unlike the C libraries' functions) are involved.

/// The golden-ratio increment of SplitMix64.
const GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// 2^-53: a 53-bit integer times this is a double in [0, 1).
const UNIT: f64 = 1.0 / (1u64 << 53) as f64;

/// SplitMix64's finaliser (variant 13 of D. Stafford's MurmurHash3 mixers).
#[must_use]
pub const fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The stream of one seed: SplitMix64 outputs and standard normals by index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Noise {
    key: u64,
}

impl Noise {
    /// The stream of `seed`.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Noise {
            key: mix(seed.wrapping_add(GAMMA)),
        }
    }

    /// The `k`-th 64-bit output (k = 0, 1, ...).
    #[must_use]
    pub const fn bits(&self, k: u64) -> u64 {
        mix(self.key.wrapping_add(k.wrapping_add(1).wrapping_mul(GAMMA)))
    }

    /// The `n`-th standard normal number, from outputs 2n and 2n + 1 (Box-Muller).
    #[must_use]
    pub fn normal(&self, n: u64) -> f64 {
        // (0, 1]: never 0, so the logarithm is finite (at most sqrt(-2 ln 2^-53) = 8.6).
        let u1 = ((self.bits(2 * n) >> 11) + 1) as f64 * UNIT;
        let u2 = (self.bits(2 * n + 1) >> 11) as f64 * UNIT;
        libm::sqrt(-2.0 * libm::log(u1)) * libm::cos(2.0 * core::f64::consts::PI * u2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// SplitMix64 written as the usual stateful generator, independently of [`Noise::bits`].
    struct SplitMix64(u64);

    impl SplitMix64 {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(GAMMA);
            mix(self.0)
        }
    }

    #[test]
    fn the_stream_is_splitmix64_seeded_with_the_seeds_first_output() {
        let mut g = SplitMix64(12345);
        let key = g.next();
        let noise = Noise::new(12345);
        assert_eq!(noise.key, key);
        let mut stream = SplitMix64(key);
        for k in 0..1000 {
            assert_eq!(noise.bits(k), stream.next(), "output {k}");
        }
    }

    #[test]
    fn splitmix64_matches_the_published_reference_values() {
        // The first outputs of the reference C implementation (splitmix64.c, S. Vigna) seeded
        // with 1234567.
        let mut g = SplitMix64(1_234_567);
        let expected = [
            6_457_827_717_110_365_317,
            3_203_168_211_198_807_973,
            9_817_491_932_198_370_423,
            4_593_380_528_125_082_431,
            16_408_922_859_458_223_821,
        ];
        for e in expected {
            assert_eq!(g.next(), e);
        }
    }

    #[test]
    fn normals_have_zero_mean_unit_variance_and_gaussian_tails() {
        let noise = Noise::new(7);
        let n = 200_000;
        let (mut sum, mut squares, mut fourth, mut beyond_two) = (0.0, 0.0, 0.0, 0);
        for i in 0..n {
            let z = noise.normal(i);
            sum += z;
            squares += z * z;
            fourth += z * z * z * z;
            beyond_two += usize::from(z.abs() > 2.0);
        }
        let n = n as f64;
        let mean = sum / n;
        let variance = squares / n - mean * mean;
        // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032 for the variance.
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((variance - 1.0).abs() < 0.015, "variance {variance}");
        // Kurtosis 3 and P(|z| > 2) = 0.0455 for a normal distribution.
        assert!(
            (fourth / n - 3.0).abs() < 0.1,
            "fourth moment {}",
            fourth / n
        );
        let tail = beyond_two as f64 / n;
        assert!((tail - 0.0455).abs() < 0.002, "P(|z| > 2) = {tail}");
    }

    #[test]
    fn successive_normals_are_uncorrelated_and_seeds_differ() {
        let a = Noise::new(1);
        let b = Noise::new(2);
        let n = 100_000;
        let (mut lag1, mut cross) = (0.0, 0.0);
        for i in 0..n {
            lag1 += a.normal(i) * a.normal(i + 1);
            cross += a.normal(i) * b.normal(i);
        }
        // Both sums have standard deviation sqrt(n) = 316.
        assert!(lag1.abs() < 1500.0, "lag-1 sum {lag1}");
        assert!(cross.abs() < 1500.0, "cross sum {cross}");
    }
}
