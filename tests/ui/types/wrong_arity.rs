use affine_shaders::prelude::*;

shader! {
    surface bad() {
        Ci = color(mix(0.0, 1.0), 0.0, 0.0);
    }
}

fn main() {}
