//! Expander unit tests: the lowered code of small shaders, pretty-printed.

use proc_macro2::TokenStream;
use quote::quote;

/// Expand with the runtime at `rt`, pretty-printed.
pub fn expand_pretty(src: TokenStream) -> String {
    let ts = crate::expand::expand(src, &quote!(rt));
    let file: syn::File = match syn::parse2(ts.clone()) {
        Ok(f) => f,
        Err(e) => panic!("the expansion does not parse: {e}\n{ts}"),
    };
    prettyplease::unparse(&file)
}

#[test]
fn screen_expands() {
    // Inline, in BMRT's variant (not the stdlib's `screen`): the expander's unit tests run on tokens.
    let out = expand_pretty(quote! {
        pub surface screen(Ka: f32 = 1.0, Kd: f32 = 0.75, Ks: f32 = 0.4,
                           roughness: f32 = 0.1, specularcolor: Color = color(1.0, 1.0, 1.0),
                           density: f32 = 0.25, frequency: f32 = 20.0) {
            let Nf = faceforward(normalize(N), I);
            let V = -normalize(I);
            if modulo(s * frequency, 1.0) < density || modulo(t * frequency, 1.0) < density {
                Oi = Os;
            } else {
                Oi = color(0.0, 0.0, 0.0);
            }
            Ci = Oi * (Cs * (Ka * ambient() + Kd * diffuse(Nf))
                       + specularcolor * Ks * specular(Nf, V, roughness));
        }
    });
    println!("{out}");
    assert!(out.contains("pub struct Screen"));
}

/// The body of the generated `shade` (between `let __lights` and `rt::Shaded`).
fn shade_body(src: TokenStream) -> String {
    let out = expand_pretty(src);
    let start = out
        .find("let __lights = __input.lights;")
        .expect("shade body");
    let end = out.rfind("rt::Shaded {").expect("result");
    out[start..end].to_string()
}

fn count(hay: &str, needle: &str) -> usize {
    hay.matches(needle).count()
}

#[test]
fn uniform_subexpressions_stay_f32_and_lift_once() {
    let b = shade_body(quote! {
        surface a(Ka: f32 = 2.0) {
            Ci = color(s * (sin(Ka * 3.0) + 1.0), 0.0, 0.0);
        }
    });
    println!("{b}");
    assert!(
        b.contains("<f32 as rt::Scalar>::sin(&__t"),
        "uniform sin is f32:\n{b}"
    );
    assert!(b.contains("(self.Ka * 3f32)"), "{b}");
    assert!(b.contains("<S as rt::Scalar>::mul_f32(&__g.s, __t"), "{b}");
    assert!(!b.contains("<S as rt::Scalar>::sin"), "{b}");
}

#[test]
fn conditions_lower_to_masks_decide_and_select() {
    let b = shade_body(quote! {
        surface a() {
            let mut x = 0.0;
            if s < 0.5 && !(t >= 0.25) { x = 1.0; } else { x = t; }
            Ci = color(x, 0.0, 0.0);
        }
    });
    println!("{b}");
    // a < b = 1 - step(b, a); a >= b = step(b, a); ! flips; && = product of positives.
    assert!(b.contains("<S as rt::Scalar>::step(&__t3, &__g.s)"), "{b}");
    assert!(b.contains("<S as rt::Scalar>::step(&__t5, &__g.t)"), "{b}");
    assert!(
        b.contains("(<S as rt::Scalar>::rsub_f32(&__t4, 1.0f32)"),
        "{b}"
    );
    assert!(b.contains("match rt::lang::truth_and(\n            rt::lang::truth_not(<S as rt::Scalar>::decide(&__t4)),"), "{b}");
    assert!(b.contains("rt::lang::Truth::Unknown => {"), "{b}");
    assert!(b.contains("x = <S as rt::Scalar>::select(&__t"), "{b}");
    assert!(b.contains("let (__then_x,) = {"), "{b}");
}

