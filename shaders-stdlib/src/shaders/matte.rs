//! `matte`: a purely diffuse surface.

use crate::shader;

shader! {
    /// RenderMan's `matte`: `Ci = Os * Cs * (Ka*ambient() + Kd*diffuse(Nf))`.
    pub surface matte(Ka: f32 = 1.0, Kd: f32 = 1.0) {
        let Nf = faceforward(normalize(N), I);
        Oi = Os;
        Ci = Os * Cs * (Ka * ambient() + Kd * diffuse(Nf));
    }
}
