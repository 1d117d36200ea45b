//! Deep recursion without stack overflow: the recursive walks over expressions (printing,
//! comparison, `subs`, `diff`, `expand`, evaluation) call [`deep`] at every level.
//!
//! Invariant: a recursive walk over an expression tree never overflows the thread's stack,
//! however deep the tree. [`deep`] runs its closure on the current stack while at least
//! [`RED_ZONE`] bytes of it are left, and otherwise on a fresh heap-allocated stack segment
//! of [`SEGMENT`] bytes (the `stacker` crate, as rustc itself does for deep recursion). The
//! depth is then bounded only by memory, which the chapter program's memory limit caps; a
//! walk 100 000 levels deep runs on a 2 MiB thread (`tests/bad_input.rs`). The check reads
//! the stack pointer and a thread-local limit at every level; its cost on the engine
//! benchmarks (`benches/core.rs`) is not measured yet.

/// Bytes of stack that must be left before a level runs on the current stack. A level of
/// the deepest walks (printing in a debug build) takes a few KiB; this leaves a wide margin.
pub(crate) const RED_ZONE: usize = 128 * 1024;

/// Size of each new stack segment.
pub(crate) const SEGMENT: usize = 4 * 1024 * 1024;

/// Runs `level` with at least [`RED_ZONE`] bytes of stack available.
#[inline]
pub(crate) fn deep<R>(level: impl FnOnce() -> R) -> R {
    stacker::maybe_grow(RED_ZONE, SEGMENT, level)
}
