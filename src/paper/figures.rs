//! The paper's figures: what each bakes, the paper's numbers, and the figure 5 plot.
//!
//! Every figure is baked on [`Scene::default`] with the affine method at 512 x 512
//! (flat mode: every texel evaluated, so the statistics are the per-texel range
//! sizes the paper reports). Figure 4 is baked at 1x and at 2x rate (each texel
//! split into 2 x 2 sample cells, the statistics over the sample cells); figure 5
//! is the blue-marble cross-section plot ([`section_plot`]).
//!
//! After the paper's six baked figures come the *paper-scale variants*: where the
//! paper's numbers lie above our sampled floor (no sound enclosure can reach them
//! on our scene), the figure again with one parameter of its shader set to the
//! value nearest the default at which the floor reaches both of the paper's
//! numbers ([`Figure::variant`], chosen from the sweeps of
//! [`crate::paper::sensitivity`]). A variant is baked like a figure (flat, the
//! default method; no hierarchical bake) and gets its own row and files.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use affine_core::{affine::Affine, Interval};
use shaders_stdlib::shaders::find;
use shaders_stdlib::DynShader;

use crate::bake::floor::{sampled_floor, Floor};
use crate::bake::mips::pyramid_size_ok;
use crate::bake::{bake_sharing, Bake, BakeOptions, Method};
use crate::output::{write_atomic, write_named, Canvas};
use crate::paper::gallery::{write_gallery, Gallery, Pyramid};
use crate::paper::sensitivity::{Param, ERODED_SCALE, SCREEN_FREQUENCY, WOOD_RINGSCALE};
use crate::paper::table::Table;
use crate::Scene;

/// One baked figure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure {
    /// The paper's figure number.
    pub number: u32,
    /// The stem of the output files (`out/STEM.png`, ...).
    pub stem: &'static str,
    /// The shader's registry name.
    pub shader: &'static str,
    /// Sample cells per texel side.
    pub rate: u32,
    /// The paper's `(< 5 %, < 1 %)` fractions.
    pub paper: (f64, f64),
    /// What the figure shows.
    pub remark: &'static str,
    /// Whether its bake also builds the mip pyramid (at power-of-two sizes; the
    /// gallery shows it level by level).
    pub mips: bool,
    /// A paper-scale variant's parameter: the registry's shader with this one
    /// parameter set (`None`: the shader with its defaults, the paper's figures).
    pub variant: Option<Variant>,
}

/// A paper-scale variant: the figure's shader with `param` set to `value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variant {
    /// The parameter (its shader is the figure's).
    pub param: Param,
    /// Its value.
    pub value: f32,
}

impl Figure {
    /// The shader the figure bakes: the registry's with its defaults, or with the
    /// variant's parameter set.
    pub fn make_shader(&self) -> std::io::Result<Box<dyn DynShader>> {
        let entry = find(self.shader).ok_or_else(|| {
            std::io::Error::other(format!("the registry has no shader '{}'", self.shader))
        })?;
        Ok(match self.variant {
            Some(v) => (v.param.with)(v.value),
            None => (entry.make)(),
        })
    }
}

/// Screen's frequency at paper scale: the value nearest the default (20) whose
/// floor reaches the paper's 91 % / 90 %. `cargo run --release --example
/// floor_sensitivity` at 512^2 (BENCHMARKS.md, "The floor's sensitivity"): floor
/// 95.1 / 90.5 % at 11.25 (0.5625x); 94.7 / 89.7 % at 12.5, 92.0 / 85.3 % at 20.
pub const SCREEN_PAPER_FREQUENCY: f32 = 11.25;

/// Wood's ringscale at paper scale: the value nearest the default (10) whose
/// floor reaches the paper's 98 % / 93 %. The same sweep: 100.0 / 94.5 % at 2.5
/// (0.25x, the sweep's lowest); from 3.125 to 4.375 the 1 % floor is 92.4 to
/// 92.8 %, 87.0 % at 10.
pub const WOOD_PAPER_RINGSCALE: f32 = 2.5;

