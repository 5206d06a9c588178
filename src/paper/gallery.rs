//! The gallery page: `out/index.html`, every figure the way the paper shows it.
//!
//! After the figures are baked, [`write_gallery`] writes one static HTML page into
//! the output folder: the statistics table beside the paper's numbers (the same
//! table as `table.md`, rendered from the same value), then for every figure the
//! error plot, the texture and the render on the sphere side by side (the paper's
//! left, middle and right images) with the command that makes them, the figure 5
//! cross-section, the mip pyramid of one figure level by level with its error per
//! level, and the error-against-time plots of the compare harness.
//!
//! The page is self-contained: inline CSS, no script, no fonts or images from the
//! network, and it names only files inside the output folder. The error-against-time
//! plots live in the repository (`bench-plots/SHADER.png`); they are copied into
//! `out/bench/` so the folder can be moved or served as it is. A file that does not
//! exist is never referenced: the page says what is missing and which command
//! makes it instead.
//!
//! ```
//! use affine_shaders::paper::figures::FIGURES;
//! use affine_shaders::paper::gallery::{references, render, Gallery};
//! use affine_shaders::paper::table::Table;
//!
//! let dir = std::env::temp_dir().join(format!("gallery-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! std::fs::write(dir.join("wood.png"), b"").unwrap(); // pretend only this was baked
//! let table = Table::from_markdown("| fig | shader | ours < 5 % |\n|---|---|---|\n| 3 | wood | 97.0 % |\n");
//! let page = Gallery { out: &dir, size: 512, figures: &FIGURES[1..2], table: &table, note: "", bench: None, pyramid: None };
//! let html = render(&page, &[]);
//! assert!(html.contains(r#"<img src="wood.png""#));
//! // Only files that exist are referenced; the missing ones are named with their command.
//! assert!(references(&html).iter().all(|f| dir.join(f).exists()));
//! assert!(html.contains("missing: <code>wood_error.png</code>"));
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::bake::mips::LevelStats;
use crate::output::write_atomic;
use crate::paper::figures::Figure;
use crate::paper::table::Table;

/// The page's file name inside the output folder.
pub const INDEX: &str = "index.html";

/// The folder inside the output folder that receives the error-against-time plots.
pub const BENCH_DIR: &str = "bench";

/// The command that makes the error-against-time plots `bench-plots/SHADER.png`
/// (the compare harness, every classic shader; see `BENCHMARKS.md`).
pub const BENCH_COMMAND: &str = "cargo bench --bench compare";

/// What the page shows.
#[derive(Clone, Copy, Debug)]
pub struct Gallery<'a> {
    /// The output folder: the figures' files are there, the page is written there.
    pub out: &'a Path,
    /// Texels per side of the figures' bakes.
    pub size: u32,
    /// The baked figures, in the order of the table's rows.
    pub figures: &'a [Figure],
    /// The statistics table ([`crate::paper::figures::table`], the one in `table.md`).
    pub table: &'a Table,
    /// The notes under the table (one paragraph per line; `` `code` `` and `*emphasis*`).
    pub note: &'a str,
    /// The folder holding the error-against-time plots (`bench-plots/`), if any.
    pub bench: Option<&'a Path>,
    /// The figure whose mip pyramid the page shows, if one was baked.
    pub pyramid: Option<Pyramid<'a>>,
}

/// A figure's mip pyramid as the page shows it: its levels' images
/// (`STEM_mipL.png`) and their statistics.
#[derive(Clone, Copy, Debug)]
pub struct Pyramid<'a> {
    /// The figure's file stem.
    pub stem: &'a str,
    /// The shader's registry name.
    pub shader: &'a str,
    /// The statistics of every level, finest first.
    pub levels: &'a [LevelStats],
}

