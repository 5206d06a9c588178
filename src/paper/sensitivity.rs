//! The floor's sensitivity: how the sampled floor of a figure moves with the
//! parameter that sets its detail per texel (BENCHMARKS.md, "The floor's
//! sensitivity").
//!
//! The paper does not give its scene's scale, and at ours its numbers lie above
//! the floor for screen and wood at 1 % and for bump and eroded at both limits:
//! no sound enclosure reaches them there. A [`Param`] is one numeric parameter of
//! a figure's shader, settable on a fresh instance; [`sweep`] computes the floor
//! ([`variation_floor`], point samples only, no bake) over a range of its value;
//! [`closest_reaching`] picks the value nearest the default whose floor reaches
//! both of the paper's numbers. The figures job bakes the chosen values as
//! *paper-scale variants* ([`crate::paper::figures::FIGURES`], the rows with a
//! `variant`), so that our numbers can be set against the paper's where the
//! comparison is possible at all. `examples/floor_sensitivity.rs` prints the sweeps.
//!
//! ```
//! use affine_shaders::paper::sensitivity::{sweep, SCREEN_FREQUENCY};
//! use affine_shaders::Scene;
//!
//! let rows = sweep(&Scene::default(), &SCREEN_FREQUENCY, &[1.0, 0.5], 32, 64);
//! assert_eq!(rows[0].value, 20.0);
//! assert_eq!(rows[1].value, 10.0);
//! assert!(rows.iter().all(|r| r.floor_1 <= r.floor_5));
//! ```

use std::fmt;

use shaders_stdlib::shaders::{bump::Bump, eroded::Eroded, screen::Screen, wood::Wood};
use shaders_stdlib::DynShader;

use crate::bake::floor::variation_floor;
use crate::bake::BakeOptions;
use crate::paper::figures::FLOOR_GRID;
use crate::Scene;

/// One numeric parameter of a figure's shader: its name, its default and a
/// fresh instance with it set (every other parameter at its default).
#[derive(Clone, Copy)]
pub struct Param {
    /// The stem of the figure whose shader it is (`screen`, ...; the paper's
    /// numbers are that figure's).
    pub figure: &'static str,
    /// The shader's registry name.
    pub shader: &'static str,
    /// The parameter's name in the shader's source (a field of its struct).
    pub name: &'static str,
    /// Its default (the struct's `Default`).
    pub default: f32,
    /// The shader with this parameter set to the value, the others at their
    /// defaults.
    pub with: fn(f32) -> Box<dyn DynShader>,
}

impl fmt::Debug for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}.{} (default {})",
            self.shader, self.name, self.default
        )
    }
}

/// Two parameters are the same when they name the same field of the same
/// shader's figure (the function is then the same too).
impl PartialEq for Param {
    fn eq(&self, other: &Param) -> bool {
        (self.figure, self.shader, self.name, self.default.to_bits())
            == (
                other.figure,
                other.shader,
                other.name,
                other.default.to_bits(),
            )
    }
}

fn screen_frequency(x: f32) -> Box<dyn DynShader> {
    Box::new(Screen {
        frequency: x,
        ..Screen::default()
    })
}

fn wood_ringscale(x: f32) -> Box<dyn DynShader> {
    Box::new(Wood {
        ringscale: x,
        ..Wood::default()
    })
}

fn bump_amplitude(x: f32) -> Box<dyn DynShader> {
    Box::new(Bump {
        amplitude: x,
        ..Bump::default()
    })
}

fn bump_frequency(x: f32) -> Box<dyn DynShader> {
    Box::new(Bump {
        frequency: x,
        ..Bump::default()
    })
}

fn eroded_scale(x: f32) -> Box<dyn DynShader> {
    Box::new(Eroded {
        scale: x,
        ..Eroded::default()
    })
}

/// Screen's strips per unit of `s` and `t` (figure 2): each strip edge is a jump
/// of the opacity inside the texels it crosses.
pub const SCREEN_FREQUENCY: Param = Param {
    figure: "screen",
    shader: "screen",
    name: "frequency",
    default: 20.0,
    with: screen_frequency,
};

/// Wood's rings per unit of distance from the axis (figure 3).
pub const WOOD_RINGSCALE: Param = Param {
    figure: "wood",
    shader: "wood",
    name: "ringscale",
    default: 10.0,
    with: wood_ringscale,
};

/// The bump's displacement (figure 6): the normal's tilt scales with it.
pub const BUMP_AMPLITUDE: Param = Param {
    figure: "bump",
    shader: "bump",
    name: "amplitude",
    default: 0.02,
    with: bump_amplitude,
};

/// The bump's waves around the sphere (figure 6): the tilt and its change per
/// texel scale with it.
pub const BUMP_FREQUENCY: Param = Param {
    figure: "bump",
    shader: "bump",
    name: "frequency",
    default: 10.0,
    with: bump_frequency,
};

/// Eroded's first octave's noise frequency (figure 7; the six octaves are it
/// times 1, 2, ..., 32).
pub const ERODED_SCALE: Param = Param {
    figure: "eroded",
    shader: "eroded",
    name: "scale",
    default: 4.0,
    with: eroded_scale,
};

