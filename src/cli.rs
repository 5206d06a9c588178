//! The command line (README.md, *Baking*).
//!
//! ```text
//! affine-shaders                      every paper figure into ./out at 512 x 512, and the table
//! affine-shaders bake SHADER [--size N] [--method point|mc:K|interval|affine|raa|cascade]
//!                            [--threshold E] [--rate R] [--refine R] [--check K] [--threads T]
//!                            [--mips | --shard I/N] [--out DIR]
//! affine-shaders merge DIR [--out OUT]
//! affine-shaders compare SHADER|all [--size N] [--report FILE]
//! affine-shaders list
//! affine-shaders figures [--size N] [--refine R] [--out DIR]
//! ```
//!
//! Bad input (an unknown shader, a size of 0 or above the maximum, a bad method or
//! threshold, an output folder that cannot be written) prints one line naming the
//! problem and the valid choices and exits with code 2 before anything is written.
//!
//! `bake --shard I/N` bakes shard `I` of `N` (0-based) of the bake into
//! `DIR/shards/SHADER/part-I-of-N` (and does nothing when that part is already
//! there); `merge DIR` assembles the parts into the five files the whole bake
//! writes, the same bytes but for the timings of `SHADER_stats.json`. An unknown
//! shard, parts of another bake in the folder or a missing part are bad input.

mod shard;

use std::path::{Path, PathBuf};

use clap::{error::ErrorKind, Parser, Subcommand};
use shaders_stdlib::shaders::{find, registry, Entry};

use crate::bake::{bake, BakeOptions, Method, MAX_SIZE};
use crate::output::{check_writable, write_all};
use crate::paper::figures::FIGURES;
use crate::Scene;

/// Bake procedural shaders into textures with guaranteed per-texel bounds.
#[derive(Debug, Parser)]
#[command(name = "affine-shaders", version)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Bake one shader: DIR/SHADER.png, _error.png, _sphere.png, _bounds.exr, _stats.json.
    Bake {
        /// The shader's name (see `list`).
        shader: String,
        /// Texels per side.
        #[arg(long, default_value = "512", allow_negative_numbers = true)]
        size: String,
        /// point, mc:K (K random samples), interval, affine, raa (fixed-size affine) or cascade (raa, then affine where raa misses the threshold).
        #[arg(long, default_value = "cascade")]
        method: String,
        /// Hierarchical mode: subdivide cells whose error is not below E.
        #[arg(long, allow_negative_numbers = true)]
        threshold: Option<String>,
        /// Sample cells per texel side (2 = twice the rate).
        #[arg(long, default_value = "1", allow_negative_numbers = true)]
        rate: String,
        /// Sub-texel refinement: split a cell that misses the threshold (0.01 in flat mode) into 2 x 2 parts, again while they miss it, down to R x R (1 = none; 2, 4 or 8).
        #[arg(long, default_value = "1", allow_negative_numbers = true)]
        refine: String,
        /// Random f64 point samples per sample cell for the soundness check.
        #[arg(long, default_value = "4", allow_negative_numbers = true)]
        check: String,
        /// Worker threads (default: one per core).
        #[arg(long, allow_negative_numbers = true)]
        threads: Option<String>,
        /// Also write the mip pyramid (every level down to 1 x 1, with guaranteed means): SHADER_mips.exr and SHADER_mipL.png per level (needs a power-of-two size).
        #[arg(long)]
        mips: bool,
        /// Bake only shard I of N (0-based) into DIR/shards/SHADER/part-I-of-N, for `merge` (skipped when that part is already there).
        #[arg(long, value_name = "I/N", allow_hyphen_values = true)]
        shard: Option<String>,
        /// The output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Assemble the shards of `bake --shard I/N --out DIR` into the five files of the whole bake.
    Merge {
        /// The folder the shards were baked into (`--out` of `bake --shard`).
        dir: PathBuf,
        /// The output folder (default: DIR).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Point, Monte Carlo, interval and affine side by side: time, error, soundness.
    Compare {
        /// The shader's name (see `list`), or `all` for every classic shader.
        shader: String,
        /// Texels per side.
        #[arg(long, default_value = "64", allow_negative_numbers = true)]
        size: String,
        /// Also write the tables into FILE (between its compare markers) and the
        /// plots into bench-plots/ beside it.
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// The shaders this build knows.
    List,
    /// Every paper figure and the stats table (what running without arguments does).
    Figures {
        /// Texels per side.
        #[arg(long, default_value = "512", allow_negative_numbers = true)]
        size: String,
        /// Also bake every figure with sub-texel refinement down to R x R (2, 4 or 8) and add its columns to the table.
        #[arg(long, default_value = "1", allow_negative_numbers = true)]
        refine: String,
        /// The output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
}

/// A failure: the message (one line) and the exit code.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The message, without the `error: ` prefix.
    pub message: String,
    /// The exit code: 2 for bad input, 1 for a failure while working.
    pub code: u8,
}

fn bad(message: String) -> Failure {
    Failure { message, code: 2 }
}

fn names() -> String {
    registry()
        .iter()
        .map(|e| e.name)
        .collect::<Vec<_>>()
        .join(", ")
}

fn shader_entry(name: &str) -> Result<&'static Entry, Failure> {
    find(name).ok_or_else(|| {
        bad(format!(
            "unknown shader '{name}': valid shaders are {}",
            names()
        ))
    })
}

fn parse_size(s: &str) -> Result<u32, Failure> {
    match s.parse::<u64>() {
        Ok(n) if (1..=MAX_SIZE as u64).contains(&n) => Ok(n as u32),
        Ok(n) => Err(bad(format!(
            "size {n} is out of range: use a whole number from 1 to {MAX_SIZE}"
        ))),
        Err(_) => Err(bad(format!(
            "invalid size '{s}': use a whole number from 1 to {MAX_SIZE}"
        ))),
    }
}

fn parse_count(what: &str, s: &str, lo: u32, hi: u32) -> Result<u32, Failure> {
    match s.parse::<u32>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => Err(bad(format!(
            "invalid {what} '{s}': use a whole number from {lo} to {hi}"
        ))),
    }
}

