//! Signals around writing files: a file being written is finished and put in
//! place before an interrupt (SIGINT, SIGTERM, SIGHUP) takes effect, so an
//! interrupted command leaves its previous output or its new one, never a
//! part; and a file-size limit (`ulimit -f`) fails the write with an error
//! instead of killing the process half-way through it.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM, SIGXFSZ};
use signal_hook::low_level::emulate_default_handler;

/// Whether an interrupt ends the process at once (not while a file is being
/// put in place), and the interrupt that arrived meanwhile.
struct Held {
    immediate: Arc<AtomicBool>,
    pending: Arc<AtomicUsize>,
}

fn held() -> Option<&'static Held> {
    static HELD: OnceLock<Option<Held>> = OnceLock::new();
    HELD.get_or_init(|| {
        let held = Held {
            immediate: Arc::new(AtomicBool::new(true)),
            pending: Arc::new(AtomicUsize::new(0)),
        };
        for signal in [SIGINT, SIGTERM, SIGHUP] {
            signal_hook::flag::register_conditional_default(signal, held.immediate.clone()).ok()?;
            signal_hook::flag::register_usize(signal, held.pending.clone(), signal as usize)
                .ok()?;
        }
        Some(held)
    })
    .as_ref()
}

/// Runs `work` (a file's write and rename) with interrupts held off; one
/// that arrived meanwhile then ends the process as it would have.
pub fn held_off<T>(work: impl FnOnce() -> T) -> T {
    let Some(held) = held() else {
        return work();
    };
    held.immediate.store(false, Ordering::SeqCst);
    let out = work();
    held.immediate.store(true, Ordering::SeqCst);
    let signal = held.pending.swap(0, Ordering::SeqCst);
    if signal != 0 {
        let _ = emulate_default_handler(signal as i32);
    }
    out
}

/// Whether an interrupt arrived while interrupts are held off: a write that
/// takes long (a shard written as its knees are studied) checks it and
/// stops, so its file is not put in place and the interrupt takes effect
/// as the hold ends.
pub fn interrupt_pending() -> bool {
    held().is_some_and(|held| held.pending.load(Ordering::SeqCst) != 0)
}

/// A write past the file-size limit returns an error (EFBIG), which the
/// writer reports, instead of SIGXFSZ ending the process with a partial
/// temporary file left behind.
pub fn file_size_limit_is_an_error() {
    let _ = signal_hook::flag::register(SIGXFSZ, Arc::new(AtomicBool::new(false)));
}
