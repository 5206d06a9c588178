//! `brick` (this project's): a running-bond brick wall from `modulo`, `floor` and
//! `smoothstep`.

use crate::shader;

shader! {
    /// Bricks of `brickwidth` x `brickheight` in `(s, t)` with mortar joints of
    /// `mortarwidth`, every other row shifted by half a brick (a varying condition
    /// on `modulo`), soft joint edges of half-width `fuzz` (`smoothstep`), matte
    /// lighting. After the Companion's brick pattern.
    pub surface brick(brickwidth: f32 = 0.25, brickheight: f32 = 0.08, mortarwidth: f32 = 0.01,
                      fuzz: f32 = 0.0025, Ka: f32 = 1.0, Kd: f32 = 1.0,
                      brickcolor: Color = color(0.5, 0.15, 0.14),
                      mortarcolor: Color = color(0.5, 0.5, 0.5)) {
        let Nf = faceforward(normalize(N), I);
        let bmwidth = brickwidth + mortarwidth;
        let bmheight = brickheight + mortarwidth;
        let mwf = mortarwidth * 0.5 / bmwidth;
        let mhf = mortarwidth * 0.5 / bmheight;
        let mut scoord = s / bmwidth;
        let tcoord = t / bmheight;
        if modulo(tcoord * 0.5, 1.0) >= 0.5 {
            scoord = scoord + 0.5;
        }
        let ss = scoord - floor(scoord);
        let tt = tcoord - floor(tcoord);
        let w = smoothstep(mwf - fuzz, mwf + fuzz, ss)
            - smoothstep(1.0 - mwf - fuzz, 1.0 - mwf + fuzz, ss);
        let h = smoothstep(mhf - fuzz, mhf + fuzz, tt)
            - smoothstep(1.0 - mhf - fuzz, 1.0 - mhf + fuzz, tt);
        Oi = Os;
        Ci = Os * mix(mortarcolor, brickcolor, w * h) * (Ka * ambient() + Kd * diffuse(Nf));
    }
}
