//! `granite` (this project's): the Companion's granite-like turbulence.

use crate::shader;

shader! {
    /// `sum = sum_{i < 6} |0.5 - noise(4 freq P)| / freq`, `freq = 1, 2, 4, ...` (a
    /// uniform loop whose frequency variable stays `f32`), scaling `Cs`; matte
    /// lighting. After the Companion's granite (which reads `I`; here the texture is
    /// fixed to the surface, `P`).
    pub surface granite(Ka: f32 = 0.4, Kd: f32 = 0.8, scale: f32 = 4.0) {
        let Nf = faceforward(normalize(N), I);
        let mut sum = 0.0;
        let mut freq = 1.0;
        for i in 0..6 {
            sum = sum + abs(0.5 - noise(scale * freq * P)) / freq;
            freq = freq * 2.0;
        }
        Oi = Os;
        Ci = Os * Cs * sum * (Ka * ambient() + Kd * diffuse(Nf));
    }
}
