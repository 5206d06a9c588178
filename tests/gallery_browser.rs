//! The gallery page (`out/index.html`) made by the figures command, checked as files
//! and in a real browser.
//!
//! One run of `figures --size 16` into a scratch folder (with a stand-in plot in its
//! `bench-plots/`) is shared by the tests:
//!
//! - the page names only files that exist in the output folder (no network, no
//!   script), every figure's three images, the cross-section and `table.md`, whose
//!   numbers are the stats files';
//! - the bake command the page prints beside a figure remakes that figure's images
//!   byte for byte;
//! - headless Chromium renders the page: every `<img>` loaded with the natural size
//!   of its file, the table in the DOM matches the `*_stats.json` files and the
//!   paper's numbers, and a screenshot of the whole page is saved (a copy is kept at
//!   `target/gallery-screenshot.png`).
//!
//! Chromium is looked up as `$AFFINE_CHROMIUM`, else `chromium`, `chromium-browser`,
//! `google-chrome` or `google-chrome-stable` on the `PATH` (Debian:
//! `apt-get install -y chromium`). Without one the browser test prints a line saying
//! it was skipped and passes, unless `AFFINE_REQUIRE_CHROMIUM=1` makes that a failure.

mod cli_support;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

use affine_shaders::paper::figures::FIGURES;
use affine_shaders::paper::gallery::references;
use affine_shaders::paper::table::Table;
use cli_support::{run, scratch};
use serde_json::Value;

/// The scratch folder holding `o/`, the output of `figures --size 16 --out o`.
fn baked() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = scratch("gallery");
        // A stand-in error-against-time plot in ./bench-plots, for the page to copy.
        let plots = dir.join("bench-plots");
        std::fs::create_dir_all(&plots).unwrap();
        image::RgbImage::from_pixel(40, 30, image::Rgb([200, 30, 30]))
            .save(plots.join("screen.png"))
            .unwrap();
        let (code, stdout, stderr) = run(&dir, &["figures", "--size", "16", "--out", "o"]);
        assert_eq!(code, 0, "figures failed:\n{stdout}\n{stderr}");
        assert!(
            stdout.lines().any(|l| l == "wrote o/index.html"),
            "figures did not say it wrote the page:\n{stdout}"
        );
        dir
    })
}

fn out() -> PathBuf {
    baked().join("o")
}

fn page() -> String {
    std::fs::read_to_string(out().join("index.html")).expect("o/index.html")
}

fn stats(stem: &str) -> Value {
    let text = std::fs::read_to_string(out().join(format!("{stem}_stats.json"))).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn num(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("{key} in {v}"))
}

/// A line on stderr that `cargo test`'s capture does not swallow.
fn say(line: &str) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// The cells of a table row (by column name) that come from a figure's stats file
/// and the paper, with the text the table must show for them.
fn expected_cells(stem: &str) -> Vec<(&'static str, String)> {
    let fig = FIGURES.iter().find(|f| f.stem == stem).expect("a figure");
    let s = stats(stem);
    let sound = s["sound"]
        .as_f64()
        .map_or("-".to_string(), |x| format!("{x:.4}"));
    vec![
        ("fig", fig.number.to_string()),
        ("shader", fig.remark.to_string()),
        (
            "ours < 5 %",
            format!("{:.1} %", 100.0 * num(&s, "within_5")),
        ),
        (
            "ours < 1 %",
            format!("{:.1} %", 100.0 * num(&s, "within_1")),
        ),
        ("paper < 5 %", format!("{:.0} %", 100.0 * fig.paper.0)),
        ("paper < 1 %", format!("{:.0} %", 100.0 * fig.paper.1)),
        ("sound", sound),
        ("s/texel (us)", format!("{:.1}", num(&s, "micros_per_cell"))),
    ]
}

#[test]
fn the_page_names_only_files_in_the_output_folder() {
    let html = page();
    let refs = references(&html);
    for r in &refs {
        assert!(
            !r.contains("..") && !r.contains(':') && !r.starts_with('/'),
            "not a relative path inside out/: {r}"
        );
        assert!(out().join(r).is_file(), "the page names {r}, not in out/");
    }
    let mut wanted = vec![
        "table.md".to_string(),
        "bluemarble_section.png".to_string(),
        "bench/screen.png".to_string(),
    ];
    for fig in FIGURES {
        for suffix in ["_error.png", ".png", "_sphere.png", "_stats.json"] {
            wanted.push(format!("{}{suffix}", fig.stem));
        }
    }
    for w in &wanted {
        assert!(refs.contains(w), "the page does not show {w}");
    }
    for bad in ["<script", "http:", "https:", "@import", "url("] {
        assert!(!html.contains(bad), "the page is not self-contained: {bad}");
    }
    // table.md (the same table as the page's) holds the stats files' numbers.
    let table = Table::from_markdown(&std::fs::read_to_string(out().join("table.md")).unwrap());
    assert_eq!(table.rows.len(), FIGURES.len());
    for (fig, row) in FIGURES.iter().zip(&table.rows) {
        for (col, want) in expected_cells(fig.stem) {
            let k = table.column(col).expect(col);
            assert_eq!(row[k], want, "table.md, {} column {col}", fig.stem);
        }
    }
}

