//! `bluemarble` (the paper's figures 4 and 5): turbulence with a loop whose trip
//! count depends on the sample's footprint, through a Catmull-Rom colour spline.

use crate::shader;

/// The shader's source, once for both derivative carriers: `[$($head)*]` is the
/// doc comment and attributes (`#[derivatives(..)]`), `$name` the surface's name.
macro_rules! bluemarble_surface {
    ([$($head:tt)*] $name:ident) => {
        shader! {
            $($head)*
            pub surface $name(Ks: f32 = 0.4, Kd: f32 = 0.6, Ka: f32 = 0.1, roughness: f32 = 0.1,
                                   txtscale: f32 = 1.0, specularcolor: Color = color(1.0, 1.0, 1.0),
                                   minpixel: f32 = 0.00001) {
                let Nf = faceforward(normalize(N), I);
                let V = -normalize(I);
                let PP = transform("shader", P) * txtscale;
                let pixelsize = max(sqrt(area(PP) * du * dv), minpixel);
                let twice = 2.0 * pixelsize;
                let mut turb = 0.0;
                let mut scale = 1.0;
                while scale > twice && scale > minpixel {
                    turb = turb + scale * noise(PP / scale);
                    scale = scale / 2.0;
                }
                if scale > pixelsize {
                    let weight = clamp(scale / pixelsize - 1.0, 0.0, 1.0);
                    turb = turb + weight * scale * noise(PP / scale);
                }
                let csp = clamp(4.0 * turb - 3.0, 0.0, 1.0);
                Ci = spline(csp,
                    color(0.25, 0.25, 0.35), color(0.25, 0.25, 0.35), color(0.20, 0.20, 0.30),
                    color(0.20, 0.20, 0.30), color(0.20, 0.20, 0.30), color(0.25, 0.25, 0.35),
                    color(0.25, 0.25, 0.35), color(0.15, 0.15, 0.26), color(0.15, 0.15, 0.26),
                    color(0.10, 0.10, 0.20), color(0.10, 0.10, 0.20), color(0.25, 0.25, 0.35),
                    color(0.10, 0.10, 0.20));
                Ci = Ci * (Ka * ambient() + Kd * diffuse(Nf));
                Oi = Os;
                Ci = Ci * Oi;
                Ci = Ci + specularcolor * Ks * specular(Nf, V, roughness);
            }
        }
    };
}

bluemarble_surface!([
    /// The Companion's blue marble. `PP = transform("shader", P) * txtscale`; the
    /// footprint `pixelsize = sqrt(area(PP) du dv)`; octaves of `scale * noise(PP/scale)`
    /// are summed while `scale > 2 pixelsize` (a *varying* loop condition: its trip
    /// count depends on derivatives), the last one faded in; `csp = clamp(4 turb - 3, 0, 1)`
    /// picks a colour from the 13-knot Catmull-Rom spline; plastic-like lighting.
    ///
    /// `area` here is `length(calculatenormal(PP))` (the paper's, a per-unit-parameter
    /// area), so the footprint multiplies by `du dv` to get RenderMan's micropolygon
    /// area. The derivatives are automatic (`Grad`): on ranges `Du(PP)` stays tight,
    /// so the loop runs as many octaves as the points in the range need (divided
    /// differences of an interval are as wide as the interval over `du`, which would
    /// keep the loop's condition uncertain to the cap).
    ///
    /// `minpixel` (not in the Companion) floors the footprint: where `area` vanishes
    /// (a sphere's poles) the Companion's loop would run until `scale` underflows on
    /// points, and over a range that touches the pole it could never end (its
    /// condition stays uncertain). With the floor at `1e-5` it runs at most 17
    /// octaves; footprints of a 512 x 512 bake (about `2e-3`) are far above it. The
    /// loop also tests `scale > minpixel`, which changes no point's result (there
    /// `twice >= 2 minpixel`) but ends it over ranges whose enclosure of `twice`
    /// reaches below the floor (an affine `max` is an approximation whose bounds can).
    #[derivatives(grad)]
] bluemarble);

bluemarble_surface!([
    /// `bluemarble` with divided differences (`Deriv`) instead of automatic
    /// differentiation: the same source, for comparing the two carriers
    /// (`affine-shaders compare`). Over ranges `area(PP)` is as wide as the range over
    /// `du`, so the varying loop runs to its `minpixel` floor.
    #[derivatives(deriv)]
] bluemarble_deriv);
