use affine_shaders::prelude::*;

shader! {
    surface bad() {
        Ci = Cs + P;
    }
}

fn main() {}
