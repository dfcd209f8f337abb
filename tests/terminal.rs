//! End to end in a real terminal (tmux): start the interface, press keys, see
//! the screen change, quit, and find the terminal restored; ended by a signal
//! from outside, the same, with the signal's exit status.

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
    /// Runs `script` in a new 100×30 session and waits for the interface.
    fn start(&self, script: &str) {
        self.start_sized(script, 100, 30);
    }

    /// Runs `script` in a new `width × height` session and waits for the
    /// interface.
    fn start_sized(&self, script: &str, width: u16, height: u16) -> String {
        let (w, h) = (width.to_string(), height.to_string());
        self.run(&[
            "new-session",
            "-d",
            "-s",
            "kneesim",
            "-x",
            &w,
            "-y",
            &h,
            script,
        ]);
        self.wait_for("controls")
    }

    /// Sends keys to the session.
    fn send(&self, keys: &[&str]) {
        let mut args = vec!["send-keys", "-t", "kneesim"];
        args.extend_from_slice(keys);
        self.run(&args);
    }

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
    let first = tmux.start_sized(&script, 100, 30);

    // The study's story, key by key: the healthy knee alone, then the torn
    // ACL beside it, then compensation raised, its trade-off, and quit.
    let send = |keys: &[&str]| tmux.send(keys);
    assert!(
        first.contains("anterior tibial translation (mm)"),
        "{first}"
    );
    assert!(
        first.contains("● healthy") && first.contains("▲ comp100"),
        "{first}"
    );
    send(&["o"]);
    // The opening frame shows "● healthy  " already: wait for what `o` hides.
    let alone = tmux.wait_for_absence("◆ acld  ");
    assert!(
        alone.contains("● healthy  "),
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
    tmux.wait_for("keys (? Esc q close)");
    send(&["Escape"]);
    let closed = tmux.wait_for_absence("keys (? Esc q close)");
    assert!(
        closed.contains("trade-off of comp50"),
        "Esc closed the help only:\n{closed}"
    );
    // q leaves the trade-off, not the interface.
    send(&["q"]);
    tmux.wait_for_absence("trade-off of comp100");
    tmux.wait_for("hamstring activation (MIF)");
    // r asks first; a key bound to nothing keeps the edits.
    send(&["r"]);
    tmux.wait_for("reset every edit?");
    send(&["x"]);
    tmux.wait_for("reset cancelled: the edits are kept");
    // u undoes a step, Ctrl-R redoes it, each saying which.
    send(&["u"]);
    tmux.wait_for("undid: comp50 fraction 75 → 70 %");
    send(&["C-r"]);
    tmux.wait_for("redid: comp50 fraction 70 → 75 %");
    // q closes the innermost of what is open, the controls' focus (the
    // message goes with it, as with any key); then, over unsaved edits, it
    // asks once, and quits.
    send(&["q"]);
    let plain = tmux.wait_for("controls (Tab)");
    assert!(!plain.contains("redid: comp50"), "{plain}");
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

impl Tmux {
    /// `#{name}` of the pane, as tmux formats it.
    fn format(&self, name: &str) -> String {
        self.run(&["display", "-p", "-t", "kneesim", name])
            .trim()
            .to_string()
    }
}

/// Waits for a file to hold something, and reads it.
fn read_when_written(path: &std::path::Path) -> String {
    let started = Instant::now();
    loop {
        if let Ok(text) = std::fs::read_to_string(path)
            && !text.trim().is_empty()
        {
            return text;
        }
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "{} was never written",
            path.display()
        );
        sleep(Duration::from_millis(50));
    }
}

