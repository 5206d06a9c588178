//! The folder of a sharded bake: shard `I` of `N` of a bake of `SHADER` into `DIR`
//! is the one file `DIR/shards/SHADER/part-I-of-N` ([`shard_file`](super::shard_file)).
//!
//! A part is written under a temporary name and renamed ([`write_part`]), so a
//! part file is whole or absent: a shard killed while it ran leaves at most a
//! hidden temporary (`.part-I-of-N.HOST.PID.NANOS.tmp`), which nothing here
//! reads, and is redone whole. [`status`] tells a shard about to run whether its part is
//! already there (and refuses a folder holding parts of another bake);
//! [`find_parts`] finds and checks every sharded bake under `DIR` for a merge.
//!
//! ```
//! use affine_shaders::bake::shard::{bake_shard, ShardSpec};
//! use affine_shaders::bake::fingerprint::Fingerprint;
//! use affine_shaders::output::shard_dir::{find_parts, status, write_part, Status};
//! use affine_shaders::prelude::*;
//! use affine_shaders::shaders_stdlib::shaders::find;
//!
//! let dir = std::env::temp_dir().join(format!("shard-dir-doc-{}", std::process::id()));
//! let matte = (find("matte").unwrap().make)();
//! let o = BakeOptions { size: 20, ..BakeOptions::default() }; // 4 tiles
//! let fp = Fingerprint::of("matte", &o);
//! for i in 0..2 {
//!     let spec = ShardSpec::new(i, 2, 4).unwrap();
//!     assert!(matches!(status(&dir, &fp, spec).unwrap(), Status::ToDo(_)));
//!     write_part(&dir, &bake_shard(&Scene::default(), matte.as_ref(), &o, spec)).unwrap();
//!     assert!(matches!(status(&dir, &fp, spec).unwrap(), Status::Done(_)));
//! }
//! let parts = find_parts(&dir).unwrap();
//! assert_eq!(parts.len(), 1);
//! let merged = parts[0].merge().unwrap();
//! assert_eq!(merged.cells, bake(&Scene::default(), matte.as_ref(), &o).cells);
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use super::shard_file::{decode, decode_header, encode, Header, MAX_HEADER};
use crate::bake::fingerprint::Fingerprint;
use crate::bake::shard::{merge, Shard, ShardSpec};
use crate::Bake;

/// The folder of the shard parts of `shader` under `dir`: `dir/shards/shader`.
pub fn folder(dir: &Path, shader: &str) -> PathBuf {
    dir.join("shards").join(shader)
}

/// The file name of shard `spec`: `part-I-of-N`.
pub fn part_name(spec: ShardSpec) -> String {
    format!("part-{}-of-{}", spec.index, spec.count)
}

/// `(I, N)` of a file named `part-I-of-N` (both written without leading zeros),
/// `None` for any other name.
///
/// ```
/// use affine_shaders::output::shard_dir::part_of_name;
/// assert_eq!(part_of_name("part-2-of-8"), Some((2, 8)));
/// for other in ["part-02-of-8", ".part-2-of-8.77.tmp", "part-2-of-8.tmp", "part-x-of-8"] {
///     assert_eq!(part_of_name(other), None);
/// }
/// ```
pub fn part_of_name(name: &str) -> Option<(u32, u32)> {
    let (i, n) = name.strip_prefix("part-")?.split_once("-of-")?;
    let num = |x: &str| -> Option<u32> {
        let canonical = !x.is_empty()
            && x.bytes().all(|b| b.is_ascii_digit())
            && (x == "0" || !x.starts_with('0'));
        canonical.then(|| x.parse().ok()).flatten()
    };
    Some((num(i)?, num(n)?))
}

