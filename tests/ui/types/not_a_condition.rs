use affine_shaders::prelude::*;

shader! {
    surface bad() {
        if s { Ci = Cs; }
    }
}

fn main() {}
