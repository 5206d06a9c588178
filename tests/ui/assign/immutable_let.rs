use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let x = 0.5;
        x = s;
        Ci = color(x, x, x);
    }
}

fn main() {}
