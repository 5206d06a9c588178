//! `stripes` (this project's): anti-aliased stripes with `filterstep`, coloured by
//! a B-spline ramp and modulated by `turbulence`.

use crate::shader;

shader! {
    /// Stripes across `s`: `filterstep(0.5, modulo(s*frequency + warp*turbulence(P*4, 3), 1))`
    /// (a step filtered over the sample's footprint from the derivatives of its
    /// argument), through a 5-knot B-spline colour ramp between `lo` and `hi`
    /// (knots `lo lo mix hi hi`); plastic lighting.
    pub surface stripes(frequency: f32 = 10.0, warp: f32 = 0.1, Ka: f32 = 1.0, Kd: f32 = 0.6,
                        Ks: f32 = 0.3, roughness: f32 = 0.1,
                        lo: Color = color(0.1, 0.2, 0.6), hi: Color = color(0.9, 0.8, 0.3)) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        let x = modulo(s * frequency + warp * turbulence(P * 4.0, 3), 1.0);
        let f = filterstep(0.5, x);
        let c = spline("bspline", f, lo, lo, mix(lo, hi, 0.5), hi, hi);
        Oi = Os;
        Ci = Os * (c * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * specular(Nf, V, roughness));
    }
}
