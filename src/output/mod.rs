//! The files a bake writes, each whole or not at all.
//!
//! [`write_all`] writes `SHADER.png` (the texture), `SHADER_error.png` (the error
//! plot with its legend), `SHADER_sphere.png` (the texture on the figures' sphere),
//! `SHADER_bounds.exr` (the bounds) and `SHADER_stats.json` (the statistics); a bake
//! with a mip pyramid also `SHADER_mips.exr` (every level's bounds) and
//! `SHADER_mipL.png` (level `L`'s texture, `L = 0` the finest). Every
//! file is first written under a temporary name in the same folder and renamed
//! once all of them are written, so a failure leaves no partial file behind.
//!
//! A sharded bake ([`bake::shard`](crate::bake::shard)) writes one file per shard
//! instead: [`shard_file`] is its format, [`shard_dir`] the folder of the parts and
//! the checks of a merge, which then writes the five files with [`write_all`].

mod exr;
mod images;
mod raster;
pub mod shard_dir;
pub mod shard_file;

use std::io::Write;
use std::path::{Path, PathBuf};

pub use self::exr::{bounds_exr, f32_down, f32_up, mips_exr};
pub use images::{error_bin, error_plot, mip_texture, row_of, sphere_render, texture, ERROR_BINS};
pub use raster::{to_u8, Canvas};

use crate::{Bake, Scene};

/// Files written together: each goes to a temporary name first, and [`Staged::commit`]
/// renames them all. Dropping an uncommitted `Staged` removes its temporaries.
#[derive(Debug, Default)]
pub struct Staged {
    files: Vec<(PathBuf, PathBuf)>,
}

impl Staged {
    /// Nothing staged yet.
    pub fn new() -> Staged {
        Staged::default()
    }

    /// Writes `bytes` to a temporary file beside `path`, to be renamed to `path`.
    pub fn add(&mut self, path: &Path, bytes: &[u8]) -> std::io::Result<()> {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
        let mut f = std::fs::File::create(&tmp)?;
        self.files.push((tmp.clone(), path.to_path_buf()));
        f.write_all(bytes)?;
        f.sync_all()?;
        Ok(())
    }

    /// Renames every staged file to its final name; returns the final names.
    pub fn commit(mut self) -> std::io::Result<Vec<PathBuf>> {
        let files = std::mem::take(&mut self.files);
        let mut done = Vec::new();
        for (k, (tmp, path)) in files.iter().enumerate() {
            if let Err(e) = std::fs::rename(tmp, path) {
                for (t, _) in &files[k..] {
                    let _ = std::fs::remove_file(t);
                }
                return Err(e);
            }
            done.push(path.clone());
        }
        Ok(done)
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        for (tmp, _) in &self.files {
            let _ = std::fs::remove_file(tmp);
        }
    }
}

/// Writes one file whole or not at all (temporary name, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<PathBuf> {
    let mut s = Staged::new();
    s.add(path, bytes)?;
    Ok(s.commit()?.remove(0))
}

/// The side of the sphere render for a texture of `n` texels: `n` within `[128, 1024]`.
pub fn render_size(n: u32) -> u32 {
    n.clamp(128, 1024)
}

/// Writes the five files of a bake into `dir` (created if missing), named after
/// the shader, and with a mip pyramid its `SHADER_mips.exr` and one
/// `SHADER_mipL.png` per level; returns their paths.
///
/// ```
/// use affine_shaders::output::write_all;
/// use affine_shaders::prelude::*;
///
/// shader! {
///     /// Red.
///     pub surface red() { Ci = color(1.0, 0.0, 0.0); }
/// }
/// let scene = Scene::default();
/// let b = bake(&scene, &Red::default(), &BakeOptions { size: 4, ..BakeOptions::default() });
/// let dir = std::env::temp_dir().join(format!("write-all-doc-{}", std::process::id()));
/// let files = write_all(&scene, &b, &dir).unwrap();
/// let names: Vec<_> = files.iter().map(|f| f.file_name().unwrap().to_owned()).collect();
/// assert_eq!(names, ["red.png", "red_error.png", "red_sphere.png", "red_bounds.exr", "red_stats.json"]);
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn write_all(scene: &Scene, bake: &Bake, dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    write_named(scene, bake, dir, &bake.stats.shader)
}

/// [`write_all`] with the files named `NAME.png`, `NAME_error.png`, ... .
pub fn write_named(
    scene: &Scene,
    bake: &Bake,
    dir: &Path,
    name: &str,
) -> std::io::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let json = serde_json::to_string_pretty(&bake.stats).map_err(std::io::Error::other)? + "\n";
    let mut s = Staged::new();
    s.add(&dir.join(format!("{name}.png")), &texture(bake).png()?)?;
    s.add(
        &dir.join(format!("{name}_error.png")),
        &error_plot(bake).png()?,
    )?;
    let render = sphere_render(scene, bake, render_size(bake.size()));
    s.add(&dir.join(format!("{name}_sphere.png")), &render.png()?)?;
    s.add(&dir.join(format!("{name}_bounds.exr")), &bounds_exr(bake)?)?;
    if !bake.mips.is_empty() {
        s.add(&dir.join(format!("{name}_mips.exr")), &mips_exr(bake)?)?;
        for (l, level) in bake.mips.iter().enumerate() {
            s.add(
                &dir.join(format!("{name}_mip{l}.png")),
                &mip_texture(level).png()?,
            )?;
        }
    }
    s.add(&dir.join(format!("{name}_stats.json")), json.as_bytes())?;
    s.commit()
}

/// Whether files can be created in `dir` (creating it if missing): tries a
/// temporary file and removes it. The error says why not.
pub fn check_writable(dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let probe = dir.join(format!(".affine-shaders-probe.{}", std::process::id()));
    std::fs::File::create(&probe)?;
    std::fs::remove_file(&probe)
}
