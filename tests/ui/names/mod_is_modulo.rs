use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let x = fmod(s, 0.5);
        Ci = color(x, x, x);
    }
}

fn main() {}
