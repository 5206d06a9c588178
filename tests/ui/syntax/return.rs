use affine_shaders::prelude::*;

shader! {
    surface bad() {
        if s < 0.5 {
            return;
        }
        Ci = Cs;
    }
}

fn main() {}