/// The command the page prints beside a figure (`data-stem`), unescaped.
fn page_command(html: &str, stem: &str) -> String {
    let tag = format!("<code class=\"cmd\" data-stem=\"{stem}\">");
    let start = html
        .find(&tag)
        .unwrap_or_else(|| panic!("no command for {stem}"))
        + tag.len();
    let end = start + html[start..].find("</code>").unwrap();
    html[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

#[test]
fn the_printed_bake_commands_remake_the_figures() {
    let html = page();
    for stem in ["screen", "bluemarble_2x"] {
        let cmd = page_command(&html, stem);
        let args = cmd
            .strip_prefix("cargo run --release -- ")
            .unwrap_or_else(|| panic!("not a cargo run command: {cmd}"));
        let mut args: Vec<String> = args.split_whitespace().map(str::to_string).collect();
        let k = args.iter().position(|a| a == "--out").expect("--out") + 1;
        let remade = Path::new("remake").join(&args[k]);
        args[k] = remade.display().to_string();
        let shader = args[1].clone();
        let argv: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, stdout, stderr) = run(baked(), &argv);
        assert_eq!(code, 0, "{cmd}:\n{stdout}\n{stderr}");
        for (suffix, theirs) in [
            ("_error.png", "_error.png"),
            (".png", ".png"),
            ("_sphere.png", "_sphere.png"),
            ("_bounds.exr", "_bounds.exr"),
        ] {
            let a = std::fs::read(out().join(format!("{stem}{suffix}"))).unwrap();
            let b = std::fs::read(baked().join(&remade).join(format!("{shader}{theirs}")))
                .unwrap_or_else(|e| panic!("{cmd} did not write {shader}{theirs}: {e}"));
            assert!(a == b, "{cmd} does not remake {stem}{suffix}");
        }
        let text =
            std::fs::read_to_string(baked().join(&remade).join(format!("{shader}_stats.json")))
                .unwrap();
        let theirs: Value = serde_json::from_str(&text).unwrap();
        let ours = stats(stem);
        for key in [
            "within_5",
            "within_1",
            "sound",
            "evaluations",
            "rate",
            "size",
        ] {
            assert_eq!(ours[key], theirs[key], "{cmd}: {key}");
        }
    }
}

/// The browser to use, if any: `$AFFINE_CHROMIUM` or the first of the usual names
/// that runs.
fn chromium() -> Option<PathBuf> {
    let mut names: Vec<PathBuf> = Vec::new();
    if let Some(p) = std::env::var_os("AFFINE_CHROMIUM") {
        names.push(PathBuf::from(p));
    }
    for n in [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ] {
        names.push(PathBuf::from(n));
    }
    names.into_iter().find(|n| {
        Command::new(n)
            .arg("--version")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
    })
}

/// Runs headless Chromium with `args` then `url`; returns its stdout. Fails after
/// two minutes.
fn headless(browser: &Path, profile: &Path, args: &[String], url: &str) -> String {
    let mut child = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--no-first-run",
            "--force-device-scale-factor=1",
            "--allow-file-access-from-files",
            "--virtual-time-budget=30000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(url)
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("chromium starts");
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = std::io::Read::read_to_string(&mut stdout, &mut s);
        s
    });
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "chromium {args:?} exited with {status}");
            break;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            panic!("chromium {args:?} did not finish within two minutes");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    reader.join().unwrap()
}

/// Collects, once the page and every image have loaded, each image's natural size
/// and the statistics table's cells (by column), and writes them as JSON into a
/// `<pre id="check">` that `--dump-dom` prints.
const CHECK_SCRIPT: &str = r#"<script>
window.addEventListener('load', function () {
  var r = { images: [], header: [], rows: [], height: 0 };
  for (var i = 0; i < document.images.length; i++) {
    var im = document.images[i];
    r.images.push({ src: im.getAttribute('src'), w: im.naturalWidth, h: im.naturalHeight, complete: im.complete });
  }
  var table = document.querySelector('table#stats');
  if (table) {
    table.querySelectorAll('thead th').forEach(function (th) { r.header.push(th.textContent); });
    table.querySelectorAll('tbody tr').forEach(function (tr) {
      var row = { stem: tr.dataset.stem || null, cells: {} };
      for (var k = 0; k < tr.cells.length; k++) { row.cells[r.header[k]] = tr.cells[k].textContent; }
      r.rows.push(row);
    });
  }
  r.height = Math.max(document.documentElement.scrollHeight, document.body.scrollHeight);
  var pre = document.createElement('pre');
  pre.id = 'check';
  pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
});
</script>
"#;

/// The browser window's width, in CSS pixels (= screenshot pixels).
const WIDTH: u32 = 1280;

