//! Unit tests of the carrier on f64: the smooth operations' values and partials
//! against the analytic derivatives and central finite differences, chains, two
//! variables, the non-smooth conventions, decide/select, and the op counter.

use super::*;

/// Check an operation's value and partials at `u` against the analytic
/// derivative and against central finite differences of the f64 function.
fn check(
    name: &str,
    op: impl Fn(&Grad<f64>) -> Grad<f64>,
    f: impl Fn(f64) -> f64,
    df: impl Fn(f64) -> f64,
    us: &[f64],
) {
    for &u in us {
        // A chain through u: x = u (du = 1) and also x = 3u - v (du = 3, dv = -1)
        // to exercise both partials.
        let g = op(&Grad::variable_u(u));
        assert!(
            (g.f - f(u)).abs() <= 1e-14 * f(u).abs().max(1.0),
            "{name}({u}) value {} vs {}",
            g.f,
            f(u)
        );
        let want = df(u);
        assert!(
            (g.du - want).abs() <= 1e-12 * want.abs().max(1.0),
            "{name}'({u}) = {} vs analytic {want}",
            g.du
        );
        assert_eq!(g.dv, 0.0, "{name} dv");
        let h = 1e-6 * u.abs().max(1.0);
        let fd = (f(u + h) - f(u - h)) / (2.0 * h);
        assert!(
            (g.du - fd).abs() <= 1e-6 * want.abs().max(1.0),
            "{name}'({u}) = {} vs finite difference {fd}",
            g.du
        );
        let x = Grad::new(u, 3.0, -1.0);
        let g2 = op(&x);
        assert!(
            (g2.du - 3.0 * want).abs() <= 3e-12 * want.abs().max(1.0),
            "{name} chain du"
        );
        assert!(
            (g2.dv + want).abs() <= 1e-12 * want.abs().max(1.0),
            "{name} chain dv"
        );
    }
}

const ANY: [f64; 6] = [-2.3, -0.7, -0.1, 0.3, 0.9, 2.6];
const POS: [f64; 5] = [0.05, 0.4, 1.0, 2.5, 7.0];
const UNIT: [f64; 5] = [-0.9, -0.4, 0.05, 0.5, 0.85];

#[test]
fn grad_unary_smooth_ops() {
    check("sqr", |x| x.sqr(), |x| x * x, |x| 2.0 * x, &ANY);
    check(
        "recip",
        |x| x.recip(),
        |x| 1.0 / x,
        |x| -1.0 / (x * x),
        &POS,
    );
    check("sqrt", |x| x.sqrt(), f64::sqrt, |x| 0.5 / x.sqrt(), &POS);
    check(
        "inversesqrt",
        |x| x.inversesqrt(),
        |x| 1.0 / x.sqrt(),
        |x| -0.5 * x.powf(-1.5),
        &POS,
    );
    check("exp", |x| x.exp(), f64::exp, f64::exp, &ANY);
    check("ln", |x| x.ln(), f64::ln, |x| 1.0 / x, &POS);
    check(
        "log",
        |x| x.log(10.0),
        f64::log10,
        |x| 1.0 / (x * 10f64.ln()),
        &POS,
    );
    check(
        "powf",
        |x| x.powf(2.5),
        |x| x.powf(2.5),
        |x| 2.5 * x.powf(1.5),
        &POS,
    );
    check(
        "powf_int_neg_base",
        |x| x.powf(3.0),
        |x| x.powi(3),
        |x| 3.0 * x * x,
        &ANY,
    );
    check(
        "powf_tiny",
        |x| x.powf(1e-9),
        |x| x.powf(1e-9f32 as f64),
        |x| 1e-9f32 as f64 * x.powf(1e-9f32 as f64 - 1.0),
        &POS,
    );
    check("sin", |x| x.sin(), f64::sin, f64::cos, &ANY);
    check("cos", |x| x.cos(), f64::cos, |x| -x.sin(), &ANY);
    check(
        "tan",
        |x| x.tan(),
        f64::tan,
        |x| 1.0 / (x.cos() * x.cos()),
        &UNIT,
    );
    check(
        "asin",
        |x| x.asin(),
        f64::asin,
        |x| 1.0 / (1.0 - x * x).sqrt(),
        &UNIT,
    );
    check(
        "acos",
        |x| x.acos(),
        f64::acos,
        |x| -1.0 / (1.0 - x * x).sqrt(),
        &UNIT,
    );
    check(
        "atan",
        |x| x.atan(),
        f64::atan,
        |x| 1.0 / (1.0 + x * x),
        &ANY,
    );
    check("neg", |x| -*x, |x| -x, |_| -1.0, &ANY);
    check("add_f32", |x| x.add_f32(1.5), |x| x + 1.5, |_| 1.0, &ANY);
    check("sub_f32", |x| x.sub_f32(1.5), |x| x - 1.5, |_| 1.0, &ANY);
    check("rsub_f32", |x| x.rsub_f32(1.5), |x| 1.5 - x, |_| -1.0, &ANY);
    check("mul_f32", |x| x.mul_f32(1.5), |x| x * 1.5, |_| 1.5, &ANY);
    check("div_f32", |x| x.div_f32(4.0), |x| x / 4.0, |_| 0.25, &ANY);
    check(
        "rdiv_f32",
        |x| x.rdiv_f32(3.0),
        |x| 3.0 / x,
        |x| -3.0 / (x * x),
        &POS,
    );
    check(
        "ops_f32",
        |x| (*x * 2.0 + 1.0 - 0.5) / 4.0,
        |x| (x * 2.0 + 0.5) / 4.0,
        |_| 0.5,
        &ANY,
    );
}

