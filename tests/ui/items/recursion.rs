use affine_shaders::prelude::*;

shader! {
    fn fib(x: f32) -> f32 { fib(x - 1.0) + fib(x - 2.0) }
    surface bad() {
        Ci = color(fib(s), 0.0, 0.0);
    }
}

fn main() {}
