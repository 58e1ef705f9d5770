//! The FMUs of the workspace: which crate builds each, and what its files are called.

/// One FMU crate.
pub struct Fmu {
    /// The cargo package.
    pub package: &'static str,
    /// Its library name (the shared library is `lib<lib>.so`).
    pub lib: &'static str,
    /// Its describe tool (a binary target of the package).
    pub describe: &'static str,
    /// The model identifier: the archive's and the binary's name.
    pub identifier: &'static str,
    /// The crate's folder in the workspace; its `resources/` folder, when it has one, goes
    /// into both archives under `resources/`.
    pub dir: &'static str,
    /// Whether `cargo build-fmu` runs the demonstration on it.
    pub demonstrate: bool,
}

/// Every FMU `cargo build-fmu` builds.
pub const FMUS: &[Fmu] = &[
    Fmu {
        package: "aeroelastic-wing-fmu",
        lib: "aeroelastic_wing_fmu",
        describe: "describe-aeroelastic-wing",
        identifier: "AeroelasticWing",
        dir: "fmus/wing",
        demonstrate: true,
    },
    Fmu {
        package: "pitch-controller-fmu",
        lib: "pitch_controller_fmu",
        describe: "describe-pitch-controller",
        identifier: "PitchController",
        dir: "fmus/pitch-controller",
        demonstrate: false,
    },
    Fmu {
        package: "wind-tunnel-fmu",
        lib: "wind_tunnel_fmu",
        describe: "describe-wind-tunnel",
        identifier: "WindTunnel",
        dir: "fmus/wind-tunnel",
        demonstrate: false,
    },
    Fmu {
        package: "gust-fmu",
        lib: "gust_fmu",
        describe: "describe-gust",
        identifier: "Gust",
        dir: "fmus/gust",
        demonstrate: false,
    },
];
