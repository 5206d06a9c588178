use shaders_stdlib::shader;

shader! {
    surface bad() {
        Ci = spline("nurbs", s, Cs, Cs, Cs, Cs);
    }
}

fn main() {}
