//! The platforms an FMU can carry binaries for, and how each is built.
//!
//! A [`Target`] is one Rust target: one thin binary, with its FMI 3.0
//! platform tuple (the folder `binaries/<tuple>/` of an FMI 3.0 FMU, one
//! binary per tuple). A [`Platform`] is one folder of an FMI 2.0 FMU,
//! `binaries/<folder>/`: FMI 2.0 names `win64`, `linux64` and `darwin64`
//! (64-bit x86) and FMI 2.0.4 takes FMI 3.0's platform tuples for the others
//! (`aarch64-linux`, `aarch64-darwin`). `darwin64` carries one universal
//! Mach-O of x86_64 and arm64: its x86_64 slice is what 2.0.4 names, and the
//! importers that look for FMI 2.0 binaries in `darwin64` on Apple Silicon
//! (fmpy among them) find their arm64 slice in the same file.

use std::path::{Path, PathBuf};
use std::process::Command;

/// How a target's binaries are linked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Linker {
    /// The host's own toolchain (cargo's default).
    Host,
    /// A Debian cross gcc, by command and package.
    Gcc {
        command: &'static str,
        debian: &'static str,
    },
    /// zig (PyPI's ziglang), through cargo-zigbuild (PyPI), from
    /// target/cross/venv; sets the minimum macOS.
    Zig,
}

/// The object format of a target's binaries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Elf,
    Pe,
    MachO,
}

/// One Rust target the FMU binaries are built for.
#[derive(Debug, PartialEq, Eq)]
pub struct Target {
    pub triple: &'static str,
    /// The FMI 3.0 platform tuple: `binaries/<tuple>/` in an FMI 3.0 FMU.
    pub fmi3_tuple: &'static str,
    /// The file name of cargo's `cdylib`: prefix, crate name, suffix.
    pub cargo_prefix: &'static str,
    /// The file name suffix of an FMU binary (`<modelIdentifier>.<suffix>`).
    pub suffix: &'static str,
    pub format: Format,
    pub architecture: object::Architecture,
    pub linker: Linker,
    /// cargo's runner for this target's tests here, relative to the root.
    pub runner: Option<&'static str>,
}

pub const X86_64_LINUX: Target = Target {
    triple: "x86_64-unknown-linux-gnu",
    fmi3_tuple: "x86_64-linux",
    cargo_prefix: "lib",
    suffix: "so",
    format: Format::Elf,
    architecture: object::Architecture::X86_64,
    linker: Linker::Host,
    runner: None,
};
pub const X86_64_WINDOWS: Target = Target {
    triple: "x86_64-pc-windows-gnu",
    fmi3_tuple: "x86_64-windows",
    cargo_prefix: "",
    suffix: "dll",
    format: Format::Pe,
    architecture: object::Architecture::X86_64,
    linker: Linker::Gcc {
        command: "x86_64-w64-mingw32-gcc",
        debian: "gcc-mingw-w64-x86-64",
    },
    runner: Some("build/cross/wine.sh"),
};
pub const AARCH64_LINUX: Target = Target {
    triple: "aarch64-unknown-linux-gnu",
    fmi3_tuple: "aarch64-linux",
    cargo_prefix: "lib",
    suffix: "so",
    format: Format::Elf,
    architecture: object::Architecture::Aarch64,
    linker: Linker::Gcc {
        command: "aarch64-linux-gnu-gcc",
        debian: "gcc-aarch64-linux-gnu libc6-dev-arm64-cross",
    },
    runner: Some("build/cross/qemu.sh"),
};
pub const X86_64_DARWIN: Target = Target {
    triple: "x86_64-apple-darwin",
    fmi3_tuple: "x86_64-darwin",
    cargo_prefix: "lib",
    suffix: "dylib",
    format: Format::MachO,
    architecture: object::Architecture::X86_64,
    linker: Linker::Zig,
    runner: None,
};
pub const AARCH64_DARWIN: Target = Target {
    triple: "aarch64-apple-darwin",
    fmi3_tuple: "aarch64-darwin",
    cargo_prefix: "lib",
    suffix: "dylib",
    format: Format::MachO,
    architecture: object::Architecture::Aarch64,
    linker: Linker::Zig,
    runner: None,
};

