//! The file of one shard of a bake (`DIR/shards/SHADER/part-I-of-N`): a little-endian
//! binary layout that keeps every `f64` of every cell bit for bit (infinities of
//! unbounded texels and NaN payloads included, which JSON cannot hold).
//!
//! ```text
//! magic            8 bytes  "AFSHARD\n"
//! version          u32      1
//! fingerprint      u32 length, then that many bytes of UTF-8 (Fingerprint::as_str)
//! index, count     u32, u32 (the shard I of N)
//! tiles            u64, u64 (its range of the bake's row-major tile list)
//! counts           u64 x 8: evaluations, fallback, interval and refine evaluations,
//!                           estimate samples, checked, inside, threads
//!                  f64 x 2: seconds, check_seconds
//! cells            u64 count, then per cell 15 f64: mean, lo, hi, mean_lo, mean_hi (r, g, b each)
//! checksum         u64: FNV-1a (64-bit) of every byte before it
//! ```
//!
//! [`decode`] checks all of it (the magic, the version, the fingerprint, the shard
//! against the bake's tiles, the cell count against the shard's tiles, the exact
//! length and the checksum) and says what is wrong with a truncated, damaged or
//! foreign file; [`decode_header`] reads the header alone from a file's first
//! bytes and its length.

use crate::bake::fingerprint::Fingerprint;
use crate::bake::shard::{tile_count, Shard, ShardCounts, ShardSpec};
use crate::Texel;

/// The first bytes of every shard file.
pub const MAGIC: &[u8; 8] = b"AFSHARD\n";

/// The format version this build writes and reads.
pub const VERSION: u32 = 1;

/// The longest fingerprint a file may hold, in bytes.
const MAX_FINGERPRINT: usize = 4096;

/// Bytes per cell: 15 `f64`.
const CELL_BYTES: u64 = 15 * 8;

/// The bytes of a header but for its fingerprint (magic, version, length, index,
/// count, tiles, counts, cell count).
const FIXED_HEADER: usize = 8 + 4 + 4 + 4 + 4 + 16 + 64 + 16 + 8;

/// The bytes a file's header takes at most: enough to read it from a prefix.
pub const MAX_HEADER: usize = FIXED_HEADER + MAX_FINGERPRINT;

/// A shard file's header: everything but the cells.
#[derive(Clone, Debug, PartialEq)]
pub struct Header {
    /// The bake.
    pub fingerprint: Fingerprint,
    /// Which shard.
    pub spec: ShardSpec,
    /// Its counts.
    pub counts: ShardCounts,
    /// The cells the file holds.
    pub cells: u64,
}

impl Header {
    /// The length of the whole file this header heads.
    pub fn file_len(&self) -> u64 {
        (FIXED_HEADER + self.fingerprint.as_str().len()) as u64 + self.cells * CELL_BYTES + 8
    }
}

/// FNV-1a, 64 bits.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The bytes of the file of `shard`.
///
/// ```
/// use affine_shaders::bake::shard::{bake_shard, ShardSpec};
/// use affine_shaders::output::shard_file::{decode, encode};
/// use affine_shaders::prelude::*;
/// use affine_shaders::shaders_stdlib::shaders::find;
///
/// let matte = (find("matte").unwrap().make)();
/// let o = BakeOptions { size: 20, ..BakeOptions::default() }; // 4 tiles
/// let shard = bake_shard(&Scene::default(), matte.as_ref(), &o, ShardSpec::new(1, 2, 4).unwrap());
/// let bytes = encode(&shard);
/// let back = decode(&bytes).unwrap();
/// assert_eq!((back.spec, &back.cells, back.counts), (shard.spec, &shard.cells, shard.counts));
/// assert!(decode(&bytes[..bytes.len() - 1]).unwrap_err().contains("truncated"));
/// ```
pub fn encode(shard: &Shard) -> Vec<u8> {
    let fp = shard.fingerprint.as_str().as_bytes();
    assert!(
        fp.len() <= MAX_FINGERPRINT,
        "a fingerprint of {} bytes",
        fp.len()
    );
    let total = tile_count(shard.fingerprint.options());
    let tiles = shard.spec.tiles(total);
    let c = &shard.counts;
    let mut out = Vec::with_capacity(FIXED_HEADER + fp.len() + shard.cells.len() * 120 + 8);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(fp.len() as u32).to_le_bytes());
    out.extend_from_slice(fp);
    out.extend_from_slice(&shard.spec.index.to_le_bytes());
    out.extend_from_slice(&shard.spec.count.to_le_bytes());
    for x in [tiles.start as u64, tiles.end as u64] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    for x in [
        c.evaluations,
        c.fallback_evaluations,
        c.interval_evaluations,
        c.refine_evaluations,
        c.estimate_samples,
        c.checked,
        c.inside,
        c.threads,
    ] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    for x in [c.seconds, c.check_seconds] {
        out.extend_from_slice(&x.to_bits().to_le_bytes());
    }
    out.extend_from_slice(&(shard.cells.len() as u64).to_le_bytes());
    for t in &shard.cells {
        for a in [t.mean, t.lo, t.hi, t.mean_lo, t.mean_hi] {
            for x in a {
                out.extend_from_slice(&x.to_bits().to_le_bytes());
            }
        }
    }
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// A reader over a byte slice that names what it ran out reading.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize, what: &str) -> Result<&[u8], String> {
        if self.bytes.len() - self.at < n {
            return Err(format!(
                "truncated shard file: it ends in its {what} (after {} bytes)",
                self.bytes.len()
            ));
        }
        let s = &self.bytes[self.at..self.at + n];
        self.at += n;
        Ok(s)
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        let b = self.take(4, what)?;
        Ok(u32::from_le_bytes(b.try_into().expect("4 bytes")))
    }

    fn u64(&mut self, what: &str) -> Result<u64, String> {
        let b = self.take(8, what)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }

    fn f64(&mut self, what: &str) -> Result<f64, String> {
        self.u64(what).map(f64::from_bits)
    }
}

