use affine_shaders::prelude::*;

shader! {
    surface bad(Kd: f32) {
        Ci = Cs * Kd;
    }
}

fn main() {
    // The struct still exists (the fallback keeps the rest of the crate compiling).
    let _ = Bad::default().Kd;
}
