use affine_shaders::prelude::*;

shader! {
    surface bad(n: i32 = 3) {
        let mut k: i32 = n;
        if s > 0.5 { k = 2; }
        let mut x = 0.0;
        for i in 0..k { x += 0.25; }
        Ci = color(x, x, x);
    }
}

fn main() {}