#[test]
fn the_page_renders_in_headless_chromium() {
    let Some(browser) = chromium() else {
        let msg =
            "no Chromium found (set AFFINE_CHROMIUM, or on Debian `apt-get install -y chromium`)";
        if std::env::var("AFFINE_REQUIRE_CHROMIUM").is_ok_and(|v| v == "1") {
            panic!("gallery browser test: {msg}, and AFFINE_REQUIRE_CHROMIUM=1 demands it");
        }
        say(&format!(
            "gallery browser test SKIPPED: {msg}; AFFINE_REQUIRE_CHROMIUM=1 makes this a failure"
        ));
        return;
    };
    let html = page();
    let dir = baked();
    // A copy of the page with the check script, beside it so the same relative paths
    // resolve; the page itself has no script.
    let body_end = html.rfind("</body>").expect("</body>");
    let checked = format!("{}{CHECK_SCRIPT}{}", &html[..body_end], &html[body_end..]);
    std::fs::write(out().join("check.html"), checked).unwrap();
    let url = |name: &str| format!("file://{}", out().join(name).display());
    let dom = headless(
        &browser,
        &dir.join("profile"),
        // The width of the screenshot below, so the measured height is the page's there.
        &[
            "--dump-dom".to_string(),
            format!("--window-size={WIDTH},800"),
        ],
        &url("check.html"),
    );
    std::fs::remove_file(out().join("check.html")).unwrap();
    let start = dom
        .find("<pre id=\"check\">")
        .unwrap_or_else(|| panic!("the check script left no result; the DOM:\n{dom}"))
        + "<pre id=\"check\">".len();
    let end = start + dom[start..].find("</pre>").unwrap();
    let json = dom[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&nbsp;", "\u{a0}")
        .replace("&amp;", "&");
    let r: Value = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{e}: {json}"));

    // Every image loaded, with the natural size of its file.
    let images = r["images"].as_array().unwrap();
    assert_eq!(images.len(), html.matches("<img ").count());
    // Three per figure, the cross-section, a figure's mip pyramid level by level,
    // and the plots copied into o/bench/.
    let plots = std::fs::read_dir(out().join("bench")).map_or(0, |d| d.count());
    let levels: usize = FIGURES
        .iter()
        .filter_map(|f| stats(f.stem)["levels"].as_array().map(Vec::len))
        .sum();
    assert!(levels > 0, "wood's pyramid at 16 x 16");
    assert_eq!(images.len(), 3 * FIGURES.len() + 1 + levels + plots);
    for im in images {
        let src = im["src"].as_str().unwrap();
        let (w, h) = image::image_dimensions(out().join(src)).expect(src);
        assert_eq!(im["complete"], true, "{src} did not finish loading");
        assert_eq!(
            (im["w"].as_u64(), im["h"].as_u64()),
            (Some(w as u64), Some(h as u64)),
            "{src}: the browser's natural size against the file's (0 = broken image)"
        );
    }

    // The table in the DOM: one row per figure, the stats files' and the paper's numbers.
    let rows = r["rows"].as_array().unwrap();
    assert_eq!(rows.len(), FIGURES.len());
    for (fig, row) in FIGURES.iter().zip(rows) {
        assert_eq!(row["stem"], fig.stem);
        for (col, want) in expected_cells(fig.stem) {
            assert_eq!(
                row["cells"][col].as_str(),
                Some(want.as_str()),
                "{} column {col}",
                fig.stem
            );
        }
    }

    // A screenshot of the whole page.
    let height = r["height"].as_u64().unwrap().clamp(600, 16000);
    let shot = dir.join("gallery-screenshot.png");
    let _ = std::fs::remove_file(&shot);
    headless(
        &browser,
        &dir.join("profile"),
        &[
            format!("--screenshot={}", shot.display()),
            format!("--window-size={WIDTH},{height}"),
        ],
        &url("index.html"),
    );
    let img = image::open(&shot).expect("the screenshot").to_rgb8();
    assert_eq!(
        (img.width() as u64, img.height() as u64),
        (WIDTH as u64, height)
    );
    let mut colours: Vec<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(
        colours.len() > 100,
        "a blank screenshot? {} colours",
        colours.len()
    );
    // The whole page is in it: the last rows are the page's background (main's
    // bottom padding below the footer), not cut-off content.
    let background = image::Rgb([0xf6, 0xf6, 0xf3]);
    for y in img.height() - 16..img.height() {
        for x in 0..img.width() {
            assert_eq!(
                *img.get_pixel(x, y),
                background,
                "the screenshot ends inside the page, at ({x}, {y})"
            );
        }
    }
    // Keep a copy in the target folder (the test binary is target/PROFILE/deps/NAME).
    let exe = std::env::current_exe().unwrap();
    if let Some(target) = exe.parent().and_then(Path::parent).and_then(Path::parent) {
        let keep = target.join("gallery-screenshot.png");
        std::fs::copy(&shot, &keep).unwrap();
        say(&format!("gallery screenshot: {}", keep.display()));
    }
}
