use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let x = s.sin();
        Ci = color(x, x, x);
    }
}

fn main() {}