#[test]
fn grad_binary_smooth_ops() {
    // Each binary op with both operands depending on u: a = u^2 + 1, b = sin(u) + 2.
    let a = |u: f64| u * u + 1.0;
    let b = |u: f64| u.sin() + 2.0;
    let da = |u: f64| 2.0 * u;
    let db = |u: f64| u.cos();
    let ga = |x: &Grad<f64>| x.sqr().add_f32(1.0);
    let gb = |x: &Grad<f64>| x.sin().add_f32(2.0);
    check(
        "add",
        |x| ga(x) + gb(x),
        |u| a(u) + b(u),
        |u| da(u) + db(u),
        &ANY,
    );
    check(
        "sub",
        |x| ga(x) - gb(x),
        |u| a(u) - b(u),
        |u| da(u) - db(u),
        &ANY,
    );
    check(
        "mul",
        |x| ga(x) * gb(x),
        |u| a(u) * b(u),
        |u| da(u) * b(u) + a(u) * db(u),
        &ANY,
    );
    check(
        "div",
        |x| ga(x) / gb(x),
        |u| a(u) / b(u),
        |u| (da(u) * b(u) - a(u) * db(u)) / (b(u) * b(u)),
        &ANY,
    );
    check(
        "pow",
        |x| ga(x).pow(&gb(x)),
        |u| a(u).powf(b(u)),
        |u| a(u).powf(b(u)) * (db(u) * a(u).ln() + b(u) * da(u) / a(u)),
        &ANY,
    );
    check(
        "atan2",
        |x| gb(x).atan2(&(*x - Grad::cst(0.5))),
        |u| b(u).atan2(u - 0.5),
        |u| ((u - 0.5) * db(u) - b(u)) / ((u - 0.5) * (u - 0.5) + b(u) * b(u)),
        &ANY,
    );
    check(
        "mix",
        |x| Grad::mix(&ga(x), &gb(x), &x.sin()),
        |u| a(u) + u.sin() * (b(u) - a(u)),
        |u| da(u) + u.cos() * (b(u) - a(u)) + u.sin() * (db(u) - da(u)),
        &ANY,
    );
    // smoothstep with moving edges e0 = u - 1, e1 = 2u + 2 around x = u/2:
    // inside the ramp for -4/3 < u <= 2.
    let inside = [-1.2, -0.5, -0.1, 0.3, 0.9, 1.9];
    check(
        "smoothstep",
        |x| Grad::smoothstep(&(*x - Grad::cst(1.0)), &(*x * 2.0 + 2.0), &(*x * 0.5)),
        |u| {
            let t = (0.5 * u - (u - 1.0)) / ((2.0 * u + 2.0) - (u - 1.0));
            3.0 * t * t - 2.0 * t * t * t
        },
        |u| {
            let (n, d) = (1.0 - 0.5 * u, u + 3.0);
            let t = n / d;
            let dt = (-0.5 * d - n) / (d * d);
            6.0 * t * (1.0 - t) * dt
        },
        &inside,
    );
    check(
        "smoothstep_fixed",
        |x| Grad::smoothstep(&Grad::cst(-1.0), &Grad::cst(2.0), x),
        |u| f64::smoothstep(&-1.0, &2.0, &u),
        |u| {
            let t = (u + 1.0) / 3.0;
            if (0.0..1.0).contains(&t) {
                2.0 * t * (1.0 - t)
            } else {
                0.0
            }
        },
        &[-2.3, -0.7, -0.1, 0.3, 0.9, 2.6, 5.0],
    );
}

