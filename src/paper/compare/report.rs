//! The report: one table per shader and the summary over shaders, in Markdown,
//! spliced into a file between two markers with the plots beside it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use affine_core::affine::DEFAULT_MAX_TERMS;

use super::{plot, Kind, Report, CHECK_SAMPLES, REFERENCE_SIDE};
use crate::output::write_atomic;

fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".to_string(), |x| format!("{x:.digits$}"))
}

/// One shader's table in Markdown.
pub fn table(r: &Report) -> String {
    let mut s = format!(
        "| {} {}x{} | us/texel | within_5 | within_1 | sound | range missed | mean width | unbounded | evaluations | rms vs mean |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
        r.shader, r.size, r.size
    );
    for row in &r.rows {
        let _ = writeln!(
            s,
            "| {} | {:.2} | {:.4} | {:.4} | {} | {} | {:.4} | {:.4} | {} | {:.4} |",
            row.kind.label(),
            row.micros_per_texel,
            row.within_5,
            row.within_1,
            opt(row.sound, 4),
            opt(row.missed, 4),
            row.mean_width,
            row.unbounded,
            row.evaluations,
            row.rms
        );
    }
    let _ = writeln!(
        s,
        "| dense reference ({q}x{q} f32 per texel) | | | | | | {:.4} | | {} | 0 |",
        r.reference_width,
        r.size as u64 * r.size as u64 * (REFERENCE_SIDE * REFERENCE_SIDE) as u64,
        q = REFERENCE_SIDE
    );
    s
}

/// The summary over shaders: times per texel of the main methods and the ratios
/// the targets name.
pub fn summary(reports: &[Report]) -> String {
    let mut s = String::from(
        "| shader | point us | mc:256 us | interval us | affine us | raa us | cascade us | raa / point | affine / point | mc:256 / cascade | mc:256 / affine | cascade sound | mc:256 missed |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in reports {
        let t = |k: Kind| r.row(k).map_or(f64::NAN, |x| x.micros_per_texel);
        let (p, mc, i, a, f, c) = (
            t(Kind::Point),
            t(Kind::MonteCarlo(256)),
            t(Kind::Interval),
            t(Kind::Affine(DEFAULT_MAX_TERMS)),
            t(Kind::Raa),
            t(Kind::Cascade),
        );
        let _ = writeln!(
            s,
            "| {} | {p:.2} | {mc:.2} | {i:.2} | {a:.2} | {f:.2} | {c:.2} | {:.1}x | {:.1}x | {:.2}x | {:.2}x | {} | {} |",
            r.shader,
            f / p,
            a / p,
            mc / c,
            mc / a,
            opt(r.row(Kind::Cascade).and_then(|x| x.sound), 6),
            opt(r.row(Kind::MonteCarlo(256)).and_then(|x| x.missed), 3),
        );
    }
    s
}

/// The marker lines that delimit the generated section of the report file.
pub const BEGIN: &str =
    "<!-- compare:begin (written by `compare --report`; edits inside are replaced) -->";
/// The closing marker.
pub const END: &str = "<!-- compare:end -->";

/// `text` with the part between [`BEGIN`] and [`END`] replaced by `section` (the
/// markers kept), or with the markers and `section` appended when absent.
pub fn splice(text: &str, section: &str) -> String {
    let body = format!("{BEGIN}\n{}\n{END}", section.trim_end());
    match (text.find(BEGIN), text.find(END)) {
        (Some(a), Some(b)) if a < b => {
            format!("{}{body}{}", &text[..a], &text[b + END.len()..])
        }
        _ => {
            let mut t = text.trim_end().to_string();
            if !t.is_empty() {
                t.push_str("\n\n");
            }
            t.push_str(&body);
            t.push('\n');
            t
        }
    }
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".to_string())
}

/// Writes `reports` into `file` between the markers (see [`splice`]; the file is
/// created when missing) with `command` as the command that made them and `machine`
/// as a line on the machine, and one plot per shader into `bench-plots/` beside
/// it. Returns the files written.
pub fn write_report(
    file: &Path,
    reports: &[Report],
    command: &str,
    machine: &str,
) -> std::io::Result<Vec<PathBuf>> {
    let dir = file.parent().unwrap_or(Path::new("."));
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let plots = dir.join("bench-plots");
    std::fs::create_dir_all(&plots)?;
    let mut written = Vec::new();
    let mut section = String::new();
    let _ = writeln!(
        section,
        "Command: `{command}`. {machine}\n\n\
         Time per texel is the bake's wall time over all {} worker threads divided by the texels \
         (the soundness check not included); `sound` is the fraction of {CHECK_SAMPLES} random f64 \
         point samples per texel inside its range; `range missed` (estimates only) is the mean \
         fraction of a dense {q}x{q} f32 reference range per texel that the estimate misses; \
         `mean width` is the mean range width per colour value with each width clipped to 1 \
         (colours lie in [0, 1]; an unbounded range counts 1), the error the plots show against time; \
         `unbounded` the fraction of colour values with an infinite range; `rms vs mean` the RMS of \
         the texture a user sees (texel values clipped to [0, 1]) against the dense reference's \
         texel means.\n",
        reports.first().map_or(0, |r| r.threads),
        q = REFERENCE_SIDE
    );
    section.push_str(&summary(reports));
    for r in reports {
        let png = plots.join(format!("{}.png", r.shader));
        written.push(write_atomic(&png, &plot(r).png()?)?);
        let _ = write!(
            section,
            "\n#### {}\n\n{}\n![{} error against time](bench-plots/{}.png)\n",
            r.shader,
            table(r),
            r.shader,
            r.shader
        );
    }
    let old = match std::fs::read_to_string(file) {
        Ok(s) => s,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(e),
    };
    written.push(write_atomic(file, splice(&old, &section).as_bytes())?);
    Ok(written)
}

/// The line on the machine a report states: threads, load average, OS and CPU.
pub fn machine_line() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    format!(
        "Machine: {cpu}, {} threads, load average {} when the report was written (other builds may share it).",
        rayon::current_num_threads(),
        load_average()
    )
}