/// Writes the part file of `shard` into its folder under `dir` (created if
/// missing), whole or not at all; returns its path.
///
/// The temporary is named for the host, the process and the time and created
/// only if no such file exists: two runs of one shard at once (a scheduler may
/// start a second before it knows the first is lost), even in containers whose
/// processes all have the same id, never write into one file. Whichever
/// renames last leaves its part, the same cells either way.
pub fn write_part(dir: &Path, shard: &Shard) -> std::io::Result<PathBuf> {
    let f = folder(dir, shard.fingerprint.shader());
    std::fs::create_dir_all(&f)?;
    let path = f.join(part_name(shard.spec));
    let tmp = f.join(format!(".{}.{}.tmp", part_name(shard.spec), unique()));
    let written = (|| {
        let mut file = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        file.write_all(&encode(shard))?;
        file.sync_all()?;
        std::fs::rename(&tmp, &path)
    })();
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written?;
    // The rename itself on disk, where the file system allows it.
    if let Ok(d) = std::fs::File::open(&f) {
        let _ = d.sync_all();
    }
    Ok(path)
}

/// `HOST.PID.NANOS`: a name no other process writes at the same time.
fn unique() -> String {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname")
        .ok()
        .or_else(|| std::env::var("HOSTNAME").ok())
        .map(|h| {
            h.trim()
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .collect::<String>()
        })
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "host".to_string());
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    format!("{host}.{}.{nanos}", std::process::id())
}

/// Reads and checks the whole part file `path` (a shard file named for the shard
/// it holds); the error is one line that names the file.
pub fn read_part(path: &Path) -> Result<Shard, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let shard = decode(&bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    named_for(path, shard.spec)?;
    Ok(shard)
}

/// Reads the header of the part file `path` (its first bytes and its length);
/// the error is one line that names the file.
pub fn read_header(path: &Path) -> Result<Header, String> {
    let cannot = |e: std::io::Error| format!("cannot read {}: {e}", path.display());
    let mut f = std::fs::File::open(path).map_err(cannot)?;
    let len = f.metadata().map_err(cannot)?.len();
    let mut prefix = Vec::with_capacity(MAX_HEADER);
    Read::by_ref(&mut f)
        .take(MAX_HEADER as u64)
        .read_to_end(&mut prefix)
        .map_err(cannot)?;
    let h = decode_header(&prefix, len).map_err(|e| format!("{}: {e}", path.display()))?;
    named_for(path, h.spec)?;
    Ok(h)
}

fn named_for(path: &Path, spec: ShardSpec) -> Result<(), String> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
    if name.as_deref() != Some(part_name(spec).as_str()) {
        return Err(format!(
            "{}: damaged shard file: it holds shard {spec}",
            path.display()
        ));
    }
    Ok(())
}

/// The part files in `folder` (by name, whatever they hold), by `(N, I)`.
fn parts_in(folder: &Path) -> Result<Vec<(u32, u32, PathBuf)>, String> {
    let entries = match std::fs::read_dir(folder) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("cannot read {}: {e}", folder.display())),
    };
    let mut out = Vec::new();
    for e in entries {
        let e = e.map_err(|e| format!("cannot read {}: {e}", folder.display()))?;
        if let Some((i, n)) = part_of_name(&e.file_name().to_string_lossy()) {
            out.push((n, i, e.path()));
        }
    }
    out.sort();
    Ok(out)
}

/// The name of `path` in messages: its file name.
fn short(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Whether `h` (of the part file `path`) is of the bake `fp` split into `count`
/// shards, the bake of `reference` (`this bake`, or a part's name); the error
/// names the difference.
fn same_bake(
    h: &Header,
    path: &Path,
    (fp, count, reference): (&Fingerprint, u32, &str),
    folder: &Path,
) -> Result<(), String> {
    if let Some((ours, theirs)) = fp.first_difference(&h.fingerprint) {
        return Err(format!(
            "shards of different bakes in {}: {} has {theirs} where {reference} has {ours}",
            folder.display(),
            short(path)
        ));
    }
    if h.spec.count != count {
        return Err(format!(
            "shards of different splits in {}: {} is a shard of {} where {reference} is split into {count}",
            folder.display(),
            short(path),
            h.spec.count
        ));
    }
    Ok(())
}

/// Where a shard stands before it runs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Status {
    /// Its part is there, whole, of this bake: nothing to do.
    Done(PathBuf),
    /// Its part is not there yet: the path to write.
    ToDo(PathBuf),
}

