//! GLUT's bitmap and stroke fonts.
//!
//! A font handle is the address of an exported data symbol, as in freeglut's
//! Linux header (`#define GLUT_BITMAP_8_BY_13 ((void *)&glutBitmap8By13)`).
//! A program compiled with `-fPIE` (Debian's default) may take that address
//! from its own copy of the symbol (a copy relocation), so a handle is matched
//! both against our own statics and against what the dynamic linker resolves
//! the name to in the global scope.
//!
//! The glyph and stroke tables are generated from the installed freeglut
//! (see `glut/tools/gen_data.py`): the same bits and coordinates, so text
//! rasterizes the same.

mod bitmap_data;
mod stroke_data;

use crate::gl;
use std::ffi::{c_void, CStr};
use std::sync::OnceLock;

pub struct BitmapFont {
    pub height: i32,
    pub xorig: f32,
    pub yorig: f32,
    /// 256 glyphs: `[width, rows...]`, rows bottom first, ceil(width/8) bytes each.
    pub glyphs: &'static [&'static [u8]],
}

pub struct StrokeChar {
    pub right: f32,
    pub strips: &'static [&'static [[f32; 2]]],
}

pub struct StrokeFont {
    pub height: f32,
    pub chars: &'static [Option<StrokeChar>],
}

/// The data symbols whose addresses are the font handles. Eight bytes each,
/// like freeglut's `void *` variables, so a copy relocation copies the same size.
#[repr(C)]
pub struct FontSymbol(usize);

macro_rules! font_symbols {
    ($($sym:ident),*) => { $(
        #[no_mangle]
        #[allow(non_upper_case_globals)]
        pub static $sym: FontSymbol = FontSymbol(0);
    )* };
}
font_symbols!(
    glutStrokeRoman, glutStrokeMonoRoman, glutBitmap9By15, glutBitmap8By13,
    glutBitmapTimesRoman10, glutBitmapTimesRoman24, glutBitmapHelvetica10,
    glutBitmapHelvetica12, glutBitmapHelvetica18
);

#[derive(Clone, Copy)]
pub enum Font {
    Bitmap(&'static BitmapFont),
    Stroke(&'static StrokeFont),
}

struct Handle {
    own: usize,
    global: usize,
    font: Font,
}

fn handles() -> &'static [Handle] {
    static TABLE: OnceLock<Vec<Handle>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let entries: [(&FontSymbol, &CStr, Font); 9] = [
            (&glutStrokeRoman, c"glutStrokeRoman", Font::Stroke(&stroke_data::ROMAN)),
            (&glutStrokeMonoRoman, c"glutStrokeMonoRoman", Font::Stroke(&stroke_data::MONO_ROMAN)),
            (&glutBitmap9By15, c"glutBitmap9By15", Font::Bitmap(&bitmap_data::FIXED_9X15)),
            (&glutBitmap8By13, c"glutBitmap8By13", Font::Bitmap(&bitmap_data::FIXED_8X13)),
            (&glutBitmapTimesRoman10, c"glutBitmapTimesRoman10", Font::Bitmap(&bitmap_data::TIMES_ROMAN_10)),
            (&glutBitmapTimesRoman24, c"glutBitmapTimesRoman24", Font::Bitmap(&bitmap_data::TIMES_ROMAN_24)),
            (&glutBitmapHelvetica10, c"glutBitmapHelvetica10", Font::Bitmap(&bitmap_data::HELVETICA_10)),
            (&glutBitmapHelvetica12, c"glutBitmapHelvetica12", Font::Bitmap(&bitmap_data::HELVETICA_12)),
            (&glutBitmapHelvetica18, c"glutBitmapHelvetica18", Font::Bitmap(&bitmap_data::HELVETICA_18)),
        ];
        entries
            .into_iter()
            .map(|(sym, name, font)| Handle {
                own: sym as *const FontSymbol as usize,
                global: gl::lookup(name) as usize,
                font,
            })
            .collect()
    })
}

/// The font a handle names. Small integers 0..=8 (the handle values of the
/// Windows header) are accepted too.
pub fn by_handle(handle: *const c_void) -> Option<Font> {
    let h = handle as usize;
    let table = handles();
    if h <= 8 {
        return Some(table[h].font);
    }
    table.iter().find(|e| e.own == h || e.global == h).map(|e| e.font)
}

pub fn bitmap_by_handle(handle: *const c_void) -> Option<&'static BitmapFont> {
    match by_handle(handle)? {
        Font::Bitmap(f) => Some(f),
        Font::Stroke(_) => None,
    }
}

pub fn stroke_by_handle(handle: *const c_void) -> Option<&'static StrokeFont> {
    match by_handle(handle)? {
        Font::Stroke(f) => Some(f),
        Font::Bitmap(_) => None,
    }
}

/// Pixel-store state freeglut sets around glBitmap (and restores with the
/// client attribute stack).
fn with_glyph_unpacking(draw: impl FnOnce()) {
    gl::push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT);
    gl::pixel_store(gl::UNPACK_SWAP_BYTES, 0);
    gl::pixel_store(gl::UNPACK_LSB_FIRST, 0);
    gl::pixel_store(gl::UNPACK_ROW_LENGTH, 0);
    gl::pixel_store(gl::UNPACK_SKIP_ROWS, 0);
    gl::pixel_store(gl::UNPACK_SKIP_PIXELS, 0);
    gl::pixel_store(gl::UNPACK_ALIGNMENT, 1);
    draw();
    gl::pop_client_attrib();
}