/// Copies the plots, then writes `out/index.html` (under a temporary name, then
/// renamed). Returns the page's path.
///
/// ```no_run
/// use affine_shaders::paper::figures::FIGURES;
/// use affine_shaders::paper::gallery::{write_gallery, Gallery};
/// use affine_shaders::paper::table::Table;
///
/// // After the figures are in out/ (what `cargo run --release` does), the page again:
/// let table = Table::from_markdown(&std::fs::read_to_string("out/table.md").unwrap());
/// let page = Gallery {
///     out: "out".as_ref(),
///     size: 512,
///     figures: &FIGURES,
///     table: &table,
///     note: "",
///     bench: Some("bench-plots".as_ref()),
///     pyramid: None,
/// };
/// assert_eq!(write_gallery(&page).unwrap(), std::path::Path::new("out/index.html"));
/// ```
///
/// The plots copied are the `*.png` files of `bench` (when given and present)
/// whose names are plain (letters, digits, `_`, `-`) and which start with the PNG
/// signature; each goes to `out/bench/NAME.png`.
pub fn write_gallery(g: &Gallery<'_>) -> std::io::Result<PathBuf> {
    let plots = match g.bench {
        Some(dir) if dir.is_dir() => copy_bench_plots(dir, g.out)?,
        _ => Vec::new(),
    };
    write_atomic(&g.out.join(INDEX), render(g, &plots).as_bytes())
}

/// Copies the plots of `bench` into `out/bench/` (see [`write_gallery`]); returns
/// their names without `.png`, sorted.
pub fn copy_bench_plots(bench: &Path, out: &Path) -> std::io::Result<Vec<String>> {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(bench)? {
        let path = entry?.path();
        let Some(stem) = path
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".png"))
        else {
            continue;
        };
        let plain = !stem.is_empty()
            && stem
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !plain || !path.is_file() {
            continue;
        }
        let bytes = std::fs::read(&path)?;
        if !bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            continue;
        }
        let dir = out.join(BENCH_DIR);
        std::fs::create_dir_all(&dir)?;
        write_atomic(&dir.join(format!("{stem}.png")), &bytes)?;
        names.push(stem.to_string());
    }
    names.sort();
    Ok(names)
}

/// The command that bakes `fig` alone at `size` into `out`, and the name of the
/// texture it writes (its other files are named alike).
///
/// `bake` names its files after the shader, so a figure whose stem is not the
/// shader's name (`bluemarble_2x`) goes into a folder of its own, so as not to
/// overwrite the other figure of the same shader. A paper-scale variant
/// ([`Figure::variant`]) has no such command (`bake` sets no shader parameters):
/// the page names the figures job for it instead.
///
/// ```
/// use affine_shaders::paper::figures::FIGURES;
/// use affine_shaders::paper::gallery::figure_command;
/// let (cmd, file) = figure_command(&FIGURES[3], 512, std::path::Path::new("out"));
/// assert_eq!(cmd, "cargo run --release -- bake bluemarble --size 512 --method cascade --rate 2 --out out/bluemarble_2x");
/// assert_eq!(file, "out/bluemarble_2x/bluemarble.png");
/// ```
pub fn figure_command(fig: &Figure, size: u32, out: &Path) -> (String, String) {
    // The options of `figures::figure_options`: the method, flat, the figure's rate, and
    // the defaults `bake` shares with `BakeOptions::default()` (4 check samples, seed 1).
    let dir = if fig.stem == fig.shader {
        out.to_path_buf()
    } else {
        out.join(fig.stem)
    };
    let method = crate::paper::figures::figure_options(fig, size, false).method;
    let mut cmd = format!(
        "cargo run --release -- bake {} --size {size} --method {method}",
        fig.shader
    );
    if fig.rate != 1 {
        let _ = write!(cmd, " --rate {}", fig.rate);
    }
    let _ = write!(cmd, " --out {}", dir.display());
    let file = dir.join(format!("{}.png", fig.shader));
    (cmd, file.display().to_string())
}

/// The command that runs every figure at `size` into `out` (the main command when
/// both are the defaults).
pub fn figures_command(size: u32, out: &Path) -> String {
    if size == 512 && out == Path::new("out") {
        "cargo run --release".to_string()
    } else {
        format!(
            "cargo run --release -- figures --size {size} --out {}",
            out.display()
        )
    }
}

/// Every `src="..."` and `href="..."` value of `html`, in order: the files the page
/// refers to (fragment links `#...` left out).
pub fn references(html: &str) -> Vec<String> {
    let mut refs = Vec::new();
    for attr in ["src=\"", "href=\""] {
        let mut rest = html;
        while let Some(k) = rest.find(attr) {
            rest = &rest[k + attr.len()..];
            let end = rest.find('"').unwrap_or(rest.len());
            let value = &rest[..end];
            if !value.starts_with('#') {
                refs.push(unescape(value));
            }
            rest = &rest[end..];
        }
    }
    refs
}

