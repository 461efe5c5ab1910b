//! The core cdylib is the drop-in libGL: give it that soname, so programs
//! linked against it record `libGL.so.1` as they do with any libGL.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
    println!("cargo:rerun-if-changed=build.rs");
}
