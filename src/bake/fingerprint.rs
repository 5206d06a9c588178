//! What makes two bakes the same bake: the shader and every option that changes a
//! cell, as one canonical line of text.
//!
//! The shards of a bake ([`shard`](super::shard)) carry its fingerprint, so that a
//! merge takes only shards of one bake and a shard run again finds its own part.
//! The options that change only how a bake runs (`threads`, `progress`) are not in
//! it: the same bake on 1 or 16 threads has the same cells.

use super::{BakeOptions, Method};

/// The identity of a bake: `shader=NAME` and `key=value` for every [`BakeOptions`]
/// field that changes its result, separated by single spaces, with the version of
/// this crate.
///
/// ```
/// use affine_shaders::bake::fingerprint::Fingerprint;
/// use affine_shaders::BakeOptions;
///
/// let o = BakeOptions { size: 48, threshold: Some(0.01), ..BakeOptions::default() };
/// let f = Fingerprint::of("matte", &o);
/// assert!(f.as_str().contains("shader=matte size=48 method=cascade threshold=0.01"));
/// // Threads do not change a bake: the same fingerprint.
/// assert_eq!(f, Fingerprint::of("matte", &BakeOptions { threads: Some(3), ..o.clone() }));
/// // It reads back, options and all.
/// let back = Fingerprint::parse(f.as_str()).unwrap();
/// assert_eq!((back.shader(), back.options().size), ("matte", 48));
/// // Another size is another bake, and the difference is named.
/// let g = Fingerprint::of("matte", &BakeOptions { size: 32, ..o });
/// assert_eq!(f.first_difference(&g), Some(("size=48".to_string(), "size=32".to_string())));
/// ```
#[derive(Clone, Debug)]
pub struct Fingerprint {
    shader: String,
    options: BakeOptions,
    text: String,
}

impl PartialEq for Fingerprint {
    fn eq(&self, other: &Fingerprint) -> bool {
        self.text == other.text
    }
}

impl Eq for Fingerprint {}

/// The key of the crate's version, the first field.
const VERSION_KEY: &str = "affine-shaders";

/// `(key, value)` of every field of `options` that changes a bake's result.
///
/// Every field is named (no `..`), so a field added to [`BakeOptions`] is a compile
/// error here until it is put in the fingerprint (it changes the cells or the
/// counts) or named with `_` (it changes only how the bake runs); one that is
/// put in is also read back in [`set`].
fn fields(options: &BakeOptions) -> Vec<(&'static str, String)> {
    let BakeOptions {
        size,
        method,
        threshold,
        rate,
        check_samples,
        threads: _,
        progress: _,
        seed,
        refine,
        // A shard bakes the finest level only: the pyramid is built from every
        // tile, so the command line refuses `--mips` with `--shard`.
        mips: _,
    } = options;
    vec![
        ("size", size.to_string()),
        ("method", method.to_string()),
        (
            "threshold",
            threshold.map_or("none".to_string(), |e| format!("{e:?}")),
        ),
        ("rate", rate.to_string()),
        ("check_samples", check_samples.to_string()),
        ("seed", seed.to_string()),
        ("refine", refine.to_string()),
    ]
}

/// Sets the field `key` of `o` from its fingerprint text `value`.
fn set(o: &mut BakeOptions, key: &str, value: &str) -> Result<(), String> {
    let num = |v: &str| -> Result<u64, String> {
        if v.is_empty() || !v.bytes().all(|b| b.is_ascii_digit()) {
            return Err(format!("'{key}={v}' is not a whole number"));
        }
        v.parse::<u64>()
            .map_err(|_| format!("'{key}={v}' is out of range"))
    };
    let small = |v: &str| -> Result<u32, String> {
        u32::try_from(num(v)?).map_err(|_| format!("'{key}={v}' is out of range"))
    };
    match key {
        "size" => o.size = small(value)?,
        "method" => o.method = value.parse::<Method>()?,
        "threshold" => {
            o.threshold = match value {
                "none" => None,
                v => Some(
                    v.parse::<f64>()
                        .map_err(|_| format!("'threshold={v}' is not a number"))?,
                ),
            }
        }
        "rate" => o.rate = small(value)?,
        "check_samples" => o.check_samples = small(value)?,
        "seed" => o.seed = num(value)?,
        "refine" => o.refine = small(value)?,
        _ => return Err(format!("unknown field '{key}'")),
    }
    Ok(())
}

impl Fingerprint {
    /// The fingerprint of a bake of the shader named `shader` with `options`.
    ///
    /// # Panics
    /// If `shader` is empty or holds whitespace or `=` (the names of `shader!`
    /// surfaces are identifiers).
    pub fn of(shader: &str, options: &BakeOptions) -> Fingerprint {
        assert!(
            !shader.is_empty() && !shader.contains(|c: char| c.is_whitespace() || c == '='),
            "a shader name for a fingerprint must be a word, not {shader:?}"
        );
        let mut text = format!(
            "{VERSION_KEY}={} shader={shader}",
            env!("CARGO_PKG_VERSION")
        );
        for (k, v) in fields(options) {
            text += &format!(" {k}={v}");
        }
        Fingerprint {
            shader: shader.to_string(),
            options: BakeOptions {
                threads: None,
                progress: false,
                ..options.clone()
            },
            text,
        }
    }

