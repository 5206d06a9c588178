//! `const NEEDS`: exactly the globals read (through helpers and built-ins too) and
//! those needed with derivatives.

use shaders_stdlib::{shader, DerivKind, GlobalSet, Shader};

shader! {
    fn stripes(x: f32) -> f32 { modulo(x * 8.0, 1.0) }
    fn facing(n: Normal) -> f32 { dot(normalize(n), -normalize(I)) }

    /// Reads only s and t.
    surface st_only() { Ci = color(stripes(s), t, 0.0); }

    /// Reads N and I through a helper.
    surface through_helper() { Ci = Cs * facing(N); }

    /// Lighting reads P; `faceforward(N, I)` reads Ng.
    surface lit() { Ci = diffuse(faceforward(normalize(N), I)); }

    /// Derivatives of s (and of P through calculatenormal).
    surface bumpy() {
        let h = sin(s * 10.0);
        N = calculatenormal(P + N * h * 0.1);
        Ci = color(N.x, N.y, Du(t * 2.0));
    }

    #[derivatives(grad)]
    surface bumpy_grad() { Ci = color(Du(s * s), 0.0, 0.0); }
}

#[test]
fn st_shader_needs_no_normal() {
    let n = StOnly::NEEDS;
    assert_eq!(n.read, GlobalSet::S.union(GlobalSet::T));
    assert!(
        !n.read.contains(GlobalSet::N)
            && !n.read.contains(GlobalSet::I)
            && !n.read.contains(GlobalSet::P)
    );
    assert!(n.deriv.is_empty());
}

#[test]
fn helpers_and_builtins_count() {
    assert_eq!(ThroughHelper::NEEDS.read.names(), vec!["N", "I", "Cs"]);
    assert_eq!(Lit::NEEDS.read.names(), vec!["P", "N", "Ng", "I"]);
}

#[test]
fn derivative_needs() {
    let n = Bumpy::NEEDS;
    assert_eq!(n.deriv.names(), vec!["P", "N", "s", "t"]);
    assert!(n.read.contains(GlobalSet::DU) && n.read.contains(GlobalSet::DV));
    assert_eq!(n.kind, DerivKind::Deriv);
    assert_eq!(BumpyGrad::NEEDS.kind, DerivKind::Grad);
    assert_eq!(BumpyGrad::NEEDS.deriv.names(), vec!["s"]);
}
