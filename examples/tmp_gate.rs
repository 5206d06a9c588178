use affine_shaders::shaders_stdlib::shaders::find;
use affine_shaders::{Affine, Interval, Scene};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map_or("eroded", String::as_str);
    let n: u32 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(256);
    let shader = (find(name).unwrap().make)();
    let sh = shader.as_ref();
    let scene = Scene::default();
    let h = 1.0 / n as f64;
    for j in (0..n).step_by(3) {
        for i in (0..n).step_by(3) {
            let (a0, b0) = (i as f64 * h, j as f64 * h);
            let (u, v) = (Interval::new(a0, a0 + h), Interval::new(b0, b0 + h));
            let ri = scene.shade_dyn(sh, &u, &v, h as f32, h as f32).ci;
            let u = Affine::from_range(a0, a0 + h);
            let v = Affine::from_range(b0, b0 + h);
            let ra = scene.shade_dyn(sh, &u, &v, h as f32, h as f32).ci;
            println!(
                "{} {} {} {} {} {}",
                ri.r.width(),
                ri.g.width(),
                ri.b.width(),
                ra.r.bounds().width(),
                ra.g.bounds().width(),
                ra.b.bounds().width()
            );
        }
    }
}
