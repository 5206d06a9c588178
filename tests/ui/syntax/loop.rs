use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let mut x = 0.0;
        loop {
            x += 1.0;
        }
        Ci = Cs;
    }
}

fn main() {}
