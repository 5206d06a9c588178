//! What the bake test suites share: a registry shader baked on the figures'
//! scene, and the options with 4 check samples per texel.

use affine_shaders::bake::{bake, Bake, BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::Scene;

/// The registry shader `name` baked with `o` on `Scene::default()`.
pub fn run(name: &str, o: &BakeOptions) -> Bake {
    let shader = (find(name).expect("registry").make)();
    bake(&Scene::default(), shader.as_ref(), o)
}

/// Flat options at `size` on `method`, 4 check samples per texel.
pub fn opts(size: u32, method: Method) -> BakeOptions {
    BakeOptions {
        size,
        method,
        check_samples: 4,
        ..BakeOptions::default()
    }
}
