//! End to end in a real terminal (tmux): start the interface, press keys, see
//! the screen change, quit, and find the terminal restored.

use std::process::Command;
use std::thread::sleep;
use std::time::{Duration, Instant};

struct Tmux {
    socket: String,
}

impl Tmux {
    fn run(&self, args: &[&str]) -> String {
        let out = Command::new("tmux")
            .arg("-L")
            .arg(&self.socket)
            .args(args)
            .output()
            .expect("tmux runs (it is on every machine of this project)");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn screen(&self) -> String {
        self.run(&["capture-pane", "-p", "-t", "kneesim"])
    }

    /// Waits until the screen shows `text`.
    fn wait_for(&self, text: &str) -> String {
        let started = Instant::now();
        loop {
            let screen = self.screen();
            if screen.contains(text) {
                return screen;
            }
            assert!(
                started.elapsed() < Duration::from_secs(30),
                "never saw {text:?}; the screen:\n{screen}"
            );
            sleep(Duration::from_millis(100));
        }
    }
}

impl Tmux {
    /// Waits until the screen no longer shows `text`.
    fn wait_for_absence(&self, text: &str) -> String {
        let started = Instant::now();
        loop {
            let screen = self.screen();
            if !screen.contains(text) {
                return screen;
            }
            assert!(
                started.elapsed() < Duration::from_secs(30),
                "{text:?} never went; the screen:\n{screen}"
            );
            sleep(Duration::from_millis(100));
        }
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        self.run(&["kill-server"]);
    }
}

#[test]
fn interface_runs_in_a_terminal_and_restores_it() {
    let tmux = Tmux {
        socket: format!("kneesim-test-{}", std::process::id()),
    };
    let bin = env!("CARGO_BIN_EXE_kneesim");
    // After the interface exits, say how, and record the terminal's modes.
    let modes = std::env::temp_dir().join(format!("kneesim-stty-{}", std::process::id()));
    let script = format!(
        "{bin}; echo exit=$?; stty -a > {}; sleep 60",
        modes.display()
    );
    tmux.run(&[
        "new-session",
        "-d",
        "-s",
        "kneesim",
        "-x",
        "100",
        "-y",
        "30",
        &script,
    ]);

    // The study's story, key by key: the healthy knee alone, then the torn
    // ACL beside it, then compensation raised, its trade-off, and quit.
    let send = |keys: &[&str]| {
        let mut args = vec!["send-keys", "-t", "kneesim"];
        args.extend_from_slice(keys);
        tmux.run(&args);
    };
    let first = tmux.wait_for("controls");
    assert!(
        first.contains("anterior tibial translation (mm)"),
        "{first}"
    );
    assert!(
        first.contains("● healthy") && first.contains("▲ comp100"),
        "{first}"
    );
    send(&["o"]);
    let alone = tmux.wait_for("● healthy  ");
    assert!(
        !alone.contains("◆ acld  "),
        "only the healthy knee:\n{alone}"
    );
    send(&["2"]);
    tmux.wait_for("◆ acld");
    send(&["3", "p"]);
    tmux.wait_for("hamstring activation (MIF)");
    // Focus the controls, pick the compensation and raise it to 75 %.
    send(&["Tab", "Down", "Right", "Right", "Right", "Right", "Right"]);
    tmux.wait_for("comp50 [75%]");
    send(&["t"]);
    tmux.wait_for("trade-off of comp50");
    tmux.wait_for("peak hamstring activation");
    send(&["?"]);
    tmux.wait_for("keys (? or Esc closes)");
    send(&["Escape"]);
    let closed = tmux.wait_for_absence("keys (? or Esc closes)");
    assert!(
        closed.contains("trade-off of comp50"),
        "Esc closed the help only:\n{closed}"
    );
    // Unsaved edits: q asks once, q again quits.
    send(&["q"]);
    tmux.wait_for("unsaved edits");
    send(&["q"]);
    let after = tmux.wait_for("exit=");
    assert!(after.contains("exit=0"), "{after}");
    assert!(
        !after.contains("controls"),
        "the interface is still on screen:\n{after}"
    );
    // Back in cooked mode: line editing and echo on again (`icanon`, `echo`).
    let started = Instant::now();
    let stty = loop {
        if let Ok(text) = std::fs::read_to_string(&modes)
            && !text.is_empty()
        {
            break text;
        }
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "stty never ran"
        );
        sleep(Duration::from_millis(50));
    };
    let _ = std::fs::remove_file(&modes);
    let flags: Vec<&str> = stty
        .split(|c: char| c.is_whitespace() || c == ';')
        .collect();
    assert!(
        flags.contains(&"icanon") && flags.contains(&"echo"),
        "the terminal is still raw:\n{stty}"
    );
}