    /// Reads a fingerprint back from its text ([`Fingerprint::as_str`]): every
    /// field present once, in order, with valid options; the error says what is
    /// wrong.
    pub fn parse(text: &str) -> Result<Fingerprint, String> {
        let mut shader = None;
        let mut options = BakeOptions::default();
        for pair in text.split(' ') {
            let (k, v) = pair
                .split_once('=')
                .ok_or_else(|| format!("'{pair}' is not key=value"))?;
            match k {
                VERSION_KEY => {}
                "shader" => shader = Some(v),
                _ => set(&mut options, k, v)?,
            }
        }
        let shader = shader.ok_or("no shader")?;
        if shader.is_empty() || shader.contains('=') {
            return Err(format!("invalid shader name '{shader}'"));
        }
        options.validate()?;
        let f = Fingerprint::of(shader, &options);
        if f.text != text {
            return Err(format!(
                "not the fingerprint this build writes: '{text}' where it would write '{}'",
                f.text
            ));
        }
        Ok(f)
    }

    /// The canonical text.
    pub fn as_str(&self) -> &str {
        &self.text
    }

    /// The shader's name.
    pub fn shader(&self) -> &str {
        &self.shader
    }

    /// The options (with `threads: None` and `progress: false`, which it leaves out).
    pub fn options(&self) -> &BakeOptions {
        &self.options
    }

    /// The first field that differs, as `(this key=value, other key=value)`;
    /// `None` when the two are the same bake.
    pub fn first_difference(&self, other: &Fingerprint) -> Option<(String, String)> {
        if self == other {
            return None;
        }
        let (a, b): (Vec<&str>, Vec<&str>) = (
            self.text.split(' ').collect(),
            other.text.split(' ').collect(),
        );
        for (x, y) in a.iter().zip(&b) {
            if x != y {
                return Some((x.to_string(), y.to_string()));
            }
        }
        Some((self.text.clone(), other.text.clone()))
    }
}

impl std::fmt::Display for Fingerprint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_result_field_reads_back() {
        let o = BakeOptions {
            size: 33,
            method: Method::MonteCarlo(7),
            threshold: None,
            rate: 2,
            check_samples: 0,
            threads: Some(2),
            progress: true,
            seed: u64::MAX,
            refine: 1,
            mips: false,
        };
        let f = Fingerprint::of("wood", &o);
        let back = Fingerprint::parse(f.as_str()).unwrap();
        assert_eq!(back, f);
        assert_eq!(
            back.options(),
            &BakeOptions {
                threads: None,
                progress: false,
                ..o
            }
        );
        let h = BakeOptions {
            threshold: Some(0.1 + 0.2),
            refine: 4,
            ..BakeOptions::default()
        };
        let back = Fingerprint::parse(Fingerprint::of("bump", &h).as_str()).unwrap();
        assert_eq!(
            back.options().threshold.map(f64::to_bits),
            h.threshold.map(f64::to_bits)
        );
        assert_eq!(back.options().refine, 4);
    }

    #[test]
    fn each_result_field_changes_it() {
        let o = BakeOptions::default();
        let base = Fingerprint::of("matte", &o);
        let others = [
            BakeOptions {
                size: 65,
                ..o.clone()
            },
            BakeOptions {
                method: Method::Raa,
                ..o.clone()
            },
            BakeOptions {
                threshold: Some(0.02),
                ..o.clone()
            },
            BakeOptions {
                rate: 2,
                ..o.clone()
            },
            BakeOptions {
                check_samples: 5,
                ..o.clone()
            },
            BakeOptions {
                seed: 2,
                ..o.clone()
            },
            BakeOptions {
                refine: 2,
                ..o.clone()
            },
        ];
        for x in &others {
            let f = Fingerprint::of("matte", x);
            assert_ne!(f, base, "{x:?}");
            assert!(base.first_difference(&f).is_some());
        }
        assert_ne!(Fingerprint::of("wood", &o), base);
        assert_eq!(
            Fingerprint::of(
                "matte",
                &BakeOptions {
                    threads: Some(7),
                    progress: true,
                    ..o
                }
            ),
            base
        );
    }

    #[test]
    fn foreign_text_is_refused() {
        let good = Fingerprint::of("matte", &BakeOptions::default());
        for bad in [
            "",
            "shader=matte",
            "size=3",
            &good.as_str().replace("size=64", "size=0"),
            &good.as_str().replace("size=64", "size=+64"),
            &good.as_str().replace("seed=1", "seed=1 mips=1"),
            &good.as_str().replace(" rate=1", ""),
            &good.as_str().replace("method=cascade", "method=fast"),
            &good.as_str().replace(' ', "  "),
        ] {
            assert!(Fingerprint::parse(bad).is_err(), "{bad:?}");
        }
    }
}