/// Reads the header from `prefix`, the first bytes of a file (at least
/// [`MAX_HEADER`] of them, or all of a shorter file), and checks it against the
/// file's length `len`.
pub fn decode_header(prefix: &[u8], len: u64) -> Result<Header, String> {
    let (h, _) = header(prefix)?;
    check_len(&h, len)?;
    Ok(h)
}

fn check_len(h: &Header, len: u64) -> Result<(), String> {
    let want = h.file_len();
    if len < want {
        return Err(format!("truncated shard file: {len} of its {want} bytes"));
    }
    if len > want {
        return Err(format!(
            "damaged shard file: {} bytes after its end",
            len - want
        ));
    }
    Ok(())
}

fn header(bytes: &[u8]) -> Result<(Header, usize), String> {
    let mut r = Reader { bytes, at: 0 };
    let magic = r
        .take(MAGIC.len(), "magic")
        .map_err(|_| "not a shard file (too short)".to_string())?;
    if magic != MAGIC {
        return Err("not a shard file (it does not start with AFSHARD)".to_string());
    }
    let version = r.u32("version")?;
    if version != VERSION {
        return Err(format!(
            "shard file of format version {version}: this build reads version {VERSION}"
        ));
    }
    let n = r.u32("fingerprint")? as usize;
    if n > MAX_FINGERPRINT {
        return Err(format!("damaged shard file: a fingerprint of {n} bytes"));
    }
    let text = std::str::from_utf8(r.take(n, "fingerprint")?)
        .map_err(|_| "damaged shard file: its fingerprint is not UTF-8".to_string())?;
    let fingerprint = Fingerprint::parse(text).map_err(|e| format!("foreign shard file: {e}"))?;
    let (index, count) = (r.u32("shard index")?, r.u32("shard count")?);
    let total = tile_count(fingerprint.options());
    let spec =
        ShardSpec::new(index, count, total).map_err(|e| format!("damaged shard file: {e}"))?;
    let (t0, t1) = (r.u64("tiles")?, r.u64("tiles")?);
    let tiles = spec.tiles(total);
    if (t0, t1) != (tiles.start as u64, tiles.end as u64) {
        return Err(format!(
            "damaged shard file: shard {spec} holds tiles {t0}..{t1} where it has {tiles:?}"
        ));
    }
    let mut u = [0u64; 8];
    for x in &mut u {
        *x = r.u64("counts")?;
    }
    let counts = ShardCounts {
        evaluations: u[0],
        fallback_evaluations: u[1],
        interval_evaluations: u[2],
        refine_evaluations: u[3],
        estimate_samples: u[4],
        checked: u[5],
        inside: u[6],
        threads: u[7],
        seconds: r.f64("counts")?,
        check_seconds: r.f64("counts")?,
    };
    let cells = r.u64("cell count")?;
    let want = Shard::cells_of(fingerprint.options(), spec) as u64;
    if cells != want {
        return Err(format!(
            "damaged shard file: shard {spec} holds {cells} cells where its tiles have {want}"
        ));
    }
    Ok((
        Header {
            fingerprint,
            spec,
            counts,
            cells,
        },
        r.at,
    ))
}

