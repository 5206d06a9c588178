use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let f = |x: f32| x * 2.0;
        Ci = Cs;
    }
}

fn main() {}
