use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let Nf = normalize(N);
        Ci = specular(Nf, -normalize(I), s * 0.2);
    }
}

fn main() {}