/// Every target, in the order binaries are built and listed.
pub const TARGETS: [&Target; 5] = [
    &X86_64_LINUX,
    &X86_64_WINDOWS,
    &AARCH64_LINUX,
    &X86_64_DARWIN,
    &AARCH64_DARWIN,
];

/// One binaries folder of an FMI 2.0 FMU.
#[derive(Debug, PartialEq, Eq)]
pub struct Platform {
    /// The folder, `binaries/<folder>/`, and the name `--platforms` takes.
    pub fmi2_folder: &'static str,
    /// The targets of its binary: one, or two joined into a universal Mach-O.
    pub targets: &'static [&'static Target],
    /// How build/cross/test.sh tests it here.
    pub tested_here: &'static str,
}

/// Every FMI 2.0 platform `cargo fmu --platforms` can build.
pub const PLATFORMS: [Platform; 5] = [
    Platform {
        fmi2_folder: "linux64",
        targets: &[&X86_64_LINUX],
        tested_here: "natively",
    },
    Platform {
        fmi2_folder: "win64",
        targets: &[&X86_64_WINDOWS],
        tested_here: "under wine",
    },
    Platform {
        fmi2_folder: "aarch64-linux",
        targets: &[&AARCH64_LINUX],
        tested_here: "under qemu-user",
    },
    Platform {
        fmi2_folder: "darwin64",
        targets: &[&X86_64_DARWIN, &AARCH64_DARWIN],
        tested_here: "not run: checked as a file only",
    },
    Platform {
        fmi2_folder: "aarch64-darwin",
        targets: &[&AARCH64_DARWIN],
        tested_here: "not run: checked as a file only",
    },
];

/// The platform this packager runs on, whose binaries it can load.
pub fn host() -> Result<&'static Platform, String> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok(&PLATFORMS[0]),
        (os, arch) => Err(format!(
            "cargo fmu reads each FMU's description from its binary built for this machine, and knows no FMI platform \
             of {arch}-{os} (it knows x86_64-linux)"
        )),
    }
}

/// The platforms named by `--platforms` (comma-separated folder names, or
/// `all`), each once, in the order of [`PLATFORMS`].
pub fn parse_platforms(list: &str) -> Result<Vec<&'static Platform>, String> {
    let names: Vec<&str> = list.split(',').map(str::trim).filter(|n| !n.is_empty()).collect();
    if names.is_empty() {
        return Err("--platforms needs a list, e.g. linux64,win64,aarch64-linux".into());
    }
    for name in &names {
        if *name != "all" && !PLATFORMS.iter().any(|p| p.fmi2_folder == *name) {
            return Err(format!("unknown platform {name}; known: all, {}", folders()));
        }
    }
    Ok(PLATFORMS
        .iter()
        .filter(|p| names.iter().any(|n| *n == "all" || *n == p.fmi2_folder))
        .collect())
}

/// The known folders, comma-separated.
pub fn folders() -> String {
    PLATFORMS.iter().map(|p| p.fmi2_folder).collect::<Vec<_>>().join(", ")
}

/// The file name of the FMU binary of a target in an FMI 2.0 or 3.0 FMU.
pub fn binary_name(identifier: &str, target: &Target) -> String {
    format!("{identifier}.{}", target.suffix)
}

/// Where build/cross/setup.sh prepares what cross builds need.
pub fn cross_dir(target_dir: &Path) -> PathBuf {
    target_dir.join("cross")
}

/// How to run cargo for a group of cross targets: the program, its
/// environment, and the arguments it needs before the command's own.
#[derive(Debug)]
pub struct CrossCargo {
    pub program: PathBuf,
    /// The cargo subcommand: `build`, `test`, ... (`zigbuild` for zig).
    pub subcommand: String,
    pub env: Vec<(String, String)>,
    pub args: Vec<String>,
}

/// The `cargo -vV`-style facts of the rustc that builds.
fn rustc_facts(rustc: &str) -> Result<(String, String), String> {
    let output = Command::new(rustc)
        .arg("-vV")
        .output()
        .map_err(|e| format!("cannot run {rustc} -vV: {e}"))?;
    let text = String::from_utf8_lossy(&output.stdout).into_owned();
    let field = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key))
            .map(|v| v.trim().to_owned())
            .ok_or_else(|| format!("{rustc} -vV prints no {key}"))
    };
    Ok((field("release:")?, field("commit-hash:")?))
}

