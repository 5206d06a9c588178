//! `eroded` (the paper's figure 7): a surface eaten away by noise, with the
//! normal of the noise-displaced point.

use crate::shader;

/// The shader's source, once for both derivative carriers: `[$($head)*]` is the
/// doc comment and attributes (`#[derivatives(..)]`), `$name` the surface's name.
macro_rules! eroded_surface {
    ([$($head:tt)*] $name:ident) => {
        shader! {
            $($head)*
            pub surface $name(Ks: f32 = 0.4, Ka: f32 = 0.1, Km: f32 = 0.3, roughness: f32 = 0.25,
                             scale: f32 = 4.0) {
                let W = transform("object", P);
                let mut size = scale;
                let mut magnitude = 0.0;
                for i in 0..6 {
                    magnitude = magnitude + 4.0 * abs(0.5 - noise(W * size)) / size;
                    size = size * 2.0;
                }
                magnitude = magnitude * magnitude * magnitude * Km;
                let Nn = calculatenormal(P - magnitude * normalize(N));
                let Nf = faceforward(normalize(Nn), I);
                let V = -normalize(I);
                Oi = smoothstep(0.0001, 0.003, magnitude);
                Ci = Oi * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness));
            }
        }
    };
}

eroded_surface!([
    /// The Companion's `eroded`: `magnitude = sum 4 |0.5 - noise(W size)| / size` over
    /// six octaves (`size = scale, 2 scale, ..., 32 scale`, by default `4, 8, ..., 128`;
    /// a uniform loop), cubed and scaled by `Km`;
    /// the normal is `calculatenormal(P - magnitude * normalize(N))` (derivatives of a
    /// noise-valued expression); opacity `smoothstep(0.0001, 0.003, magnitude)`;
    /// ambient plus specular. Defaults are the Companion's (docs/LANGUAGE.md,
    /// *The classic shaders*); `scale` (the first octave's noise frequency, the
    /// Companion's literal 4) is this project's parameter, for the floor's
    /// sensitivity (BENCHMARKS.md), and its default gives the Companion's shader bit
    /// for bit. Divided differences (`Deriv`), the paper's carrier.
] eroded);

eroded_surface!([
    /// `eroded` with automatic differentiation (`Grad`) instead of divided differences:
    /// the same source, for comparing the two carriers (`affine-shaders compare`).
    #[derivatives(grad)]
] eroded_grad);
