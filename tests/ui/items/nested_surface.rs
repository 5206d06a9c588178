use affine_shaders::prelude::*;

shader! {
    surface outer() {
        surface inner() {
            Ci = Cs;
        }
        Ci = Cs;
    }
}

fn main() {}
