use affine_shaders::prelude::*;

shader! {
    surface bad() {
        println!("shading");
        Ci = Cs;
    }
}

fn main() {}
