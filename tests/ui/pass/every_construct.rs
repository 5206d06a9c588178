use affine_shaders::prelude::*;

shader! {
    /// A helper, inlined at each call.
    fn stripe(x: f32, freq: f32) -> f32 {
        let m = modulo(x * freq, 1.0);
        smoothstep(0.2, 0.3, m)
    }

    /// Uses every construct of the language once.
    pub surface everything(Kd: f32 = 0.8, tint: Color = color(1.0, 0.5, 0.25), n: i32 = 3,
                           flip: bool = false, up: Vector = vector(0.0, 0.0, 1.0)) {
        let k: Uniform<f32> = Kd * PI / 4.0;
        let mut acc = 0.0;
        for i in 0..n {
            acc += stripe(s, 2.0 + i) / (1.0 + i);
        }
        let mut steps = 0.0;
        let mut x = t;
        while x < 1.0 {
            x += 0.3;
            steps += 1.0;
        }
        let w = if s < 0.5 && !(t > 0.75) || flip { 1.0 } else { 0.5 };
        let mut c = tint * w;
        c.g = c.g * 0.5;
        if acc >= 0.5 { c += color(0.1, 0.1, 0.1); } else { c -= 0.05; }
        let pt = point(s, t, 0.0) + up * sin(s * 3.0) - P * 0.0;
        let d = length(pt) + distance(P, E) * 0.0 + dot(normalize(N), up);
        let e = abs(-d) + sqrt(clamp(s, 0.0, 1.0)) + pow(max(t, 0.1), 2.0) + min(s, t);
        let f = exp(-e) + log(1.0 + e) + atan(s, 1.0) + asin(s * 0.5) + acos(t * 0.5);
        let g = floor(e) + ceil(e) + round(e) + sign(e - 1.0) + step(0.5, s) + mix(s, t, 0.5);
        let h = radians(degrees(e)) + inversesqrt(1.0 + e) + tan(0.1 * s) + cos(s) + fract(e);
        let r = reflect(normalize(I), normalize(N));
        let q = refract(normalize(I), normalize(N), 0.9) + cross(r, up);
        N = normalize(N + q * 0.0);
        let Nf = faceforward(N, I, Ng);
        let lit = Kd * diffuse(Nf) + phong(Nf, -normalize(I), 20.0) + ambient();
        Ci = c * lit * (f + g + h) * 0.01 + Cs * k * steps * 0.1 + mix(Cs, tint, 0.5) * acc;
        Oi = 1.0;
    }

    /// Derivatives on the default carrier.
    surface bumps() {
        let h = sin(s * 10.0) * 0.1;
        let n = calculatenormal(P + N * h);
        let a = area(P);
        Ci = color(Du(h), Dv(h), Deriv(h, s)) * a + color(n.x, n.y, n.z);
    }

    /// The same on automatic differentiation.
    #[derivatives(grad)]
    surface bumps_grad() {
        let h = sin(s * 10.0) * 0.1;
        Ci = color(Du(h), Dv(h), 0.0);
    }
}

fn main() {
    let lights = Lights::default();
    let plane = Plane::default();
    let p: Shaded<f32> = shade(&Everything::default(), &plane, 0.3f32, 0.6f32, 0.01, 0.01, &lights);
    assert!(p.ci.r.is_finite());
    let _: Shaded<Interval> =
        shade(&Everything::default(), &plane, Interval::new(0.3, 0.31), Interval::new(0.6, 0.61), 0.01, 0.01, &lights);
    let b: Shaded<f64> = shade(&Bumps, &plane, 0.3f64, 0.6f64, 0.01, 0.01, &lights);
    assert!(b.ci.r.is_finite());
    let g: Shaded<f64> = shade(&BumpsGrad, &plane, 0.3f64, 0.6f64, 0.01, 0.01, &lights);
    assert!((g.ci.r - (0.3f64 * 10.0).cos()).abs() < 1e-5);
    assert_eq!(<BumpsGrad as Shader>::NEEDS.kind, affine_shaders::shaders_stdlib::DerivKind::Grad);
}
