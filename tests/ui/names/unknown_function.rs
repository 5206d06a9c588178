use affine_shaders::prelude::*;

shader! {
    surface bad() {
        Ci = color(1.0, 1.0, 1.0) * normalise(N).x;
    }
}

fn main() {}
