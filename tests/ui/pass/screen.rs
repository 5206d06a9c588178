use affine_shaders::prelude::*;

// Inline, in BMRT's variant (not the stdlib's `screen`): this case checks that `shader!` compiles it through the prelude.
shader! {
    /// The "screen" shader: a wire-frame lattice of opaque strips.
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
}

fn main() {
    let lights = Lights::default();
    let plane = Plane::default();
    let sh = Screen::default();
    assert_eq!(sh.frequency, 20.0);
    let p: Shaded<f32> = shade(&sh, &plane, 0.3f32, 0.6f32, 0.01, 0.01, &lights);
    let i: Shaded<Interval> =
        shade(&sh, &plane, Interval::new(0.3, 0.31), Interval::new(0.6, 0.61), 0.01, 0.01, &lights);
    assert!(i.ci.r.contains(p.ci.r as f64) || (p.ci.r as f64 - i.ci.r.lo()).abs() < 1e-5);
    let a: Shaded<Affine> =
        shade(&sh, &plane, Affine::from_range(0.3, 0.31), Affine::from_range(0.6, 0.61), 0.01, 0.01, &lights);
    let [r, _g, _b] = a.ci.bounds();
    assert!(r.lo() <= r.hi());
    let d: &dyn DynShader = &sh;
    assert_eq!(d.name(), "screen");
}
