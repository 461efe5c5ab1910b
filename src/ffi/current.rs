//! Finding the current context from a GL call.
//!
//! In a shared library a thread-local is reached through `__tls_get_addr`
//! and the accessor around it: ~15 instructions of a glColor3f's ~50. Mesa
//! avoids it with initial-exec TLS, which Rust does not offer on stable. So
//! one thread, the first to make a context current while no other thread
//! holds the fast slot, is recognised by its thread pointer instead (a
//! register read on x86-64 Linux: `%fs:0` holds the thread control block's
//! own address, unique among live threads) and reaches its slot through
//! `context::FAST_SLOT`; every other thread takes the thread-local lookup.
//! `context::CurrentSlot` says why a key read there that equals the
//! reader's own names the reader's live slot. Elsewhere the lookup is the
//! thread-local one always.

use std::sync::atomic::Ordering;

use crate::context::{self, Context};

/// This thread's key: its thread pointer (never 0 or `context::CLAIMING`).
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
#[inline(always)]
fn thread_key() -> usize {
    let key: usize;
    // SAFETY: on x86-64 Linux (glibc and musl alike, as the TLS ABI
    // requires) the word at %fs:0 is the thread pointer itself; reading it
    // has no side effects.
    unsafe {
        std::arch::asm!("mov {}, qword ptr fs:[0]", out(reg) key, options(nostack, readonly, preserves_flags, pure));
    }
    key
}

/// Runs `f` on this thread's current context; `None` when there is none.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
#[inline(always)]
pub(super) fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    let fast = &context::FAST_SLOT;
    if thread_key() == fast.thread.load(Ordering::Relaxed) {
        let slot = fast.slot.load(Ordering::Relaxed);
        // SAFETY: `fast.thread` holds this thread's own key, which only
        // this thread writes there, after it wrote `fast.slot`: the address
        // of its thread-local slot, which lives until the thread exits
        // (whose destructor clears `fast.thread` first).
        unsafe { &*slot }.with(f)
    } else {
        slow_with_current(f)
    }
}

#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
#[inline(never)]
fn slow_with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    context::with_current(f)
}

/// After a context was made current on this thread: the fast slot, if free.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub(super) fn claim_fast_slot() {
    context::claim_fast_slot(thread_key())
}

/// In a fork's child: the fast slot of a thread that did not fork is freed.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub(super) fn after_fork_in_child() {
    context::fast_slot_after_fork(thread_key())
}

#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
#[inline(always)]
pub(super) fn with_current<R>(f: impl FnOnce(&mut Context) -> R) -> Option<R> {
    context::with_current(f)
}

#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
pub(super) fn claim_fast_slot() {}

#[cfg(not(all(target_arch = "x86_64", target_os = "linux")))]
pub(super) fn after_fork_in_child() {}
