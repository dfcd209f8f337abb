//! Progress on standard error while a long command works: a line rewritten in
//! place every half second on a terminal, a new line every five seconds
//! otherwise (a log keeps every line); for work that counts its items, a
//! progress bar on a terminal.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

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

/// The line said when the work has ended: how long it took, or, where it
/// stopped early (a failed write), how far it got.
fn last_line(what: &str, done: usize, total: usize, took: Duration) -> String {
    let seconds = took.as_secs_f64();
    if done < total {
        format!("{what}: stopped after {done} of {total} in {seconds:.2} s")
    } else {
        format!(
            "{what}: {total} done in {seconds:.2} s ({:.2} ms each)",
            1e3 * seconds / total.max(1) as f64
        )
    }
}

/// Runs `work`, which counts what it has finished in `done` (of `total`):
/// on a terminal with a progress bar on standard error, otherwise with a
/// line every five seconds; then a last line with the time the work took.
pub fn counting<T: Send>(
    what: &str,
    total: usize,
    done: &AtomicUsize,
    work: impl FnOnce() -> T + Send,
) -> T {
    let began = Instant::now();
    // The work's own time, for the last line (the reporter stops after it).
    let took = std::sync::OnceLock::new();
    let timed = || {
        let result = work();
        let _ = took.set(began.elapsed());
        result
    };
    let line = || match took.get() {
        Some(t) => last_line(what, done.load(Ordering::Relaxed), total, *t),
        None => format!(
            "{what}: {} of {total} done, {:.1} s",
            done.load(Ordering::Relaxed),
            began.elapsed().as_secs_f64()
        ),
    };
    if !stderr_is_terminal() {
        return while_working(line, timed);
    }
    let style = ProgressStyle::with_template(
        "kneesim: {msg} [{wide_bar}] {pos}/{len} ({elapsed}, about {eta} to go)",
    )
    .expect("a valid template")
    .progress_chars("=> ");
    let bar = ProgressBar::new(total as u64)
        .with_style(style)
        .with_message(what.to_string());
    let finished = AtomicBool::new(false);
    let result = std::thread::scope(|scope| {
        scope.spawn(|| {
            while !finished.load(Ordering::Relaxed) {
                bar.set_position(done.load(Ordering::Relaxed) as u64);
                std::thread::sleep(Duration::from_millis(100));
            }
        });
        let result = timed();
        finished.store(true, Ordering::Relaxed);
        result
    });
    bar.finish_and_clear();
    say(&line());
    result
}

#[cfg(test)]
mod tests {
    use super::last_line;
    use std::time::Duration;

    #[test]
    fn the_last_line_says_how_far_work_that_stopped_got() {
        let took = Duration::from_millis(1500);
        assert_eq!(
            last_line("knees", 4, 4, took),
            "knees: 4 done in 1.50 s (375.00 ms each)"
        );
        assert_eq!(
            last_line("knees", 3, 4, took),
            "knees: stopped after 3 of 4 in 1.50 s"
        );
    }
}
