//! libGLU.so: soname libGLU.so.1, GL from whichever libGL.so.1 the loader finds.
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGLU.so.1");
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,lazy");
    println!("cargo:rustc-link-lib=dylib=GL");
    println!("cargo:rerun-if-changed=build.rs");
}
