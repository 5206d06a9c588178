//! `wood` (the paper's figure 3): rings around the x axis, perturbed by noise.

use crate::shader;

shader! {
    /// The Companion's `wood`: `PP = transform("shader", P) + noise(PP)` (vector noise
    /// of a point), ring distance `r = sqrt(PP.y^2 + PP.z^2) * ringscale`, perturbed by
    /// `abs(noise(r))`, folded to `[0, 1)`, shaped by two smoothsteps into the mix of
    /// the light and dark wood; plastic-like lighting with a highlight that follows
    /// the rings. Defaults are the Companion's (docs/LANGUAGE.md, *The classic shaders*).
    pub surface wood(ringscale: f32 = 10.0, lightwood: Color = color(0.3, 0.12, 0.03),
                     darkwood: Color = color(0.05, 0.01, 0.005), Ka: f32 = 0.2, Kd: f32 = 0.4,
                     Ks: f32 = 0.6, roughness: f32 = 0.1) {
        let Nf = faceforward(normalize(N), I);
        let V = -normalize(I);
        let mut PP = transform("shader", P);
        PP = PP + vnoise(PP);
        let mut r = sqrt(PP.y * PP.y + PP.z * PP.z) * ringscale;
        r = r + abs(noise(r));
        r = r - floor(r);
        r = smoothstep(0.0, 0.8, r) - smoothstep(0.83, 1.0, r);
        Ci = mix(lightwood, darkwood, r);
        Oi = Os;
        Ci = Oi * Ci * (Ka * ambient() + Kd * diffuse(Nf))
            + (0.3 * r + 0.7) * Ks * specular(Nf, V, roughness);
    }
}
