//! `plastic`: diffuse colour plus a white highlight.

use crate::shader;

shader! {
    /// RenderMan's `plastic`:
    /// `Ci = Os * (Cs*(Ka*ambient() + Kd*diffuse(Nf)) + specularcolor*Ks*specular(Nf, V, roughness))`.
    pub surface plastic(Ks: f32 = 0.5, Kd: f32 = 0.5, Ka: f32 = 1.0, roughness: f32 = 0.1,
                        specularcolor: Color = color(1.0, 1.0, 1.0)) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        Oi = Os;
        Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf))
                   + specularcolor * Ks * specular(Nf, V, roughness));
    }
}
