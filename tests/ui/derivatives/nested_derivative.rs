use affine_shaders::prelude::*;

shader! {
    surface bad() {
        let d = Du(s * s);
        let dd = Du(d);
        Ci = color(dd, dd, dd);
    }
}

fn main() {}
