//! The arithmetic under the equations of motion and the integrator (not a
//! link of the chain, the number type its links compute in). Lane types
//! for the one generic kernel (equations of motion, RK4, statistics, seat
//! filter): a plain `f64` (one lane, the scalar path) and four-lane `f64`
//! arithmetic for designs integrated side by side in structure-of-arrays
//! form. Every
//! operation is a plain loop over the four lanes, which LLVM turns into
//! SIMD instructions (AVX2 where the CPU has it, SSE2 otherwise). There are
//! no fused multiply-adds, so results do not depend on the instruction set.
//!
//! The polytropic law needs `x^r`; `f64::powf` is a library call that does
//! not vectorise, so [`F4::powf`] evaluates `exp(r ln x)` with branch-free
//! polynomial `ln` and `exp` accurate to a few units in the last place.

#[cfg(target_arch = "x86_64")]
pub(crate) mod x86;

use std::ops::{Add, Div, Mul, Neg, Sub};

/// Number of lanes.
pub const LANES: usize = 4;

/// Four `f64` lanes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct F4(pub [f64; LANES]);

macro_rules! lanewise {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for F4 {
            type Output = F4;
            #[inline(always)]
            fn $f(self, o: F4) -> F4 {
                let mut r = [0.0; LANES];
                for l in 0..LANES {
                    r[l] = self.0[l] $op o.0[l];
                }
                F4(r)
            }
        }
        impl $tr<f64> for F4 {
            type Output = F4;
            #[inline(always)]
            fn $f(self, o: f64) -> F4 {
                let mut r = [0.0; LANES];
                for l in 0..LANES {
                    r[l] = self.0[l] $op o;
                }
                F4(r)
            }
        }
        impl $tr<F4> for f64 {
            type Output = F4;
            #[inline(always)]
            fn $f(self, o: F4) -> F4 {
                let mut r = [0.0; LANES];
                for l in 0..LANES {
                    r[l] = self $op o.0[l];
                }
                F4(r)
            }
        }
    };
}
lanewise!(Add, add, +);
lanewise!(Sub, sub, -);
lanewise!(Mul, mul, *);
lanewise!(Div, div, /);

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        F4(self.0.map(|v| -v))
    }
}

impl F4 {
    /// All lanes equal to `v`.
    #[inline(always)]
    pub fn splat(v: f64) -> F4 {
        F4([v; LANES])
    }

    /// Lane-wise maximum with a scalar.
    #[inline(always)]
    pub fn max_s(self, v: f64) -> F4 {
        F4(self.0.map(|x| if x > v { x } else { v }))
    }

    /// Lane-wise minimum with a scalar.
    #[inline(always)]
    pub fn min_s(self, v: f64) -> F4 {
        F4(self.0.map(|x| if x < v { x } else { v }))
    }

    /// Lane-wise maximum.
    #[inline(always)]
    pub fn max(self, o: F4) -> F4 {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = if self.0[l] > o.0[l] {
                self.0[l]
            } else {
                o.0[l]
            };
        }
        F4(r)
    }

    /// Lane-wise minimum.
    #[inline(always)]
    pub fn min(self, o: F4) -> F4 {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = if self.0[l] < o.0[l] {
                self.0[l]
            } else {
                o.0[l]
            };
        }
        F4(r)
    }

    /// Lane-wise absolute value.
    #[inline(always)]
    pub fn abs(self) -> F4 {
        F4(self.0.map(f64::abs))
    }

    /// `if self < bound { a } else { b }` per lane.
    #[inline(always)]
    pub fn select_lt(self, bound: F4, a: F4, b: F4) -> F4 {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = if self.0[l] < bound.0[l] {
                a.0[l]
            } else {
                b.0[l]
            };
        }
        F4(r)
    }

    /// `if self > 0 { a } else { b }` per lane.
    #[inline(always)]
    pub fn select_pos(self, a: F4, b: F4) -> F4 {
        let mut r = [0.0; LANES];
        for l in 0..LANES {
            r[l] = if self.0[l] > 0.0 { a.0[l] } else { b.0[l] };
        }
        F4(r)
    }

    /// `x^r` per lane for `x > 0` as `exp(r ln x)`; relative error of a few
    /// 1e-16 for the arguments of the gas law. Lanes with `x <= 0` give
    /// meaningless values (callers select them away).
    #[inline(always)]
    pub fn powf(self, r: f64) -> F4 {
        F4(self.0.map(|x| exp_poly(r * ln_poly(x))))
    }
}

