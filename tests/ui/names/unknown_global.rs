use affine_shaders::prelude::*;

shader! {
    surface bad() {
        Ci = Cs * dPdw.x;
    }
}

fn main() {}
