use affine_shaders::prelude::*;

shader! {
    surface bad() {
        Ci = color(Cs.x, 0.0, 0.0);
    }
}

fn main() {}