#[test]
fn uniform_conditions_stay_rust_ifs() {
    let b = shade_body(quote! {
        surface a(k: f32 = 1.0, on: bool = true) {
            let mut x = s;
            if k > 0.5 && on { x = s * 2.0; }
            Ci = color(x, 0.0, 0.0);
        }
    });
    assert!(b.contains("if __t"), "{b}");
    assert!(!b.contains("decide"), "{b}");
}

#[test]
fn or_of_complements_is_a_negated_product() {
    // s < 0.5 || t < 0.5 = 1 - (1 - (1 - step(0.5, s)))(1 - (1 - step(0.5, t)))
    //                    = 1 - step(0.5, s) * step(0.5, t): no `1 - x` is computed, and
    // the branches are swapped (the mask holds where the condition fails).
    let b = shade_body(quote! {
        surface a() { let mut x = 0.0; if s < 0.5 || t < 0.5 { x = 1.0; } Ci = color(x, 0.0, 0.0); }
    });
    assert_eq!(count(&b, "rsub_f32"), 0, "{b}");
    assert!(
        b.contains("let __t6 = (__t4.clone() * __t5.clone());"),
        "{b}"
    );
    let yes = b
        .find("Truth::True => {}")
        .expect("True: the else branch, which is empty");
    assert!(yes < b.find("Truth::False => {").unwrap(), "{b}");
    // With positive operands the complements are computed.
    let b = shade_body(quote! {
        surface a() { let mut x = 0.0; if s >= 0.5 || t >= 0.5 { x = 1.0; } Ci = color(x, 0.0, 0.0); }
    });
    assert_eq!(count(&b, "rsub_f32"), 2, "{b}");
}

#[test]
fn varying_while_runs_under_the_mask_with_a_cap() {
    let b = shade_body(quote! {
        surface a() {
            let mut x = t;
            let mut n = 0.0;
            while x < 1.0 { x += s + 0.1; n += 1.0; }
            Ci = color(n, x, 0.0);
        }
    });
    println!("{b}");
    // x < 1.0 is negated: the mask step(1, x) is 1 where the loop ends.
    assert!(b.contains("rt::lang::Truth::True => break"), "{b}");
    assert!(b.contains("<S as rt::Scalar>::step(&__t3, &x)"), "{b}");
    // Uncertain: the leaving points' values go into the exit accumulators (joins).
    assert!(
        b.contains("__exit_x = x.clone();") && b.contains("__exit_n = n.clone();"),
        "{b}"
    );
    assert_eq!(
        count(&b, "&<S as rt::Scalar>::cst(0.5f32),\n"),
        4,
        "two joins per variable:\n{b}"
    );
    assert_eq!(
        count(&b, "x = __t6.clone();"),
        1,
        "the body is emitted once:\n{b}"
    );
}

#[test]
fn uniform_loops_stay_plain() {
    let b = shade_body(quote! {
        surface a(octaves: i32 = 4) {
            let mut x = 0.0;
            for i in 0..octaves { x += s / (1.0 + i); }
            let mut k = 1.0;
            while k < 8.0 { k = k * 2.0; }
            Ci = color(x * k, 0.0, 0.0);
        }
    });
    assert!(b.contains("for i in (0i32)..(self.octaves) {"), "{b}");
    assert!(b.contains("loop {") && b.contains("if !(__t"), "{b}");
    assert!(!b.contains("decide"), "{b}");
}

#[test]
fn cse_computes_identical_subexpressions_once() {
    let b = shade_body(quote! {
        surface a() { Ci = color(sin(s * 10.0) - sin(s * 10.0), 0.0, 0.0); }
    });
    assert_eq!(count(&b, "<S as rt::Scalar>::sin("), 1, "{b}");
    assert_eq!(count(&b, "mul_f32(&__g.s, 10f32)"), 1, "{b}");
}

