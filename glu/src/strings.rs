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
        assert!(check_extension(b"GL_ARB_foo", b"GL_EXT_a GL_ARB_foo GL_b"));
        assert!(!check_extension(b"GL_ARB_fo", b"GL_ARB_foo"));
        assert!(!check_extension(b"", b"GL_ARB_foo"));
    }
}
