use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let mut x = 0.0;
        for i in 0..floor(s * 4.0) {
            x += 0.25;
        }
        Ci = color(x, x, x);
    }
}

fn main() {}
