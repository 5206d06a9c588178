use affine_shaders::prelude::*;

shader! {
    surface bad() {
        diffuse(N);
        Ci = Cs;
    }
}

fn main() {}
