//! Pixel comparison of two pictures of the same scene.
//!
//! Each pixel falls in one of three classes:
//! - *equal*: every channel within the tolerance;
//! - *coverage differs*: one picture shows the background there and the other
//!   does not (the rasterizers disagree on whether the primitive covers the
//!   pixel, which GL leaves partly open for lines and points);
//! - *differs*: covered in both (or in neither) but a channel is off by more
//!   than the tolerance.
//!
//! The last two are counted separately and each has its own cap.

use super::ctest::Settings;
use image::{Rgba, RgbaImage};
use std::collections::HashMap;

/// The outcome of comparing `actual` with `expected`.
#[derive(Clone, Debug, Default)]
pub struct Comparison {
    pub total: usize,
    /// Pixels beyond the tolerance, not counting coverage differences.
    pub differing: usize,
    /// Largest channel difference among the `differing`/equal pixels.
    pub max_difference: u8,
    /// Pixels that are background in exactly one of the pictures.
    pub coverage_differs: usize,
    pub background: [u8; 4],
}

impl Comparison {
    pub fn differing_cap(&self, settings: &Settings) -> usize {
        cap(self.total, settings.diff_cap)
    }

    pub fn coverage_cap(&self, settings: &Settings) -> usize {
        cap(self.total, settings.coverage_cap)
    }

    pub fn passes(&self, settings: &Settings) -> bool {
        self.differing <= self.differing_cap(settings) && self.coverage_differs <= self.coverage_cap(settings)
    }

    /// True when the pictures are identical.
    pub fn identical(&self) -> bool {
        self.differing == 0 && self.coverage_differs == 0 && self.max_difference == 0
    }

    pub fn summary(&self, settings: &Settings) -> String {
        format!(
            "differing {} of {} px (cap {}), max diff {}/255 (tolerance {}), coverage differs {} px (cap {})",
            self.differing,
            self.total,
            self.differing_cap(settings),
            self.max_difference,
            settings.tolerance,
            self.coverage_differs,
            self.coverage_cap(settings),
        )
    }
}

fn cap(total: usize, fraction: f64) -> usize {
    (total as f64 * fraction).floor() as usize
}

/// The most frequent colour: the clear colour in almost every scene.
pub fn most_frequent_colour(image: &RgbaImage) -> [u8; 4] {
    let mut counts: HashMap<[u8; 4], usize> = HashMap::new();
    for pixel in image.pixels() {
        *counts.entry(pixel.0).or_default() += 1;
    }
    counts.into_iter().max_by_key(|&(colour, n)| (n, colour)).map_or([0; 4], |(colour, _)| colour)
}

fn channel_difference(a: &Rgba<u8>, b: &Rgba<u8>) -> u8 {
    a.0.iter().zip(b.0.iter()).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0)
}

/// How one pixel compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelClass {
    Equal,
    Differs,
    /// Covered in `expected` only.
    MissingInActual,
    /// Covered in `actual` only.
    ExtraInActual,
}

pub fn classify(expected: &Rgba<u8>, actual: &Rgba<u8>, background: [u8; 4], tolerance: u8) -> PixelClass {
    let expected_bg = expected.0 == background;
    let actual_bg = actual.0 == background;
    match (expected_bg, actual_bg) {
        (false, true) => PixelClass::MissingInActual,
        (true, false) => PixelClass::ExtraInActual,
        _ if channel_difference(expected, actual) > tolerance => PixelClass::Differs,
        _ => PixelClass::Equal,
    }
}

/// Compares two pictures of equal size.
pub fn compare(expected: &RgbaImage, actual: &RgbaImage, settings: &Settings) -> Comparison {
    assert_eq!(expected.dimensions(), actual.dimensions(), "compare() needs pictures of one size");
    let background = settings.background.unwrap_or_else(|| most_frequent_colour(expected));
    let mut result = Comparison { total: expected.pixels().len(), background, ..Default::default() };
    for (e, a) in expected.pixels().zip(actual.pixels()) {
        match classify(e, a, background, settings.tolerance) {
            PixelClass::MissingInActual | PixelClass::ExtraInActual => result.coverage_differs += 1,
            class => {
                if class == PixelClass::Differs {
                    result.differing += 1;
                }
                result.max_difference = result.max_difference.max(channel_difference(e, a));
            }
        }
    }
    result
}

/// A picture of where and how much two pictures differ: equal pixels are a
/// dim grey copy of `expected`, differing ones red (brighter = larger
/// difference), pixels covered only in `expected` cyan, only in `actual` yellow.
pub fn difference_image(expected: &RgbaImage, actual: &RgbaImage, background: [u8; 4], tolerance: u8) -> RgbaImage {
    RgbaImage::from_fn(expected.width(), expected.height(), |x, y| {
        let e = expected.get_pixel(x, y);
        let a = actual.get_pixel(x, y);
        match classify(e, a, background, tolerance) {
            PixelClass::Equal => {
                let grey = ((e[0] as u32 + e[1] as u32 + e[2] as u32) / 12) as u8;
                Rgba([grey, grey, grey, 255])
            }
            PixelClass::Differs => {
                let amplified = 128 + (channel_difference(e, a) as u32 * 8).min(127);
                Rgba([amplified as u8, 0, 0, 255])
            }
            PixelClass::MissingInActual => Rgba([0, 255, 255, 255]),
            PixelClass::ExtraInActual => Rgba([255, 255, 0, 255]),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solid(colour: [u8; 4]) -> RgbaImage {
        RgbaImage::from_pixel(10, 10, Rgba(colour))
    }

    #[test]
    fn a_one_step_difference_is_within_the_default_tolerance() {
        let mut e = solid([0, 0, 0, 255]);
        e.put_pixel(3, 3, Rgba([100, 0, 0, 255]));
        let mut a = e.clone();
        a.put_pixel(3, 3, Rgba([101, 0, 0, 255]));
        let c = compare(&e, &a, &Settings::default());
        assert_eq!((c.differing, c.coverage_differs, c.max_difference), (0, 0, 1));
        assert!(c.passes(&Settings::default()) && !c.identical());
    }

    #[test]
    fn coverage_and_colour_differences_are_counted_apart() {
        let mut e = solid([0, 0, 0, 255]);
        for x in 0..5 {
            e.put_pixel(x, 0, Rgba([200, 0, 0, 255]));
        }
        let mut a = e.clone();
        a.put_pixel(0, 0, Rgba([100, 0, 0, 255])); // colour differs
        a.put_pixel(1, 0, Rgba([0, 0, 0, 255])); // missing
        a.put_pixel(9, 9, Rgba([9, 9, 9, 255])); // extra
        let c = compare(&e, &a, &Settings::default());
        assert_eq!((c.differing, c.coverage_differs, c.max_difference), (1, 2, 100));
        assert!(!c.passes(&Settings::default()));
    }
}
