use shaders_stdlib::shader;

shader! {
    surface bad() {
        Ci = Cs * pnoise(s * 8.0, t * 4.0);
    }
}

fn main() {}