#[test]
fn grad_chains() {
    // f = exp(sin(u^2)) * sqrt(1 + u^2) / atan(u + 3)
    check(
        "chain",
        |x| x.sqr().sin().exp() * x.sqr().add_f32(1.0).sqrt() / x.add_f32(3.0).atan(),
        |u| (u * u).sin().exp() * (1.0 + u * u).sqrt() / (u + 3.0).atan(),
        |u| {
            let (a, b, c) = ((u * u).sin().exp(), (1.0 + u * u).sqrt(), (u + 3.0).atan());
            let da = a * (u * u).cos() * 2.0 * u;
            let db = u / b;
            let dc = 1.0 / (1.0 + (u + 3.0) * (u + 3.0));
            (da * b + a * db) / c - a * b * dc / (c * c)
        },
        &ANY,
    );
    // f = ln(cos(u)^2 + 2) ^ 1.5 + asin(u/3)
    check(
        "chain2",
        |x| x.cos().sqr().add_f32(2.0).ln().powf(1.5) + x.div_f32(3.0).asin(),
        |u| (u.cos().powi(2) + 2.0).ln().powf(1.5) + (u / 3.0).asin(),
        |u| {
            let g = u.cos().powi(2) + 2.0;
            1.5 * g.ln().sqrt() * (-2.0 * u.cos() * u.sin()) / g + 1.0 / (9.0 - u * u).sqrt()
        },
        &ANY,
    );
}

#[test]
fn grad_two_variables() {
    // f(u, v) = u^2 v + sin(u v) at (0.7, 1.3).
    let (u0, v0) = (0.7f64, 1.3f64);
    let u = Grad::variable_u(u0);
    let v = Grad::variable_v(v0);
    let r = u.sqr() * v + (u * v).sin();
    assert!((r.du - (2.0 * u0 * v0 + v0 * (u0 * v0).cos())).abs() < 1e-14);
    assert!((r.dv - (u0 * u0 + u0 * (u0 * v0).cos())).abs() < 1e-14);
    assert_eq!(Differential::du(&r, &0.1), r.du);
    assert_eq!(Differential::dv(&r, &0.1), r.dv);
    assert_eq!(Differential::value(&r), r.f);
    // Divided differences of the same function approach the Grad partials.
    let h = 1e-7;
    let du = crate::Deriv::new(u0, u0 + h, u0);
    let dv = crate::Deriv::new(v0, v0, v0 + h);
    let d = du.sqr() * dv + (du * dv).sin();
    assert!((d.du(&h) - r.du).abs() < 1e-5);
    assert!((d.dv(&h) - r.dv).abs() < 1e-5);
}