/// Where shard `spec` of the bake `fp` into `dir` stands: done (its part file is
/// there and reads whole) or to do. The error (one line, naming the file) is a
/// folder that holds parts of another bake or another split, or a part file that
/// cannot be read.
pub fn status(dir: &Path, fp: &Fingerprint, spec: ShardSpec) -> Result<Status, String> {
    let f = folder(dir, fp.shader());
    for (_, _, path) in parts_in(&f)? {
        let h = read_header(&path)?;
        same_bake(&h, &path, (fp, spec.count, "this bake"), &f)?;
    }
    let own = f.join(part_name(spec));
    if !own.exists() {
        return Ok(Status::ToDo(own));
    }
    read_part(&own).map_err(|e| format!("{e} (remove it to bake the shard again)"))?;
    Ok(Status::Done(own))
}

/// The parts of one sharded bake, checked: all of one bake and one split, every
/// shard present, every file whole.
#[derive(Clone, Debug)]
pub struct Parts {
    /// The bake.
    pub fingerprint: Fingerprint,
    /// The part files, shard 0 first.
    pub paths: Vec<PathBuf>,
}

impl Parts {
    /// Reads the parts and assembles the bake ([`merge`]).
    pub fn merge(&self) -> Result<Bake, String> {
        let shards = self
            .paths
            .iter()
            .map(|p| read_part(p))
            .collect::<Result<Vec<_>, _>>()?;
        merge(shards)
    }
}

/// Every sharded bake under `dir` (one per shader folder of `dir/shards` that
/// holds parts, by name), each checked whole: its parts all of one bake and one
/// split, none missing, every file read and its checksum right. The error (one
/// line) names the first problem: no parts at all, parts of different bakes or
/// splits in one folder, the first missing part, or a file that cannot be read.
pub fn find_parts(dir: &Path) -> Result<Vec<Parts>, String> {
    let root = dir.join("shards");
    let entries = std::fs::read_dir(&root).map_err(|e| {
        let why = match e.kind() {
            std::io::ErrorKind::NotFound => "there is no such folder".to_string(),
            _ => e.to_string(),
        };
        format!(
            "no shards to merge in {}: cannot read {}: {why}",
            dir.display(),
            root.display()
        )
    })?;
    let mut folders: Vec<PathBuf> = entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    folders.sort();
    let mut out = Vec::new();
    for f in folders {
        let parts = parts_in(&f)?;
        let Some((count, _, first)) = parts.first() else {
            continue;
        };
        let fp = read_header(first)?.fingerprint;
        let shader = f.file_name().map(|n| n.to_string_lossy().into_owned());
        if shader.as_deref() != Some(fp.shader()) {
            return Err(format!(
                "{}: a shard of {} in the folder of {}",
                first.display(),
                fp.shader(),
                shader.unwrap_or_default()
            ));
        }
        let mut paths = Vec::new();
        let reference = short(first);
        for (_, _, path) in &parts {
            same_bake(&read_header(path)?, path, (&fp, *count, &reference), &f)?;
        }
        for index in 0..*count {
            let spec = ShardSpec {
                index,
                count: *count,
            };
            let path = f.join(part_name(spec));
            if !parts.iter().any(|(_, i, _)| *i == index) {
                return Err(format!(
                    "shard {spec} of {} is missing: {}",
                    fp.shader(),
                    path.display()
                ));
            }
            read_part(&path)?;
            paths.push(path);
        }
        out.push(Parts {
            fingerprint: fp,
            paths,
        });
    }
    if out.is_empty() {
        return Err(format!(
            "no shards to merge in {}: no part files under {}",
            dir.display(),
            root.display()
        ));
    }
    Ok(out)
}
