//! `screen` (the paper's figure 2): a wire-frame lattice of opaque strips.

use crate::shader;

shader! {
    /// The Companion's `screen`: opaque where `mod(s*frequency, 1) < density` or
    /// `mod(t*frequency, 1) < density`, transparent elsewhere; plastic lighting
    /// scaled by the opacity. Defaults are the Companion's (docs/LANGUAGE.md,
    /// *The classic shaders*).
    pub surface screen(Ks: f32 = 0.5, Kd: f32 = 0.5, Ka: f32 = 0.1, roughness: f32 = 0.1,
                       density: f32 = 0.25, frequency: f32 = 20.0,
                       specularcolor: Color = color(1.0, 1.0, 1.0)) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        if modulo(s * frequency, 1.0) < density || modulo(t * frequency, 1.0) < density {
            Oi = 1.0;
        } else {
            Oi = 0.0;
        }
        Ci = Oi * (Cs * (Ka * ambient() + Kd * diffuse(Nf))
                   + specularcolor * Ks * specular(Nf, V, roughness));
    }
}
