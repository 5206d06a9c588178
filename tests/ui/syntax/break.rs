use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let mut x = 0.0;
        while x < 10.0 {
            x += 1.0;
            if x > 5.0 { break; }
        }
        Ci = color(x, x, x);
    }
}

fn main() {}
