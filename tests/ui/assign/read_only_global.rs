use affine_shaders::prelude::*;

shader! {
    surface bad() {
        s = s * 2.0;
        Ci = color(s, s, s);
    }
}

fn main() {}
