//! Every `Scalar` operation as data, so one table drives the tests of every type.
//!
//! `Un`, `Bin` and `Tern` name the operations; `apply` runs one on any `Scalar`,
//! so the same operation runs on the f64 oracle and on the type under test.

use affine_core::Scalar;

/// A one-argument operation (uniform parameters included).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Un {
    /// `-x`.
    Neg,
    /// `x + c`.
    AddF(f32),
    /// `x - c`.
    SubF(f32),
    /// `c - x`.
    RsubF(f32),
    /// `x * c`.
    MulF(f32),
    /// `x / c`.
    DivF(f32),
    /// `c / x`.
    RdivF(f32),
    /// `x^2`.
    Sqr,
    /// `1 / x`.
    Recip,
    /// `sqrt(x)`.
    Sqrt,
    /// `1 / sqrt(x)`.
    InverseSqrt,
    /// `exp(x)`.
    Exp,
    /// `ln(x)`.
    Ln,
    /// `log(x, base)`.
    Log(f32),
    /// `x^e` for a uniform exponent.
    Powf(f32),
    /// `x^n` for a small power (the shading language's `x * x * x`).
    Powi(u32),
    /// `sin(x)`.
    Sin,
    /// `cos(x)`.
    Cos,
    /// `tan(x)`.
    Tan,
    /// `asin(x)`.
    Asin,
    /// `acos(x)`.
    Acos,
    /// `atan(x)`.
    Atan,
    /// `|x|`.
    Abs,
    /// `sign(x)`.
    Sign,
    /// `floor(x)`.
    Floor,
    /// `ceil(x)`.
    Ceil,
    /// `round(x)`.
    Round,
    /// `fract(x)`.
    Fract,
    /// `modulo(x, m)`.
    Modulo(f32),
    /// `clamp(x, lo, hi)`.
    Clamp(f32, f32),
}

/// A two-argument operation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bin {
    /// `x + y`.
    Add,
    /// `x - y`.
    Sub,
    /// `x * y`.
    Mul,
    /// `x / y`.
    Div,
    /// `pow(x, y)`.
    Pow,
    /// `atan2(x, y)`.
    Atan2,
    /// `min(x, y)`.
    Min,
    /// `max(x, y)`.
    Max,
    /// `step(x, y)`: edge `x`.
    Step,
}

/// A three-argument operation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tern {
    /// `smoothstep(a, b, c)`.
    Smoothstep,
    /// `mix(a, b, c)`.
    Mix,
    /// `select(step(a, 0.5), b, c)`: a conditional on a mask derived from the first argument.
    SelectOnStep,
}

/// Every one-argument operation, with the uniform parameters the tests use.
pub const UNARY: &[Un] = &[
    Un::Neg,
    Un::AddF(1.5),
    Un::SubF(-0.25),
    Un::RsubF(2.0),
    Un::MulF(-3.0),
    Un::MulF(1e-3),
    Un::DivF(7.0),
    Un::RdivF(1.0),
    Un::Sqr,
    Un::Recip,
    Un::Sqrt,
    Un::InverseSqrt,
    Un::Exp,
    Un::Ln,
    Un::Log(10.0),
    Un::Log(0.5),
    Un::Powf(2.0),
    Un::Powf(3.0),
    Un::Powf(-1.0),
    Un::Powf(-2.0),
    Un::Powf(0.5),
    Un::Powf(10.0),
    Un::Powf(2.5),
    Un::Powf(0.0),
    Un::Powi(3),
    Un::Powi(4),
    Un::Powi(7),
    Un::Sin,
    Un::Cos,
    Un::Tan,
    Un::Asin,
    Un::Acos,
    Un::Atan,
    Un::Abs,
    Un::Sign,
    Un::Floor,
    Un::Ceil,
    Un::Round,
    Un::Fract,
    Un::Modulo(1.0),
    Un::Modulo(0.25),
    Un::Modulo(-2.0),
    Un::Clamp(0.0, 1.0),
    Un::Clamp(-0.5, 0.25),
];

/// Every two-argument operation.
pub const BINARY: &[Bin] = &[
    Bin::Add,
    Bin::Sub,
    Bin::Mul,
    Bin::Div,
    Bin::Pow,
    Bin::Atan2,
    Bin::Min,
    Bin::Max,
    Bin::Step,
];

/// Every three-argument operation.
pub const TERNARY: &[Tern] = &[Tern::Smoothstep, Tern::Mix, Tern::SelectOnStep];