const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
/// `1.5 * 2^52`: adding and subtracting it rounds to an integer.
const MAGIC: f64 = 6_755_399_441_055_744.0;
/// Odd series of `atanh` after its `s^19` term, innermost first.
const LN_SERIES: [f64; 9] = [
    1.0 / 17.0,
    1.0 / 15.0,
    1.0 / 13.0,
    1.0 / 11.0,
    1.0 / 9.0,
    1.0 / 7.0,
    1.0 / 5.0,
    1.0 / 3.0,
    1.0,
];
/// Taylor series of `exp` from `1/13!` down to `1`, Horner order.
const EXP_SERIES: [f64; 14] = [
    1.0 / 6_227_020_800.0,
    1.0 / 479_001_600.0,
    1.0 / 39_916_800.0,
    1.0 / 3_628_800.0,
    1.0 / 362_880.0,
    1.0 / 40_320.0,
    1.0 / 5_040.0,
    1.0 / 720.0,
    1.0 / 120.0,
    1.0 / 24.0,
    1.0 / 6.0,
    0.5,
    1.0,
    1.0,
];

/// Natural logarithm of a positive normal `x`, branch-free:
/// `x = m 2^e`, `m` in `[sqrt(1/2), sqrt(2))`, `ln m = 2 atanh(s)` with
/// `s = (m-1)/(m+1)` by its odd series to `s^19`.
#[inline(always)]
pub fn ln_poly(x: f64) -> f64 {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let big = m > std::f64::consts::SQRT_2;
    let m = if big { 0.5 * m } else { m };
    let e = (e + big as i64) as f64;
    let s = (m - 1.0) / (m + 1.0);
    let z = s * s;
    let p = 1.0
        + z * (1.0 / 3.0
            + z * (1.0 / 5.0
                + z * (1.0 / 7.0
                    + z * (1.0 / 9.0
                        + z * (1.0 / 11.0
                            + z * (1.0 / 13.0
                                + z * (1.0 / 15.0 + z * (1.0 / 17.0 + z * (1.0 / 19.0)))))))));
    e * LN2_HI + (e * LN2_LO + 2.0 * s * p)
}

/// `exp(y)` for `|y| < 700`, branch-free: `y = k ln 2 + t`, `|t| <= ln2/2`,
/// Taylor series of `exp(t)` to `t^13`, and `2^k` built from its bits.
#[inline(always)]
pub fn exp_poly(y: f64) -> f64 {
    const LOG2E: f64 = std::f64::consts::LOG2_E;
    let kf = (y * LOG2E + MAGIC) - MAGIC;
    let t = (y - kf * LN2_HI) - kf * LN2_LO;
    let mut p = EXP_SERIES[0];
    for c in &EXP_SERIES[1..] {
        p = p * t + *c;
    }
    let k = (kf + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits()) as i64;
    let scale = f64::from_bits(((k + 1023) as u64) << 52);
    p * scale
}

/// Most lanes any [`Lanes`] type has (AVX-512: eight `f64`).
pub const MAX_LANES: usize = 8;

