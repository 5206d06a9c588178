use shaders_stdlib::shader;

shader! {
    surface bad() {
        let Q = transform("eye", P);
        Ci = Cs * Q.x;
    }
}

fn main() {}