fn parse_threshold(s: &str) -> Result<f64, Failure> {
    match s.parse::<f64>() {
        Ok(e) if e.is_finite() && e > 0.0 => Ok(e),
        _ => Err(bad(format!(
            "invalid threshold '{s}': use a positive number such as 0.01"
        ))),
    }
}

fn writable(dir: &Path) -> Result<(), Failure> {
    check_writable(dir).map_err(|e| {
        bad(format!(
            "cannot write to output folder '{}': {e}",
            dir.display()
        ))
    })
}

fn io_failure(e: std::io::Error) -> Failure {
    Failure {
        message: format!("writing the outputs failed: {e}"),
        code: 1,
    }
}

/// Runs the command line on `args` (without the program name); prints to stdout.
///
/// ```
/// use affine_shaders::cli::run;
///
/// assert!(run(["list".to_string()]).is_ok()); // prints the shaders
/// let bad = run(["bake".to_string(), "nosuch".to_string()]).unwrap_err();
/// assert_eq!(bad.code, 2); // bad input, nothing written
/// assert!(bad.message.starts_with("unknown shader 'nosuch'"));
/// ```
pub fn run<I: IntoIterator<Item = String>>(args: I) -> Result<(), Failure> {
    let argv = std::iter::once("affine-shaders".to_string()).chain(args);
    let cli = match Cli::try_parse_from(argv) {
        Ok(c) => c,
        Err(e) => match e.kind() {
            ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                print!("{e}");
                return Ok(());
            }
            kind => return Err(bad(clap_line(&e.to_string(), kind))),
        },
    };
    match cli.command {
        None => figures("512", Path::new("out"), "1"),
        Some(Command::Figures { size, out, refine }) => figures(&size, &out, &refine),
        Some(Command::List) => {
            for e in registry() {
                let fig = e.figure.map_or(String::new(), |f| format!(" (figure {f})"));
                println!("{:<12} {}{fig}", e.name, e.summary);
            }
            Ok(())
        }
        Some(Command::Bake {
            shader,
            size,
            method,
            threshold,
            rate,
            refine,
            check,
            threads,
            mips,
            shard,
            out,
        }) => {
            let entry = shader_entry(&shader)?;
            let size = parse_size(&size)?;
            let method: Method = method.parse().map_err(bad)?;
            let threshold = threshold.as_deref().map(parse_threshold).transpose()?;
            let rate = parse_count("rate", &rate, 1, 8)?;
            let refine = parse_count("refine", &refine, 1, 8)?;
            let check_samples = parse_count("check", &check, 0, 4096)?;
            let threads = threads
                .as_deref()
                .map(|t| parse_count("threads", t, 1, 1024).map(|n| n as usize))
                .transpose()?;
            let options = BakeOptions {
                size,
                method,
                threshold,
                rate,
                refine,
                check_samples,
                threads,
                progress: true,
                mips,
                ..BakeOptions::default()
            };
            options.validate().map_err(bad)?;
            if let Some(spec) = &shard {
                if mips {
                    return Err(bad(
                        "--mips and --shard do not go together: bake the pyramid whole (its coarse levels need every tile)".to_string(),
                    ));
                }
                return shard::bake(entry, &options, spec, &out);
            }
            writable(&out)?;
            let scene = Scene::default();
            let shader = (entry.make)();
            let b = bake(&scene, shader.as_ref(), &options);
            let files = write_all(&scene, &b, &out).map_err(io_failure)?;
            let s = &b.stats;
            println!(
                "{} {} {}x{} ({}{}): within_5 {:.4}, within_1 {:.4}, sound {}, {} evaluations (flat {}), {:.2} s",
                s.shader,
                s.method,
                s.size,
                s.size,
                s.mode,
                if s.refine > 1 {
                    format!(", refined to {}x{}: {} sub-cell evaluations", s.refine, s.refine, s.refine_evaluations)
                } else {
                    String::new()
                },
                s.within_5,
                s.within_1,
                s.sound.map_or("-".to_string(), |x| format!("{x:.6}")),
                s.evaluations,
                s.flat_evaluations,
                s.seconds
            );
            for l in s.levels.iter().flatten().filter(|l| l.level > 0) {
                println!(
                    "  mip level {} ({}x{}): within_5 {:.4}, within_1 {:.4}, sound {}",
                    l.level,
                    l.size,
                    l.size,
                    l.within_5,
                    l.within_1,
                    l.sound.map_or("-".to_string(), |x| format!("{x:.6}")),
                );
            }
            for f in files {
                println!("wrote {}", f.display());
            }
            Ok(())
        }
        Some(Command::Merge { dir, out }) => shard::merge(&dir, out.as_deref().unwrap_or(&dir)),
        Some(Command::Compare {
            shader,
            size,
            report,
        }) => {
            let entries: Vec<&Entry> = if shader == "all" {
                registry().iter().collect()
            } else {
                vec![shader_entry(&shader)?]
            };
            let size = parse_size(&size)?;
            if let Some(file) = &report {
                let dir = file.parent().filter(|d| !d.as_os_str().is_empty());
                writable(dir.unwrap_or(Path::new(".")))?;
            }
            let to = report
                .as_ref()
                .map(|f| format!(" --report {}", f.display()));
            let command = format!(
                "affine-shaders compare {shader} --size {size}{}",
                to.unwrap_or_default()
            );
            crate::paper::compare::run(&entries, size, report.as_deref(), &command)
                .map(|_| ())
                .map_err(io_failure)
        }
    }
}

