//! `metal`: a specular surface coloured by `Cs`.

use crate::shader;

shader! {
    /// RenderMan's `metal`: `Ci = Os * Cs * (Ka*ambient() + Ks*specular(Nf, V, roughness))`.
    pub surface metal(Ka: f32 = 1.0, Ks: f32 = 1.0, roughness: f32 = 0.25) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        Oi = Os;
        Ci = Os * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness));
    }
}