/// Eroded's first noise size at paper scale: the value nearest the default (4)
/// whose floor reaches the paper's 77 % / 53 %. The same sweep: 81.0 / 56.2 % at 5
/// (1.25x); 72.9 / 44.1 % at 4, and at most 67.2 / 41.9 % from 1 to 3.75. A larger
/// first size makes the magnitude (a sum of `noise / size`, cubed) smaller, so
/// more of the sphere is eaten away (transparent, black, no variation): the floor
/// rises with the noise's frequency here, not against it.
pub const ERODED_PAPER_SCALE: f32 = 5.0;

/// The baked figures of the paper (figure 5 is the plot, [`section_plot`]), then
/// the paper-scale variants of those whose floor lies below the paper's numbers
/// (screen, wood, eroded; bump has none: the floor of the unbumped sphere in its
/// light, 99.4 / 92.6 %, is already below the paper's 94 % at 1 %).
pub const FIGURES: [Figure; 9] = [
    Figure {
        number: 2,
        stem: "screen",
        shader: "screen",
        rate: 1,
        paper: (0.91, 0.90),
        remark: "screen, with illumination",
        mips: false,
        variant: None,
    },
    Figure {
        number: 3,
        stem: "wood",
        shader: "wood",
        rate: 1,
        paper: (0.98, 0.93),
        remark: "wood (noise at fixed frequency)",
        mips: true,
        variant: None,
    },
    Figure {
        number: 4,
        stem: "bluemarble",
        shader: "bluemarble",
        rate: 1,
        paper: (0.81, 0.59),
        remark: "blue marble (turbulence)",
        mips: false,
        variant: None,
    },
    Figure {
        number: 4,
        stem: "bluemarble_2x",
        shader: "bluemarble",
        rate: 2,
        paper: (0.92, 0.82),
        remark: "blue marble, twice the rate",
        mips: false,
        variant: None,
    },
    Figure {
        number: 6,
        stem: "bump",
        shader: "bump",
        rate: 1,
        paper: (0.98, 0.94),
        remark: "sine-wave bump (calculatenormal)",
        mips: false,
        variant: None,
    },
    Figure {
        number: 7,
        stem: "eroded",
        shader: "eroded",
        rate: 1,
        paper: (0.77, 0.53),
        remark: "eroded (noise + derivatives)",
        mips: false,
        variant: None,
    },
    Figure {
        number: 2,
        stem: "screen_paper",
        shader: "screen",
        rate: 1,
        paper: (0.91, 0.90),
        remark: "screen at frequency 11.25 (paper scale)",
        mips: false,
        variant: Some(Variant {
            param: SCREEN_FREQUENCY,
            value: SCREEN_PAPER_FREQUENCY,
        }),
    },
    Figure {
        number: 3,
        stem: "wood_paper",
        shader: "wood",
        rate: 1,
        paper: (0.98, 0.93),
        remark: "wood at ringscale 2.5 (paper scale)",
        mips: false,
        variant: Some(Variant {
            param: WOOD_RINGSCALE,
            value: WOOD_PAPER_RINGSCALE,
        }),
    },
    Figure {
        number: 7,
        stem: "eroded_paper",
        shader: "eroded",
        rate: 1,
        paper: (0.77, 0.53),
        remark: "eroded at scale 5 (paper scale)",
        mips: false,
        variant: Some(Variant {
            param: ERODED_SCALE,
            value: ERODED_PAPER_SCALE,
        }),
    },
];

/// The options of a figure's bake at `size` (with its mip pyramid where the
/// figure has one and `size` is a power of two).
pub fn figure_options(fig: &Figure, size: u32, progress: bool) -> BakeOptions {
    BakeOptions {
        size,
        method: Method::Cascade,
        rate: fig.rate,
        progress,
        mips: fig.mips && pyramid_size_ok(size),
        ..BakeOptions::default()
    }
}

/// A figure's bakes ([`bake_figure`]).
#[derive(Clone, Debug)]
pub struct FigureBakes {
    /// The flat bake, whose files are written.
    pub flat: Bake,
    /// The hierarchical bake, if asked for.
    pub hier: Option<Bake>,
    /// The refined bake, if asked for.
    pub refined: Option<Bake>,
    /// The files written.
    pub files: Vec<PathBuf>,
}

