use affine_shaders::prelude::*;

shader! {
    surface bad(Kd: f32 = 0.5) {
        Kd = Kd * 2.0;
        Ci = Cs * Kd;
    }
}

fn main() {}
