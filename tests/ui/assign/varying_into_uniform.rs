use affine_shaders::prelude::*;

shader! {
    surface bad(freq: f32 = 4.0) {
        let mut k: Uniform<f32> = freq * 2.0;
        k = s * freq;
        Ci = color(k, k, k);
    }
}

fn main() {}
