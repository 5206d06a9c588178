use affine_shaders::prelude::*;

shader! {
    fn half(x: f32) -> f32 {
        let y = x * 0.5;
    }
    surface bad() {
        Ci = color(half(s), 0.0, 0.0);
    }
}

fn main() {}