impl BitmapFont {
    fn glyph(&self, c: u8) -> &'static [u8] {
        self.glyphs[c as usize]
    }

    pub fn width(&self, c: u8) -> i32 {
        self.glyph(c).first().copied().unwrap_or(0) as i32
    }

    fn draw_glyph(&self, c: u8) {
        let g = self.glyph(c);
        let w = self.width(c);
        gl::bitmap(w, self.height, self.xorig, self.yorig, w as f32, 0.0, g.get(1..).unwrap_or(&[]));
    }

    pub fn draw_char(&self, c: u8) {
        with_glyph_unpacking(|| self.draw_glyph(c));
    }

    /// Draws a string; a newline moves the raster position back to the start
    /// of the line and one font height down.
    pub fn draw_string(&self, s: &[u8]) {
        if s.is_empty() {
            return;
        }
        with_glyph_unpacking(|| {
            let mut x = 0.0f32;
            for &c in s {
                if c == b'\n' {
                    gl::bitmap(0, 0, 0.0, 0.0, -x, -(self.height as f32), &[]);
                    x = 0.0;
                } else {
                    self.draw_glyph(c);
                    x += self.width(c) as f32;
                }
            }
        });
    }

    /// Width of the longest line.
    pub fn length(&self, s: &[u8]) -> i32 {
        let mut best = 0;
        for line in s.split(|&c| c == b'\n') {
            best = best.max(line.iter().map(|&c| self.width(c)).sum());
        }
        best
    }
}

impl StrokeFont {
    pub fn char(&self, c: i32) -> Option<&'static StrokeChar> {
        let i = usize::try_from(c).ok()?;
        self.chars.get(i)?.as_ref()
    }

    pub fn draw_char(&self, c: i32) {
        let Some(ch) = self.char(c) else { return };
        draw_strips(ch);
        gl::translate(ch.right, 0.0, 0.0);
    }

    pub fn draw_string(&self, s: &[u8]) {
        let mut length = 0.0f32;
        for &c in s {
            if c as usize >= self.chars.len() {
                continue;
            }
            if c == b'\n' {
                gl::translate(-length, -self.height, 0.0);
                length = 0.0;
            } else if let Some(ch) = self.char(c as i32) {
                draw_strips(ch);
                length += ch.right;
                gl::translate(ch.right, 0.0, 0.0);
            }
        }
    }

    pub fn width(&self, c: i32) -> f32 {
        self.char(c).map_or(0.0, |ch| ch.right)
    }

    pub fn length(&self, s: &[u8]) -> f32 {
        let mut best = 0.0f32;
        let mut line = 0.0f32;
        for &c in s {
            if c as usize >= self.chars.len() {
                continue;
            }
            if c == b'\n' {
                best = best.max(line);
                line = 0.0;
            } else if let Some(ch) = self.char(c as i32) {
                line += ch.right;
            }
        }
        best.max(line)
    }
}

fn draw_strips(ch: &StrokeChar) {
    for strip in ch.strips {
        gl::begin(gl::LINE_STRIP);
        for p in strip.iter() {
            gl::vertex2(p[0], p[1]);
        }
        gl::end();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_fonts_are_monospaced() {
        for c in 32u8..127 {
            assert_eq!(bitmap_data::FIXED_8X13.width(c), 8);
            assert_eq!(bitmap_data::FIXED_9X15.width(c), 9);
        }
        assert_eq!(bitmap_data::FIXED_8X13.height, 14);
        assert_eq!(bitmap_data::HELVETICA_18.height, 23);
    }

    #[test]
    fn glyph_rows_match_their_width() {
        for f in [&bitmap_data::FIXED_8X13, &bitmap_data::TIMES_ROMAN_24, &bitmap_data::HELVETICA_12] {
            assert_eq!(f.glyphs.len(), 256);
            for g in f.glyphs {
                let w = g[0] as usize;
                assert_eq!(g.len(), 1 + f.height as usize * w.div_ceil(8));
            }
        }
    }

    #[test]
    fn mono_roman_has_one_advance_and_lengths_take_the_longest_line() {
        let f = &stroke_data::MONO_ROMAN;
        let w = f.width('A' as i32);
        assert!(w > 100.0 && w < 110.0, "{w}");
        assert_eq!(f.width('i' as i32), w);
        assert_eq!(f.length(b"ab\nabc"), 3.0 * w);
        assert_eq!(bitmap_data::FIXED_8X13.length(b"abc\nab"), 24);
    }

    #[test]
    fn small_integer_handles_name_the_windows_fonts() {
        assert!(matches!(by_handle(std::ptr::null()), Some(Font::Stroke(_))));
        assert!(matches!(by_handle(3 as *const c_void), Some(Font::Bitmap(_))));
        let own = &glutBitmapHelvetica18 as *const FontSymbol as *const c_void;
        assert_eq!(bitmap_by_handle(own).map(|f| f.height), Some(23));
        assert!(stroke_by_handle(own).is_none());
    }
}