/// The one line of a clap error: its message lines before the usage, joined, with
/// the valid commands added where a command was wrong.
fn clap_line(rendered: &str, kind: ErrorKind) -> String {
    let msg: Vec<&str> = rendered
        .lines()
        .take_while(|l| !l.starts_with("Usage:"))
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .collect();
    let mut line = msg.join(" ");
    if let Some(rest) = line.strip_prefix("error: ") {
        line = rest.to_string();
    }
    if kind == ErrorKind::InvalidSubcommand {
        line += " (valid commands: bake, compare, list, figures, merge)";
    }
    line
}

/// No arguments / `figures`: every figure into `out`, then the table.
fn figures(size: &str, out: &Path, refine: &str) -> Result<(), Failure> {
    let size = parse_size(size)?;
    let refine = parse_count("refine", refine, 1, 8)?;
    BakeOptions {
        size,
        refine,
        ..BakeOptions::default()
    }
    .validate()
    .map_err(bad)?;
    for fig in FIGURES {
        shader_entry(fig.shader)?;
    }
    writable(out)?;
    let page = crate::paper::figures::run_all(out, size, refine).map_err(io_failure)?;
    println!("wrote {}", page.display());
    Ok(())
}

/// The binary's entry: runs [`run`] on `args` (the process arguments after the
/// program name, which the binary passes), prints a failure as one `error: ...`
/// line on stderr, and returns the exit code.
pub fn main(args: impl IntoIterator<Item = String>) -> std::process::ExitCode {
    match run(args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("error: {}", f.message);
            std::process::ExitCode::from(f.code)
        }
    }
}
