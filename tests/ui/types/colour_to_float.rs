use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let mut x = 0.5;
        x = Cs;
        Ci = color(x, x, x);
    }
}

fn main() {}
