//! `bump` (the paper's figure 6): a surface modulated by a sine wave in `s`,
//! lit with the normal `calculatenormal` derives from the displaced point.

use crate::shader;

/// The shader's source, once for both derivative carriers: `[$($head)*]` is the
/// doc comment and attributes (`#[derivatives(..)]`), `$name` the surface's name.
macro_rules! bump_surface {
    ([$($head:tt)*] $name:ident) => {
        shader! {
            $($head)*
            pub surface $name(amplitude: f32 = 0.02, frequency: f32 = 10.0, Ka: f32 = 1.0, Kd: f32 = 0.5,
                             Ks: f32 = 0.5, roughness: f32 = 0.1,
                             specularcolor: Color = color(1.0, 1.0, 1.0)) {
                let Pd = P + amplitude * sin(2.0 * PI * frequency * s) * normalize(N);
                let Nn = calculatenormal(Pd);
                let Nf = faceforward(normalize(Nn), I);
                let V = -normalize(I);
                Oi = Os;
                Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf))
                           + specularcolor * Ks * specular(Nf, V, roughness));
            }
        }
    };
}

bump_surface!([
    /// The paper's sine-wave bump: `Pd = P + amplitude * sin(2 pi frequency s) * normalize(N)`,
    /// `Nf = faceforward(normalize(calculatenormal(Pd)), I)`, then plastic lighting.
    ///
    /// Defaults (the paper gives none; docs/LANGUAGE.md, *The classic shaders*):
    /// `amplitude 0.02` and `frequency 10` (ten waves around the sphere, a slope of
    /// `2 pi 10 0.02 = 1.26` per unit of `s`: visible ridges without folding), and
    /// plastic's `Ka 1, Kd 0.5, Ks 0.5, roughness 0.1`. Divided differences (`Deriv`),
    /// the paper's carrier.
] bump);

bump_surface!([
    /// `bump` with automatic differentiation (`Grad`) instead of divided differences:
    /// the same source, for comparing the two carriers (`affine-shaders compare`).
    #[derivatives(grad)]
] bump_grad);