#[test]
fn cse_respects_assignments_and_scopes() {
    let b = shade_body(quote! {
        surface a() {
            let mut x = s;
            let p = sin(x);
            x = x + 1.0;
            let q = sin(x);
            if t < 0.5 { let r = cos(t); x = r; }
            let w = cos(t);
            Ci = color(p, q, w + x);
        }
    });
    assert_eq!(
        count(&b, "<S as rt::Scalar>::sin("),
        2,
        "x changed in between:\n{b}"
    );
    // cos(t) inside the branch is out of scope afterwards: computed again, once per branch copy.
    assert_eq!(count(&b, "<S as rt::Scalar>::cos("), 3, "{b}");
}

#[test]
fn derivatives_use_the_carrier_only_in_the_cone() {
    let b = shade_body(quote! {
        surface a() {
            let f = sin(s * 10.0);
            let g = cos(t * 3.0);
            Ci = color(Du(f), g, f);
        }
    });
    println!("{b}");
    assert!(b.contains("let __gd = rt::lang::deriv_globals("), "{b}");
    assert!(b.contains("<rt::Deriv<S> as rt::Scalar>::sin(&__t"), "{b}");
    assert!(b.contains("mul_f32(&__gd.s, 10f32)"), "{b}");
    assert!(b.contains("<S as rt::Scalar>::cos("), "g stays plain:\n{b}");
    assert!(
        b.contains("<rt::Deriv<S> as rt::Differential<S>>::du(&f, &__g.du)"),
        "{b}"
    );
    assert!(
        b.contains("<rt::Deriv<S> as rt::Differential<S>>::value(&f)"),
        "f projected where plain S is wanted:\n{b}"
    );
}

#[test]
fn grad_attribute_selects_the_carrier() {
    let out = expand_pretty(quote! {
        #[derivatives(grad)]
        surface a() { Ci = color(Du(s * s), 0.0, 0.0); }
    });
    assert!(out.contains("rt::Grad<S>"), "{out}");
    assert!(out.contains("kind: rt::DerivKind::Grad"), "{out}");
    assert!(out.contains("rt::lang::grad_globals("), "{out}");
}

#[test]
fn errors_come_with_a_stub() {
    let ts = crate::expand::expand(
        quote! { pub surface bad(Kd: f32 = 1.0) { Ci = Cs * nope; } },
        &quote!(rt),
    )
    .to_string();
    assert!(ts.contains("compile_error"), "{ts}");
    assert!(ts.contains("pub struct Bad"), "{ts}");
    assert!(ts.contains("unreachable"), "{ts}");
    assert_eq!(
        ts.matches("compile_error").count(),
        1,
        "one mistake, one error: {ts}"
    );
}

/// The example of ARCHITECTURE.md: `cargo test -p shader-macro architecture_example -- --nocapture`.
#[test]
fn architecture_example() {
    let src = quote! {
        /// Stripes along `s`.
        pub surface stripes(freq: f32 = 4.0, width: f32 = 0.5) {
            let x = modulo(s * freq, 1.0);
            if x < width { Ci = Cs * (x + x); } else { Ci = color(0.0, 0.0, 0.0); }
            Ci = Ci + Du(x) * 0.01;
        }
    };
    let out = expand_pretty(src);
    println!("{out}");
    assert!(out.contains("pub struct Stripes"));
}

/// Whether `hay` contains `needle`, ignoring whitespace (the pretty-printer breaks lines).
fn has(hay: &str, needle: &str) -> bool {
    // Also drop the trailing commas it adds when it breaks a list.
    let squash = |x: &str| {
        x.split_whitespace()
            .collect::<String>()
            .replace(",>", ">")
            .replace(",)", ")")
    };
    squash(hay).contains(&squash(needle))
}

