//! `min` and `max` that WebAssembly computes inline. Rust's `f64::min` and
//! `max` (and glam's vector ones, made of them) return the other operand
//! when one is NaN; WebAssembly's `f64.min` returns NaN, so on wasm32 they
//! compile to calls of `fmin`/`fmax` — a call per coordinate of every box
//! in the engine's innermost loops (contact, stacking, the layer solve).
//! For numbers that are not NaN (the engine's geometry: the decoders refuse
//! non-finite input) these give the same values.

use glam::{DVec2, DVec3};

pub trait MinMax: Copy {
    /// The smaller (componentwise).
    fn least(self, other: Self) -> Self;
    /// The larger (componentwise).
    fn most(self, other: Self) -> Self;
}

impl MinMax for f64 {
    #[inline]
    fn least(self, other: Self) -> Self {
        if other < self {
            other
        } else {
            self
        }
    }
    #[inline]
    fn most(self, other: Self) -> Self {
        if other > self {
            other
        } else {
            self
        }
    }
}

impl MinMax for DVec2 {
    #[inline]
    fn least(self, other: Self) -> Self {
        DVec2::new(self.x.least(other.x), self.y.least(other.y))
    }
    #[inline]
    fn most(self, other: Self) -> Self {
        DVec2::new(self.x.most(other.x), self.y.most(other.y))
    }
}

impl MinMax for DVec3 {
    #[inline]
    fn least(self, other: Self) -> Self {
        DVec3::new(self.x.least(other.x), self.y.least(other.y), self.z.least(other.z))
    }
    #[inline]
    fn most(self, other: Self) -> Self {
        DVec3::new(self.x.most(other.x), self.y.most(other.y), self.z.most(other.z))
    }
}