/// What the batched equations of motion need of a lane type: lane-wise
/// IEEE arithmetic (no fused multiply-add), selects, and the bit-level
/// steps of `ln` and `exp`. The polynomial parts of [`Lanes::ln`],
/// [`Lanes::exp`] and [`Lanes::powf`] are written once, here, so every lane
/// type performs the same operations in the same order and gives bitwise
/// the same results: [`F4`] (portable), and on x86-64 four AVX2 lanes and
/// eight AVX-512 lanes.
///
/// Scalars multiply, add and subtract on the right (`v * 2.0`); IEEE
/// addition and multiplication commute exactly, so `v * c` equals the
/// scalar code's `c * v` bit for bit.
pub trait Lanes:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
{
    /// Number of lanes (at most [`MAX_LANES`]).
    const N: usize;
    /// All lanes equal to `v`.
    fn splat(v: f64) -> Self;
    /// Lanes from the first [`Lanes::N`] values of `src`.
    fn load(src: &[f64; MAX_LANES]) -> Self;
    /// Writes the lanes to the first [`Lanes::N`] values of `dst`.
    fn store(self, dst: &mut [f64; MAX_LANES]);
    /// `if self < o { self } else { o }` per lane.
    fn min(self, o: Self) -> Self;
    /// `if self > o { self } else { o }` per lane.
    fn max(self, o: Self) -> Self;
    /// Absolute value per lane.
    fn abs(self) -> Self;
    /// `if self < bound { a } else { b }` per lane.
    fn select_lt(self, bound: Self, a: Self, b: Self) -> Self;
    /// `if self > 0 { a } else { b }` per lane.
    fn select_pos(self, a: Self, b: Self) -> Self;
    /// For positive normal lanes `x = m 2^(e - 1023)`: the biased exponent
    /// field `e` (as an exact `f64`) and the mantissa `m` in `[1, 2)`.
    fn exponent_mantissa(self) -> (Self, Self);
    /// `2^k` for integer-valued lanes `k` in `[-1022, 1023]`.
    fn exp2_int(self) -> Self;
    /// True when any lane is NaN.
    fn any_nan(self) -> bool;
    /// Bit `l` set where `self < o` in lane `l`.
    fn lt_bits(self, o: Self) -> u32;
    /// Bits of every lane, `2^N - 1`.
    const ALL_BITS: u32 = (1 << Self::N) - 1;

    /// Natural logarithm of positive normal lanes: the operations of
    /// [`ln_poly`].
    #[inline(always)]
    fn ln(self) -> Self {
        let (e, m) = self.exponent_mantissa();
        let root2 = Self::splat(std::f64::consts::SQRT_2);
        // big = m > sqrt(2): halve m and count one more power of two.
        let e = (e - 1023.0) + root2.select_lt(m, Self::splat(1.0), Self::splat(0.0));
        let m = root2.select_lt(m, m * 0.5, m);
        let s = (m - 1.0) / (m + 1.0);
        let z = s * s;
        let mut p = Self::splat(1.0 / 19.0);
        for c in LN_SERIES {
            p = z * p + c;
        }
        e * LN2_HI + (e * LN2_LO + s * 2.0 * p)
    }

    /// `exp(y)` for `|y| < 700`: the operations of [`exp_poly`].
    #[inline(always)]
    fn exp(self) -> Self {
        let kf = (self * std::f64::consts::LOG2_E + MAGIC) - MAGIC;
        let t = (self - kf * LN2_HI) - kf * LN2_LO;
        let mut p = Self::splat(EXP_SERIES[0]);
        for c in &EXP_SERIES[1..] {
            p = p * t + *c;
        }
        p * kf.exp2_int()
    }

    /// `x^r` for positive lanes, `exp(r ln x)` as [`F4::powf`].
    #[inline(always)]
    fn powf(self, r: f64) -> Self {
        (self.ln() * r).exp()
    }

    /// `u^(-1/5)` for positive normal lanes: two steps of the
    /// fourth-order iteration `w <- w (1 - e)^(-1/5)`, `e = 1 - u w^5`, from
    /// a 2 % first guess built from the exponent bits. Relative error a few
    /// units in the last place. (Builds [`SeedTable`].)
    #[inline(always)]
    fn recip_fifth_root(self) -> Self {
        // First guess: log2 u from the exponent and a linear mantissa,
        // times -1/5, and 2^t = 2^k 2^f with a quadratic 2^f.
        let (e, m) = self.exponent_mantissa();
        let t = ((e - 1023.0) + (m - 1.0)) * -0.2;
        let k = (t + MAGIC) - MAGIC;
        let f = t - k;
        let mut w =
            (f * (f * 0.240_226_506_959_100_7 + std::f64::consts::LN_2) + 1.0) * k.exp2_int();
        for _ in 0..2 {
            let w2 = w * w;
            let w5 = w2 * w2 * w;
            let e = Self::splat(1.0) - self * w5;
            // (1 - e)^(-1/5) - 1 = e/5 + 3e^2/25 + 11e^3/125 + O(e^4).
            w = w + w * (e * (e * (e * FIFTH_ROOT_SERIES[2] + FIFTH_ROOT_SERIES[1]) + 0.2));
        }
        w
    }

