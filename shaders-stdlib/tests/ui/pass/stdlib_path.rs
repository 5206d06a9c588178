use shaders_stdlib::{shade, shader, Interval, Lights, Plane, Shader};

shader! {
    /// Compiled in a crate that sees only `shaders_stdlib`.
    pub surface tinted(tint: Color = color(1.0, 0.5, 0.0)) {
        Ci = tint * s + Cs * (1.0 - s);
        Oi = Os;
    }
}

fn main() {
    let lights = Lights::default();
    let p = shade(&Tinted::default(), &Plane::default(), 0.25f32, 0.5f32, 0.01, 0.01, &lights);
    assert_eq!(p.ci.g, 0.5 * 0.25 + 0.75);
    let r = shade(&Tinted::default(), &Plane::default(), Interval::new(0.0, 1.0), Interval::new(0.5, 0.5), 0.01, 0.01, &lights);
    assert!(r.ci.g.contains(0.5) && r.ci.g.contains(1.0));
    assert_eq!(Tinted::NAME, "tinted");
}