#[test]
fn spline_transform_and_noise_lower_to_the_runtime() {
    let b = shade_body(quote! {
        surface a() {
            let Q = transform("shader", P);
            let R = transform("object", "camera", P);
            let n = noise(Q) + snoise(s, t) + cellnoise(s) + noise(Q, t);
            let c = spline("bspline", n, color(0.0, 0.0, 0.0), Cs, Cs, color(1.0, 1.0, 1.0));
            let f = spline(t, 0.0, 1.0, 2.0, 3.0);
            Ci = c * f + cnoise(R) * pnoise(Q, point(4.0, 4.0, 4.0)) * turbulence(Q, 3);
        }
    });
    println!("{b}");
    assert!(
        has(&b, "__input.spaces.transform::<S>(rt::Space::ShaderSpace"),
        "{b}"
    );
    assert!(
        has(
            &b,
            "__input.spaces.transform2::<S>(rt::Space::Object, rt::Space::Camera"
        ),
        "{b}"
    );
    assert!(has(&b, "<S as rt::noise::Noise>::noise3("), "{b}");
    assert!(has(&b, "<S as rt::noise::Noise>::snoise2("), "{b}");
    assert!(has(&b, "<S as rt::noise::Noise>::cellnoise1("), "{b}");
    assert!(has(&b, "<S as rt::noise::Noise>::noise4("), "{b}");
    assert!(has(&b, "<S as rt::noise::Noise>::vnoise3("), "{b}");
    assert!(
        has(
            &b,
            "rt::builtins::spline::spline_color::<S>(rt::builtins::spline::Basis::BSpline"
        ),
        "{b}"
    );
    assert!(
        has(
            &b,
            "rt::builtins::spline::spline::<S>(rt::builtins::spline::Basis::CatmullRom"
        ),
        "{b}"
    );
    assert!(has(&b, "pnoise3("), "{b}");
    assert!(has(&b, "rt::noise::fractal::turbulence3::<S>("), "{b}");
}

#[test]
fn uniform_noise_and_splines_stay_f32() {
    let b = shade_body(quote! {
        surface a(k: f32 = 0.3) {
            Ci = color(noise(k), spline(k, 0.0, 1.0, 0.0, 1.0), 0.0) * s;
        }
    });
    assert!(has(&b, "<f32 as rt::noise::Noise>::noise1("), "{b}");
    assert!(has(&b, "rt::builtins::spline::spline::<f32>("), "{b}");
}

#[test]
fn filterstep_takes_the_derivatives_of_its_second_argument_only() {
    let a = crate::analyze::tests::analyzed(quote! {
        surface a() {
            let e = t * 0.5;
            let x = s * 4.0;
            Ci = filterstep(e, x);
        }
    });
    let name = |n: &str| a.shader.vars.iter().position(|v| v.name == n).unwrap();
    assert!(a.cone.var[name("x")]);
    assert!(!a.cone.var[name("e")]);
    let b = shade_body(quote! {
        surface a() { Ci = filterstep(0.5, s * 4.0); }
    });
    assert!(
        has(
            &b,
            "rt::builtins::filterstep::filterstep::<S, rt::Deriv<S>>("
        ),
        "{b}"
    );
}

#[test]
fn new_builtin_misuse_is_reported() {
    use crate::analyze::tests::errors_of;
    let cases = [
        (
            quote! { surface a() { Ci = spline("nurbs", s, 0.0, 1.0, 2.0, 3.0); } },
            "unknown spline basis",
        ),
        (
            quote! { surface a() { Ci = spline(s, 0.0, 1.0, 2.0); } },
            "at least 4 knots",
        ),
        (
            quote! { surface a() { Ci = spline("bezier", s, 0.0, 1.0, 2.0, 3.0, 4.0); } },
            "4 + 3k knots",
        ),
        (
            quote! { surface a() { Ci = spline(s, 0.0, Cs, 2.0, P); } },
            "knots of `spline` must be of one type",
        ),
        (
            quote! { surface a() { let Q = transform("eye", P); Ci = Cs * Q.x; } },
            "unknown space",
        ),
        (
            quote! { surface a() { Ci = Cs * vnoise(s, t).x; } },
            "`vnoise` takes",
        ),
        (
            quote! { surface a() { Ci = Cs * pnoise(P, point(s, s, s)); } },
            "must be uniform",
        ),
        (
            quote! { surface a() { Ci = Cs * turbulence(P, s); } },
            "must be uniform",
        ),
        (
            quote! { surface a() { Ci = Cs * filterstep(s, 0.5); } },
            "uniform",
        ),
        (
            quote! { surface a(p: Point = transform("object", point(0.0, 0.0, 0.0))) { Ci = Cs; } },
            "default",
        ),
    ];
    for (src, want) in cases {
        let errs = errors_of(src.clone());
        assert!(
            errs.iter().any(|e| e.contains(want)),
            "{src}: expected an error containing {want:?}, got {errs:?}"
        );
    }
}

