use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let x = s?;
        Ci = color(x, x, x);
    }
}

fn main() {}
