use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let x;
        x = s;
        Ci = color(x, x, x);
    }
}

fn main() {}