/// Reads a whole shard file, checking everything; the error (one line) says what
/// is wrong.
pub fn decode(bytes: &[u8]) -> Result<Shard, String> {
    let (h, at) = header(bytes)?;
    check_len(&h, bytes.len() as u64)?;
    let body = bytes.len() - 8;
    let sum = u64::from_le_bytes(bytes[body..].try_into().expect("8 bytes"));
    if fnv1a(&bytes[..body]) != sum {
        return Err("damaged shard file: its checksum does not match".to_string());
    }
    let mut r = Reader { bytes, at };
    let mut cells = Vec::with_capacity(h.cells as usize);
    for _ in 0..h.cells {
        let mut a = [[0.0; 3]; 5];
        for x in a.iter_mut().flatten() {
            *x = r.f64("cells")?;
        }
        cells.push(Texel {
            mean: a[0],
            lo: a[1],
            hi: a[2],
            mean_lo: a[3],
            mean_hi: a[4],
        });
    }
    Ok(Shard {
        fingerprint: h.fingerprint,
        spec: h.spec,
        cells,
        counts: h.counts,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BakeOptions;

    fn shard() -> Shard {
        let o = BakeOptions {
            size: 20,
            ..BakeOptions::default()
        };
        let odd = Texel {
            mean: [0.5, -0.0, f64::from_bits(0x7ff8_0000_0000_0123)],
            lo: [f64::NEG_INFINITY, 0.25, 1e-300],
            hi: [f64::INFINITY, 0.75, 1.0],
            mean_lo: [0.0, 0.1, 0.2],
            mean_hi: [1.0, 0.9, 0.8],
        };
        let spec = ShardSpec::new(1, 2, 4).unwrap();
        Shard {
            fingerprint: Fingerprint::of("matte", &o),
            spec,
            cells: vec![odd; Shard::cells_of(&o, spec)],
            counts: ShardCounts {
                evaluations: 7,
                seconds: 0.125,
                threads: 2,
                ..ShardCounts::default()
            },
        }
    }

    fn bits(t: &Texel) -> Vec<u64> {
        [t.mean, t.lo, t.hi, t.mean_lo, t.mean_hi]
            .iter()
            .flat_map(|a| a.map(f64::to_bits))
            .collect()
    }

    #[test]
    fn every_bit_reads_back() {
        let s = shard();
        let bytes = encode(&s);
        let back = decode(&bytes).unwrap();
        assert_eq!(back.fingerprint, s.fingerprint);
        assert_eq!(back.counts, s.counts);
        assert_eq!(back.cells.len(), s.cells.len());
        for (a, b) in back.cells.iter().zip(&s.cells) {
            assert_eq!(bits(a), bits(b));
        }
        let h = decode_header(&bytes[..MAX_HEADER.min(bytes.len())], bytes.len() as u64).unwrap();
        assert_eq!((h.spec, h.cells), (s.spec, s.cells.len() as u64));
        assert_eq!(h.file_len(), bytes.len() as u64);
    }

    #[test]
    fn damage_is_named() {
        let bytes = encode(&shard());
        let err = |b: &[u8]| decode(b).unwrap_err();
        for cut in [0, 5, 12, 40, FIXED_HEADER, bytes.len() - 8, bytes.len() - 1] {
            let e = err(&bytes[..cut]);
            assert!(
                e.contains("truncated") || e.contains("not a shard file"),
                "cut at {cut}: {e}"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(err(&longer).contains("after its end"));
        let mut flipped = bytes.clone();
        let k = bytes.len() - 20;
        flipped[k] ^= 1;
        assert!(err(&flipped).contains("checksum"));
        let mut magic = bytes.clone();
        magic[0] = b'X';
        assert!(err(&magic).contains("not a shard file"));
        let mut version = bytes.clone();
        version[8] = 9;
        assert!(err(&version).contains("version 9"));
        let mut count = bytes.clone();
        // The shard count sits right after the fingerprint: make it 1 of 9.
        let fp = shard().fingerprint.as_str().len();
        count[16 + fp + 4..16 + fp + 8].copy_from_slice(&9u32.to_le_bytes());
        assert!(
            err(&count).contains("invalid shard '1/9'"),
            "{}",
            err(&count)
        );
        assert!(decode_header(&bytes, bytes.len() as u64 - 1)
            .unwrap_err()
            .contains("truncated"));
    }
}