/// The swept parameters, in the figures' order.
pub const PARAMS: [Param; 5] = [
    SCREEN_FREQUENCY,
    WOOD_RINGSCALE,
    BUMP_AMPLITUDE,
    BUMP_FREQUENCY,
    ERODED_SCALE,
];

/// The multiples of the default a sweep visits: `0.25` to `1` in steps of
/// `1/16`, then `1.25` to `2` in steps of `1/4` (less detail per texel first:
/// the floor rises as the detail falls).
pub const FACTORS: [f64; 17] = [
    0.25, 0.3125, 0.375, 0.4375, 0.5, 0.5625, 0.625, 0.6875, 0.75, 0.8125, 0.875, 0.9375, 1.0,
    1.25, 1.5, 1.75, 2.0,
];

/// One point of a sweep: the parameter's value and the floor there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SweepRow {
    /// The multiple of the default.
    pub factor: f64,
    /// The parameter's value, `factor * default` rounded to `f32`.
    pub value: f32,
    /// The floor's fraction below 5 %.
    pub floor_5: f64,
    /// Likewise below 1 %.
    pub floor_1: f64,
}

impl SweepRow {
    /// Whether the floor reaches (`>=`) both of `paper`'s fractions.
    pub fn reaches(&self, paper: (f64, f64)) -> bool {
        self.floor_5 >= paper.0 && self.floor_1 >= paper.1
    }
}

/// The floor of `p`'s shader at `factor * default` for each of `factors`, on a
/// `size x size` texture at rate 1: the figures' floor ([`variation_floor`] with
/// the bakes' default seed, `cells` cells, a [`FLOOR_GRID`]-point grid per side;
/// the figures use [`FLOOR_CELLS`](crate::paper::figures::FLOOR_CELLS) cells).
pub fn sweep(scene: &Scene, p: &Param, factors: &[f64], size: u32, cells: u32) -> Vec<SweepRow> {
    let seed = BakeOptions::default().seed;
    // The default as the decimal it is written as (0.02, not 0.0199999995...), so
    // that 0.3125 x 0.02 is 0.00625.
    let default: f64 = p.default.to_string().parse().unwrap_or(p.default as f64);
    factors
        .iter()
        .map(|&factor| {
            let value = (factor * default) as f32;
            let shader = (p.with)(value);
            let (floor_5, floor_1) =
                variation_floor(scene, shader.as_ref(), size, 1, seed, cells, FLOOR_GRID);
            SweepRow {
                factor,
                value,
                floor_5,
                floor_1,
            }
        })
        .collect()
}

/// The row nearest the default (the smallest `|ln factor|`; the smaller value
/// on a tie) whose floor reaches both of `paper`'s fractions, if any.
pub fn closest_reaching(rows: &[SweepRow], paper: (f64, f64)) -> Option<SweepRow> {
    rows.iter()
        .filter(|r| r.reaches(paper))
        .min_by(|a, b| {
            let d = |r: &SweepRow| r.factor.ln().abs();
            d(a).total_cmp(&d(b)).then(a.factor.total_cmp(&b.factor))
        })
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(factor: f64, floor_5: f64, floor_1: f64) -> SweepRow {
        SweepRow {
            factor,
            value: factor as f32,
            floor_5,
            floor_1,
        }
    }

    #[test]
    fn the_closest_row_reaching_both_numbers_is_chosen() {
        let rows = [
            row(0.25, 0.99, 0.99),
            row(0.5, 0.95, 0.91),
            row(0.75, 0.95, 0.89),
            row(1.0, 0.93, 0.85),
            row(2.0, 0.92, 0.95),
        ];
        // 0.75 misses 1 %; 0.5 and 2 both reach, equally far from 1 in ratio:
        // the smaller value wins the tie.
        assert_eq!(closest_reaching(&rows, (0.91, 0.90)), Some(rows[1]));
        assert_eq!(closest_reaching(&rows, (0.91, 0.85)), Some(rows[3]));
        assert_eq!(closest_reaching(&rows, (1.0, 0.5)), None);
        assert!(rows[0].reaches((0.99, 0.99)) && !rows[2].reaches((0.9, 0.9)));
    }

    #[test]
    fn every_param_sets_its_field_and_its_default_is_the_shaders() {
        use shaders_stdlib::shaders::find;
        let scene = Scene::default();
        for p in PARAMS {
            let registry = (find(p.shader).unwrap().make)();
            let (at_default, other) = ((p.with)(p.default), (p.with)(0.5 * p.default));
            assert_eq!(at_default.name(), p.shader);
            let mut differ = 0;
            for k in 0..40 {
                let (u, v) = (0.013 + 0.0247 * k as f64, 0.31 + 0.0113 * k as f64);
                let shade = |s: &dyn DynShader| {
                    let ci = scene.shade_dyn::<f64>(s, &u, &v, 1e-3, 1e-3).ci;
                    [ci.r, ci.g, ci.b].map(f64::to_bits)
                };
                assert_eq!(
                    shade(at_default.as_ref()),
                    shade(registry.as_ref()),
                    "{p:?}"
                );
                differ += (shade(other.as_ref()) != shade(registry.as_ref())) as u32;
            }
            assert!(differ >= 10, "{p:?}: {differ} of 40 points changed");
        }
    }
}
