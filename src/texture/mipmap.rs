//! GL_GENERATE_MIPMAP (GL 1.4 §3.8.8): levels base+1 ..= q rebuilt from
//! the base level whenever the base level's texels change.
//!
//! In: a texture object with its base level. Out: the other levels, each
//! half the size of the one before (down to 1), with its internal format and
//! border.
//!
//! The filter is Mesa 22's on llvmpipe, measured: a blit with bilinear
//! sampling exactly between texels, i.e. a 2×2 (×2) box filter on the bytes
//! the sampler reads, done one axis after the other (s, then t, then r),
//! each step the average of two bytes rounded half up ((a + b + 1) / 2): a
//! 2×2 block 200, 100 / 50, 51 gives 150 and 51, then 101 (the plain mean is
//! 100.25). The blit then writes those bytes into the format as glCopyTexImage
//! writes framebuffer bytes (`InternalFormat::stored_from_framebuffer`: RGB5
//! truncates, b >> 3; 400 random RGB5 2×2 blocks all as Mesa). Formats of
//! more than 8 bits average their exact components instead, in f32 as
//! llvmpipe's blit does. Measured
//! agreement: every texel of every level for RGBA, RGB, RGB5, RGB5_A1,
//! R3_G3_B2, ALPHA, LUMINANCE_ALPHA, LUMINANCE4_ALPHA4, LUMINANCE16, INTENSITY,
//! RGBA4, RGBA16 and 3D textures; RGB10 and RGB10_A2 levels read back as
//! bytes are within 1/255 of Mesa's (about 5 % of their components differ).

use crate::state::texture::TextureObject;

use super::image::TexImage;
use super::specify::put_level;

/// The two source indices (stored array, border included) a destination
/// index `j` of a halved axis averages.
fn sources(j: usize, border: usize, dst_inner: usize, src_inner: usize) -> [usize; 2] {
    if border == 1 && j == 0 {
        return [0, 0];
    }
    if border == 1 && j == dst_inner + 1 {
        return [src_inner + 1, src_inner + 1];
    }
    let i = j - border;
    if src_inner == 1 {
        [border, border]
    } else {
        [2 * i + border, 2 * i + 1 + border]
    }
}

/// Halves `src` along each of its `dims` dimensions.
fn halve(src: &TexImage, dims: usize) -> TexImage {
    let b = src.border;
    let inner = |n: usize, d: usize| if dims > d { n - 2 * b } else { n };
    let src_inner = [inner(src.width, 0), inner(src.height, 1), inner(src.depth, 2)];
    let dst_inner: [usize; 3] = std::array::from_fn(|d| if dims > d { (src_inner[d] / 2).max(1) } else { src_inner[d] });
    let stored = |d: usize| if dims > d { dst_inner[d] + 2 * b } else { dst_inner[d] };
    let (w, h, depth) = (stored(0), stored(1), stored(2));
    let format = src.format();
    let mut dst = TexImage::filled(w, h, depth, b, &format, [0.0; 4]);
    let axis = |j: usize, d: usize| if dims > d { sources(j, b, dst_inner[d], src_inner[d]) } else { [j, j] };
    let wide = !src.wide.is_empty();
    let at = |x: usize, y: usize, z: usize| (z * src.height + y) * src.width + x;
    for z in 0..depth {
        let zs = axis(z, 2);
        for y in 0..h {
            let ys = axis(y, 1);
            for x in 0..w {
                let xs = axis(x, 0);
                let i = (z * h + y) * w + x;
                if wide {
                    // llvmpipe's f32 blit: components c / max, lerped by ½ one
                    // axis after the other, then c · max rounded half to even
                    // (RGBA16: 800 random 2×2 blocks all as Mesa).
                    let bits = format.slot_bits();
                    let c = |x, y, z| -> [f32; 4] {
                        let v = src.wide[at(x, y, z)];
                        std::array::from_fn(|k| v[k] as f32 * (1.0 / ((1u32 << bits[k]) - 1) as f32))
                    };
                    let lerp = |a: [f32; 4], b: [f32; 4]| -> [f32; 4] { std::array::from_fn(|k| a[k] + 0.5 * (b[k] - a[k])) };
                    let row = |y, z| lerp(c(xs[0], y, z), c(xs[1], y, z));
                    let slice = |z| lerp(row(ys[0], z), row(ys[1], z));
                    let v = lerp(slice(zs[0]), slice(zs[1]));
                    let rgba = std::array::from_fn(|k| {
                        let max = ((1u32 << bits[k]) - 1) as f32;
                        (v[k] * max).round_ties_even() as f64 / max as f64
                    });
                    dst.store(i, &format, rgba);
                } else {
                    let t = |x, y, z| src.texels[at(x, y, z)];
                    let avg = |a: [u8; 4], b: [u8; 4]| -> [u8; 4] { std::array::from_fn(|k| (a[k] as u16 + b[k] as u16).div_ceil(2) as u8) };
                    let row = |y, z| avg(t(xs[0], y, z), t(xs[1], y, z));
                    let slice = |z| avg(row(ys[0], z), row(ys[1], z));
                    // The blit writes its bytes as a copy writes the framebuffer's.
                    dst.store_copied(i, &format, avg(slice(zs[0]), slice(zs[1])));
                }
            }
        }
    }
    dst
}

