//! Seeded randomness without dependencies: `SplitMix64` and uniform random
//! rotations.

use std::f64::consts::TAU;

use glam::DQuat;

use crate::Rotation;

/// Steele, Lea & Flood's `SplitMix64`: a tiny, fast, seedable generator
/// (not cryptographic). The same seed always gives the same sequence.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator starting from `seed`.
    #[must_use]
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

    /// A uniform number in `[0, 1)` with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform number in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// A rotation drawn uniformly from SO(3) (Shoemake's subgroup algorithm:
/// uniform on the unit 3-sphere of quaternions).
///
/// ```
/// use rotlab_core::{random_rotation, SplitMix64};
/// let mut rng = SplitMix64::new(7);
/// let a = random_rotation(&mut rng);
/// let b = random_rotation(&mut SplitMix64::new(7));
/// assert_eq!(a.wxyz(), b.wxyz());
/// ```
pub fn random_rotation(rng: &mut SplitMix64) -> Rotation {
    let u1 = rng.next_f64();
    let (s2, c2) = (TAU * rng.next_f64()).sin_cos();
    let (s3, c3) = (TAU * rng.next_f64()).sin_cos();
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    Rotation::from_unit(DQuat::from_xyzw(a * s2, a * c2, b * s3, b * c3))
}
