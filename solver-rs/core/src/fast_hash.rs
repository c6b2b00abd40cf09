//! A fast hash for the engine's own keys (integers and integer arrays made
//! by the engine, never by a visitor): SplitMix64's finaliser per word.
//! std's default (SipHash) resists keys chosen to collide, which these are
//! not, and in WebAssembly it cost more than the work it served (the faces'
//! identities on every commit, the crease lines' cells on every press).

use std::hash::{BuildHasherDefault, Hasher};

/// One more word into a running 64-bit hash (a full avalanche per word).
pub fn hash_in(hash: u64, word: u64) -> u64 {
    let mut z = (hash ^ word).wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// [`hash_in`] as a [`Hasher`].
#[derive(Clone, Copy, Default)]
pub struct FastHasher(u64);

impl Hasher for FastHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.0 = hash_in(self.0, u64::from_le_bytes(word));
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = hash_in(self.0, x);
    }
    fn write_i64(&mut self, x: i64) {
        self.0 = hash_in(self.0, x as u64);
    }
    fn write_u32(&mut self, x: u32) {
        self.0 = hash_in(self.0, u64::from(x));
    }
    fn write_usize(&mut self, x: usize) {
        self.0 = hash_in(self.0, x as u64);
    }
}

/// A hash map with [`FastHasher`].
pub type FastMap<K, V> = std::collections::HashMap<K, V, BuildHasherDefault<FastHasher>>;