/// Rebuilds levels base+1 ..= q of `face` from its base level (nothing
/// when the base level is missing or empty).
pub fn generate(object: &mut TextureObject, face: usize) {
    if object.base_level < 0 {
        return;
    }
    let base = object.base_level as usize;
    let Some(first) = object.image(face, base).cloned() else { return };
    let size = object.inner_size(&first);
    if size.contains(&0) {
        return;
    }
    let dims = object.target.dims();
    let largest = size.iter().copied().max().unwrap_or(1);
    let last = (base + largest.ilog2() as usize).min(object.max_level.max(0) as usize).min(object.target.max_levels() - 1);
    let mut previous = first;
    for level in base + 1..=last {
        let next = halve(&previous, dims);
        put_level(object, face, level, Some(next.clone()));
        previous = next;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consts::*;
    use crate::state::texture::TextureTarget;
    use crate::texture::image::InternalFormat;

    fn image(w: usize, h: usize, format: u32, bytes: &[[u8; 4]]) -> TexImage {
        let f = InternalFormat::decode(format as i32).unwrap();
        let mut img = TexImage::filled(w, h, 1, 0, &f, [0.0; 4]);
        for (i, b) in bytes.iter().enumerate() {
            img.store(i, &f, b.map(|c| c as f64 / 255.0));
        }
        img
    }

    #[test]
    fn averages_round_half_up_one_axis_at_a_time() {
        // Measured on Mesa 22 llvmpipe (glGetTexImage of level 1).
        let mut t = TextureObject::new(TextureTarget::Tex2D);
        t.faces[0].push(Some(image(2, 2, GL_RGBA, &[[1, 2, 1, 200], [1, 0, 1, 100], [1, 1, 0, 50], [0, 0, 0, 51]])));
        generate(&mut t, 0);
        assert_eq!(t.image(0, 1).unwrap().texels.as_slice(), vec![[1, 1, 1, 101]]);
        let mut t = TextureObject::new(TextureTarget::Tex2D);
        t.faces[0].push(Some(image(4, 1, GL_RGBA, &[[0, 0, 0, 0], [1, 3, 255, 254], [10, 20, 30, 40], [11, 21, 31, 41]])));
        generate(&mut t, 0);
        assert_eq!(t.image(0, 1).unwrap().texels.as_slice(), vec![[1, 2, 128, 127], [11, 21, 31, 41]]);
        assert_eq!(t.image(0, 2).unwrap().texels.as_slice(), vec![[6, 12, 80, 84]]);
        assert!(t.image(0, 3).is_none());
    }

    #[test]
    fn narrow_formats_average_their_bytes_then_store() {
        let mut t = TextureObject::new(TextureTarget::Tex2D);
        t.faces[0].push(Some(image(4, 1, GL_RGB5, &[[0, 0, 0, 0], [1, 3, 255, 254], [10, 20, 30, 40], [11, 21, 31, 41]])));
        generate(&mut t, 0);
        // Bytes (0, 8) → 4 → 5-bit 0; (0, 255) → 128 → 16 (132); (16, 24) → 20 → 2 (16).
        assert_eq!(t.image(0, 1).unwrap().texels.as_slice(), vec![[0, 0, 132, 255], [8, 16, 33, 255]]);
    }

    #[test]
    fn max_level_stops_generation() {
        let mut t = TextureObject::new(TextureTarget::Tex2D);
        t.max_level = 1;
        t.faces[0].push(Some(image(4, 4, GL_RGBA, &[[9, 9, 9, 9]; 16])));
        generate(&mut t, 0);
        assert!(t.image(0, 1).is_some() && t.image(0, 2).is_none());
    }
}
