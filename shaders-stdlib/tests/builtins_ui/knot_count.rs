use shaders_stdlib::shader;

shader! {
    surface bad() {
        Ci = Cs * spline("bezier", s, 0.0, 1.0, 0.5, 0.0, 1.0);
    }
}

fn main() {}