/// Whether `rustc` has the standard library of `triple` installed.
pub fn std_installed(rustc: &str, triple: &str) -> bool {
    let Ok(output) = Command::new(rustc)
        .args(["--print", "target-libdir", "--target", triple])
        .output()
    else {
        return false;
    };
    let dir = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    std::fs::read_dir(dir).into_iter().flatten().flatten().any(|e| {
        let name = e.file_name();
        let name = name.to_string_lossy();
        name.starts_with("libstd-") && name.ends_with(".rlib")
    })
}

/// The setup command for `platforms`, for error messages.
pub fn setup_command(platforms: &[&str]) -> String {
    format!("bash build/cross/setup.sh {}", platforms.join(" "))
}

/// Which program is on PATH, if any.
fn on_path(program: &str) -> Option<PathBuf> {
    std::env::var_os("PATH")
        .map(|p| std::env::split_paths(&p).map(|d| d.join(program)).find(|f| f.is_file()))
        .unwrap_or_default()
}

/// The cargo for building `targets` (all with the same [`Linker`] kind)
/// into `build_dir`, from `root`: the installed std where there is one for
/// every target, else `-Zbuild-std` with the sysroot build/cross/setup.sh
/// made (which has the std's source); the linkers; for zig, cargo-zigbuild
/// and the minimum macOS.
pub fn cross_cargo(
    cargo: &str,
    root: &Path,
    target_dir: &Path,
    targets: &[&Target],
    platform_names: &[&str],
) -> Result<CrossCargo, String> {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let cross = cross_dir(target_dir);
    let setup = setup_command(platform_names);
    let mut env = vec![("CARGO_TARGET_DIR".to_owned(), cross.join("build").display().to_string())];
    let mut args = Vec::new();
    let mut program = PathBuf::from(cargo);
    // zig's linker ignores the exported-symbols list rustc gives it, so the
    // darwin builds make every Rust symbol hidden instead, the std's too:
    // their std is always built from source.
    let missing_std: Vec<&str> = targets
        .iter()
        .filter(|t| t.linker == Linker::Zig || !std_installed(&rustc, t.triple))
        .map(|t| t.triple)
        .collect();
    if !missing_std.is_empty() {
        let sysroot = cross.join("sysroot");
        let (release, hash) = rustc_facts(&rustc)?;
        let prepared = std::fs::read_to_string(sysroot.join(".prepared")).unwrap_or_default();
        if prepared.trim() != hash {
            return Err(format!(
                "the standard library of {} is to be built from source (it is not installed, or the target is \
                 linked by zig), and no source of it for rustc {release} is prepared in {}: run `{setup}` (it \
                 unpacks Debian's rust-src {release} there), or, for a gcc-linked target, `rustup target add {}`",
                missing_std.join(", "),
                sysroot.display(),
                missing_std.join(" ")
            ));
        }
        // The sysroot's own cargo and rustc: rustc finds its sysroot from
        // where its librustc_driver is, which LD_LIBRARY_PATH (set by rustup
        // and cargo for the host's toolchain) must not redirect.
        program = sysroot.join("bin/cargo");
        let library_path = std::env::var("LD_LIBRARY_PATH").unwrap_or_default();
        env.push((
            "LD_LIBRARY_PATH".into(),
            format!("{}:{library_path}", sysroot.join("lib").display()),
        ));
        env.push(("RUSTC".into(), sysroot.join("bin/rustc").display().to_string()));
        env.push(("RUSTC_BOOTSTRAP".into(), "1".into()));
        args.push("-Zbuild-std=std,panic_unwind".into());
    }
    let mut subcommand = String::new();
    for target in targets {
        let variable = target.triple.to_uppercase().replace('-', "_");
        match target.linker {
            Linker::Host => {}
            Linker::Gcc { command, debian } => {
                if on_path(command).is_none() {
                    return Err(format!(
                        "{} is linked with {command}, which is not installed: run `{setup}`, or apt-get install {debian}",
                        target.triple
                    ));
                }
                env.push((format!("CARGO_TARGET_{variable}_LINKER"), command.into()));
                if let Some(runner) = target.runner {
                    env.push((
                        format!("CARGO_TARGET_{variable}_RUNNER"),
                        root.join(runner).display().to_string(),
                    ));
                }
            }
            Linker::Zig => {
                let venv = cross.join("venv/bin");
                if !venv.join("cargo-zigbuild").is_file() || !venv.join("python-zig").is_file() {
                    return Err(format!(
                        "{} is linked with zig through cargo-zigbuild, not installed in {}: run `{setup}`",
                        target.triple,
                        venv.display()
                    ));
                }
                // cargo-zigbuild runs `cargo` from PATH: the one chosen above.
                let path = std::env::var("PATH").unwrap_or_default();
                let cargo_dir = program.parent().filter(|d| !d.as_os_str().is_empty());
                let mut dirs = vec![venv.clone()];
                dirs.extend(cargo_dir.map(Path::to_path_buf));
                let prefix = std::env::join_paths(dirs).map_err(|e| e.to_string())?;
                env.push(("PATH".into(), format!("{}:{path}", prefix.to_string_lossy())));
                env.push(("CARGO".into(), program.display().to_string()));
                // zig's own default is the newest macOS; rustc's are 10.12
                // (x86_64) and 11.0 (arm64): one build of both takes 11.0.
                let deployment = std::env::var("MACOSX_DEPLOYMENT_TARGET").unwrap_or_else(|_| MACOS_MINIMUM.into());
                env.push(("MACOSX_DEPLOYMENT_TARGET".into(), deployment));
                // C-level exports (the fmi2* functions) keep default visibility.
                env.push((
                    format!("CARGO_TARGET_{variable}_RUSTFLAGS"),
                    "-Zdefault-visibility=hidden".into(),
                ));
                program = venv.join("cargo-zigbuild");
                subcommand = "zigbuild".into();
            }
        }
    }
    for target in targets {
        args.push("--target".into());
        args.push(target.triple.into());
    }
    if subcommand.is_empty() {
        subcommand = "build".into();
    }
    Ok(CrossCargo {
        program,
        subcommand,
        env,
        args,
    })
}

