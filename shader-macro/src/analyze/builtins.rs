//! The catalogue of built-in functions: signatures and the globals they read implicitly
//! (the names, the [`Builtin`] enum, are in `builtin.rs`).
//!
//! Signatures follow RenderMan: floats promote to colours and points where a colour or a
//! point is expected, integers promote to floats. `mix` works on every value type.

use crate::ast::{Global, Ty};
pub use crate::builtin::Builtin;

/// The spline bases by their RenderMan names, with the knots each segment
/// advances by (the runtime's `builtins::spline::Basis`).
pub const SPLINE_BASES: &[(&str, &str, usize)] = &[
    ("catmull-rom", "CatmullRom", 1),
    ("catmullrom", "CatmullRom", 1),
    ("b-spline", "BSpline", 1),
    ("bspline", "BSpline", 1),
    ("bezier", "Bezier", 3),
    ("hermite", "Hermite", 2),
    ("linear", "Linear", 1),
];

/// The coordinate systems `transform` knows (the runtime's `Space`).
pub const SPACES: &[(&str, &str)] = &[
    ("current", "Current"),
    ("world", "World"),
    ("object", "Object"),
    ("shader", "ShaderSpace"),
    ("camera", "Camera"),
];

/// A checked call: the type each argument is converted to, and the result type.
pub struct Signature {
    /// The argument types after promotion.
    pub args: Vec<Ty>,
    /// The result type.
    pub ret: Ty,
}

impl Builtin {
    /// The built-in called `name`.
    pub fn from_name(name: &str) -> Option<Builtin> {
        Builtin::ALL.iter().copied().find(|b| b.name() == name)
    }

    /// Whether this is one of the derivative operators (the seeds of the derivative cone).
    pub fn is_derivative(self) -> bool {
        matches!(
            self,
            Builtin::Du
                | Builtin::Dv
                | Builtin::Deriv
                | Builtin::Calculatenormal
                | Builtin::Area
                | Builtin::Filterstep
        )
    }

    /// The arguments whose derivatives are taken (the cone's seeds).
    pub fn derivative_args(self, argc: usize) -> std::ops::Range<usize> {
        match self {
            Builtin::Deriv => 0..argc,
            Builtin::Filterstep => 1..argc.min(2),
            _ if self.is_derivative() => 0..argc.min(1),
            _ => 0..0,
        }
    }

    /// The result type when it does not depend on the arguments (used to bind a
    /// variable whose initializer failed to check, so its uses report nothing more).
    pub fn result_hint(self) -> Option<Ty> {
        match self {
            Builtin::Transform
            | Builtin::Vtransform
            | Builtin::Ntransform
            | Builtin::Vnoise
            | Builtin::Point
            | Builtin::Vector
            | Builtin::Normal
            | Builtin::Normalize
            | Builtin::Faceforward
            | Builtin::Reflect
            | Builtin::Refract
            | Builtin::Cross
            | Builtin::Calculatenormal => Some(Ty::Vec3),
            Builtin::Color
            | Builtin::Cnoise
            | Builtin::Ambient
            | Builtin::Diffuse
            | Builtin::Specular
            | Builtin::Phong => Some(Ty::Color),
            _ => None,
        }
    }

    /// Whether this reads the scene's coordinate systems (not allowed in defaults).
    pub fn is_transform(self) -> bool {
        matches!(
            self,
            Builtin::Transform | Builtin::Vtransform | Builtin::Ntransform
        )
    }

    /// Whether this reads the lights (and so the shaded point `P`).
    pub fn is_lighting(self) -> bool {
        matches!(self, Builtin::Diffuse | Builtin::Specular | Builtin::Phong)
    }