/// Bakes `fig` at `size` and writes its five files into `out`; with
/// `Some(threshold)` also bakes it hierarchically (nothing written) to count the
/// evaluations hierarchical mode saves, and with `refine > 1` with sub-texel
/// refinement down to `refine x refine` sub-cells per texel (nothing written, no
/// soundness check: the refined cells are checked by the test suites). The later
/// bakes take what they share with the flat one from it ([`bake_sharing`]).
pub fn bake_figure(
    scene: &Scene,
    fig: &Figure,
    size: u32,
    out: &Path,
    threshold: Option<f64>,
    refine: u32,
    progress: bool,
) -> std::io::Result<FigureBakes> {
    let shader = fig.make_shader()?;
    let options = figure_options(fig, size, progress);
    let later = |o: BakeOptions| BakeOptions {
        check_samples: 0,
        mips: false,
        ..o
    };
    let hier = threshold.map(|e| {
        later(BakeOptions {
            threshold: Some(e),
            ..options.clone()
        })
    });
    let refined = (refine > 1).then(|| {
        later(BakeOptions {
            refine,
            ..options.clone()
        })
    });
    let then: Vec<BakeOptions> = hier.iter().chain(&refined).cloned().collect();
    let (flat, mut bakes) = bake_sharing(scene, shader.as_ref(), &options, &then);
    // `bakes` is in `then`'s order, the refined bake (if asked for) last.
    let refined = refined.and(bakes.pop());
    let hier = hier.and(bakes.pop());
    let files = write_named(scene, &flat, out, fig.stem)?;
    Ok(FigureBakes {
        flat,
        hier,
        refined,
        files,
    })
}

/// The texture size an example was given as its first argument: 512 when none,
/// else a whole number from 1 to [`MAX_SIZE`](crate::bake::MAX_SIZE).
pub fn size_argument(arg: Option<String>) -> Result<u32, String> {
    let Some(a) = arg else { return Ok(512) };
    match a.parse::<u32>() {
        Ok(n) if (1..=crate::bake::MAX_SIZE).contains(&n) => Ok(n),
        _ => Err(format!(
            "the size must be a whole number from 1 to {}, not '{a}'",
            crate::bake::MAX_SIZE
        )),
    }
}

