use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let stripes = modulo(s * 4.0, 1.0);
        Ci = color(strips, 0.0, 0.0);
    }
}

fn main() {}
