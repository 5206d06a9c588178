use affine_shaders::prelude::*;

shader! {
    fn scaled(x: f32) -> f32 { x * k }
    surface bad(k: f32 = 2.0) {
        Ci = color(scaled(s), 0.0, 0.0);
    }
}

fn main() {}
