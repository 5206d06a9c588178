use affine_shaders::prelude::*;

struct Plain;

fn main() {
    let lights = Lights::default();
    let _ = shade(&Plain, &Plane::default(), 0.5f32, 0.5f32, 0.01, 0.01, &lights);
}