    /// `u^(-7/5)` for positive normal lanes without `ln`, `exp` or a
    /// division. For `u` in `[2^-5, 2)`, the gas law's range: `w0 ~
    /// u^(-1/5)` is looked up in `table` (to 4e-4), and with `e = 1 - u
    /// w0^5`, `u^(-7/5) = w0^7 (1 - e)^(-7/5)` is summed to `e^6` (Estrin's
    /// scheme, for a short chain of dependent operations). Other lanes use
    /// [`Lanes::recip_fifth_root`]. Relative error below 1e-15.
    #[inline(always)]
    fn recip_pow_7_5(self, table: &SeedTable) -> Self {
        let w = self.lookup(table);
        let w2 = w * w;
        let w4 = w2 * w2;
        let w7 = w4 * (w2 * w);
        let e = Self::splat(1.0) - self * (w4 * w);
        let e2 = e * e;
        let e4 = e2 * e2;
        let b = SEVEN_FIFTHS_SERIES;
        let p = (e * b[1] + b[0]) + e2 * (e * b[3] + b[2]) + e4 * (e * b[5] + b[4]);
        let v = w7 + (w7 * e) * p;
        let (lo, hi) = (Self::splat(SEED_LO), Self::splat(2.0));
        let inside = self.lt_bits(hi) & !self.lt_bits(lo);
        if inside == Self::ALL_BITS {
            v
        } else {
            let w = self.recip_fifth_root();
            let w2 = w * w;
            let far = w2 * w2 * w2 * w;
            self.select_lt(lo, far, self.select_lt(hi, v, far))
        }
    }

    /// `table[((bits >> 45) - SEED_BASE) mod 1024]` per lane: for lanes in
    /// `[2^-5, 2)` the entry of the [`SeedTable`] bin that holds the lane,
    /// for any other lane some entry of the table.
    fn lookup(self, table: &SeedTable) -> Self;
}

/// Coefficients of `(1 - e)^(-1/5) - 1 = sum_n c_n e^n`, `n = 1..3`.
const FIFTH_ROOT_SERIES: [f64; 3] = [0.2, 3.0 / 25.0, 11.0 / 125.0];
/// Coefficients of `((1 - e)^(-7/5) - 1) / e = sum_n b_n e^n`, `n = 0..5`.
const SEVEN_FIFTHS_SERIES: [f64; 6] = [
    7.0 / 5.0,
    42.0 / 25.0,
    238.0 / 125.0,
    1309.0 / 625.0,
    35_343.0 / 15_625.0,
    188_496.0 / 78_125.0,
];
/// Smallest `u` of the [`SeedTable`], `2^-5`.
const SEED_LO: f64 = 0.031_25;
/// Mantissa bits that choose a bin.
const SEED_BITS: u32 = 7;
/// Length of the table: six octaves `[2^-5, 2)` of `2^7` bins, padded to
/// a power of two so that any index can be wrapped into it.
pub const SEED_LEN: usize = 1024;
/// Bins in use.
const SEED_BINS: usize = 6 << SEED_BITS;
/// Bits-to-index offset: `bits(2^-5) >> 45`.
pub const SEED_BASE: u64 = (1023 - 5) << SEED_BITS;
/// Shift from the bits of `u` to its bin.
pub const SEED_SHIFT: u32 = 52 - SEED_BITS;

/// `u^(-1/5)` at the middle of each of 768 bins of `u` in `[2^-5, 2)`
/// (seven mantissa bits), the first guess of [`Lanes::recip_pow_7_5`];
/// the padding holds 1.
pub type SeedTable = [f64; SEED_LEN];

/// The shared [`SeedTable`], computed on first use with
/// [`Lanes::recip_fifth_root`] (plain IEEE arithmetic, the same on every
/// platform).
pub fn seed_table() -> &'static SeedTable {
    static TABLE: std::sync::OnceLock<Box<SeedTable>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = Box::new([1.0; SEED_LEN]);
        for (i, v) in t.iter_mut().enumerate().take(SEED_BINS) {
            let mid =
                f64::from_bits(((SEED_BASE + i as u64) << SEED_SHIFT) | (1 << (SEED_SHIFT - 1)));
            *v = F4::splat(mid).recip_fifth_root().0[0];
        }
        t
    })
}

