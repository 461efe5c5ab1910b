//! Link setup for libglut.so: the soname a program records, and the GL library
//! it needs at run time (whichever libGL.so.1 the loader finds first: Mesa's
//! OSMesa in target/dropin-mesa, fixedgl in target/dropin).
fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libglut.so.3");
    // Lazy binding: a GL library that lacks an entry point GLUT never calls
    // (fixedgl while it grows) must not stop the library from loading.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-z,lazy");
    println!("cargo:rustc-link-lib=dylib=GL");
    println!("cargo:rerun-if-changed=build.rs");
}
