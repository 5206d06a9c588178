use affine_shaders::prelude::*;

shader! {
    surface bad(frequency: f32 = 4.0) {
        let x = mod(s * frequency, 1.0);
        Ci = color(x, x, x);
    }
}

fn main() {}
