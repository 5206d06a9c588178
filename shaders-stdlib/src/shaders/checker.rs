//! `checker` (this project's): a checkerboard from nested varying conditions.

use crate::shader;

shader! {
    /// A checkerboard of `frequency` x `frequency` squares over `(s, t)`: `Cs` and
    /// `blackcolor`, chosen by two nested varying `if`s (the inner ones under the
    /// outer one's mask), matte lighting.
    pub surface checker(frequency: f32 = 8.0, Ka: f32 = 1.0, Kd: f32 = 0.8,
                        blackcolor: Color = color(0.05, 0.05, 0.05)) {
        let Nf = faceforward(normalize(N), I);
        let ss = modulo(s * frequency, 1.0);
        let tt = modulo(t * frequency, 1.0);
        let mut c = Cs;
        if ss < 0.5 {
            if tt < 0.5 { c = Cs; } else { c = blackcolor; }
        } else {
            if tt < 0.5 { c = blackcolor; } else { c = Cs; }
        }
        Oi = Os;
        Ci = Os * c * (Ka * ambient() + Kd * diffuse(Nf));
    }
}
