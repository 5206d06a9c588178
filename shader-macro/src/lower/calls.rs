//! Built-in calls: one arm per built-in, laid out in the order of the rows of
//! `Builtin::signature` in `analyze/builtins.rs` (which checks what these arms lower),
//! so the two files read side by side.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote, quote_spanned};

use super::cse::reads;
use super::emitter::owned;
use super::{Emitter, Level, Val};
use crate::analyze::builtins::{Builtin, SPACES, SPLINE_BASES};
use crate::ast::*;

impl Emitter<'_> {
    /// A call of the built-in `b` at `level`.
    pub(crate) fn call(
        &mut self,
        b: Builtin,
        args: &[Expr],
        level: Level,
        sp: Span,
    ) -> TokenStream {
        use Builtin as B;
        let rt = self.rt.clone();
        let t = self.scalar(level);
        let scalar = quote_spanned!(sp=> <#t as #rt::Scalar>);
        let vec3 = quote_spanned!(sp=> #rt::Vec3);
        match b {
            B::Abs
            | B::Sign
            | B::Floor
            | B::Ceil
            | B::Round
            | B::Fract
            | B::Sqrt
            | B::Inversesqrt
            | B::Exp
            | B::Sin
            | B::Cos
            | B::Tan
            | B::Asin
            | B::Acos => self.path_call(&scalar, b.name(), args, level, sp),
            B::Radians | B::Degrees => {
                let k = if b == B::Radians {
                    std::f32::consts::PI / 180.0
                } else {
                    180.0 / std::f32::consts::PI
                };
                let x = self.expr_at(&args[0], level).tokens;
                quote_spanned!(sp=> <#t as #rt::Scalar>::mul_f32(&#x, #k))
            }
            B::Log if args.len() == 1 => self.path_call(&scalar, "ln", args, level, sp),
            B::Log => {
                let base = self.expr(&args[1]);
                if base.level == Level::U {
                    let x = self.expr_at(&args[0], level).tokens;
                    let y = base.tokens;
                    quote_spanned!(sp=> <#t as #rt::Scalar>::log(&#x, #y))
                } else {
                    // log_b(x) = ln(x) / ln(b) for a varying base.
                    let x = self.expr_at(&args[0], level).tokens;
                    let y = self.convert(base, level, reads(&args[1])).tokens;
                    quote_spanned!(sp=> (<#t as #rt::Scalar>::ln(&#x) / <#t as #rt::Scalar>::ln(&#y)))
                }
            }
            B::Atan if args.len() == 2 => self.path_call(&scalar, "atan2", args, level, sp),
            B::Atan => self.path_call(&scalar, "atan", args, level, sp),
            B::Min | B::Max | B::Step => self.path_call(&scalar, b.name(), args, level, sp),
            B::Pow | B::Modulo | B::Clamp => {
                let uniform_tail = args[1..].iter().all(|a| self.node_level(a) == Level::U);
                let x = self.expr_at(&args[0], level).tokens;
                if uniform_tail {
                    let rest: Vec<TokenStream> =
                        args[1..].iter().map(|a| self.expr(a).tokens).collect();
                    let m = match b {
                        B::Pow => quote!(powf),
                        B::Modulo => quote!(modulo),
                        _ => quote!(clamp),
                    };
                    return quote_spanned!(sp=> <#t as #rt::Scalar>::#m(&#x, #(#rest),*));
                }
                let rest: Vec<TokenStream> = args[1..]
                    .iter()
                    .map(|a| self.expr_at(a, level).tokens)
                    .collect();
                match b {
                    B::Pow => {
                        let e = &rest[0];
                        quote_spanned!(sp=> <#t as #rt::Scalar>::pow(&#x, &#e))
                    }
                    // modulo(x, m) = x - m * floor(x / m) for a varying m (RenderMan's floor mod).
                    B::Modulo => {
                        let m = &rest[0];
                        quote_spanned!(sp=> (#x.clone() - #m.clone() * <#t as #rt::Scalar>::floor(&(#x.clone() / #m.clone()))))
                    }
                    // clamp(x, lo, hi) = min(max(x, lo), hi) for varying limits.
                    _ => {
                        let (lo, hi) = (&rest[0], &rest[1]);
                        quote_spanned!(sp=> <#t as #rt::Scalar>::min(&<#t as #rt::Scalar>::max(&#x, &#lo), &#hi))
                    }
                }
            }
            B::Smoothstep => self.path_call(&scalar, b.name(), args, level, sp),
            B::Mix => {
                let vals = self.args_at(args, level);
                let (x, y, w) = (&vals[0], &vals[1], &vals[2]);
                match args[0].ty {
                    Ty::Color => quote_spanned!(sp=> #rt::Color::mix(&#x, &#y, &#w)),
                    Ty::Vec3 => quote_spanned!(sp=> #rt::Vec3::mix(&#x, &#y, &#w)),
                    _ => quote_spanned!(sp=> <#t as #rt::Scalar>::mix(&#x, &#y, &#w)),
                }
            }
            // The cosine of two vectors of length at most 1 lies in [-1, 1] (analyze/unit.rs).
            B::Dot if self.a.unit.is_unit(&args[0]) && self.a.unit.is_unit(&args[1]) => {
                let d = self.path_call(&vec3, b.name(), args, level, sp);
                quote_spanned!(sp=> <#t as #rt::Scalar>::known_within(&#d, -1.0, 1.0))
            }
            B::Dot | B::Distance | B::Cross | B::Reflect | B::Length => {
                self.path_call(&vec3, b.name(), args, level, sp)
            }
            B::Area | B::Calculatenormal => {
                // calculatenormal(P) = Du(P) x Dv(P); area(P) = |calculatenormal(P)|.
                let p = self.expr_at(&args[0], Level::D).tokens;
                let pu = self.derivative(true, Ty::Vec3, &p, sp);
                let pv = self.derivative(false, Ty::Vec3, &p, sp);
                let n = quote_spanned!(sp=> #rt::Vec3::cross(&#pu, &#pv));
                if b == B::Area {
                    quote_spanned!(sp=> #rt::Vec3::length(&#n))
                } else {
                    n
                }
            }
            // The surface's own N, where the surface promises it is unit, is its own
            // normalization (Globals::unit_normal): no division by its length.
            B::Normalize if matches!(args[0].kind, ExprKind::Global(Global::N)) => {
                let n = &self.args_at(args, level)[0];
                quote_spanned!(sp=> if __g.unit_normal {
                    #rt::lang::unit_normal(&#n)
                } else {
                    #vec3::normalize(&#n)
                })
            }
            B::Normalize => self.path_call(&vec3, b.name(), args, level, sp),
            B::Faceforward => {
                let vals = self.args_at(args, level);
                let (n, i) = (&vals[0], &vals[1]);
                let nref = match vals.get(2) {
                    Some(r) => r.clone(),
                    // RenderMan's two-argument form faces against the geometric normal.
                    None => {
                        let g = Val {
                            tokens: self.global(Global::Ng, level.max(Level::S)),
                            level: level.max(Level::S),
                            ty: Ty::Vec3,
                        };
                        self.convert(g, level, Vec::new()).tokens
                    }
                };
                quote_spanned!(sp=> #rt::Vec3::faceforward_with(&#n, &#i, &#nref))
            }
            B::Refract => self.path_call(&vec3, b.name(), args, level, sp),
            B::Color | B::Point | B::Vector | B::Normal => {
                let vals: Vec<TokenStream> = args
                    .iter()
                    .map(|a| owned(&self.expr_at(a, level)))
                    .collect();
                let ty = if b == B::Color {
                    quote!(Color)
                } else {
                    quote!(Vec3)
                };
                if vals.len() == 1 {
                    let x = &vals[0];
                    quote_spanned!(sp=> #rt::#ty::<#t>::splat(#x))
                } else {
                    let (x, y, z) = (&vals[0], &vals[1], &vals[2]);
                    quote_spanned!(sp=> #rt::#ty::<#t>::new(#x, #y, #z))
                }
            }
            B::Ambient => quote_spanned!(sp=> #rt::ambient::<#t>(__lights)),
            B::Diffuse | B::Specular | B::Phong => {
                // A normal of length at most 1 (analyze/unit.rs) bounds each cosine by
                // 1: the `_unit` forms; phong's reflected view needs `V` unit too.
                let unit = self.a.unit.is_unit(&args[0])
                    && (b != B::Phong || self.a.unit.is_unit(&args[1]));
                let name = if unit {
                    format!("{}_unit", b.name())
                } else {
                    b.name().to_string()
                };
                let m = Ident::new(&name, sp);
                let p = self.global(Global::P, level);
                let n = self.expr_at(&args[0], level).tokens;
                if b == B::Diffuse {
                    return quote_spanned!(sp=> #rt::#m::<#t>(__lights, &#p, &#n));
                }
                let v = self.expr_at(&args[1], level).tokens;
                let k = self.expr(&args[2]).tokens;
                quote_spanned!(sp=> #rt::#m::<#t>(__lights, &#p, &#n, &#v, #k))
            }
            B::Du | B::Dv => {
                let x = self.expr_at(&args[0], Level::D).tokens;
                self.derivative(b == B::Du, args[0].ty, &x, sp)
            }
            B::Deriv => {
                // Deriv(f, g) = Du(f)/Du(g) + Dv(f)/Dv(g) (paper section 3.3).
                let f = self.expr_at(&args[0], Level::D).tokens;
                let g = self.expr_at(&args[1], Level::D).tokens;
                let fu = self.derivative(true, Ty::Float, &f, sp);
                let gu = self.derivative(true, Ty::Float, &g, sp);
                let fv = self.derivative(false, Ty::Float, &f, sp);
                let gv = self.derivative(false, Ty::Float, &g, sp);
                quote_spanned!(sp=> (#fu / #gu + #fv / #gv))
            }
            B::Filterstep => {
                // filterstep(edge, x): the box-filtered step with x's derivatives
                // (builtins::filterstep); a plain `S` value like `Du`.
                let d = self.scalar(Level::D);
                let edge = self.expr_at(&args[0], Level::S).tokens;
                let x = self.expr_at(&args[1], Level::D).tokens;
                quote_spanned!(sp=> #rt::builtins::filterstep::filterstep::<S, #d>(&#edge, &#x, &__g.du, &__g.dv))
            }
            B::Fresnel => {
                let vals = self.args_at(args, level);
                let (i, n, eta) = (&vals[0], &vals[1], &vals[2]);
                quote_spanned!(sp=> #rt::builtins::geometric::fresnel::<#t>(&#i, &#n, &#eta))
            }
            B::Xcomp | B::Ycomp | B::Zcomp => {
                let x = self.expr_at(&args[0], level).tokens;
                let m = Ident::new(b.name(), sp);
                quote_spanned!(sp=> #rt::builtins::geometric::#m(&#x))
            }
            B::Transform | B::Vtransform | B::Ntransform => {
                let spaces: Vec<Ident> = args[..args.len() - 1]
                    .iter()
                    .map(|a| {
                        let v = match &a.kind {
                            ExprKind::Str(name) => SPACES
                                .iter()
                                .find(|(n, _)| n == name)
                                .map_or("Current", |(_, v)| v),
                            _ => "Current",
                        };
                        Ident::new(v, sp)
                    })
                    .collect();
                let p = self.expr_at(&args[args.len() - 1], level).tokens;
                let base = b.name();
                let m = if spaces.len() == 2 {
                    format_ident!("{}2", base)
                } else {
                    format_ident!("{}", base)
                };
                quote_spanned!(sp=> __input.spaces.#m::<#t>(#(#rt::Space::#spaces,)* &#p))
            }
            B::Spline => {
                let off = usize::from(args[0].ty == Ty::Str);
                let basis = match &args[0].kind {
                    ExprKind::Str(name) if off == 1 => SPLINE_BASES
                        .iter()
                        .find(|(n, _, _)| n == name)
                        .map_or("CatmullRom", |(_, v, _)| v),
                    _ => "CatmullRom",
                };
                let basis = Ident::new(basis, sp);
                let x = self.expr_at(&args[off], level).tokens;
                let knots: Vec<TokenStream> = args[off + 1..]
                    .iter()
                    .map(|a| owned(&self.expr_at(a, level)))
                    .collect();
                let f = if args[off + 1].ty == Ty::Color {
                    quote!(spline_color)
                } else {
                    quote!(spline)
                };
                quote_spanned!(sp=> #rt::builtins::spline::#f::<#t>(#rt::builtins::spline::Basis::#basis, &#x, &[#(#knots),*]))
            }
            B::Noise | B::Snoise | B::Cellnoise | B::Vnoise | B::Cnoise => {
                let vals = self.args_at(args, level);
                let dim: usize = match (args.len(), args[0].ty) {
                    (1, Ty::Vec3) => 3,
                    (1, _) => 1,
                    (_, Ty::Vec3) => 4,
                    _ => 2,
                };
                let stem = match b {
                    B::Noise => "noise",
                    B::Snoise => "snoise",
                    B::Cellnoise => "cellnoise",
                    _ => "vnoise",
                };
                let m = format_ident!("{}{}", stem, dim);
                let call = quote_spanned!(sp=> <#t as #rt::noise::Noise>::#m(#(&#vals),*));
                if b == B::Cnoise {
                    quote_spanned!(sp=> { let __v = #call; #rt::Color::<#t>::new(__v.x, __v.y, __v.z) })
                } else {
                    call
                }
            }
            B::Pnoise => {
                // The periods are uniform (`uniform_args`): plain f32s.
                let n = args.len() / 2;
                let vals: Vec<TokenStream> = args[..n]
                    .iter()
                    .map(|a| self.expr_at(a, level).tokens)
                    .collect();
                let per: Vec<TokenStream> = args[n..].iter().map(|a| self.expr(a).tokens).collect();
                let three = args[0].ty == Ty::Vec3;
                match (n, three) {
                    (1, false) => {
                        let (x, px) = (&vals[0], &per[0]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise1(&#x, #px))
                    }
                    (1, true) => {
                        let (p, pp) = (&vals[0], &per[0]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise3(&#p, [#pp.x, #pp.y, #pp.z]))
                    }
                    (_, false) => {
                        let (x, y, px, py) = (&vals[0], &vals[1], &per[0], &per[1]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise2(&#x, &#y, #px, #py))
                    }
                    (_, true) => {
                        let (p, w, pp, pw) = (&vals[0], &vals[1], &per[0], &per[1]);
                        quote_spanned!(sp=> <#t as #rt::noise::Noise>::pnoise4(&#p, &#w, [#pp.x, #pp.y, #pp.z, #pw]))
                    }
                }
            }
            B::Turbulence | B::Fbm => {
                // turbulence(p, octaves) / fbm(p, octaves): lacunarity 2, gain 1/2
                // (the Companion's sums); octaves uniform, 6 when omitted.
                let p = self.expr_at(&args[0], level).tokens;
                let oct = match args.get(1) {
                    Some(o) => {
                        let o = self.expr(o).tokens;
                        quote!(((#o).max(0.0) as u32))
                    }
                    None => quote!(6u32),
                };
                let m = if b == B::Turbulence {
                    quote!(turbulence3)
                } else {
                    quote!(fbm3)
                };
                quote_spanned!(sp=> #rt::noise::fractal::#m::<#t>(&#p, #oct, 2.0f32, 0.5f32))
            }
        }
    }

    /// Every argument at `level`.
    fn args_at(&mut self, args: &[Expr], level: Level) -> Vec<TokenStream> {
        args.iter().map(|a| self.expr_at(a, level).tokens).collect()
    }

    /// `path::name(&arg0, &arg1, ...)` with every argument at `level`.
    fn path_call(
        &mut self,
        path: &TokenStream,
        name: &str,
        args: &[Expr],
        level: Level,
        sp: Span,
    ) -> TokenStream {
        let m = Ident::new(name, sp);
        let vals = self.args_at(args, level);
        quote_spanned!(sp=> #path::#m(#(&#vals),*))
    }

    /// `Du(x)` / `Dv(x)` of a carrier value: a plain `S` value.
    fn derivative(&mut self, u: bool, ty: Ty, x: &TokenStream, sp: Span) -> TokenStream {
        let rt = self.rt.clone();
        let d = self.scalar(Level::D);
        let step = if u { quote!(__g.du) } else { quote!(__g.dv) };
        match (ty, u) {
            (Ty::Vec3, true) => quote_spanned!(sp=> #rt::lang::du_v::<S, #d>(&#x, &#step)),
            (Ty::Vec3, false) => quote_spanned!(sp=> #rt::lang::dv_v::<S, #d>(&#x, &#step)),
            (Ty::Color, true) => quote_spanned!(sp=> #rt::lang::du_c::<S, #d>(&#x, &#step)),
            (Ty::Color, false) => quote_spanned!(sp=> #rt::lang::dv_c::<S, #d>(&#x, &#step)),
            (_, true) => quote_spanned!(sp=> <#d as #rt::Differential<S>>::du(&#x, &#step)),
            (_, false) => quote_spanned!(sp=> <#d as #rt::Differential<S>>::dv(&#x, &#step)),
        }
    }
}

#[cfg(test)]
mod tests {
    /// The arms of the top-level `match` of the function `from` in `src` (the lines at
    /// 12 spaces that start with `prefix` or `| prefix`), each as the built-ins it names.
    fn arms<'s>(src: &'s str, from: &str, prefix: &str) -> Vec<Vec<&'s str>> {
        let body = &src[src.find(from).expect("the function")..];
        let body = &body[..body.find("\n    }\n").expect("its end")];
        let mut arms: Vec<Vec<&str>> = Vec::new();
        for l in body.lines().filter_map(|l| l.strip_prefix("            ")) {
            if l.starts_with(prefix) {
                arms.push(Vec::new());
            } else if !l.starts_with(&format!("| {prefix}")) {
                continue;
            }
            let names = l.split(prefix).skip(1);
            let names = names.map(|w| w.split(|c: char| !c.is_ascii_alphanumeric()).next());
            arms.last_mut().expect("an arm").extend(names.flatten());
        }
        arms
    }

    /// The arms of [`super::Emitter::call`] follow the rows of `Builtin::signature`:
    /// an arm may lower part of a row, or adjacent rows together, but never goes back
    /// to an earlier row.
    #[test]
    fn the_arms_follow_the_rows_of_the_signatures() {
        let rows = arms(
            include_str!("../analyze/builtins.rs"),
            "pub fn signature(",
            "Builtin::",
        );
        let all = crate::builtin::Builtin::ALL.len();
        assert_eq!(rows.concat().len(), all, "{rows:?}");
        let mut last = 0;
        for name in arms(include_str!("calls.rs"), "fn call(", "B::").concat() {
            let row = rows.iter().position(|r| r.contains(&name));
            let row = row.unwrap_or_else(|| panic!("`{name}` has no row"));
            assert!(
                row >= last,
                "the arm of `{name}` (row {row}) stands after the arms of row {last}"
            );
            last = row;
        }
    }
}
