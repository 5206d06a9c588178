use affine_shaders::prelude::*;

shader! {
    surface bad(freq: f32 = 4.0) {
        let d = Du(freq * 2.0);
        Ci = color(d, d, d);
    }
}

fn main() {}