/// The minimum macOS of the darwin binaries, unless MACOSX_DEPLOYMENT_TARGET
/// says otherwise.
pub const MACOS_MINIMUM: &str = "11.0";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn platforms_parse_in_table_order() {
        let p = parse_platforms("win64, linux64,win64").unwrap();
        assert_eq!(
            p.iter().map(|p| p.fmi2_folder).collect::<Vec<_>>(),
            ["linux64", "win64"]
        );
        assert_eq!(parse_platforms("all").unwrap().len(), PLATFORMS.len());
        assert!(parse_platforms("win32").unwrap_err().contains("unknown platform win32"));
        assert!(parse_platforms("").is_err());
    }

    #[test]
    fn folders_are_the_standards() {
        // FMI 2.0's names for x86, FMI 3.0's tuples (FMI 2.0.4) for the rest.
        let folder = |t: &Target| PLATFORMS.iter().find(|p| p.targets == [t]).map(|p| p.fmi2_folder);
        assert_eq!(folder(&X86_64_LINUX), Some("linux64"));
        assert_eq!(folder(&X86_64_WINDOWS), Some("win64"));
        assert_eq!(folder(&AARCH64_LINUX), Some("aarch64-linux"));
        assert_eq!(folder(&AARCH64_DARWIN), Some("aarch64-darwin"));
        let darwin64 = PLATFORMS.iter().find(|p| p.fmi2_folder == "darwin64").unwrap();
        assert_eq!(darwin64.targets, [&X86_64_DARWIN, &AARCH64_DARWIN]);
        let tuples: Vec<_> = TARGETS.iter().map(|t| t.fmi3_tuple).collect();
        assert_eq!(
            tuples,
            [
                "x86_64-linux",
                "x86_64-windows",
                "aarch64-linux",
                "x86_64-darwin",
                "aarch64-darwin"
            ]
        );
        assert_eq!(binary_name("M", &X86_64_WINDOWS), "M.dll");
        assert_eq!(binary_name("M", &AARCH64_DARWIN), "M.dylib");
    }
}
