//! Reading C arguments: the only place GLUT dereferences caller pointers.
//! Each helper checks for NULL once and copies the data out.

use std::ffi::{c_char, c_int, CStr};

/// A NUL-terminated string (lossy UTF-8); `None` for NULL.
pub fn string(p: *const c_char) -> Option<String> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// The bytes of a NUL-terminated string; empty for NULL.
pub fn bytes(p: *const u8) -> Vec<u8> {
    if p.is_null() {
        return Vec::new();
    }
    unsafe { CStr::from_ptr(p as *const c_char) }.to_bytes().to_vec()
}

/// glutInit's `(int *argc, char **argv)`.
pub fn args(argc: *mut c_int, argv: *mut *mut c_char) -> Vec<String> {
    if argc.is_null() || argv.is_null() {
        return Vec::new();
    }
    let n = unsafe { *argc }.max(0) as usize;
    (0..n).filter_map(|i| string(unsafe { *argv.add(i) })).collect()
}

/// Rewrites argv in place so that it holds only `kept` (a subsequence of the
/// original arguments, in order), NULL-terminated, and updates argc.
pub fn set_args(argc: *mut c_int, argv: *mut *mut c_char, kept: &[String]) {
    if argc.is_null() || argv.is_null() {
        return;
    }
    let n = unsafe { *argc }.max(0) as usize;
    let mut out = 0;
    let mut k = kept.iter().peekable();
    for i in 0..n {
        let p = unsafe { *argv.add(i) };
        if let (Some(want), Some(have)) = (k.peek(), string(p)) {
            if **want == have {
                unsafe { *argv.add(out) = p };
                out += 1;
                k.next();
            }
        }
    }
    if out < n {
        unsafe { *argv.add(out) = std::ptr::null_mut() };
    }
    unsafe { *argc = out as c_int };
}

/// Three doubles (the sponge offset); zeros for NULL.
pub fn doubles3(p: *const f64) -> [f64; 3] {
    if p.is_null() {
        return [0.0; 3];
    }
    unsafe { [*p, *p.add(1), *p.add(2)] }
}

pub fn write_int(p: *mut c_int, v: c_int) {
    if !p.is_null() {
        unsafe { *p = v }
    }
}
