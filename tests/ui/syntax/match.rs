use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let k = match 1 { _ => 0.5 };
        Ci = color(k, k, k);
    }
}

fn main() {}
