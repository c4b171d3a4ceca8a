//! A small, dependency-free content digest: 64-bit FNV-1a (Fowler, Noll
//! and Vo; offset basis 0xcbf29ce484222325, prime 0x100000001b3).
//!
//! It detects accidental and casual changes of a file (an edited number, a
//! truncated or corrupted write, a file of another run put in its place);
//! it is not a cryptographic signature and does not resist someone who
//! recomputes it on purpose. Digests are written as `fnv1a64:` followed by
//! 16 lower-case hexadecimal digits.

/// FNV-1a 64-bit offset basis.
const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
/// FNV 64-bit prime.
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// A running FNV-1a 64 digest: feed bytes with [`Fnv1a64::update`] in any
/// number of pieces; the result depends only on the concatenation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fnv1a64(u64);

impl Default for Fnv1a64 {
    fn default() -> Self {
        Fnv1a64(OFFSET_BASIS)
    }
}

impl Fnv1a64 {
    /// The digest of no bytes.
    pub fn new() -> Self {
        Self::default()
    }

    /// Feeds `bytes`.
    pub fn update(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(PRIME);
        }
    }

    /// The digest of everything fed so far.
    pub fn value(&self) -> u64 {
        self.0
    }

    /// The digest as text: `fnv1a64:` and 16 hexadecimal digits.
    pub fn text(&self) -> String {
        digest_text(self.0)
    }
}

/// FNV-1a 64 of `bytes`.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h = Fnv1a64::new();
    h.update(bytes);
    h.value()
}

/// `value` as `fnv1a64:` and 16 lower-case hexadecimal digits.
pub fn digest_text(value: u64) -> String {
    format!("fnv1a64:{value:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_answers_of_the_reference_implementation() {
        // Test vectors of the FNV reference code (Noll's test suite).
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn pieces_give_the_digest_of_the_whole() {
        let mut h = Fnv1a64::new();
        h.update(b"foo");
        h.update(b"");
        h.update(b"bar");
        assert_eq!(h.value(), fnv1a64(b"foobar"));
        assert_eq!(h.text(), "fnv1a64:85944171f73967e8");
    }
}
