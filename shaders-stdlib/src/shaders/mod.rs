//! The classic shaders, each written with `shader!` in its own file, and a
//! registry that lists them by surface name.
//!
//! | name | figure | what |
//! |---|---|---|
//! | [`screen`](screen::Screen) | 2 | wire-frame lattice (varying `if` on `modulo`) |
//! | [`wood`](wood::Wood) | 3 | rings around the x axis, vector and float noise |
//! | [`bluemarble`](bluemarble::Bluemarble) | 4 | turbulence with an area-dependent varying loop, colour spline |
//! | [`bump`](bump::Bump) | 6 | sine-wave displacement, `calculatenormal` |
//! | [`eroded`](eroded::Eroded) | 7 | six noise octaves, `calculatenormal` of a noise-displaced point |
//! | [`matte`](matte::Matte), [`metal`](metal::Metal), [`plastic`](plastic::Plastic) | | RenderMan's standard surfaces |
//! | [`checker`](checker::Checker) | | nested varying conditions |
//! | [`brick`](brick::Brick) | | `modulo`, `floor`, `smoothstep` |
//! | [`granite`](granite::Granite) | | a uniform loop of turbulence octaves |
//! | [`stripes`](stripes::Stripes) | | `filterstep` (derivatives) and a B-spline colour ramp |
//!
//! ```
//! use shaders_stdlib::shaders::{find, registry};
//! assert!(registry().len() >= 11);
//! let wood = find("wood").unwrap();
//! assert_eq!((wood.figure, (wood.make)().name()), (Some(3), "wood"));
//! ```

pub mod bluemarble;
pub mod brick;
pub mod bump;
pub mod checker;
pub mod eroded;
pub mod granite;
pub mod matte;
pub mod metal;
pub mod plastic;
pub mod screen;
pub mod stripes;
pub mod wood;

use crate::DynShader;

/// One registered shader.
pub struct Entry {
    /// The surface name (`Shader::NAME`), what the CLI takes.
    pub name: &'static str,
    /// One line on what it shows.
    pub summary: &'static str,
    /// The paper's figure number, where it has one.
    pub figure: Option<u32>,
    /// A boxed instance with the default parameters.
    pub make: fn() -> Box<dyn crate::DynShader>,
}

fn make<T: DynShader + Default + 'static>() -> Box<dyn DynShader> {
    Box::new(T::default())
}

static REGISTRY: &[Entry] = &[
    Entry {
        name: "screen",
        summary: "wire-frame lattice of opaque strips (varying if on modulo)",
        figure: Some(2),
        make: make::<screen::Screen>,
    },
    Entry {
        name: "wood",
        summary: "wood rings: vector noise of P, float noise of the ring distance",
        figure: Some(3),
        make: make::<wood::Wood>,
    },
    Entry {
        name: "bluemarble",
        summary: "blue marble: area-dependent turbulence loop, Catmull-Rom colour spline",
        figure: Some(4),
        make: make::<bluemarble::Bluemarble>,
    },
    Entry {
        name: "bump",
        summary: "sine-wave bump in s, normal from calculatenormal",
        figure: Some(6),
        make: make::<bump::Bump>,
    },
    Entry {
        name: "eroded",
        summary: "six noise octaves, calculatenormal of a noise-displaced point",
        figure: Some(7),
        make: make::<eroded::Eroded>,
    },
    Entry {
        name: "matte",
        summary: "RenderMan matte: ambient plus diffuse",
        figure: None,
        make: make::<matte::Matte>,
    },
    Entry {
        name: "metal",
        summary: "RenderMan metal: ambient plus specular",
        figure: None,
        make: make::<metal::Metal>,
    },
    Entry {
        name: "plastic",
        summary: "RenderMan plastic: diffuse plus a white highlight",
        figure: None,
        make: make::<plastic::Plastic>,
    },
    Entry {
        name: "checker",
        summary: "checkerboard from nested varying conditions",
        figure: None,
        make: make::<checker::Checker>,
    },
    Entry {
        name: "brick",
        summary: "running-bond bricks: modulo, floor and smoothstep",
        figure: None,
        make: make::<brick::Brick>,
    },
    Entry {
        name: "granite",
        summary: "granite-like turbulence: a uniform loop of noise octaves",
        figure: None,
        make: make::<granite::Granite>,
    },
    Entry {
        name: "stripes",
        summary: "anti-aliased stripes: filterstep with derivatives, B-spline colour ramp",
        figure: None,
        make: make::<stripes::Stripes>,
    },
];

/// Every classic shader, by surface name.
pub fn registry() -> &'static [Entry] {
    REGISTRY
}

/// The shader called `name`.
pub fn find(name: &str) -> Option<&'static Entry> {
    REGISTRY.iter().find(|e| e.name == name)
}
