use affine_shaders::prelude::*;

shader! {
    surface bad(Kd: f64 = 0.5) {
        Ci = Cs * Kd;
    }
}

fn main() {}
