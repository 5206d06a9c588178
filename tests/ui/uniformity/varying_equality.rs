use affine_shaders::prelude::*;

shader! {
    surface bad() {
        if s == 0.5 { Ci = Cs; }
    }
}

fn main() {}
