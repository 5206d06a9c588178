use affine_shaders::prelude::*;

shader! {
    surface bad(Kd: f32 = s * 2.0) {
        Ci = Cs * Kd;
    }
}

fn main() {}
