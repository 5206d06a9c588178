use affine_shaders::prelude::*;

shader! {
    surface bad(n: i32 = 3) {
        let x = n as f32;
        Ci = color(x, x, x);
    }
}

fn main() {}