/// Ended from outside (`kill`, a closed connection), the interface hands the
/// terminal back as it found it: out of the alternate screen, the cursor
/// shown, line editing and echo on; it says how it ended, and exits with
/// 128 + the signal's number.
#[test]
fn a_signal_ends_the_interface_and_restores_the_terminal() {
    let bin = env!("CARGO_BIN_EXE_kneesim");
    for (name, number, edited) in [("TERM", 15, true), ("HUP", 1, false), ("INT", 2, true)] {
        let id = format!("{}-{name}", std::process::id());
        let tmux = Tmux {
            socket: format!("kneesim-signal-{id}"),
        };
        let dir = std::env::temp_dir();
        let pid_file = dir.join(format!("kneesim-pid-{id}"));
        let modes = dir.join(format!("kneesim-stty-signal-{id}"));
        // The inner shell writes its pid, then becomes kneesim (`exec`).
        let script = format!(
            "sh -c 'echo $$ > {pid}; exec {bin}'; echo \"status $?\"; stty -a > {modes}; sleep 60",
            pid = pid_file.display(),
            modes = modes.display(),
        );
        tmux.start(&script);
        if edited {
            // Focus the controls and raise the compensation: an unsaved edit.
            tmux.run(&["send-keys", "-t", "kneesim", "Tab", "Down", "Right"]);
            tmux.wait_for("comp50 [55%]");
        }
        assert_eq!(tmux.format("#{alternate_on}"), "1", "SIG{name}");
        let pid = read_when_written(&pid_file);
        let _ = std::fs::remove_file(&pid_file);
        let killed = Command::new("kill")
            .arg(format!("-{name}"))
            .arg(pid.trim())
            .status()
            .expect("kill runs");
        assert!(killed.success(), "kill -{name} {pid}");
        let after = tmux.wait_for("status ");
        assert!(
            after.contains(&format!("status {}", 128 + number)),
            "SIG{name}:\n{after}"
        );
        assert!(
            after.contains(&format!("ended by SIG{name}")),
            "SIG{name}:\n{after}"
        );
        assert_eq!(
            after.contains("unsaved edits were not saved"),
            edited,
            "SIG{name}:\n{after}"
        );
        assert!(
            !after.contains("controls"),
            "SIG{name}: the interface is still on screen:\n{after}"
        );
        assert_eq!(
            tmux.format("#{alternate_on}"),
            "0",
            "SIG{name}: still in the alternate screen"
        );
        assert_eq!(
            tmux.format("#{cursor_flag}"),
            "1",
            "SIG{name}: the cursor is hidden"
        );
        let stty = read_when_written(&modes);
        let _ = std::fs::remove_file(&modes);
        let flags: Vec<&str> = stty
            .split(|c: char| c.is_whitespace() || c == ';')
            .collect();
        assert!(
            flags.contains(&"icanon") && flags.contains(&"echo"),
            "SIG{name}: the terminal is still raw:\n{stty}"
        );
    }
}

/// A closed connection: the terminal hangs up, then SIGHUP arrives (as a
/// login shell passes it on); the interface still exits, with 129, though its
/// terminal is gone.
#[test]
fn a_hung_up_terminal_ends_the_interface() {
    let bin = env!("CARGO_BIN_EXE_kneesim");
    let id = format!("{}-hangup", std::process::id());
    let tmux = Tmux {
        socket: format!("kneesim-signal-{id}"),
    };
    let dir = std::env::temp_dir();
    let pid_file = dir.join(format!("kneesim-pid-{id}"));
    let status_file = dir.join(format!("kneesim-status-{id}"));
    // The outer shell outlives the hang-up to record the status.
    let script = format!(
        "trap '' HUP; sh -c 'echo $$ > {pid}; exec {bin}' 2>/dev/null; echo $? > {status}",
        pid = pid_file.display(),
        status = status_file.display(),
    );
    tmux.start(&script);
    let pid = read_when_written(&pid_file);
    let _ = std::fs::remove_file(&pid_file);
    tmux.run(&["kill-server"]);
    sleep(Duration::from_millis(300));
    let killed = Command::new("kill")
        .args(["-HUP", pid.trim()])
        .status()
        .expect("kill runs");
    assert!(killed.success(), "kill -HUP {pid}");
    let status = read_when_written(&status_file);
    let _ = std::fs::remove_file(&status_file);
    assert_eq!(status.trim(), "129");
}

