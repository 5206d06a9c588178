use affine_shaders::prelude::*;

shader! {
    /// One mistake in the body: the struct and its `Shader` impl still exist, so the
    /// code below reports nothing more.
    pub surface bad(Kd: f32 = 0.5) {
        Ci = Cs * Kd * undefined_thing;
    }
}

fn main() {
    let b = Bad { Kd: 1.0 };
    let lights = Lights::default();
    let _ = shade(&b, &Plane::default(), 0.5f32, 0.5f32, 0.01, 0.01, &lights);
}
