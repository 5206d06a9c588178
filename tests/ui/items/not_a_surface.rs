use affine_shaders::prelude::*;

shader! {
    displacement bumpy() {
        P = P + N * 0.1;
    }
}

fn main() {}
