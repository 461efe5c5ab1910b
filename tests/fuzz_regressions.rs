//! The fuzz decoder (fuzz/src/decode.rs) on the inputs kept in
//! fuzz/regressions/ and on 300 seeded inputs of the stable driver's
//! generator, among them seed 392, which hung (exponential display-list
//! fan-out) until the decoder bounded list calls per compiled list. Any panic,
//! including one the C boundary catches, fails the test.
extern crate fixedgl;

#[path = "../fuzz/src/decode.rs"]
mod decode;

use std::sync::atomic::{AtomicUsize, Ordering};

static PANICS: AtomicUsize = AtomicUsize::new(0);

/// The stable driver's input for a seed (fuzz/src/bin/drive.rs).
fn input(seed: u64) -> Vec<u8> {
    let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    };
    let len = 16 + (next() % 4080) as usize;
    (0..len).map(|_| next() as u8).collect()
}

#[test]
fn fuzz_regressions_and_seeds() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        PANICS.fetch_add(1, Ordering::SeqCst);
        default(info);
    }));
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/regressions");
    let mut kept = 0;
    for entry in std::fs::read_dir(&dir).expect("fuzz/regressions") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "bin") {
            decode::run(&std::fs::read(&path).expect("read input"));
            kept += 1;
        }
    }
    for seed in 1..=300 {
        decode::run(&input(seed));
    }
    assert!(kept > 0, "no inputs in fuzz/regressions/");
    assert_eq!(PANICS.load(Ordering::SeqCst), 0, "panics while replaying fuzz inputs");
}