/// Two knees in a real terminal, 160×48: the published knee compared with
/// the knee with a gastrocnemius (picked with `O`, compared with `C`); an
/// edit of comp100's window end saved with `s` (comp50's window stays as it
/// was), undone with `u`; the presentation layout left with q, the
/// interface still running; then comparing left with Esc, and a clean quit
/// that restores the terminal.
#[test]
fn comparing_two_knees_in_a_terminal() {
    let id = format!("{}-compare", std::process::id());
    let tmux = Tmux {
        socket: format!("kneesim-test-{id}"),
    };
    let bin = env!("CARGO_BIN_EXE_kneesim");
    // The saved file is written in the folder kneesim runs in.
    let dir = std::env::temp_dir().join(format!("kneesim-compare-{id}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let modes = dir.join("stty");
    let script = format!(
        "cd {dir}; {bin}; echo exit=$?; stty -a > {modes}; sleep 60",
        dir = dir.display(),
        modes = modes.display()
    );
    tmux.start_sized(&script, 160, 48);
    let send = |keys: &[&str]| tmux.send(keys);
    send(&["O"]);
    tmux.wait_for("open a scenario (Esc or q closes)");
    send(&["Down", "Down", "C"]);
    let both = tmux.wait_for("comparing paper with paper-gastrocnemius");
    assert!(
        both.contains("paper-gastrocnemius: ○ healthy"),
        "both knees in the legend:\n{both}"
    );
    // comp100, both knees' curves of it; then its window end, 60 → 61 %.
    send(&["4"]);
    tmux.wait_for("△ comp100");
    send(&["Tab", "Down", "Down", "Down", "Right"]);
    tmux.wait_for("61 % (was 60)");
    // s asks for the name, a free one offered; Enter writes it.
    send(&["s"]);
    tmux.wait_for("kneesim-edited.toml");
    send(&["Enter"]);
    let saved = tmux.wait_for("scenario written to");
    let file = dir.join("kneesim-edited.toml");
    let text = read_when_written(&file);
    let doc: toml::Value = toml::from_str(&text).expect("the saved file is TOML");
    let window = |i: usize| {
        let c = &doc["conditions"][i];
        let w = &c["activation"]["compensate"]["window-pct"];
        (
            c["name"].as_str().unwrap().to_string(),
            w[0].as_float().unwrap(),
            w[1].as_float().unwrap(),
        )
    };
    assert_eq!(
        window(2),
        ("comp50".to_string(), 7.0, 60.0),
        "{saved}\n{text}"
    );
    let (name, start, end) = window(3);
    assert!(name.starts_with("comp100"), "{text}");
    assert_eq!((start, end), (7.0, 61.0), "{text}");
    // Undone: the window end as it was.
    send(&["u"]);
    tmux.wait_for("undid: comp100 window end 61 → 60 %");
    // The presentation layout hides the controls; Esc brings them back and
    // the interface keeps running, still comparing.
    send(&["f"]);
    tmux.wait_for_absence("controls (Tab)");
    send(&["q"]);
    let back = tmux.wait_for("comparing paper with paper-gastrocnemius");
    assert!(
        back.contains("controls (Tab)"),
        "q left the presentation only:\n{back}"
    );
    // Esc again leaves compare mode, not the interface.
    send(&["Escape"]);
    let alone = tmux.wait_for("stopped comparing with paper-gastrocnemius");
    assert!(alone.contains("controls"), "{alone}");
    // In the plain view (the presentation layout took the focus back to
    // the plot) q asks once, since the undo left values other than those
    // saved, before it quits.
    send(&["q"]);
    let asked = tmux.wait_for("unsaved edits");
    assert!(asked.contains("controls"), "{asked}");
    send(&["q"]);
    let after = tmux.wait_for("exit=");
    assert!(after.contains("exit=0"), "{after}");
    assert!(
        !after.contains("controls"),
        "the interface is still on screen:\n{after}"
    );
    assert_eq!(
        tmux.format("#{alternate_on}"),
        "0",
        "still in the alternate screen"
    );
    let stty = read_when_written(&modes);
    let flags: Vec<&str> = stty
        .split(|c: char| c.is_whitespace() || c == ';')
        .collect();
    assert!(
        flags.contains(&"icanon") && flags.contains(&"echo"),
        "the terminal is still raw:\n{stty}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `kneesim --keys` opens the live interface at a prepared step: the screen
/// is the frame `kneesim render --keys` draws after the same keys (but for
/// the status line, where the live interface says how long a solve took), and
/// the interface goes on from there.
#[test]
fn the_interface_opens_after_prepared_keys() {
    let tmux = Tmux {
        socket: format!("kneesim-test-{}-keys", std::process::id()),
    };
    let bin = env!("CARGO_BIN_EXE_kneesim");
    let keys = "o234t";
    let script = format!("{bin} --keys {keys}; echo exit=$?; sleep 60");
    tmux.start_sized(&script, 80, 24);
    let live = tmux.wait_for("peak patellofemoral contact force");
    let out = Command::new(bin)
        .args(["render", "--size", "80x24", "--keys", keys])
        .output()
        .unwrap();
    assert!(out.status.success());
    let frame = String::from_utf8(out.stdout).unwrap();
    let rows = |s: &str| -> Vec<String> {
        s.lines()
            .take(23)
            .map(|l| l.trim_end().to_string())
            .collect()
    };
    assert_eq!(rows(&live), rows(&frame), "live:\n{live}\nrender:\n{frame}");
    // The interface goes on: `t` closes the trade-off, `q` quits.
    tmux.send(&["t"]);
    tmux.wait_for_absence("trade-off of comp100");
    tmux.send(&["q"]);
    tmux.wait_for("exit=0");
}

/// A lecturer's saved edit, opened beside the knee it was made from: the
/// save (pressed through `--keys`) names the file's knee after it, the
/// comparison pairs its `comp70` with the published `comp50` and names both
/// files, and the cut it saved in every condition is lifted in every one.
#[test]
fn a_saved_edit_compared_with_its_original_in_a_terminal() {
    let id = format!("{}-origin", std::process::id());
    let tmux = Tmux {
        socket: format!("kneesim-test-{id}"),
    };
    let bin = env!("CARGO_BIN_EXE_kneesim");
    let dir = std::env::temp_dir().join(format!("kneesim-origin-{id}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    // comp50 to 70 %, aPCL cut in every condition, saved.
    let edit = "<Tab><Down><Right><Right><Right><Right><Down><Down><Down><Down><Down><Down><Down><Down><Down><Right>s<Enter>";
    let script = format!(
        "cd {dir}; {bin} --keys '{edit}'; {bin} --scenario kneesim-edited.toml --compare paper --keys 3; echo exit=$?; sleep 60",
        dir = dir.display()
    );
    tmux.start_sized(&script, 160, 48);
    tmux.wait_for("scenario written to");
    let text = read_when_written(&dir.join("kneesim-edited.toml"));
    assert!(text.contains("name = \"kneesim-edited\""), "{text}");
    assert!(text.contains("edited-from = \"comp50\""), "{text}");
    // Quit the first interface: q leaves the controls, then quits (the
    // edits are saved: it does not ask).
    tmux.send(&["q"]);
    tmux.wait_for("controls (Tab)");
    tmux.send(&["q"]);
    let both = tmux.wait_for("comparing kneesim-edited (kneesim-edited.toml) with paper");
    assert!(both.contains("comp70"), "{both}");
    assert!(
        both.contains("paper: □ comp50"),
        "the original's comp50 beside it:\n{both}"
    );
    // The saved cut is every knee's own; ← → lifts it in every condition.
    tmux.send(&[
        "Tab", "Down", "Down", "Down", "Down", "Down", "Down", "Down", "Down", "Down", "Down",
        "Right",
    ]);
    tmux.wait_for("aPCL restored in every condition");
    tmux.send(&["Right"]);
    tmux.wait_for("aPCL cut again in every condition");
    // Each q closes what is open (the message, the controls' focus, the
    // comparison), the last quits.
    for _ in 0..6 {
        if tmux.screen().contains("exit=0") {
            break;
        }
        tmux.send(&["q"]);
        sleep(Duration::from_millis(400));
    }
    tmux.wait_for("exit=0");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The lecture's rule, in a terminal at 80×24: in every mode (the help, the
/// picker, the trade-off, the presentation view, the focus on the controls,
/// a typed value, a message, the comparison) `q` and then Esc close that
/// mode and nothing more; the interface runs until the plain view's `q`.
#[test]
fn q_and_esc_close_every_mode_and_only_it() {
    let tmux = Tmux {
        socket: format!("kneesim-test-{}-modes", std::process::id()),
    };
    let bin = env!("CARGO_BIN_EXE_kneesim");
    let script = format!("{bin} --compare paper-gastrocnemius --keys 3; echo exit=$?; sleep 60");
    tmux.start_sized(&script, 80, 24);
    let comparing = "comparing paper with paper-gastrocnemius";
    tmux.wait_for(comparing);
    // Still running and comparing: the screen comes back to the title (a
    // capture can catch a frame half drawn, so it is waited for).
    let running = |screen: &str, what: &str| {
        assert!(
            !screen.contains("exit="),
            "{what} ended the interface:\n{screen}"
        );
        let now = tmux.wait_for(comparing);
        assert!(!now.contains("exit="), "{what} ended the interface:\n{now}");
    };
    for close in ["q", "Escape"] {
        // (mode, keys that open it, what shows it open)
        for (mode, open, shown) in [
            ("help", "?", "help and keys"),
            ("picker", "O", "open a scenario"),
            ("trade-off", "t", "trade-off of comp50"),
            ("focus", "Tab", "▶ controls"),
        ] {
            tmux.send(&[open]);
            tmux.wait_for(shown);
            tmux.send(&[close]);
            let after = tmux.wait_for_absence(shown);
            running(&after, &format!("{close} in the {mode}"));
        }
        // The presentation view hides the controls; closed, they are back.
        tmux.send(&["f"]);
        tmux.wait_for_absence("controls (Tab)");
        tmux.send(&[close]);
        let after = tmux.wait_for("controls (Tab)");
        running(&after, &format!("{close} in the presentation view"));
    }
    // A typed value: q is a character there; Esc closes the line, and the
    // next Esc the focus (the message the line left goes with it).
    tmux.send(&["Tab", "Down", "Enter"]);
    tmux.wait_for("fraction, 0 % to 100 %");
    tmux.send(&["q"]);
    tmux.wait_for("q▏");
    tmux.send(&["Escape"]);
    let kept = tmux.wait_for("fraction kept");
    running(&kept, "Esc in a typed value");
    assert!(
        kept.contains("▶ controls"),
        "Esc closed the line only:\n{kept}"
    );
    tmux.send(&["Escape"]);
    let after = tmux.wait_for_absence("▶ controls");
    running(&after, "Esc on the controls");
    assert!(!after.contains("fraction kept"), "{after}");
    // The comparison, with q; then the plain view: Esc asks, q quits.
    tmux.send(&["q"]);
    let alone = tmux.wait_for("stopped comparing with paper-gastrocnemius");
    assert!(!alone.contains("exit="), "{alone}");
    tmux.send(&["Escape"]);
    tmux.wait_for("Esc again quits");
    tmux.send(&["x"]);
    let stayed = tmux.wait_for_absence("Esc again quits");
    assert!(
        !stayed.contains("exit="),
        "a key after Esc keeps it running:\n{stayed}"
    );
    tmux.send(&["q"]);
    tmux.wait_for("exit=0");
}