/// `s` with `& < > " '` written as HTML entities.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}

/// The inverse of [`escape`].
fn unescape(s: &str) -> String {
    s.replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

/// One line of the notes as HTML: escaped, `` `x` `` as `<code>`, `*x*` as `<em>`
/// (a delimiter without its pair is kept as written).
fn inline(line: &str) -> String {
    let mut s = escape(line);
    for (delim, tag) in [('`', "code"), ('*', "em")] {
        let parts: Vec<&str> = s.split(delim).collect();
        if parts.len() < 3 {
            continue;
        }
        let mut o = String::new();
        let pairs = (parts.len() - 1) / 2;
        for (k, p) in parts.iter().enumerate() {
            if k > 0 {
                if k <= 2 * pairs {
                    let _ = write!(o, "<{}{tag}>", if k % 2 == 1 { "" } else { "/" });
                } else {
                    o.push(delim);
                }
            }
            o.push_str(p);
        }
        s = o;
    }
    s
}

const STYLE: &str = "
body { font: 15px/1.45 system-ui, -apple-system, 'Segoe UI', sans-serif; margin: 0; color: #1d2328; background: #f6f6f3; }
main { max-width: 1240px; margin: 0 auto; padding: 16px 24px 48px; }
h1 { font-size: 26px; margin: 8px 0 4px; }
h2 { font-size: 20px; margin: 36px 0 8px; border-bottom: 1px solid #d4d4cc; padding-bottom: 4px; }
code { font: 13px/1.4 ui-monospace, 'DejaVu Sans Mono', monospace; background: #e9e9e2; padding: 1px 4px; border-radius: 3px; }
code.cmd { display: inline-block; white-space: pre-wrap; word-break: break-all; }
nav a { margin-right: 12px; }
a { color: #1d5fa8; }
table { border-collapse: collapse; background: #fff; font-size: 14px; }
th, td { border: 1px solid #d4d4cc; padding: 4px 8px; text-align: right; }
th { background: #ecece6; }
td:nth-child(2), th:nth-child(2) { text-align: left; }
td.paper { background: #f3efe4; }
.triple { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 14px; align-items: start; }
figure { margin: 0; background: #fff; border: 1px solid #d4d4cc; padding: 8px; }
figure img { display: block; width: 100%; height: auto; background: #000; }
figure img.px { image-rendering: pixelated; }
figure img.plot, figure img.error { background: #fff; }
figcaption { font-size: 13px; color: #4a5259; margin-top: 6px; }
.missing { border: 1px dashed #b44; background: #fff4f2; padding: 10px; font-size: 13px; }
.summary { font-size: 14px; margin: 8px 0; }
.summary span { margin-right: 14px; white-space: nowrap; }
.plots { display: grid; grid-template-columns: repeat(2, minmax(0, 1fr)); gap: 14px; }
.wide { max-width: 1024px; }
footer { margin-top: 40px; font-size: 13px; color: #5b636a; }
";

/// The width in the header of the PNG file at `path`, if it is one (the IHDR chunk
/// follows the 8-byte signature: length, `IHDR`, then the width as a big-endian u32).
fn png_width(path: &Path) -> Option<u32> {
    use std::io::Read as _;
    let mut head = [0u8; 24];
    std::fs::File::open(path).ok()?.read_exact(&mut head).ok()?;
    (head.starts_with(b"\x89PNG\r\n\x1a\n") && &head[12..16] == b"IHDR")
        .then(|| u32::from_be_bytes([head[16], head[17], head[18], head[19]]))
}

/// The three images of a figure: file suffix, caption, CSS class.
const TRIPLE: [(&str, &str, &str); 3] = [
    (
        "_error.png",
        "error plot: each texel's range size (the largest channel's enclosure width), colour-coded; the legend gives each bin's share",
        "error",
    ),
    (
        ".png",
        "texture: each texel's mean (the affine centre), t upward",
        "",
    ),
    (
        "_sphere.png",
        "the texture on the lit sphere of the figures' scene (ray cast)",
        "",
    ),
];

/// The page for `g`, with `plots` the names of the plots present in `out/bench/`.
/// Refers only to files that exist in `g.out` (checked as it renders).
pub fn render(g: &Gallery<'_>, plots: &[String]) -> String {
    let exists = |name: &str| g.out.join(name).is_file();
    let all = figures_command(g.size, g.out);
    let Table { header, rows } = g.table;
    let col = |name: &str| g.table.column(name);
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>affine-shaders: the paper's figures at {n} x {n}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<main>",
        n = g.size
    );
    let _ = write!(
        h,
        "<h1>Sampling procedural shaders using affine arithmetic: the figures</h1>\n\
         <p>Heidrich, Slusallek and Seidel's figures baked again by this implementation: every shader \
         evaluated with affine arithmetic over each texel of a {n} x {n} texture on the figures' sphere, \
         so every texel has a guaranteed enclosure of its colour. The paper's textures are 512 x 512.</p>\n\
         <p>This page and every file it shows: <code class=\"cmd\">{cmd}</code></p>\n<nav>",
        n = g.size,
        cmd = escape(&all)
    );
    h += "<a href=\"#statistics\">statistics</a>";
    for fig in g.figures {
        let _ = write!(
            h,
            "<a href=\"#fig-{}\">figure {}: {}</a>",
            escape(fig.stem),
            fig.number,
            escape(fig.stem)
        );
    }
    h += "<a href=\"#fig-section\">figure 5: cross-section</a>";
    if g.pyramid.is_some() {
        h += "<a href=\"#mips\">mip pyramid</a>";
    }
    h += "<a href=\"#bench\">error against time</a></nav>\n";

    // The statistics table, cell for cell the one in table.md.
    h += "<h2 id=\"statistics\">Statistics beside the paper's</h2>\n";
    let _ = writeln!(
        h,
        "<p>A colour value's <em>error</em> is the width of its enclosure; <code>&lt; 5 %</code> and \
         <code>&lt; 1 %</code> are the fractions of colour values (texels x channels) whose error is below \
         0.05 and 0.01. The paper's columns are shaded. The same table is in {}.</p>",
        if exists("table.md") {
            "<a href=\"table.md\">table.md</a>".to_string()
        } else {
            "<code>table.md</code>".to_string()
        }
    );
    h += "<table id=\"stats\">\n<thead><tr>";
    for c in header {
        let _ = write!(h, "<th>{}</th>", escape(c));
    }
    h += "</tr></thead>\n<tbody>\n";
    let stems_fit = rows.len() == g.figures.len();
    for (k, row) in rows.iter().enumerate() {
        if stems_fit {
            let _ = write!(h, "<tr data-stem=\"{}\">", escape(g.figures[k].stem));
        } else {
            h += "<tr>";
        }
        for (i, c) in row.iter().enumerate() {
            let name = header.get(i).map_or("", String::as_str);
            let class = if name.starts_with("paper") {
                " class=\"paper\""
            } else {
                ""
            };
            let _ = write!(
                h,
                "<td data-col=\"{}\"{class}>{}</td>",
                escape(name),
                escape(c)
            );
        }
        h += "</tr>\n";
    }
    h += "</tbody>\n</table>\n";
    for line in g.note.lines().filter(|l| !l.trim().is_empty()) {
        let _ = writeln!(h, "<p class=\"summary\">{}</p>", inline(line));
    }

    // One section per figure: error plot, texture, sphere.
    for (k, fig) in g.figures.iter().enumerate() {
        let stem = escape(fig.stem);
        let _ = writeln!(
            h,
            "<section id=\"fig-{stem}\">\n<h2>Figure {}: {}</h2>\n<div class=\"triple\">",
            fig.number,
            escape(fig.remark)
        );
        for (suffix, caption, class) in TRIPLE {
            let name = format!("{}{suffix}", fig.stem);
            // Images narrower than their box (about 390 px) are enlarged without
            // smoothing, so each texel stays a sharp square; larger ones are smoothed.
            let small = png_width(&g.out.join(&name)).is_some_and(|w| w < 390);
            let class = if small {
                format!("{class} px")
            } else {
                class.to_string()
            };
            let class = class.trim();
            if exists(&name) {
                let _ = writeln!(
                    h,
                    "<figure><img src=\"{n}\" class=\"{class}\" alt=\"{n}\"><figcaption><code>{n}</code>: {caption}</figcaption></figure>",
                    n = escape(&name)
                );
            } else {
                let _ = writeln!(
                    h,
                    "<figure class=\"missing\">missing: <code>{}</code>. <code class=\"cmd\">{}</code> makes it.</figure>",
                    escape(&name),
                    escape(&all)
                );
            }
        }
        h += "</div>\n";
        if let Some(row) = rows.get(k).filter(|_| stems_fit) {
            h += "<p class=\"summary\">";
            for name in [
                "ours < 5 %",
                "paper < 5 %",
                "ours < 1 %",
                "paper < 1 %",
                "sound",
            ] {
                if let Some(c) = col(name).and_then(|i| row.get(i)) {
                    let _ = write!(h, "<span>{}: <b>{}</b></span>", escape(name), escape(c));
                }
            }
            h += "</p>\n";
        }
        match fig.variant {
            // `bake` sets no shader parameters: a variant is made by the figures job.
            Some(v) => {
                let _ = write!(
                    h,
                    "<p>The paper-scale variant of figure {}: <code>{}</code> with <code>{} = {}</code> \
                     (default {}), the value nearest the default at which the sampled floor reaches the paper's \
                     numbers (<code>BENCHMARKS.md</code>, \"The floor's sensitivity\"). Made by the figures job \
                     only (<code>bake</code> sets no shader parameters): <code class=\"cmd\">{}</code>.",
                    fig.number,
                    escape(fig.shader),
                    escape(v.param.name),
                    v.value,
                    v.param.default,
                    escape(&all)
                );
            }
            None => {
                let (cmd, file) = figure_command(fig, g.size, g.out);
                let _ = write!(
                    h,
                    "<p>This figure alone: <code class=\"cmd\" data-stem=\"{stem}\">{}</code> \
                     (writes <code>{}</code> and its <code>_error</code>, <code>_sphere</code>, <code>_bounds.exr</code>, \
                     <code>_stats.json</code> files; or <code class=\"cmd\">cargo run --release --example fig{}_{stem} -- {}</code> \
                     into <code>out/</code>).",
                    escape(&cmd),
                    escape(&file),
                    fig.number,
                    g.size
                );
            }
        }
        for (suffix, label) in [
            ("_stats.json", "statistics (JSON)"),
            ("_bounds.exr", "bounds lo / hi / mean (OpenEXR)"),
        ] {
            let name = format!("{}{suffix}", fig.stem);
            if exists(&name) {
                let _ = write!(h, " <a href=\"{n}\">{label}</a>", n = escape(&name));
            }
        }
        h += "</p>\n</section>\n";
    }

    // Figure 5: the cross-section.
    h += "<section id=\"fig-section\">\n<h2>Figure 5: blue marble cross-section</h2>\n";
    let section = "bluemarble_section.png";
    if exists(section) {
        let _ = writeln!(
            h,
            "<figure class=\"wide\"><img src=\"{section}\" class=\"plot\" alt=\"{section}\">\
             <figcaption><code>{section}</code>: <code>Ci.b</code> of blue marble along <code>u</code> in \
             [0, 0.25] at <code>v</code> = 0.3: the true curve (black, dense f64 samples) inside the affine \
             enclosures of one-texel cells (orange) and of half-texel cells (blue).</figcaption></figure>"
        );
    } else {
        let _ = writeln!(
            h,
            "<p class=\"missing\">missing: <code>{section}</code>. <code class=\"cmd\">{}</code> makes it.</p>",
            escape(&all)
        );
    }
    let _ = write!(
        h,
        "<p>Alone: <code class=\"cmd\">cargo run --release --example fig5_section -- {}</code> (into <code>out/</code>).",
        g.size
    );
    if exists("bluemarble_section.csv") {
        h += " <a href=\"bluemarble_section.csv\">every enclosure and the sampled curve (CSV)</a>";
    }
    h += "</p>\n</section>\n";

    if let Some(p) = &g.pyramid {
        pyramid_section(&mut h, p, &exists);
    }

    // The compare harness's plots.
    h += "<section id=\"bench\">\n<h2>Error against time</h2>\n";
    let _ = writeln!(
        h,
        "<p>The compare harness (<code>BENCHMARKS.md</code>): for each shader, the time per texel against \
         the error of point sampling, Monte Carlo with 4 to 1024 samples per texel, interval and affine \
         arithmetic. Made by <code class=\"cmd\">{BENCH_COMMAND}</code> into <code>bench-plots/</code> of \
         the repository, copied here into <code>{BENCH_DIR}/</code> by the figures command.</p>\n<div class=\"plots\">"
    );
    let mut shown: Vec<&str> = Vec::new();
    for fig in g.figures {
        if !shown.contains(&fig.shader) {
            shown.push(fig.shader);
        }
    }
    for p in plots {
        if !shown.contains(&p.as_str()) {
            shown.push(p);
        }
    }
    for shader in shown {
        let name = format!("{BENCH_DIR}/{shader}.png");
        if plots.iter().any(|p| p == shader) && exists(&name) {
            let _ = writeln!(
                h,
                "<figure><img src=\"{n}\" class=\"plot\" alt=\"{n}\"><figcaption><code>{s}</code>: error against time per texel</figcaption></figure>",
                n = escape(&name),
                s = escape(shader)
            );
        } else {
            let _ = writeln!(
                h,
                "<figure class=\"missing\">no plot for <code>{s}</code> yet: <code class=\"cmd\">{BENCH_COMMAND}</code> \
                 writes <code>bench-plots/{s}.png</code> (every classic shader, a few minutes); run \
                 <code class=\"cmd\">{}</code> again to copy it here.</figure>",
                escape(&all),
                s = escape(shader)
            );
        }
    }
    h += "</div>\n</section>\n";
    let _ = writeln!(
        h,
        "<footer>A static page: inline CSS, no script, nothing from the network; every file it shows is \
         in this folder. Written by <code>{}</code>.</footer>\n</main>\n</body>\n</html>",
        escape(&all)
    );
    h
}

/// The mip pyramid's section: every level's texture (enlarged, each texel a sharp
/// square) with its error figures, and the file holding every level's bounds.
fn pyramid_section(h: &mut String, p: &Pyramid<'_>, exists: &dyn Fn(&str) -> bool) {
    let stem = escape(p.stem);
    let _ = writeln!(
        h,
        "<section id=\"mips\">\n<h2>Mip pyramid: {stem}</h2>\n\
         <p>Every level from the bake's texels down to 1 x 1: a coarser texel's value is the average of \
         its four children (the box filter a renderer uses to build mip levels), its enclosure their hull, \
         and its guaranteed mean bound the average of theirs, rounded outward. No level above the finest \
         takes a shader evaluation. <code>&lt; 5 %</code> and <code>&lt; 1 %</code> are the fractions of \
         the level's colour values whose enclosure is narrower than 0.05 and 0.01 (a coarse texel spans \
         more of the pattern); <code>sound</code> is checked with point samples of its own on every level.</p>\n\
         <div class=\"plots\">"
    );
    for l in p.levels {
        let name = format!("{}_mip{}.png", p.stem, l.level);
        let figures = format!(
            "level {}, {} x {}: &lt; 5 % <b>{:.1} %</b>, &lt; 1 % <b>{:.1} %</b>, sound <b>{}</b>, {} evaluations",
            l.level,
            l.size,
            l.size,
            100.0 * l.within_5,
            100.0 * l.within_1,
            l.sound.map_or("-".to_string(), |x| format!("{x:.4}")),
            l.evaluations
        );
        if exists(&name) {
            let _ = writeln!(
                h,
                "<figure><img src=\"{n}\" class=\"px\" alt=\"{n}\"><figcaption><code>{n}</code>: {figures}</figcaption></figure>",
                n = escape(&name)
            );
        } else {
            let _ = writeln!(
                h,
                "<figure class=\"missing\">missing: <code>{}</code> ({figures}).</figure>",
                escape(&name)
            );
        }
    }
    h.push_str("</div>\n<p>");
    let exr = format!("{}_mips.exr", p.stem);
    if exists(&exr) {
        let _ = write!(
            h,
            "Every level's bounds (lo / hi / mean / mean_lo / mean_hi, a mip-mapped OpenEXR): <a href=\"{n}\">{n}</a>. ",
            n = escape(&exr)
        );
    }
    let _ = writeln!(
        h,
        "Alone: <code class=\"cmd\">cargo run --release -- bake {} --mips</code> (into <code>out/</code>).</p>\n</section>",
        escape(p.shader)
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::figures::FIGURES;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("affine-gallery-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    const PNG: &[u8] = b"\x89PNG\r\n\x1a\nrest";

    fn table() -> Table {
        Table::from_markdown(
            "| fig | shader | ours < 5 % | paper < 5 % | sound |\n|---|---|---|---|---|\n\
        | 2 | screen, with illumination | 12.1 % | 91 % | 1.0000 |\n\
        | 3 | wood <noise> & rings | 28.0 % | 98 % | 1.0000 |\n",
        )
    }

    #[test]
    fn only_existing_files_are_referenced_and_missing_ones_are_named() {
        let out = scratch("refs");
        for f in [
            "screen.png",
            "screen_error.png",
            "screen_stats.json",
            "table.md",
            "wood_mip1.png",
        ] {
            std::fs::write(out.join(f), PNG).unwrap();
        }
        let level = |level: u32, size: u32| LevelStats {
            level,
            size,
            within_5: 0.5,
            within_1: 0.25,
            sound: Some(1.0),
            checked: 12,
            mean_error: 0.1,
            mean_bound_width: 0.01,
            unbounded: 0,
            evaluations: 0,
        };
        let levels = [level(0, 2), level(1, 1)];
        let bench = scratch("refs-bench");
        std::fs::write(bench.join("wood.png"), PNG).unwrap();
        std::fs::write(bench.join("not a plot.png"), PNG).unwrap();
        std::fs::write(bench.join("fake.png"), b"not a png").unwrap();
        std::fs::write(bench.join("notes.txt"), b"x").unwrap();
        let table = table();
        let g = Gallery {
            out: &out,
            size: 16,
            figures: &FIGURES[..2],
            table: &table,
            note: "Hier. = `--threshold 0.01`, *flat* mode.",
            bench: Some(&bench),
            pyramid: Some(Pyramid {
                stem: "wood",
                shader: "wood",
                levels: &levels,
            }),
        };
        let page = write_gallery(&g).unwrap();
        assert_eq!(page, out.join(INDEX));
        let html = std::fs::read_to_string(&page).unwrap();
        let refs = references(&html);
        for r in &refs {
            assert!(
                !r.contains("..") && !r.contains(':') && !r.starts_with('/'),
                "{r}"
            );
            assert!(
                out.join(r).is_file(),
                "the page names {r}, which is not in out/"
            );
        }
        for r in [
            "screen.png",
            "screen_error.png",
            "screen_stats.json",
            "table.md",
            "bench/wood.png",
            "wood_mip1.png",
        ] {
            assert!(refs.iter().any(|x| x == r), "{r} not on the page");
        }
        assert!(html.contains("level 1, 1 x 1: &lt; 5 % <b>50.0 %</b>"));
        assert!(html.contains("cargo run --release -- bake wood --mips"));
        assert_eq!(
            copy_bench_plots(&bench, &out).unwrap(),
            ["wood"],
            "only plain names with the PNG signature are copied"
        );
        for missing in [
            "screen_sphere.png",
            "wood.png",
            "wood_error.png",
            "bluemarble_section.png",
            "wood_mip0.png",
        ] {
            assert!(
                html.contains(&format!("missing: <code>{missing}</code>")),
                "{missing}"
            );
        }
        assert!(html.contains("no plot for <code>screen</code> yet"));
        assert!(html.contains(BENCH_COMMAND));
        assert!(html.contains("<code>--threshold 0.01</code>, <em>flat</em> mode."));
        // Self-contained: no script, no network, no CSS imports.
        for bad in ["<script", "http:", "https:", "@import", "url("] {
            assert!(!html.contains(bad), "{bad}");
        }
        let _ = std::fs::remove_dir_all(&out);
        let _ = std::fs::remove_dir_all(&bench);
    }

    #[test]
    fn the_table_is_the_markdown_cell_for_cell() {
        let out = scratch("table");
        let table = table();
        let g = Gallery {
            out: &out,
            size: 512,
            figures: &FIGURES[..2],
            table: &table,
            note: "",
            bench: None,
            pyramid: None,
        };
        let html = render(&g, &[]);
        assert!(!html.contains("id=\"mips\""), "no pyramid, no section");
        assert!(html.contains("<tr data-stem=\"screen\"><td data-col=\"fig\">2</td>"));
        assert!(html
            .contains("<td data-col=\"shader\">wood &lt;noise&gt; &amp; rings</td><td data-col=\"ours &lt; 5 %\">28.0 %</td><td data-col=\"paper &lt; 5 %\" class=\"paper\">98 %</td>"));
        assert!(html.contains("<th>ours &lt; 5 %</th>"));
        assert!(html.contains(&format!(
            "<code class=\"cmd\">{}</code>",
            escape(&figures_command(512, &out))
        )));
        // A table whose rows do not match the figures gets no stems.
        let g2 = Gallery {
            figures: &FIGURES[..3],
            ..g
        };
        assert!(!render(&g2, &[]).contains("data-stem=\"screen\"><td"));
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn a_variant_names_its_parameter_and_the_figures_job() {
        let out = scratch("variant");
        let variants: Vec<Figure> = FIGURES
            .iter()
            .filter(|f| f.variant.is_some())
            .copied()
            .collect();
        assert!(!variants.is_empty());
        let table = Table::default();
        let g = Gallery {
            out: &out,
            size: 64,
            figures: &variants,
            table: &table,
            note: "",
            bench: None,
            pyramid: None,
        };
        let html = render(&g, &[]);
        for fig in &variants {
            let v = fig.variant.unwrap();
            assert!(html.contains(&format!("<section id=\"fig-{}\">", fig.stem)));
            assert!(html.contains(&format!(
                "<code>{}</code> with <code>{} = {}</code> (default {})",
                fig.shader, v.param.name, v.value, v.param.default
            )));
            // No bake command (it could not set the parameter), no per-figure example.
            assert!(!html.contains(&format!("data-stem=\"{}\">cargo", fig.stem)));
            assert!(!html.contains(&format!("_{} -- 64", fig.stem)));
            assert!(html.contains(&format!("missing: <code>{}.png</code>", fig.stem)));
        }
        assert!(!html.contains("-- bake "));
        assert!(html.contains(&format!(
            "<code class=\"cmd\">{}</code>.",
            escape(&figures_command(64, &out))
        )));
        let _ = std::fs::remove_dir_all(&out);
    }

    #[test]
    fn png_width_reads_the_header() {
        let dir = scratch("png");
        let png = crate::output::Canvas::new(37, 5, [0; 3]).png().unwrap();
        std::fs::write(dir.join("a.png"), &png).unwrap();
        std::fs::write(dir.join("b.png"), b"\x89PNG\r\n\x1a\nshort").unwrap();
        assert_eq!(png_width(&dir.join("a.png")), Some(37));
        assert_eq!(png_width(&dir.join("b.png")), None);
        assert_eq!(png_width(&dir.join("none.png")), None);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn commands_and_inline_markup() {
        let out = Path::new("o");
        let (cmd, file) = figure_command(&FIGURES[1], 16, out);
        assert_eq!(
            cmd,
            "cargo run --release -- bake wood --size 16 --method cascade --out o"
        );
        assert_eq!(file, "o/wood.png");
        assert_eq!(
            figures_command(16, out),
            "cargo run --release -- figures --size 16 --out o"
        );
        assert_eq!(
            figures_command(512, Path::new("out")),
            "cargo run --release"
        );
        assert_eq!(inline("a `b` *c* d*"), "a <code>b</code> <em>c</em> d*");
        assert_eq!(inline("x < `y`"), "x &lt; <code>y</code>");
        assert_eq!(
            escape("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;"
        );
        assert_eq!(unescape(&escape("<a \"'&'\">")), "<a \"'&'\">");
        assert_eq!(
            references("<img src=\"a&amp;b.png\"> <a href=\"#x\">x</a> <a href=\"t.md\">"),
            ["a&b.png", "t.md"]
        );
    }
}