impl Lanes for F4 {
    const N: usize = LANES;
    #[inline(always)]
    fn splat(v: f64) -> F4 {
        F4::splat(v)
    }
    #[inline(always)]
    fn load(src: &[f64; MAX_LANES]) -> F4 {
        F4([src[0], src[1], src[2], src[3]])
    }
    #[inline(always)]
    fn store(self, dst: &mut [f64; MAX_LANES]) {
        dst[..LANES].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn min(self, o: F4) -> F4 {
        F4::min(self, o)
    }
    #[inline(always)]
    fn max(self, o: F4) -> F4 {
        F4::max(self, o)
    }
    #[inline(always)]
    fn abs(self) -> F4 {
        F4::abs(self)
    }
    #[inline(always)]
    fn select_lt(self, bound: F4, a: F4, b: F4) -> F4 {
        F4::select_lt(self, bound, a, b)
    }
    #[inline(always)]
    fn select_pos(self, a: F4, b: F4) -> F4 {
        F4::select_pos(self, a, b)
    }
    #[inline(always)]
    fn exponent_mantissa(self) -> (F4, F4) {
        let e = self.0.map(|x| ((x.to_bits() >> 52) & 0x7ff) as f64);
        let m = self
            .0
            .map(|x| f64::from_bits((x.to_bits() & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000));
        (F4(e), F4(m))
    }
    #[inline(always)]
    fn exp2_int(self) -> F4 {
        F4(self.0.map(|k| {
            let k = (k + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits());
            f64::from_bits(k.wrapping_add(1023) << 52)
        }))
    }
    #[inline(always)]
    fn any_nan(self) -> bool {
        self.0.iter().any(|v| v.is_nan())
    }
    #[inline(always)]
    fn lt_bits(self, o: F4) -> u32 {
        let mut bits = 0;
        for l in 0..LANES {
            bits |= ((self.0[l] < o.0[l]) as u32) << l;
        }
        bits
    }
    #[inline(always)]
    fn lookup(self, table: &SeedTable) -> F4 {
        F4(self.0.map(|u| {
            let i = (u.to_bits() >> SEED_SHIFT).wrapping_sub(SEED_BASE) as usize;
            table[i & (SEED_LEN - 1)]
        }))
    }
}

/// One lane: a plain `f64`, the scalar case of every generic kernel
/// (`Model::forces`, `sim::integrate`, `Evaluator::evaluate`). The
/// operations are those of the other lane types, lane by lane, so a
/// one-lane run gives bitwise the results of lane `l` of a wide one.
impl Lanes for f64 {
    const N: usize = 1;
    #[inline(always)]
    fn splat(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn load(src: &[f64; MAX_LANES]) -> f64 {
        src[0]
    }
    #[inline(always)]
    fn store(self, dst: &mut [f64; MAX_LANES]) {
        dst[0] = self;
    }
    #[inline(always)]
    fn min(self, o: f64) -> f64 {
        if self < o {
            self
        } else {
            o
        }
    }
    #[inline(always)]
    fn max(self, o: f64) -> f64 {
        if self > o {
            self
        } else {
            o
        }
    }
    #[inline(always)]
    fn abs(self) -> f64 {
        f64::abs(self)
    }
    #[inline(always)]
    fn select_lt(self, bound: f64, a: f64, b: f64) -> f64 {
        if self < bound {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn select_pos(self, a: f64, b: f64) -> f64 {
        if self > 0.0 {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn exponent_mantissa(self) -> (f64, f64) {
        let bits = self.to_bits();
        (
            ((bits >> 52) & 0x7ff) as f64,
            f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000),
        )
    }
    #[inline(always)]
    fn exp2_int(self) -> f64 {
        let k = (self + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits());
        f64::from_bits(k.wrapping_add(1023) << 52)
    }
    #[inline(always)]
    fn any_nan(self) -> bool {
        self.is_nan()
    }
    #[inline(always)]
    fn lt_bits(self, o: f64) -> u32 {
        (self < o) as u32
    }
    #[inline(always)]
    fn lookup(self, table: &SeedTable) -> f64 {
        let i = (self.to_bits() >> SEED_SHIFT).wrapping_sub(SEED_BASE) as usize;
        table[i & (SEED_LEN - 1)]
    }
}

/// Which build of the batched kernel runs, and with how many lanes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// One lane, a plain `f64`: the scalar reference path, one design at a
    /// time.
    Scalar,
    /// Portable code over [`F4`] (whatever the compiler makes of it for
    /// the target's baseline instruction set, SSE2 on x86-64): four lanes.
    Portable,
    /// AVX2 intrinsics, four lanes (x86-64).
    Avx2,
    /// AVX-512 intrinsics, eight lanes (x86-64 with AVX-512F; built with
    /// Rust 1.89 or newer, whose AVX-512 intrinsics are stable).
    Avx512,
}

impl Kernel {
    /// Every kernel, slowest first.
    pub const ALL: [Kernel; 4] = [
        Kernel::Scalar,
        Kernel::Portable,
        Kernel::Avx2,
        Kernel::Avx512,
    ];

    /// The fastest kernel this CPU runs.
    pub fn detect() -> Kernel {
        *Kernel::ALL
            .iter()
            .rev()
            .find(|k| k.available())
            .unwrap_or(&Kernel::Portable)
    }

    /// True when this CPU has the kernel's instruction set.
    pub fn available(self) -> bool {
        match self {
            Kernel::Scalar | Kernel::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(all(target_arch = "x86_64", haulride_avx512))]
            Kernel::Avx512 => std::arch::is_x86_feature_detected!("avx512f"),
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// Number of designs the kernel integrates together.
    pub fn lanes(self) -> usize {
        match self {
            Kernel::Scalar => 1,
            Kernel::Portable | Kernel::Avx2 => 4,
            Kernel::Avx512 => 8,
        }
    }

    /// Name for reports (`portable`, `avx2`, `avx512`).
    pub fn name(self) -> &'static str {
        match self {
            Kernel::Scalar => "scalar",
            Kernel::Portable => "portable",
            Kernel::Avx2 => "avx2",
            Kernel::Avx512 => "avx512",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ln_exp_and_pow_match_the_library_to_a_few_ulp() {
        let mut worst: f64 = 0.0;
        let mut x = 0.3;
        while x < 40.0 {
            let rel_ln = (ln_poly(x) - x.ln()).abs() / x.ln().abs().max(1e-3);
            let y = x - 20.0;
            let rel_exp = (exp_poly(y) / y.exp() - 1.0).abs();
            let rel_pow = (F4::splat(x).powf(1.4).0[0] / x.powf(1.4) - 1.0).abs();
            worst = worst.max(rel_ln).max(rel_exp).max(rel_pow);
            x *= 1.000_37;
        }
        assert!(worst < 2e-15, "worst relative error {worst:e}");
        assert!((exp_poly(0.0) - 1.0).abs() < 1e-16);
        assert!((ln_poly(1.0)).abs() < 1e-16);
    }

    #[test]
    fn recip_pow_7_5_matches_the_library() {
        let mut worst: f64 = 0.0;
        let mut u = 0.01;
        while u < 100.0 {
            let got = F4::splat(u).recip_pow_7_5(seed_table()).0[0];
            worst = worst.max((got / u.powf(-1.4) - 1.0).abs());
            u *= 1.000_71;
        }
        assert!(worst < 4e-15, "worst relative error {worst:e}");
        let mut u = 0.01;
        while u < 100.0 {
            let got = F4::splat(u).recip_fifth_root().0[0];
            assert!((got / u.powf(-0.2) - 1.0).abs() < 1e-15, "u = {u}");
            u *= 1.000_71;
        }
    }

    #[test]
    fn lane_ops_are_lanewise() {
        let a = F4([1.0, -2.0, 3.0, -4.0]);
        let b = F4([0.5, 0.5, 4.0, -5.0]);
        assert_eq!((a + b).0, [1.5, -1.5, 7.0, -9.0]);
        assert_eq!((a * 2.0).0, [2.0, -4.0, 6.0, -8.0]);
        assert_eq!(a.max_s(0.0).0, [1.0, 0.0, 3.0, 0.0]);
        assert_eq!(
            a.select_pos(F4::splat(1.0), F4::splat(-1.0)).0,
            [1.0, -1.0, 1.0, -1.0]
        );
        assert_eq!(a.select_lt(b, a, b).0, [0.5, -2.0, 3.0, -5.0]);
    }
}
