//! A tiny RGB raster: rectangles, lines, 8x8 bitmap text (font8x8), PNG encoding.

use image::{codecs::png::PngEncoder, ExtendedColorType, ImageEncoder};

/// An RGB image, 8 bits per channel, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The pixels, row-major.
    pub pixels: Vec<[u8; 3]>,
}

impl Canvas {
    /// A canvas filled with `bg`.
    pub fn new(width: u32, height: u32, bg: [u8; 3]) -> Canvas {
        Canvas {
            width,
            height,
            pixels: vec![bg; (width * height) as usize],
        }
    }

    /// Sets pixel `(x, y)` if it is on the canvas.
    pub fn set(&mut self, x: i64, y: i64, c: [u8; 3]) {
        if x >= 0 && y >= 0 && (x as u32) < self.width && (y as u32) < self.height {
            self.pixels[(y as u32 * self.width + x as u32) as usize] = c;
        }
    }

    /// Fills the rectangle `[x, x + w) x [y, y + h)` (clipped).
    pub fn fill(&mut self, x: i64, y: i64, w: i64, h: i64, c: [u8; 3]) {
        for yy in y.max(0)..(y + h).min(self.height as i64) {
            for xx in x.max(0)..(x + w).min(self.width as i64) {
                self.set(xx, yy, c);
            }
        }
    }

    /// A line from `(x0, y0)` to `(x1, y1)` (DDA, one pixel wide).
    pub fn line(&mut self, x0: f64, y0: f64, x1: f64, y1: f64, c: [u8; 3]) {
        let n = (x1 - x0).abs().max((y1 - y0).abs()).ceil().max(1.0) as i64;
        for k in 0..=n {
            let f = k as f64 / n as f64;
            let x = x0 + (x1 - x0) * f;
            let y = y0 + (y1 - y0) * f;
            self.set(x.round() as i64, y.round() as i64, c);
        }
    }

    /// `text` with its top-left corner at `(x, y)`, each glyph 8x8 pixels times
    /// `scale`, in colour `c`. Characters outside ASCII print as `?`.
    pub fn text(&mut self, x: i64, y: i64, text: &str, scale: i64, c: [u8; 3]) {
        for (k, ch) in text.chars().enumerate() {
            let code = if ch.is_ascii() {
                ch as usize
            } else {
                b'?' as usize
            };
            let glyph = font8x8::legacy::BASIC_LEGACY[code];
            let gx = x + k as i64 * 8 * scale;
            for (row, bits) in glyph.iter().enumerate() {
                for col in 0..8 {
                    if bits & (1 << col) != 0 {
                        self.fill(gx + col * scale, y + row as i64 * scale, scale, scale, c);
                    }
                }
            }
        }
    }

    /// Copies `other` onto this canvas with its top-left corner at `(x, y)`.
    pub fn blit(&mut self, other: &Canvas, x: i64, y: i64) {
        for yy in 0..other.height {
            for xx in 0..other.width {
                let c = other.pixels[(yy * other.width + xx) as usize];
                self.set(x + xx as i64, y + yy as i64, c);
            }
        }
    }

    /// The PNG encoding of the canvas.
    pub fn png(&self) -> std::io::Result<Vec<u8>> {
        let mut out = Vec::new();
        let raw: Vec<u8> = self.pixels.iter().flatten().copied().collect();
        PngEncoder::new(&mut out)
            .write_image(&raw, self.width, self.height, ExtendedColorType::Rgb8)
            .map_err(std::io::Error::other)?;
        Ok(out)
    }
}

/// A colour value in `[0, 1]` (clamped; NaN is 0) as an 8-bit channel.
pub fn to_u8(x: f64) -> u8 {
    if x.is_nan() {
        0
    } else {
        (x.clamp(0.0, 1.0) * 255.0).round() as u8
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_sets_pixels_and_png_encodes() {
        let mut c = Canvas::new(40, 10, [0; 3]);
        c.text(0, 0, "Hi", 1, [255; 3]);
        assert!(c.pixels.contains(&[255; 3]));
        let png = c.png().unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let back = image::load_from_memory(&png).unwrap().to_rgb8();
        assert_eq!((back.width(), back.height()), (40, 10));
    }

    #[test]
    fn channels_clamp() {
        assert_eq!(
            (to_u8(-1.0), to_u8(2.0), to_u8(f64::NAN), to_u8(0.5)),
            (0, 255, 0, 128)
        );
    }
}
