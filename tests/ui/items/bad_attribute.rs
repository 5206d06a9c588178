use affine_shaders::prelude::*;

shader! {
    #[derivatives(symbolic)]
    surface bad() {
        Ci = color(Du(s), 0.0, 0.0);
    }
}

fn main() {}