#[test]
fn products_of_one_value_become_powers() {
    let b = shade_body(quote! {
        surface a(k: f32 = 2.0) {
            let x = s * 3.0;
            let sq = x * x;
            let cube = x * (x * x);
            let four = (s * 3.0) * x * x * (s * 3.0);
            let mixed = x * x * t;
            let uni = k * k * k;
            Ci = color(sq + cube, four + mixed, uni * s);
        }
    });
    println!("{b}");
    // sq and the `x * x` inside mixed: two squares (one temp each, the second CSE'd).
    assert_eq!(count(&b, "rt::Scalar>::sqr(&"), 1, "{b}");
    assert_eq!(count(&b, "rt::Scalar>::powi(&x, 3u32)"), 1, "{b}");
    // `s * 3.0` and `x` are the same value by key only through the variable, so
    // four is x^2 * (s*3)^2 grouped as written: no power of one key.
    assert_eq!(count(&b, "powi("), 1, "{b}");
    // The uniform product stays plain f32 arithmetic.
    assert!(
        b.contains("self.k * self.k") || b.contains("(self.k * self.k)"),
        "{b}"
    );
}

/// `normalize(N)` of the surface's own normal takes `N` itself where the surface
/// promises it is unit (`Globals::unit_normal`); `normalize` of anything else,
/// and of a normal the body assigns (a variable from then on), divides as before.
#[test]
fn normalize_of_the_surface_normal_lowers_to_the_unit_normal_branch() {
    let b = shade_body(quote! {
        surface a() {
            let Nf = faceforward(normalize(N), I);
            let V = -normalize(I);
            Ci = diffuse(Nf) + color(dot(Nf, V), 0.0, 0.0);
        }
    });
    println!("{b}");
    assert_eq!(count(&b, "__g.unit_normal"), 1);
    assert_eq!(count(&b, "lang::unit_normal"), 1);
    // The fallback branch and normalize(I).
    assert_eq!(count(&b, "::normalize("), 2);
    let assigned = shade_body(quote! {
        surface a() {
            N = N * 2.0;
            Ci = diffuse(normalize(N));
        }
    });
    assert_eq!(count(&assigned, "unit_normal"), 0, "{assigned}");
    assert_eq!(count(&assigned, "::normalize("), 1, "{assigned}");
}

#[test]
fn lighting_of_unit_normals_lowers_to_the_unit_forms() {
    let b = shade_body(quote! {
        surface a(r: f32 = 0.2) {
            let Nf = faceforward(normalize(N), I);
            let V = -normalize(I);
            let w = N * 0.5;
            Ci = diffuse(Nf) + specular(Nf, V, r) + phong(Nf, V, 8.0)
                + diffuse(w) + specular(w, V, r) + phong(Nf, I, 8.0)
                + color(dot(Nf, V), dot(w, V), 0.0);
        }
    });
    println!("{b}");
    for f in ["diffuse_unit", "specular_unit", "phong_unit"] {
        assert_eq!(count(&b, &format!("rt::{f}::")), 1, "{f}");
    }
    // `w` is not unit, nor phong's view `I`.
    assert_eq!(count(&b, "rt::diffuse::"), 1);
    assert_eq!(count(&b, "rt::specular::"), 1);
    assert_eq!(count(&b, "rt::phong::"), 1);
    assert_eq!(count(&b, "known_within"), 1);
}
