//! The sharded bake on the command line: `bake ... --shard I/N` and `merge DIR`
//! (README.md, *Sharded bakes*).

use std::path::Path;

use shaders_stdlib::shaders::Entry;

use super::{bad, io_failure, writable, Failure};
use crate::bake::fingerprint::Fingerprint;
use crate::bake::shard::{bake_shard, tile_count, ShardSpec};
use crate::bake::BakeOptions;
use crate::output::shard_dir::{find_parts, status, write_part, Status};
use crate::output::write_all;
use crate::Scene;

/// `bake SHADER ... --shard I/N --out DIR`: shard `I` of `N` of the bake into
/// `DIR/shards/SHADER/part-I-of-N`, unless that part is already there.
pub(super) fn bake(
    entry: &Entry,
    options: &BakeOptions,
    spec: &str,
    out: &Path,
) -> Result<(), Failure> {
    let spec = ShardSpec::parse(spec, tile_count(options)).map_err(bad)?;
    let shader = (entry.make)();
    let fp = Fingerprint::of(shader.name(), options);
    match status(out, &fp, spec).map_err(bad)? {
        Status::Done(path) => {
            println!(
                "shard {spec} of {} is already done: {}",
                fp.shader(),
                path.display()
            );
            return Ok(());
        }
        Status::ToDo(path) => writable(path.parent().unwrap_or(out))?,
    }
    let s = bake_shard(&Scene::default(), shader.as_ref(), options, spec);
    let path = write_part(out, &s).map_err(io_failure)?;
    let tiles = spec.tiles(tile_count(options));
    let c = &s.counts;
    println!(
        "{} {} {}x{} shard {spec}: tiles {} to {} of {}, {} cells, {} evaluations, {:.2} s",
        fp.shader(),
        options.method,
        options.size,
        options.size,
        tiles.start,
        tiles.end - 1,
        tile_count(options),
        s.cells.len(),
        c.evaluations,
        c.seconds
    );
    println!("wrote {}", path.display());
    Ok(())
}

/// `merge DIR [--out OUT]`: every sharded bake under `DIR/shards` into the five
/// files of the whole bake in `OUT`; nothing is written unless every part of
/// every bake is there and whole.
pub(super) fn merge(dir: &Path, out: &Path) -> Result<(), Failure> {
    let parts = find_parts(dir).map_err(bad)?;
    writable(out)?;
    let scene = Scene::default();
    for p in &parts {
        let b = p.merge().map_err(bad)?;
        let files = write_all(&scene, &b, out).map_err(io_failure)?;
        let s = &b.stats;
        println!(
            "{} {} {}x{} ({}) merged from {} shards: within_5 {:.4}, within_1 {:.4}, sound {}, {} evaluations, {:.2} s over the shards",
            s.shader,
            s.method,
            s.size,
            s.size,
            s.mode,
            p.paths.len(),
            s.within_5,
            s.within_1,
            s.sound.map_or("-".to_string(), |x| format!("{x:.6}")),
            s.evaluations,
            s.seconds
        );
        for f in files {
            println!("wrote {}", f.display());
        }
    }
    Ok(())
}