/// The main of the per-figure examples (`examples/fig*.rs`), given the arguments
/// after the program name: bakes `FIGURES[index]` at the size given as the first
/// argument (default 512) into `out/`, prints the files, its within_5 / within_1
/// beside the paper's, and the evaluations hierarchical mode (threshold 0.01) would
/// need. A bad size is one line and exit code 2, an I/O error exit code 1.
pub fn run_example(index: usize, mut args: impl Iterator<Item = String>) -> ExitCode {
    let size = match size_argument(args.next()) {
        Ok(n) => n,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let fig = FIGURES[index];
    let FigureBakes {
        flat, hier, files, ..
    } = match bake_figure(
        &Scene::default(),
        &fig,
        size,
        Path::new("out"),
        Some(0.01),
        1,
        true,
    ) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    for f in files {
        println!("wrote {}", f.display());
    }
    let s = &flat.stats;
    println!(
        "figure {} ({}) at {size}x{size}: within_5 {:.3} (paper {:.2}), within_1 {:.3} (paper {:.2}), sound {:?}",
        fig.number, fig.remark, s.within_5, fig.paper.0, s.within_1, fig.paper.1, s.sound
    );
    if let Some(h) = hier {
        println!(
            "hierarchical (threshold 0.01): {} evaluations instead of the flat bake's {}",
            h.stats.evaluations, s.evaluations
        );
    }
    ExitCode::SUCCESS
}

/// The folder, relative to the current one, that holds the error-against-time plots
/// the gallery shows (`cargo bench --bench compare` writes them).
pub const BENCH_PLOTS: &str = "bench-plots";

/// The main job: every figure at `size` into `out` (with sub-texel refinement
/// beside the default bake when `refine > 1`), the figure 5 plot, `table.md` and
/// the gallery page; prints the files and the table as it goes. Returns the page's
/// path. The caller validates `size`, `refine` and `out` (the command line does).
pub fn run_all(out: &Path, size: u32, refine: u32) -> std::io::Result<PathBuf> {
    let scene = Scene::default();
    let start = Instant::now();
    let mut rows = Vec::new();
    for fig in FIGURES {
        eprintln!(
            "figure {}: {} at {size}x{size}, rate {}",
            fig.number, fig.stem, fig.rate
        );
        // The paper-scale variants are compared on their flat bakes only.
        let threshold = fig.variant.is_none().then_some(0.01);
        let FigureBakes {
            flat,
            hier,
            refined,
            files,
        } = bake_figure(&scene, &fig, size, out, threshold, refine, true)?;
        for f in files {
            println!("wrote {}", f.display());
        }
        let floor = figure_floor(&scene, &fig, &flat)?;
        rows.push(Row {
            fig,
            flat,
            hier,
            refined,
            floor,
        });
    }
    eprintln!("figure 5: the blue-marble cross-section");
    let (files, w1, w2) = section_plot(&scene, size, out)?;
    for f in files {
        println!("wrote {}", f.display());
    }
    let t = table(&rows);
    let note = format!(
        "The default method (cascade: raa, then affine where it can still pass), flat mode, {size}x{size} texels on the figures' sphere; sound = fraction of f64 point samples inside their texel's range.\n\
         Floor = the fraction whose *sampled* variation (a {g}x{g} f64 grid in each of {c} random cells) is below the limit: \
         no sound enclosure can do better (ARCHITECTURE.md, \"The sampled floor\").\n\
         Ours / floor = our fractions below 5 % and 1 % over the floor's, on the floor's cells.\n\
         Hier. = hierarchical mode at threshold 0.01 from 16x16-texel cells (its evaluations against the flat bake's, every stage counted; not made for the paper-scale variants).\n\
         Paper scale = the figure with one parameter of its shader set to the value nearest the default whose floor reaches both of the paper's numbers at 512x512 (BENCHMARKS.md, \"The floor's sensitivity\"); bump has none (the unbumped sphere's floor is below the paper's 1 %).{refined_note}\n\
         Figure 5 ({}): mean enclosure width of Ci.b along u in [0, 0.25] at v = 0.3: {w1:.4} at 1x rate, {w2:.4} at 2x.\n\
         Total {:.1} s.\n",
        out.join("bluemarble_section.png").display(),
        start.elapsed().as_secs_f64(),
        g = FLOOR_GRID,
        c = FLOOR_CELLS,
        refined_note = if refine > 1 {
            format!("\nRefined = the same bakes with sub-texel refinement: a texel above 0.01 split into 2x2 parts with its own du, dv, again while they miss it, down to {refine}x{refine} (evaluations include the sub-cells'; BakeOptions::refine). The refined bakes take each cell's cascade from the default bake's (bake_sharing), so their time is what the refinement adds to it.")
        } else {
            String::new()
        },
    );
    let md = t.markdown();
    println!("\n{md}\n{note}");
    write_atomic(&out.join("table.md"), format!("{md}\n{note}").as_bytes())?;
    // The gallery page: the same table, every figure's images side by side, and the
    // error-against-time plots of `bench-plots/` in the current folder (the
    // repository's root, where the README runs this; elsewhere the page names the
    // command that makes them).
    let figs: Vec<_> = rows.iter().map(|r| r.fig).collect();
    let pyramid = rows.iter().find_map(|r| {
        r.flat.stats.levels.as_deref().map(|levels| Pyramid {
            stem: r.fig.stem,
            shader: r.fig.shader,
            levels,
        })
    });
    write_gallery(&Gallery {
        out,
        size,
        figures: &figs,
        table: &t,
        note: &note,
        bench: Some(Path::new(BENCH_PLOTS)),
        pyramid,
    })
}

/// One enclosure of the cross-section: `u` range and the channel's bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SectionCell {
    /// The cell's `u` range.
    pub u: [f64; 2],
    /// The enclosure of the plotted channel over the cell.
    pub bounds: Interval,
}

