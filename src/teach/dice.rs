//! xorshift64 (Marsaglia's 13, 7, 17): a small deterministic generator, so that a seed
//! always gives the same exercise and a verdict always the same sample states.

/// The generator's state; never zero (a zero state stays zero).
pub struct Dice(u64);

impl Dice {
    /// A generator started at `seed` (0 becomes 1).
    pub fn new(seed: u64) -> Self {
        Dice(seed.max(1))
    }

    /// The next 64 bits: x ^= x ≪ 13, x ^= x ≫ 7, x ^= x ≪ 17.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// Uniform in [0, 1): the top 53 bits over 2⁵³.
    pub fn unit(&mut self) -> f64 {
        #[expect(clippy::cast_precision_loss, reason = "53 bits fit an f64's mantissa exactly")]
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        u
    }

    /// One of `options`, uniformly (up to the modulo bias, which a homework does not see).
    pub fn pick<'a, T>(&mut self, options: &'a [T]) -> &'a T {
        let k = usize::try_from(self.next_u64() % options.len() as u64).unwrap_or(0);
        &options[k]
    }
}

#[cfg(test)]
mod tests {
    use super::Dice;

    /// The first outputs of xorshift64 from 1, worked by hand: 1 ^ 1≪13 = 8193,
    /// 8193 ^ 8193≫7 = 8193 ^ 64 = 8257, 8257 ^ 8257≪17 = 1082269761.
    #[test]
    fn xorshift64_from_one() {
        assert_eq!(Dice::new(1).next_u64(), 1_082_269_761);
        assert_eq!(Dice::new(0).next_u64(), 1_082_269_761);
    }
}
