use affine_shaders::prelude::*;

shader! {
    surface bad(Kd: f32 = 0.5, Kd: f32 = 0.7) {
        Ci = Cs * Kd;
    }
}

fn main() {}