/// The blue-marble cross-section of figure 5: `u` in `[u0, u1]` at `v = v`, the
/// blue channel of `Ci`: `(true curve as (u, value) f64 samples, affine enclosures
/// of cells of one texel, of half a texel)`, with `du = dv = 1/size`.
pub fn section(
    scene: &Scene,
    shader: &dyn shaders_stdlib::DynShader,
    size: u32,
    [u0, u1]: [f64; 2],
    v: f64,
) -> (Vec<(f64, f64)>, Vec<SectionCell>, Vec<SectionCell>) {
    let du = 1.0 / size as f32;
    let cells = |rate: u32| -> Vec<SectionCell> {
        let m = size * rate;
        let (k0, k1) = (
            (u0 * m as f64).floor() as u32,
            (u1 * m as f64).ceil() as u32,
        );
        (k0..k1)
            .map(|k| {
                let u = [k as f64 / m as f64, (k + 1) as f64 / m as f64];
                let uu = Affine::from_range(u[0], u[1]);
                let vv = Affine::from_range(v, v);
                let r = scene.shade_dyn(shader, &uu, &vv, du, du);
                SectionCell {
                    u,
                    bounds: r.ci.b.bounds(),
                }
            })
            .collect()
    };
    let n = 8 * size as usize;
    let curve = (0..=n)
        .map(|k| {
            let u = u0 + (u1 - u0) * k as f64 / n as f64;
            (u, scene.shade_dyn::<f64>(shader, &u, &v, du, du).ci.b)
        })
        .collect();
    (curve, cells(1), cells(2))
}

/// Draws figure 5: the true curve (black) inside the enclosures at 1x rate (orange)
/// and 2x rate (blue), `u` across, the blue channel up. Enclosures beyond the
/// plotted range are clipped at its edges.
pub fn section_canvas(
    curve: &[(f64, f64)],
    one: &[SectionCell],
    two: &[SectionCell],
    [u0, u1]: [f64; 2],
    v: f64,
) -> Canvas {
    let (w, h) = (1024i64, 560i64);
    let (left, right, top, bottom) = (64i64, 16i64, 48i64, 40i64);
    let (pw, ph) = (w - left - right, h - top - bottom);
    let (cmin, cmax) = curve
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let span = (cmax - cmin).max(1e-3);
    let (ylo, yhi) = (cmin - 0.6 * span, cmax + 0.6 * span);
    let x_of = |u: f64| left as f64 + (u - u0) / (u1 - u0) * pw as f64;
    let y_of = |y: f64| top as f64 + (yhi - y.clamp(ylo, yhi)) / (yhi - ylo) * ph as f64;
    let mut c = Canvas::new(w as u32, h as u32, [255; 3]);
    let boxes = |cells: &[SectionCell], col: [u8; 3], c: &mut Canvas| {
        for s in cells {
            let (xa, xb) = (x_of(s.u[0].max(u0)), x_of(s.u[1].min(u1)));
            let (ya, yb) = (y_of(s.bounds.hi()), y_of(s.bounds.lo()));
            c.fill(
                xa.round() as i64,
                ya.round() as i64,
                ((xb - xa).round() as i64).max(1),
                ((yb - ya).round() as i64).max(1),
                col,
            );
        }
    };
    boxes(one, [250, 200, 150], &mut c);
    boxes(two, [140, 180, 240], &mut c);
    for p in curve.windows(2) {
        c.line(
            x_of(p[0].0),
            y_of(p[0].1),
            x_of(p[1].0),
            y_of(p[1].1),
            [0; 3],
        );
    }
    // Axes, ticks and labels.
    let ink = [0u8; 3];
    c.line(
        left as f64,
        (top + ph) as f64,
        (left + pw) as f64,
        (top + ph) as f64,
        ink,
    );
    c.line(left as f64, top as f64, left as f64, (top + ph) as f64, ink);
    for k in 0..=5 {
        let u = u0 + (u1 - u0) * k as f64 / 5.0;
        let x = x_of(u);
        c.line(x, (top + ph) as f64, x, (top + ph + 5) as f64, ink);
        c.text(x as i64 - 16, top + ph + 10, &format!("{u:.3}"), 1, ink);
    }
    for k in 0..=4 {
        let y = ylo + (yhi - ylo) * k as f64 / 4.0;
        let py = y_of(y);
        c.line((left - 5) as f64, py, left as f64, py, ink);
        c.text(2, py as i64 - 4, &format!("{y:.3}"), 1, ink);
    }
    c.text(
        left,
        8,
        &format!("figure 5: blue marble Ci.b along u at v = {v}: true curve (black),"),
        1,
        ink,
    );
    c.fill(left, 24, 16, 8, [250, 200, 150]);
    c.text(left + 20, 24, "affine enclosures at 1x rate", 1, ink);
    c.fill(left + 300, 24, 16, 8, [140, 180, 240]);
    c.text(left + 320, 24, "at 2x rate", 1, ink);
    c.text(left + pw / 2 - 8, h - 14, "u", 1, ink);
    c
}

