use affine_shaders::prelude::*;

shader! {
    fn brightness(c: Color) -> f32 { (c.r + c.g + c.b) / 3.0 }
    surface bad() {
        Ci = color(brightness(P), 0.0, 0.0);
    }
}

fn main() {}