impl Un {
    /// Run this operation on any scalar.
    pub fn apply<T: Scalar>(self, x: &T) -> T {
        match self {
            Un::Neg => -x.clone(),
            Un::AddF(c) => x.add_f32(c),
            Un::SubF(c) => x.sub_f32(c),
            Un::RsubF(c) => x.rsub_f32(c),
            Un::MulF(c) => x.mul_f32(c),
            Un::DivF(c) => x.div_f32(c),
            Un::RdivF(c) => x.rdiv_f32(c),
            Un::Sqr => x.sqr(),
            Un::Recip => x.recip(),
            Un::Sqrt => x.sqrt(),
            Un::InverseSqrt => x.inversesqrt(),
            Un::Exp => x.exp(),
            Un::Ln => x.ln(),
            Un::Log(b) => x.log(b),
            Un::Powf(e) => x.powf(e),
            Un::Powi(n) => x.powi(n),
            Un::Sin => x.sin(),
            Un::Cos => x.cos(),
            Un::Tan => x.tan(),
            Un::Asin => x.asin(),
            Un::Acos => x.acos(),
            Un::Atan => x.atan(),
            Un::Abs => x.abs(),
            Un::Sign => x.sign(),
            Un::Floor => x.floor(),
            Un::Ceil => x.ceil(),
            Un::Round => x.round(),
            Un::Fract => x.fract(),
            Un::Modulo(m) => x.modulo(m),
            Un::Clamp(lo, hi) => x.clamp(lo, hi),
        }
    }

    /// Whether `x` is inside this operation's domain (the contract of `Scalar`:
    /// poles and domain edges excluded). Outside it a point value (NaN, an
    /// infinity at a pole, or IEEE's `pow` of a negative base) is not a value
    /// the enclosure must hold, but the result must be decorated.
    pub fn in_domain(self, x: f64) -> bool {
        match self {
            Un::Recip | Un::RdivF(_) => x != 0.0,
            Un::Sqrt => x >= 0.0,
            Un::InverseSqrt | Un::Ln | Un::Log(_) => x > 0.0,
            Un::Asin | Un::Acos => (-1.0..=1.0).contains(&x),
            Un::Powf(e) if e.fract() != 0.0 => {
                if e > 0.0 {
                    x >= 0.0
                } else {
                    x > 0.0
                }
            }
            Un::Powf(e) if e < 0.0 => x != 0.0,
            _ => true,
        }
    }

    /// The points where this operation jumps, bends or peaks, inside `[lo, hi]`
    /// (sampled in addition to the regular grid).
    pub fn critical_points(self, lo: f64, hi: f64) -> Vec<f64> {
        use std::f64::consts::{FRAC_PI_2, PI};
        let mut pts = vec![0.0, -0.0, 1.0, -1.0];
        match self {
            Un::Sin | Un::Cos | Un::Tan => {
                let (a, b) = ((lo / FRAC_PI_2).floor(), (hi / FRAC_PI_2).ceil());
                // counted steps: `k += 1.0` would stall where 1 is below an ulp of k
                if (b - a).abs() < 64.0 {
                    for i in 0..=(b - a) as usize {
                        pts.push((a + i as f64) * FRAC_PI_2);
                    }
                }
                pts.push(PI);
            }
            Un::Floor | Un::Ceil | Un::Round | Un::Fract | Un::Modulo(_) => {
                let (a, b) = (lo.floor(), hi.ceil());
                if (b - a).abs() < 64.0 {
                    for i in 0..=4 * (b - a) as usize {
                        let k = a + i as f64 * 0.25;
                        pts.extend([k, k - 0.5, k + 0.5, k.next_down(), k.next_up()]);
                    }
                }
            }
            Un::Clamp(a, b) => pts.extend([a as f64, b as f64]),
            _ => {}
        }
        pts.retain(|p| *p >= lo && *p <= hi);
        pts
    }
}

impl Bin {
    /// Whether `(x, y)` is inside this operation's domain (see [`Un::in_domain`]).
    pub fn in_domain(self, x: f64, y: f64) -> bool {
        match self {
            Bin::Div => y != 0.0,
            // x^0 = 1 everywhere (IEEE and RenderMan), so a zero exponent is in the domain
            Bin::Pow => x > 0.0 || (x == 0.0 && y > 0.0) || y == 0.0,
            _ => true,
        }
    }

    /// Run this operation on any scalar.
    pub fn apply<T: Scalar>(self, x: &T, y: &T) -> T {
        match self {
            Bin::Add => x.clone() + y.clone(),
            Bin::Sub => x.clone() - y.clone(),
            Bin::Mul => x.clone() * y.clone(),
            Bin::Div => x.clone() / y.clone(),
            Bin::Pow => x.pow(y),
            Bin::Atan2 => x.atan2(y),
            Bin::Min => x.min(y),
            Bin::Max => x.max(y),
            Bin::Step => T::step(x, y),
        }
    }
}

impl Tern {
    /// Whether the point oracle computes this operation with several roundings:
    /// `mix` and `smoothstep` do, so their oracle may be off by a few ulps of
    /// the inputs' magnitude (the enclosure holds the exact value, not the
    /// oracle's rounded one).
    pub fn composite(self) -> bool {
        matches!(self, Tern::Mix | Tern::Smoothstep)
    }

    /// Run this operation on any scalar.
    pub fn apply<T: Scalar>(self, a: &T, b: &T, c: &T) -> T {
        match self {
            Tern::Smoothstep => T::smoothstep(a, b, c),
            Tern::Mix => T::mix(a, b, c),
            Tern::SelectOnStep => {
                let mask = T::step(a, &T::cst(0.5));
                match mask.decide() {
                    affine_core::Truth::True => b.clone(),
                    affine_core::Truth::False => c.clone(),
                    affine_core::Truth::Unknown => T::select(&mask, b, c),
                }
            }
        }
    }
}
