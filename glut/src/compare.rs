//! Image comparison for GLUT programs rendered two ways (fixedgl vs Mesa,
//! or our GLUT vs the system freeglut).
//!
//! The bar: a pixel "differs" when any channel differs by more than 1/255;
//! at most 0.1 % of pixels may differ. Pixels off by more than 64/255 are
//! also counted as coverage differences (a primitive covering a pixel in one
//! image and not the other) and reported separately.

use std::path::Path;

#[derive(Debug, Clone, PartialEq)]
pub struct Stats {
    pub width: u32,
    pub height: u32,
    pub pixels: u64,
    /// Pixels with some channel off by more than 1/255.
    pub differing: u64,
    /// Pixels with some channel off by more than 64/255.
    pub coverage: u64,
    pub max_diff: u8,
}

pub const MAX_DIFFERING_FRACTION: f64 = 0.001;

impl Stats {
    pub fn differing_fraction(&self) -> f64 {
        self.differing as f64 / self.pixels.max(1) as f64
    }
    pub fn passes(&self) -> bool {
        self.differing_fraction() <= MAX_DIFFERING_FRACTION
    }
    pub fn summary(&self) -> String {
        format!(
            "{}x{}: {} of {} pixels differ by >1/255 ({:.4} %), {} coverage differences (>64/255), max difference {}/255 -> {}",
            self.width,
            self.height,
            self.differing,
            self.pixels,
            100.0 * self.differing_fraction(),
            self.coverage,
            self.max_diff,
            if self.passes() { "PASS" } else { "FAIL" }
        )
    }
}

/// An RGB image, top row first.
pub struct Rgb {
    pub width: u32,
    pub height: u32,
    pub data: Vec<u8>,
}

/// Reads a PNG, or a binary PPM (P6) as the freeglut capture shim writes.
pub fn load(path: &Path) -> Result<Rgb, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if bytes.starts_with(b"P6") {
        return parse_ppm(&bytes).ok_or_else(|| format!("{}: bad PPM", path.display()));
    }
    let img = image::load_from_memory(&bytes).map_err(|e| format!("{}: {e}", path.display()))?.to_rgb8();
    Ok(Rgb { width: img.width(), height: img.height(), data: img.into_raw() })
}

fn parse_ppm(b: &[u8]) -> Option<Rgb> {
    let mut fields = Vec::new();
    let mut i = 2;
    while fields.len() < 3 {
        while b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        let start = i;
        while !b.get(i)?.is_ascii_whitespace() {
            i += 1;
        }
        fields.push(std::str::from_utf8(&b[start..i]).ok()?.parse::<u32>().ok()?);
    }
    let (w, h) = (fields[0], fields[1]);
    let data = b.get(i + 1..i + 1 + (w * h * 3) as usize)?.to_vec();
    Some(Rgb { width: w, height: h, data })
}

pub fn compare(a: &Rgb, b: &Rgb) -> Result<(Stats, Rgb), String> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(format!("sizes differ: {}x{} vs {}x{}", a.width, a.height, b.width, b.height));
    }
    let mut s = Stats { width: a.width, height: a.height, pixels: (a.width * a.height) as u64, differing: 0, coverage: 0, max_diff: 0 };
    let mut diff = Vec::with_capacity(a.data.len());
    for (pa, pb) in a.data.chunks_exact(3).zip(b.data.chunks_exact(3)) {
        let d = pa.iter().zip(pb).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        s.max_diff = s.max_diff.max(d);
        if d > 1 {
            s.differing += 1;
        }
        if d > 64 {
            s.coverage += 1;
        }
        // Diff image: grey copy of `a`, differing pixels in red (brighter = larger).
        let grey = (pa.iter().map(|&c| c as u32).sum::<u32>() / 9) as u8;
        diff.extend_from_slice(&if d > 1 { [128u8.saturating_add(d / 2), 0, 0] } else { [grey, grey, grey] });
    }
    Ok((s, Rgb { width: a.width, height: a.height, data: diff }))
}

pub fn save_png(img: &Rgb, path: &Path) -> Result<(), String> {
    image::save_buffer(path, &img.data, img.width, img.height, image::ExtendedColorType::Rgb8).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_differences_against_the_bar() {
        let a = Rgb { width: 2, height: 1, data: vec![10, 10, 10, 200, 0, 0] };
        let b = Rgb { width: 2, height: 1, data: vec![11, 10, 10, 0, 0, 0] };
        let (s, _) = compare(&a, &b).unwrap();
        assert_eq!((s.differing, s.coverage, s.max_diff), (1, 1, 200));
        assert!(!s.passes());
        let (s, _) = compare(&a, &a).unwrap();
        assert!(s.passes() && s.max_diff == 0);
    }

    #[test]
    fn reads_ppm() {
        let img = parse_ppm(b"P6\n2 1\n255\n\x01\x02\x03\x04\x05\x06").unwrap();
        assert_eq!((img.width, img.height, img.data.len()), (2, 1, 6));
    }
}
