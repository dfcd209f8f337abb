//! The scenarios and the gait data built into the binary, so that kneesim
//! runs from any folder without its checkout.

/// A scenario built into the binary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Builtin {
    /// The name `--scenario` takes.
    pub name: &'static str,
    /// Where it lives in a checkout.
    pub file: &'static str,
    /// What it is, in a line.
    pub summary: &'static str,
    pub text: &'static str,
}

impl Builtin {
    /// How messages name it.
    pub fn source(&self) -> String {
        format!("{} (built in)", self.file)
    }
}

/// A built-in scenario named `NAME`, from `scenarios/NAME.toml`: its file and
/// text follow from the name.
macro_rules! builtin {
    ($name:literal, $summary:literal) => {
        Builtin {
            name: $name,
            file: concat!("scenarios/", $name, ".toml"),
            summary: $summary,
            text: include_str!(concat!("../../scenarios/", $name, ".toml")),
        }
    };
}

/// Every built-in scenario; the first is the default.
pub const BUILTINS: &[Builtin] = &[
    builtin!(
        "paper",
        "the published study: the substitute knee calibrated to the published healthy knee"
    ),
    builtin!(
        "substitute",
        "the uncalibrated substitute knee (MRI-based lenhart2015 geometry), published stiffnesses"
    ),
    builtin!(
        "paper-gastrocnemius",
        "beyond the published model: the knee with a gastrocnemius, calibrated to the published healthy knee"
    ),
    builtin!(
        "physiological",
        "beyond the published model: a knee with a gastrocnemius calibrated to loads measured in vivo in level walking (TF 2.5-2.8 BW), the hamstrings at the activation walking needs"
    ),
    builtin!(
        "substitute-gastrocnemius",
        "the substitute knee with a gastrocnemius (beyond the published model)"
    ),
];

/// The built-in scenario named `name`.
pub fn builtin(name: &str) -> Option<&'static Builtin> {
    BUILTINS.iter().find(|b| b.name == name)
}

/// The built-in scenarios' names, for a message (`paper, substitute, …`).
pub fn names() -> String {
    BUILTINS
        .iter()
        .map(|b| b.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The default scenario: the published study.
pub fn default_builtin() -> &'static Builtin {
    &BUILTINS[0]
}

/// The gait data the built-in scenarios name, built in too.
pub const GAIT: &str = include_str!("../../scenarios/gait/winter-normal.csv");
/// The `gait` value that names the built-in gait data: it is used when no
/// such file exists beside the scenario.
pub const GAIT_PATH: &str = "gait/winter-normal.csv";
/// How messages name the built-in gait data.
pub const GAIT_SOURCE: &str = "scenarios/gait/winter-normal.csv (built in)";
