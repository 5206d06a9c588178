//! What the two anatomy examples (`eroded_anatomy`, `bluemarble_anatomy`) share:
//! their flags (and the checks of `--method` and `--size`), the floor columns of a stage's row, and the exit on a bad flag.

use std::process::ExitCode;

use affine_shaders::bake::floor::Floor;
use affine_shaders::bake::Method;

/// The value of `--flag`'s argument, or a one-line error.
pub fn parse<T: std::str::FromStr>(flag: &str, value: Option<String>) -> Result<T, String> {
    value
        .and_then(|v| v.parse().ok())
        .ok_or_else(|| format!("error: {flag} needs a value"))
}

/// `--method`'s argument as a bake method, or a one-line error.
pub fn method(value: Option<String>) -> Result<Method, String> {
    let m: String = parse("--method", value)?;
    m.parse().map_err(|e| format!("error: {e}"))
}

/// `--size` within the bakes' limits, or a one-line error.
pub fn check_size(size: u32) -> Result<u32, String> {
    if (1..=4096).contains(&size) {
        Ok(size)
    } else {
        Err("error: --size needs a whole number from 1 to 4096".into())
    }
}

/// A stage's columns `ours < 5 % / < 1 % | floor | ours / floor` (a ratio is
/// `-` where the floor is 0).
pub fn floor_columns(f: &Floor) -> String {
    let of = |ours: f64, floor: f64| {
        if floor > 0.0 {
            format!("{:.2}", ours / floor)
        } else {
            "-".to_string()
        }
    };
    format!(
        "{:.1} / {:.1} | {:.1} / {:.1} | {} / {}",
        100.0 * f.ours_5,
        100.0 * f.ours_1,
        100.0 * f.floor_5,
        100.0 * f.floor_1,
        of(f.ours_5, f.floor_5),
        of(f.ours_1, f.floor_1),
    )
}

/// Success, or the error's one line and exit code 2.
pub fn exit(run: Result<(), String>) -> ExitCode {
    match run {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
    }
}
