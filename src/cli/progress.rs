//! Progress on standard error while a long command works: a line rewritten in
//! place every half second on a terminal, a new line every five seconds
//! otherwise (a log keeps every line).

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use super::{say, stderr_is_terminal};

/// Runs `work` while a thread reports `line()` on standard error; the last
/// line is reported when the work is done.
pub fn while_working<T: Send>(
    line: impl Fn() -> String + Sync,
    work: impl FnOnce() -> T + Send,
) -> T {
    let terminal = stderr_is_terminal();
    let done = AtomicBool::new(false);
    std::thread::scope(|scope| {
        let reporter = scope.spawn(|| {
            let every = Duration::from_millis(if terminal { 500 } else { 5000 });
            let tick = Duration::from_millis(50);
            let mut last = Instant::now();
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(tick);
                if last.elapsed() >= every {
                    last = Instant::now();
                    report(terminal, &line(), false);
                }
            }
            report(terminal, &line(), true);
        });
        let result = work();
        done.store(true, Ordering::Relaxed);
        let _ = reporter.join();
        result
    })
}

/// On a terminal the line replaces the last; the final one stays.
fn report(terminal: bool, line: &str, last: bool) {
    if terminal {
        use std::io::Write;
        let end = if last { "\n" } else { "" };
        let _ = write!(std::io::stderr().lock(), "\r\x1b[2Kkneesim: {line}{end}");
    } else {
        say(line);
    }
}