/// Figure 5 into `out`: `bluemarble_section.png` and `bluemarble_section.csv`
/// (every enclosure and the sampled curve). Returns the files and the mean
/// enclosure widths at 1x and 2x.
pub fn section_plot(
    scene: &Scene,
    size: u32,
    out: &Path,
) -> std::io::Result<(Vec<PathBuf>, f64, f64)> {
    let entry = find("bluemarble")
        .ok_or_else(|| std::io::Error::other("the registry has no shader 'bluemarble'"))?;
    let shader = (entry.make)();
    let (range, v) = ([0.0, 0.25], 0.3);
    let (curve, one, two) = section(scene, shader.as_ref(), size, range, v);
    let png = section_canvas(&curve, &one, &two, range, v).png()?;
    let mut csv = String::from("kind,u0,u1,lo,hi\n");
    for (kind, cells) in [("1x", &one), ("2x", &two)] {
        for s in cells.iter() {
            csv += &format!(
                "{kind},{},{},{},{}\n",
                s.u[0],
                s.u[1],
                s.bounds.lo(),
                s.bounds.hi()
            );
        }
    }
    for (u, y) in &curve {
        csv += &format!("curve,{u},{u},{y},{y}\n");
    }
    std::fs::create_dir_all(out)?;
    let files = vec![
        write_atomic(&out.join("bluemarble_section.png"), &png)?,
        write_atomic(&out.join("bluemarble_section.csv"), csv.as_bytes())?,
    ];
    let mean = |c: &[SectionCell]| c.iter().map(|s| s.bounds.width()).sum::<f64>() / c.len() as f64;
    Ok((files, mean(&one), mean(&two)))
}

/// Cells sampled for a figure's [`Floor`], and the grid side per cell.
pub const FLOOR_CELLS: u32 = 1024;
/// Points per side of each floor cell's sampling grid.
pub const FLOOR_GRID: u32 = 9;

/// The sampled floor of a figure's flat bake ([`sampled_floor`] of the figure's
/// shader, its variant's where it has one, on [`FLOOR_CELLS`] cells, a
/// [`FLOOR_GRID`]-point grid per side).
pub fn figure_floor(scene: &Scene, fig: &Figure, flat: &Bake) -> std::io::Result<Floor> {
    let shader = fig.make_shader()?;
    Ok(sampled_floor(
        scene,
        shader.as_ref(),
        flat,
        FLOOR_CELLS,
        FLOOR_GRID,
    ))
}

/// One row of the figures table: the figure, its flat bake, its hierarchical bake
/// (for the evaluations saved) and its sampled floor.
#[derive(Clone, Debug)]
pub struct Row {
    /// The figure.
    pub fig: Figure,
    /// The flat bake (the statistics).
    pub flat: Bake,
    /// The hierarchical bake at the figures' threshold, if made.
    pub hier: Option<Bake>,
    /// The bake with sub-texel refinement, if made ([`bake_figure`]).
    pub refined: Option<Bake>,
    /// The sampled floor of the flat bake.
    pub floor: Floor,
}