#[test]
fn grad_non_smooth_conventions() {
    let x = Grad::new(-1.25f64, 2.0, -3.0);
    for g in [
        x.floor(),
        x.ceil(),
        x.round(),
        x.sign(),
        Grad::step(&Grad::cst(0.0), &x),
    ] {
        assert_eq!((g.du, g.dv), (0.0, 0.0));
    }
    assert_eq!(x.floor().f, -2.0);
    assert_eq!(x.round().f, -1.0);
    let a = x.abs();
    assert_eq!((a.f, a.du, a.dv), (1.25, -2.0, 3.0));
    let f = x.fract();
    assert_eq!((f.f, f.du, f.dv), (0.75, 2.0, -3.0));
    let m = x.modulo(0.5);
    assert_eq!((m.f, m.du, m.dv), (0.25, 2.0, -3.0));
    let y = Grad::new(0.5f64, 7.0, 8.0);
    let mn = x.min(&y);
    assert_eq!((mn.f, mn.du, mn.dv), (-1.25, 2.0, -3.0));
    let mx = x.max(&y);
    assert_eq!((mx.f, mx.du, mx.dv), (0.5, 7.0, 8.0));
    let mn2 = y.min(&x);
    assert_eq!((mn2.f, mn2.du, mn2.dv), (-1.25, 2.0, -3.0));
    let mx2 = y.max(&x);
    assert_eq!((mx2.f, mx2.du, mx2.dv), (0.5, 7.0, 8.0));
    let c_in = x.clamp(-2.0, 0.0);
    assert_eq!((c_in.f, c_in.du, c_in.dv), (-1.25, 2.0, -3.0));
    let c_lo = x.clamp(-1.0, 0.0);
    assert_eq!((c_lo.f, c_lo.du, c_lo.dv), (-1.0, 0.0, 0.0));
    let c_hi = x.clamp(-3.0, -2.0);
    assert_eq!((c_hi.f, c_hi.du, c_hi.dv), (-2.0, 0.0, 0.0));
    // smoothstep outside its ramp and on a degenerate ramp is flat.
    let s = Grad::smoothstep(&Grad::cst(0.0), &Grad::cst(1.0), &x);
    assert_eq!((s.f, s.du, s.dv), (0.0, 0.0, 0.0));
    let s = Grad::smoothstep(&Grad::cst(-1.25), &Grad::cst(-1.25), &x);
    assert_eq!((s.f, s.du, s.dv), (1.0, 0.0, 0.0));
    let s = Grad::smoothstep(&Grad::cst(0.0), &Grad::cst(-2.0), &x);
    assert_eq!((s.f, s.du, s.dv), (0.0, 0.0, 0.0));
    // pow with a uniform exponent at a zero base stays finite.
    let z = Grad::variable_u(0.0f64).pow(&Grad::cst(2.0));
    assert_eq!((z.f, z.du), (0.0, 0.0));
    let z = Grad::variable_u(0.0f64).powf(1.0);
    assert_eq!((z.f, z.du), (0.0, 1.0));
    let z = Grad::variable_u(0.0f64).powf(0.0);
    assert_eq!((z.f, z.du, z.dv), (1.0, 0.0, 0.0));
}

#[test]
fn grad_decide_select_constant() {
    let m = Grad::new(1.0f64, 5.0, 5.0);
    assert_eq!(m.decide(), Truth::True);
    assert_eq!(Grad::new(0.0f64, 1.0, 1.0).decide(), Truth::False);
    assert_eq!(Grad::new(0.5f64, 0.0, 0.0).decide(), Truth::Unknown);
    let a = Grad::new(1.0f64, 2.0, 3.0);
    let b = Grad::new(4.0f64, 5.0, 6.0);
    assert_eq!(Grad::select(&m, &a, &b), a);
    assert_eq!(Grad::select(&Grad::cst(0.0), &a, &b), b);
    let c = <Grad<f32> as Scalar>::cst(2.0);
    assert_eq!((c.f, c.du, c.dv), (2.0, 0.0, 0.0));
    assert_eq!(a.bounds(), 1.0f64.bounds());
    assert_eq!(a.center(), 1.0);
    let vu = Grad::variable_u(3.0f32);
    assert_eq!((vu.du, vu.dv), (1.0, 0.0));
    let vv = Grad::variable_v(3.0f32);
    assert_eq!((vv.du, vv.dv), (0.0, 1.0));
}

#[cfg(feature = "op-counter")]
#[test]
fn grad_ops_are_counted() {
    let x = Grad::variable_u(1.0f64);
    let (_, n) = crate::counter::measure(|| (x * x).sin() + x);
    assert_eq!(n.grad_ops, 3);
}
