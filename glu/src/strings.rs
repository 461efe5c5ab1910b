//! gluErrorString, gluGetString and gluCheckExtension.

pub const VERSION: u32 = 100800;
pub const EXTENSIONS: u32 = 100801;

/// NUL-terminated, so the C side can return them as they are.
pub fn error_string(code: u32) -> Option<&'static [u8]> {
    Some(match code {
        0 => b"no error\0",
        0x0500 => b"invalid enumerant\0",
        0x0501 => b"invalid value\0",
        0x0502 => b"invalid operation\0",
        0x0503 => b"stack overflow\0",
        0x0504 => b"stack underflow\0",
        0x0505 => b"out of memory\0",
        0x8031 => b"table too large\0",
        100900 => b"invalid enumerant\0",
        100901 => b"invalid value\0",
        100902 => b"out of memory\0",
        100903 => b"incompatible gl version\0",
        100904 => b"invalid operation\0",
        100151 => b"tessellation: gluTessBeginPolygon was not called\0",
        100152 => b"tessellation: gluTessBeginContour was not called\0",
        100153 => b"tessellation: gluTessEndPolygon was not called\0",
        100154 => b"tessellation: gluTessEndContour was not called\0",
        100155 => b"tessellation: coordinate beyond GLU_TESS_MAX_COORD\0",
        100156 => b"tessellation: crossing edges need a combine callback\0",
        // GLU_NURBS_ERROR1..37, SGI's texts (spelling included).
        100251 => b"spline order un-supported\0",
        100252 => b"too few knots\0",
        100253 => b"valid knot range is empty\0",
        100254 => b"decreasing knot sequence knot\0",
        100255 => b"knot multiplicity greater than order of spline\0",
        100256 => b"gluEndCurve() must follow gluBeginCurve()\0",
        100257 => b"gluBeginCurve() must precede gluEndCurve()\0",
        100258 => b"missing or extra geometric data\0",
        100259 => b"can't draw piecewise linear trimming curves\0",
        100260 => b"missing or extra domain data\0",
        100261 => b"missing or extra domain data\0",
        100262 => b"gluEndTrim() must precede gluEndSurface()\0",
        100263 => b"gluBeginSurface() must precede gluEndSurface()\0",
        100264 => b"curve of improper type passed as trim curve\0",
        100265 => b"gluBeginSurface() must precede gluBeginTrim()\0",
        100266 => b"gluEndTrim() must follow gluBeginTrim()\0",
        100267 => b"gluBeginTrim() must precede gluEndTrim()\0",
        100268 => b"invalid or missing trim curve\0",
        100269 => b"gluBeginTrim() must precede gluPwlCurve()\0",
        100270 => b"piecewise linear trimming curve referenced twice\0",
        100271 => b"piecewise linear trimming curve and nurbs curve mixed\0",
        100272 => b"improper usage of trim data type\0",
        100273 => b"nurbs curve referenced twice\0",
        100274 => b"nurbs curve and piecewise linear trimming curve mixed\0",
        100275 => b"nurbs surface referenced twice\0",
        100276 => b"invalid property\0",
        100277 => b"gluEndSurface() must follow gluBeginSurface()\0",
        100278 => b"intersecting or misoriented trim curves\0",
        100279 => b"intersecting trim curves\0",
        100280 => b"UNUSED\0",
        100281 => b"unconnected trim curves\0",
        100282 => b"unknown knot error\0",
        100283 => b"negative vertex count encountered\0",
        100284 => b"negative byte-stride encounteed\0",
        100285 => b"unknown type descriptor\0",
        100286 => b"null control point reference\0",
        100287 => b"duplicate point on piecewise linear trimming curve\0",
        _ => return None,
    })
}

pub fn get_string(name: u32) -> Option<&'static [u8]> {
    match name {
        VERSION => Some(b"1.3\0"),
        EXTENSIONS => Some(b"\0"),
        _ => None,
    }
}

/// Whether `name` is one of the space-separated words of `list`.
pub fn check_extension(name: &[u8], list: &[u8]) -> bool {
    !name.is_empty() && list.split(|&c| c == b' ').any(|w| w == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings() {
        assert_eq!(error_string(0x0501), Some(&b"invalid value\0"[..]));
        assert_eq!(error_string(12345), None);
        for e in 100151..=100156 {
            assert!(error_string(e).is_some_and(|s| s.starts_with(b"tessellation: ") && s.ends_with(b"\0")));
        }
        assert_eq!(error_string(100157), None);
        assert!((100251..=100287).all(|e| error_string(e).is_some()));
        assert!(check_extension(b"GL_ARB_foo", b"GL_EXT_a GL_ARB_foo GL_b"));
        assert!(!check_extension(b"GL_ARB_fo", b"GL_ARB_foo"));
        assert!(!check_extension(b"", b"GL_ARB_foo"));
    }
}