    /// The globals read implicitly, beside the arguments.
    pub fn implicit_reads(self, argc: usize) -> &'static [Global] {
        match self {
            Builtin::Diffuse | Builtin::Specular | Builtin::Phong => &[Global::P],
            Builtin::Faceforward if argc == 2 => &[Global::Ng],
            Builtin::Du => &[Global::Du],
            Builtin::Dv => &[Global::Dv],
            Builtin::Deriv | Builtin::Calculatenormal | Builtin::Area | Builtin::Filterstep => {
                &[Global::Du, Global::Dv]
            }
            _ => &[],
        }
    }

    /// Which arguments must be uniform (the runtime takes them as `f32`).
    pub fn uniform_args(self, argc: usize) -> &'static [usize] {
        match (self, argc) {
            (Builtin::Specular | Builtin::Phong, _) => &[2],
            // pnoise(x, period), pnoise(p, period); pnoise(x, y, px, py), pnoise(p, w, period, wperiod).
            (Builtin::Pnoise, 2) => &[1],
            (Builtin::Pnoise, 4) => &[2, 3],
            (Builtin::Turbulence | Builtin::Fbm, _) => &[1],
            _ => &[],
        }
    }

    /// Checks that need the arguments themselves (string literals and the knot
    /// count of `spline`); on error, a lowercase message and the argument index.
    pub fn check_args(self, args: &[crate::ast::Expr]) -> Result<(), (usize, String)> {
        use crate::ast::ExprKind;
        let lit = |i: usize| match &args[i].kind {
            ExprKind::Str(s) => Ok(s.clone()),
            _ => Err((
                i,
                format!(
                    "argument {} of `{}` must be a string literal",
                    i + 1,
                    self.name()
                ),
            )),
        };
        match self {
            Builtin::Spline => {
                let (step, name) = if args[0].ty == Ty::Str {
                    let b = lit(0)?;
                    match SPLINE_BASES.iter().find(|(n, _, _)| *n == b) {
                        Some((_, _, step)) => (*step, b),
                        None => {
                            return Err((
                                0,
                                format!(
                                "unknown spline basis {b:?}; the bases are \"catmull-rom\", \"bspline\", \"bezier\", \"hermite\", \"linear\""
                            ),
                            ))
                        }
                    }
                } else {
                    (1, "catmull-rom".to_string())
                };
                let off = usize::from(args[0].ty == Ty::Str);
                let n = args.len() - off - 1;
                if n < 4 || (n - 4) % step != 0 {
                    let need = if step == 1 {
                        "at least 4 knots".to_string()
                    } else {
                        format!("4 + {step}k knots")
                    };
                    return Err((
                        args.len() - 1,
                        format!("a {name} spline needs {need}, found {n}"),
                    ));
                }
                Ok(())
            }
            Builtin::Transform | Builtin::Vtransform | Builtin::Ntransform => {
                for i in 0..args.len() - 1 {
                    let sp = lit(i)?;
                    if !SPACES.iter().any(|(n, _)| *n == sp) {
                        return Err((
                            i,
                            format!("unknown space {sp:?}; the spaces are \"current\", \"world\", \"object\", \"shader\", \"camera\""),
                        ));
                    }
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Check the argument types; on error, a lowercase message.
    pub fn signature(self, args: &[Ty]) -> Result<Signature, String> {
        use Ty::*;
        let n = args.len();
        let arity = |ok: &[usize]| -> Result<(), String> {
            if ok.contains(&n) {
                Ok(())
            } else {
                let want = ok
                    .iter()
                    .map(|k| k.to_string())
                    .collect::<Vec<_>>()
                    .join(" or ");
                let s = if ok == [1] { "" } else { "s" };
                Err(format!(
                    "`{}` takes {want} argument{s}, found {n}",
                    self.name()
                ))
            }
        };
        let fixed = |want: &[Ty], ret: Ty| -> Result<Signature, String> {
            for (i, (&have, &w)) in args.iter().zip(want).enumerate() {
                if !promotes(have, w) {
                    return Err(format!(
                        "argument {} of `{}` must be a {}, found a {}",
                        i + 1,
                        self.name(),
                        w.name(),
                        have.name()
                    ));
                }
            }
            Ok(Signature {
                args: want.to_vec(),
                ret,
            })
        };
        match self {
            Builtin::Abs
            | Builtin::Sign
            | Builtin::Floor
            | Builtin::Ceil
            | Builtin::Round
            | Builtin::Fract
            | Builtin::Sqrt
            | Builtin::Inversesqrt
            | Builtin::Exp
            | Builtin::Sin
            | Builtin::Cos
            | Builtin::Tan
            | Builtin::Asin
            | Builtin::Acos
            | Builtin::Radians
            | Builtin::Degrees => {
                arity(&[1])?;
                fixed(&[Float], Float)
            }
            Builtin::Log | Builtin::Atan => {
                arity(&[1, 2])?;
                fixed(&[Float, Float][..n], Float)
            }
            Builtin::Min | Builtin::Max | Builtin::Pow | Builtin::Modulo | Builtin::Step => {
                arity(&[2])?;
                fixed(&[Float, Float], Float)
            }
            Builtin::Clamp | Builtin::Smoothstep => {
                arity(&[3])?;
                fixed(&[Float, Float, Float], Float)
            }
            Builtin::Mix => {
                arity(&[3])?;
                let t = join(args[0], args[1]).ok_or_else(|| {
                    format!(
                        "`mix` needs two values of one type, found a {} and a {}",
                        args[0].name(),
                        args[1].name()
                    )
                })?;
                fixed(&[t, t, Float], t)
            }
            Builtin::Dot | Builtin::Distance => {
                arity(&[2])?;
                fixed(&[Vec3, Vec3], Float)
            }
            Builtin::Cross | Builtin::Reflect => {
                arity(&[2])?;
                fixed(&[Vec3, Vec3], Vec3)
            }
            Builtin::Length | Builtin::Area => {
                arity(&[1])?;
                fixed(&[Vec3], Float)
            }
            Builtin::Normalize | Builtin::Calculatenormal => {
                arity(&[1])?;
                fixed(&[Vec3], Vec3)
            }
            Builtin::Faceforward => {
                arity(&[2, 3])?;
                fixed(&[Vec3, Vec3, Vec3][..n], Vec3)
            }
            Builtin::Refract => {
                arity(&[3])?;
                fixed(&[Vec3, Vec3, Float], Vec3)
            }
            Builtin::Color | Builtin::Point | Builtin::Vector | Builtin::Normal => {
                arity(&[1, 3])?;
                let ret = if self == Builtin::Color { Color } else { Vec3 };
                fixed(&[Float, Float, Float][..n], ret)
            }
            Builtin::Ambient => {
                arity(&[0])?;
                fixed(&[], Color)
            }
            Builtin::Diffuse => {
                arity(&[1])?;
                fixed(&[Vec3], Color)
            }
            Builtin::Specular | Builtin::Phong => {
                arity(&[3])?;
                fixed(&[Vec3, Vec3, Float], Color)
            }
            Builtin::Du | Builtin::Dv => {
                arity(&[1])?;
                match args[0] {
                    Int | Float => fixed(&[Float], Float),
                    Color => fixed(&[Color], Color),
                    Vec3 => fixed(&[Vec3], Vec3),
                    other => Err(format!(
                        "`{}` takes a float, colour or point, found a {}",
                        self.name(),
                        other.name()
                    )),
                }
            }
            Builtin::Deriv => {
                arity(&[2])?;
                fixed(&[Float, Float], Float)
            }
            Builtin::Filterstep => {
                arity(&[2])?;
                fixed(&[Float, Float], Float)
            }
            Builtin::Fresnel => {
                arity(&[3])?;
                fixed(&[Vec3, Vec3, Float], Float)
            }
            Builtin::Xcomp | Builtin::Ycomp | Builtin::Zcomp => {
                arity(&[1])?;
                fixed(&[Vec3], Float)
            }
            Builtin::Transform | Builtin::Vtransform | Builtin::Ntransform => {
                arity(&[2, 3])?;
                fixed(&[Str, Str, Vec3][3 - n..], Vec3)
            }
            Builtin::Spline => {
                let off = usize::from(args.first() == Some(&Str));
                if n < off + 5 {
                    return Err(format!(
                        "`spline` takes {}a value and at least 4 knots, found {n} argument{}",
                        if off == 1 { "a basis name, " } else { "" },
                        if n == 1 { "" } else { "s" }
                    ));
                }
                let mut kt = args[off + 1];
                for &k in &args[off + 2..] {
                    kt = join(kt, k).ok_or_else(|| {
                        format!(
                            "the knots of `spline` must be of one type, found a {} and a {}",
                            kt.name(),
                            k.name()
                        )
                    })?;
                }
                let kt = if kt == Int { Float } else { kt };
                if !matches!(kt, Float | Color) {
                    return Err(format!(
                        "`spline` knots must be floats or colours, found a {}",
                        kt.name()
                    ));
                }
                let mut want = vec![Str; off];
                want.push(Float);
                want.extend(std::iter::repeat_n(kt, n - off - 1));
                fixed(&want, kt)
            }
            Builtin::Noise
            | Builtin::Snoise
            | Builtin::Cellnoise
            | Builtin::Vnoise
            | Builtin::Cnoise => {
                let ret = match self {
                    Builtin::Vnoise => Vec3,
                    Builtin::Cnoise => Color,
                    _ => Float,
                };
                let num = |t: Ty| matches!(t, Int | Float);
                let two_floats_ok = !matches!(self, Builtin::Vnoise | Builtin::Cnoise);
                match args {
                    [a] if num(*a) => fixed(&[Float], ret),
                    [Vec3] => fixed(&[Vec3], ret),
                    [a, b] if num(*a) && num(*b) && two_floats_ok => fixed(&[Float, Float], ret),
                    [Vec3, b] if num(*b) => fixed(&[Vec3, Float], ret),
                    _ => Err(format!(
                        "`{}` takes (float), {}(point) or (point, float), found ({})",
                        self.name(),
                        if two_floats_ok {
                            "(float, float), "
                        } else {
                            ""
                        },
                        args.iter().map(|t| t.name()).collect::<Vec<_>>().join(", ")
                    )),
                }
            }
            Builtin::Pnoise => {
                let num = |t: Ty| matches!(t, Int | Float);
                match args {
                    [a, b] if num(*a) && num(*b) => fixed(&[Float, Float], Float),
                    [Vec3, b] if promotes(*b, Vec3) => fixed(&[Vec3, Vec3], Float),
                    [a, b, c, d] if [a, b, c, d].iter().all(|t| num(**t)) => {
                        fixed(&[Float, Float, Float, Float], Float)
                    }
                    [Vec3, b, c, d] if num(*b) && promotes(*c, Vec3) && num(*d) => {
                        fixed(&[Vec3, Float, Vec3, Float], Float)
                    }
                    _ => Err(format!(
                        "`pnoise` takes (float, period), (float, float, period, period), (point, point period) or (point, float, point period, period), found ({})",
                        args.iter().map(|t| t.name()).collect::<Vec<_>>().join(", ")
                    )),
                }
            }
            Builtin::Turbulence | Builtin::Fbm => {
                arity(&[1, 2])?;
                fixed(&[Vec3, Float][..n], Float)
            }
        }
    }
}

/// Whether a value of type `have` may stand where `want` is expected (RenderMan promotion).
pub fn promotes(have: Ty, want: Ty) -> bool {
    have == want
        || (have == Ty::Int && matches!(want, Ty::Float | Ty::Color | Ty::Vec3))
        || (have == Ty::Float && matches!(want, Ty::Color | Ty::Vec3))
}

/// The common type of two values in arithmetic, if they mix.
pub fn join(a: Ty, b: Ty) -> Option<Ty> {
    if promotes(a, b) {
        Some(b)
    } else if promotes(b, a) {
        Some(a)
    } else {
        None
    }
}

/// The closest known name within edit distance 2, for "did you mean" hints.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = edit_distance(&name.to_lowercase(), &c.to_lowercase());
        let limit = if name.len() <= 3 { 1 } else { 2 };
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arity_and_promotion() {
        assert!(Builtin::Sin.signature(&[Ty::Float, Ty::Float]).is_err());
        let s = Builtin::Mix
            .signature(&[Ty::Float, Ty::Color, Ty::Float])
            .unwrap();
        assert_eq!(s.ret, Ty::Color);
        assert!(Builtin::Normalize.signature(&[Ty::Color]).is_err());
        assert_eq!(Builtin::Color.signature(&[Ty::Int]).unwrap().ret, Ty::Color);
    }

    #[test]
    fn suggestions() {
        assert_eq!(
            suggest("normalise", Builtin::ALL.iter().map(|b| b.name())),
            Some("normalize")
        );
        assert_eq!(
            suggest("zzzzzz", Builtin::ALL.iter().map(|b| b.name())),
            None
        );
    }
}
