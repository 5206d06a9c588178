use affine_shaders::prelude::*;

shader! {
    surface bad(octaves: i32 = 4) {
        let mut x = 0.0;
        for i in octaves {
            x += 0.25;
        }
        Ci = color(x, x, x);
    }
}

fn main() {}