/// The stats table of the figures beside the paper's numbers and the sampled
/// floor (the best any sound method can reach, estimated on sampled cells); its
/// Markdown is `table.md`, its HTML the gallery's.
pub fn table(rows: &[Row]) -> Table {
    let refined = rows.iter().any(|r| r.refined.is_some());
    let mut header: Vec<String> = [
        "fig",
        "shader",
        "ours < 5 %",
        "ours < 1 %",
        "paper < 5 %",
        "paper < 1 %",
        "floor < 5 %",
        "floor < 1 %",
        "ours / floor",
        "sound",
        "s/texel (us)",
        "hier. evaluations (saved)",
    ]
    .map(String::from)
    .to_vec();
    if refined {
        header.extend(
            [
                "refined < 5 %",
                "refined < 1 %",
                "refined evaluations",
                "refinement s/texel (us, beyond the default)",
            ]
            .map(String::from),
        );
    }
    let percent = |x: f64| format!("{:.1} %", 100.0 * x);
    // Ours against the floor on the floor's own cells (both fractions there).
    let ratio = |ours: f64, floor: f64| {
        if floor > 0.0 {
            format!("{:.2}", ours / floor)
        } else {
            "-".to_string()
        }
    };
    let body = rows
        .iter()
        .map(|row| {
            let (fig, st, floor) = (&row.fig, &row.flat.stats, &row.floor);
            // Against the flat bake's own evaluations: a cascade's flat bake
            // evaluates some cells more than once (its sparse and interval
            // stages), which `flat_evaluations` (one per cell) does not count.
            let hier = row.hier.as_ref().map_or("-".to_string(), |h| {
                let flat = st.evaluations.max(1);
                let saved = 1.0 - h.stats.evaluations as f64 / flat as f64;
                format!(
                    "{} of {} ({:.1} %)",
                    h.stats.evaluations,
                    flat,
                    100.0 * saved
                )
            });
            let mut cells = vec![
                fig.number.to_string(),
                fig.remark.to_string(),
                percent(st.within_5),
                percent(st.within_1),
                format!("{:.0} %", 100.0 * fig.paper.0),
                format!("{:.0} %", 100.0 * fig.paper.1),
                percent(floor.floor_5),
                percent(floor.floor_1),
                format!(
                    "{} / {}",
                    ratio(floor.ours_5, floor.floor_5),
                    ratio(floor.ours_1, floor.floor_1)
                ),
                st.sound.map_or("-".to_string(), |x| format!("{x:.4}")),
                format!("{:.1}", st.micros_per_cell),
                hier,
            ];
            if refined {
                match &row.refined {
                    Some(r) => {
                        let rs = &r.stats;
                        cells.extend([
                            percent(rs.within_5),
                            percent(rs.within_1),
                            format!("{} ({} sub-cells)", rs.evaluations, rs.refine_evaluations),
                            format!("{:.1}", rs.micros_per_cell),
                        ]);
                    }
                    None => cells.extend(["-"; 4].map(String::from)),
                }
            }
            cells
        })
        .collect();
    Table { header, rows: body }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bake::bake;
    use crate::paper::sensitivity::PARAMS;

    #[test]
    fn the_variants_follow_their_figures() {
        let originals: Vec<&Figure> = FIGURES.iter().filter(|f| f.variant.is_none()).collect();
        assert_eq!(
            originals.len(),
            6,
            "the paper's six baked figures come first"
        );
        assert!(FIGURES[..6].iter().all(|f| f.variant.is_none()));
        let mut stems: Vec<&str> = FIGURES.iter().map(|f| f.stem).collect();
        stems.sort_unstable();
        stems.dedup();
        assert_eq!(stems.len(), FIGURES.len(), "every stem is its own");
        for fig in FIGURES.iter().filter(|f| f.variant.is_some()) {
            let v = fig.variant.unwrap();
            let of = originals
                .iter()
                .find(|o| o.stem == v.param.figure)
                .expect("the variant's figure");
            assert_eq!(
                (fig.number, fig.shader, fig.rate, fig.paper),
                (of.number, of.shader, of.rate, of.paper),
                "{}",
                fig.stem
            );
            assert_eq!(v.param.shader, fig.shader);
            assert!(PARAMS.contains(&v.param));
            assert_ne!(v.value, v.param.default);
            assert_eq!(fig.stem, format!("{}_paper", of.stem));
            assert_eq!(
                fig.remark,
                format!(
                    "{} at {} {} (paper scale)",
                    fig.shader, v.param.name, v.value
                )
            );
            assert_eq!(fig.make_shader().unwrap().name(), fig.shader);
        }
    }

    /// The figures' rows at `size` (flat bakes, no hierarchical one), as `run_all`
    /// makes them.
    fn rows(size: u32) -> Vec<Row> {
        let scene = Scene::default();
        FIGURES
            .iter()
            .map(|fig| {
                let shader = fig.make_shader().unwrap();
                let flat = bake(&scene, shader.as_ref(), &figure_options(fig, size, false));
                let floor = figure_floor(&scene, fig, &flat).unwrap();
                Row {
                    fig: *fig,
                    flat,
                    hier: None,
                    refined: None,
                    floor,
                }
            })
            .collect()
    }

    #[test]
    fn the_table_has_a_row_per_figure_and_variant() {
        let rows = rows(8);
        let t = table(&rows);
        assert_eq!(t.rows.len(), FIGURES.len());
        let (shader, paper, ratio) = (
            t.column("shader").unwrap(),
            t.column("paper < 1 %").unwrap(),
            t.column("ours / floor").unwrap(),
        );
        for (fig, row) in FIGURES.iter().zip(&t.rows) {
            assert_eq!(row[shader], fig.remark);
            assert_eq!(row[paper], format!("{:.0} %", 100.0 * fig.paper.1));
            assert!(row[ratio].contains(" / "), "{row:?}");
        }
        for stem in ["screen_paper", "wood_paper", "eroded_paper"] {
            let k = FIGURES.iter().position(|f| f.stem == stem).unwrap();
            assert!(t.rows[k][shader].ends_with("(paper scale)"), "{stem}");
        }
    }

    #[test]
    fn a_variants_floor_is_its_own_shaders() {
        let scene = Scene::default();
        let (fig, of) = (
            FIGURES.iter().find(|f| f.stem == "screen_paper").unwrap(),
            &FIGURES[0],
        );
        let shader = fig.make_shader().unwrap();
        let default = of.make_shader().unwrap();
        let b = bake(&scene, shader.as_ref(), &figure_options(fig, 16, false));
        let got = figure_floor(&scene, fig, &b).unwrap();
        let theirs = sampled_floor(&scene, shader.as_ref(), &b, FLOOR_CELLS, FLOOR_GRID);
        let defaults = sampled_floor(&scene, default.as_ref(), &b, FLOOR_CELLS, FLOOR_GRID);
        assert_eq!(got, theirs);
        assert_ne!(
            (got.floor_5, got.floor_1),
            (defaults.floor_5, defaults.floor_1),
            "the default shader gives the same floor: the test cannot tell them apart"
        );
        // And the bake itself is the variant's: the default shader bakes another texture.
        let d = bake(&scene, default.as_ref(), &figure_options(of, 16, false));
        let changed = b
            .cells
            .iter()
            .zip(&d.cells)
            .filter(|(x, y)| x.mean != y.mean);
        assert!(
            changed.count() > 16,
            "the variant bakes the default's texture"
        );
    }

    #[test]
    fn an_example_size_is_checked_not_guessed() {
        assert_eq!(size_argument(None), Ok(512));
        assert_eq!(size_argument(Some("64".into())), Ok(64));
        for bad in ["0", "x", "-3", "4097", "1.5", ""] {
            let e = size_argument(Some(bad.into())).unwrap_err();
            assert!(e.contains(&format!("not '{bad}'")), "{e}");
        }
    }
}
