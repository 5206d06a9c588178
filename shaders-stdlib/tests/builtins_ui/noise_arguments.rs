use shaders_stdlib::shader;

shader! {
    surface bad() {
        Ci = cnoise(s, t);
    }
}

fn main() {}
