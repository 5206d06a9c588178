//! The floor without a bake (`bake::floor::variation_floor`) against the floor of
//! a bake (`sampled_floor`): the same cells, the same numbers bit for bit.

use affine_shaders::bake::floor::{sampled_floor, variation_floor};
use affine_shaders::bake::{bake, BakeOptions, Method};
use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::Scene;

#[test]
fn the_variation_floor_is_the_sampled_floors() {
    let scene = Scene::default();
    for (name, size, rate, seed, cells, k) in [
        ("screen", 16, 1, 1, 256, 9),
        ("wood", 12, 1, 7, 100, 5),
        ("bluemarble", 8, 2, 3, 64, 4),
        ("bump", 16, 1, 1, 128, 2),
    ] {
        let shader = (find(name).unwrap().make)();
        let o = BakeOptions {
            size,
            rate,
            seed,
            method: Method::Cascade,
            check_samples: 0,
            ..BakeOptions::default()
        };
        let b = bake(&scene, shader.as_ref(), &o);
        let f = sampled_floor(&scene, shader.as_ref(), &b, cells, k);
        let (f5, f1) = variation_floor(&scene, shader.as_ref(), size, rate, seed, cells, k);
        assert_eq!(
            (f5.to_bits(), f1.to_bits()),
            (f.floor_5.to_bits(), f.floor_1.to_bits()),
            "{name} {size}x{size} rate {rate} seed {seed}: {f:?}"
        );
        // Another seed draws other cells (the numbers are the cells', not a constant).
        let other = variation_floor(&scene, shader.as_ref(), size, rate, seed + 1, cells, k);
        let third = variation_floor(&scene, shader.as_ref(), size, rate, seed + 2, cells, k);
        assert!(
            other != (f5, f1) || third != (f5, f1),
            "{name}: three seeds, one floor"
        );
    }
}
