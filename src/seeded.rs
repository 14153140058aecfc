//! A small seeded random number generator (SplitMix64), so that a scene placed "at random"
//! is the same scene on every run and in every test.

/// A deterministic stream of random numbers from a seed.
///
/// ```
/// use phong_lab::seeded::SeededRandom;
/// let mut a = SeededRandom::new(22);
/// let mut b = SeededRandom::new(22);
/// let x = a.range(-5.0, 5.0);
/// assert_eq!(x, b.range(-5.0, 5.0));
/// assert!((-5.0..5.0).contains(&x));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SeededRandom {
    state: u64,
}

impl SeededRandom {
    /// The stream that `seed` starts.
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A number in `[0, 1)`.
    pub fn unit(&mut self) -> f32 {
        // The top 24 bits: every value is exact in an f32.
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }

    /// A number in `[low, high)`.
    pub fn range(&mut self, low: f32, high: f32) -> f32 {
        low + (high - low) * self.unit()
    }
}
