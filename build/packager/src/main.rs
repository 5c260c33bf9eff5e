//! `cargo fmu [--write-generated] [--platforms LIST]`: builds every FMU
//! crate of the workspace in release and writes
//! target/fmu/<modelIdentifier>.fmu (FMI 2.0) and, for the models that offer
//! it, target/fmu/fmi3/<modelIdentifier>.fmu (FMI 3.0, the same binaries);
//! with `--write-generated` it also rewrites the committed files generated
//! from the code (each crate's FMI 2.0 and FMI 3.0 modelDescription.xml, the
//! C header, the README's variable table).
//!
//! `--platforms linux64,win64,aarch64-linux,darwin64,aarch64-darwin` (or
//! `all`) puts a binary of each platform into each FMU, in the folder FMI
//! 2.0 (2.0.4) names, and into each FMI 3.0 FMU under its targets' platform
//! tuples; the default is this machine's, linux64. The other
//! platforms' binaries are cross-built (see [`fmu_packager::platform`]) and
//! checked as files ([`fmu_packager::binary`]); each FMU's description
//! comes from its linux64 binary, built from the same source.
//!
//! `cargo fmu --platforms LIST --cargo ARGS...` runs `cargo ARGS...` for the
//! listed cross platforms, with what their builds need (the cross cargo, its
//! `--target`s, linkers, and runners under which `cargo test` runs the
//! tests): build/cross/test.sh runs the test suites that way.

use fmu_framework::docs::readme_with;
use fmu_framework::ffi::describe_library;
use fmu_packager::binary;
use fmu_packager::platform::{self, Linker, Platform, Target};
use fmu_packager::{
    COMMITTED_HEADER, FmuCrate, build, build_cross, fmi3_description_path, fmu_crates, header, model_identifier,
    package, root,
};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage: cargo fmu [--write-generated] [--platforms LIST]\n       \
                     cargo fmu --platforms LIST --cargo CARGO-ARGUMENTS...\n\
                     LIST: comma-separated, of all, linux64, win64, aarch64-linux, darwin64, aarch64-darwin";

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("cargo fmu: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The command line.
struct Arguments {
    write_generated: bool,
    platforms: Vec<&'static Platform>,
    /// `--cargo`: the arguments for cargo.
    cargo: Option<Vec<String>>,
}

fn arguments() -> Result<Option<Arguments>, String> {
    let mut args = std::env::args().skip(1);
    let mut parsed = Arguments {
        write_generated: false,
        platforms: vec![platform::host()?],
        cargo: None,
    };
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--help" | "-h" => {
                println!("{USAGE}");
                return Ok(None);
            }
            "--write-generated" => parsed.write_generated = true,
            "--platforms" => {
                let list = args
                    .next()
                    .ok_or_else(|| format!("--platforms needs a list; {USAGE}"))?;
                parsed.platforms = platform::parse_platforms(&list)?;
            }
            "--cargo" => {
                parsed.cargo = Some(args.by_ref().collect());
            }
            unknown => return Err(format!("unknown argument {unknown}; {USAGE}")),
        }
    }
    Ok(Some(parsed))
}

fn run() -> Result<ExitCode, String> {
    let Some(arguments) = arguments()? else {
        return Ok(ExitCode::SUCCESS);
    };
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target_dir = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let host = platform::host()?;
    let cross: Vec<&Platform> = arguments.platforms.iter().copied().filter(|p| *p != host).collect();
    if let Some(cargo_arguments) = arguments.cargo {
        return run_cargo(&cargo, &root, &target_dir, &cross, &cargo_arguments);
    }
    let crates = fmu_crates(&cargo, &root)?;
    eprintln!(
        "cargo fmu: building {} FMUs ({}) in release for {}",
        crates.len(),
        crates.iter().map(|c| c.package.as_str()).collect::<Vec<_>>().join(", "),
        arguments
            .platforms
            .iter()
            .map(|p| p.fmi2_folder)
            .collect::<Vec<_>>()
            .join(", ")
    );
    // This machine's build: each FMU's description and the reference exports.
    let libraries = build(&cargo, &root, &crates)?;
    let mut fmus = Vec::new();
    for (spec, library) in crates.iter().zip(&libraries) {
        let described = describe_library(library)?;
        let identifier = model_identifier(&described.model_description)?.to_owned();
        let data = std::fs::read(library).map_err(|e| format!("cannot read {}: {e}", library.display()))?;
        let reference = binary::exports(&data).map_err(|e| format!("{}: {e}", library.display()))?;
        binary::check_reference_exports(&reference).map_err(|e| format!("{}: {e}", library.display()))?;
        let mut fmu = Fmu {
            spec,
            described,
            identifier,
            reference,
            binaries: Vec::new(),
            binaries3: Vec::new(),
        };
        if arguments.platforms.contains(&host) {
            fmu.add_fmi3(host.targets[0], &data);
            fmu.binaries.push((fmi2_path(host, &fmu.identifier), data));
        }
        fmus.push(fmu);
    }
    // The other platforms' builds, one cargo call per kind of linker.
    let identifiers: Vec<String> = fmus.iter().map(|f| f.identifier.clone()).collect();
    let built = build_others(&cargo, &root, &target_dir, &crates, &identifiers, &cross)?;
    for platform in &cross {
        for (index, fmu) in fmus.iter_mut().enumerate() {
            let (entry, thin) = platform_binary(platform, fmu, |target| &built[&target.triple][index])?;
            for (target, data) in platform.targets.iter().zip(&thin) {
                fmu.add_fmi3(target, data);
            }
            fmu.binaries.push(entry);
        }
    }
    for fmu in &fmus {
        let path = target_dir.join("fmu").join(format!("{}.fmu", fmu.identifier));
        let described = &fmu.described;
        package(
            &described.model_description,
            &described.documentation,
            &fmu.binaries,
            &path,
        )
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("{}", path.display());
        if let Some(fmi3) = &described.fmi3_model_description {
            let path = target_dir.join("fmu/fmi3").join(format!("{}.fmu", fmu.identifier));
            package(fmi3, &described.documentation, &fmu.binaries3, &path)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            println!("{}", path.display());
        }
        if arguments.write_generated {
            write_generated(fmu.spec, &fmu.described)?;
        }
    }
    if arguments.write_generated {
        std::fs::write(root.join(COMMITTED_HEADER), header(&root))
            .map_err(|e| format!("cannot write {COMMITTED_HEADER}: {e}"))?;
        println!("wrote {COMMITTED_HEADER}");
    }
    Ok(ExitCode::SUCCESS)
}

/// A file of an archive: its path and its bytes.
type Entry = (String, Vec<u8>);

/// One FMU being packaged.
struct Fmu<'a> {
    spec: &'a FmuCrate,
    described: fmu_framework::ffi::Described,
    identifier: String,
    /// What its linux64 binary exports: what every binary must export.
    reference: BTreeSet<String>,
    /// Its entries under binaries/ (FMI 2.0 folders).
    binaries: Vec<Entry>,
    /// The same binaries, thin, under FMI 3.0's platform tuples.
    binaries3: Vec<Entry>,
}

impl Fmu<'_> {
    /// Adds a thin binary to the FMI 3.0 entries, once per tuple (darwin64's
    /// arm64 slice and aarch64-darwin are the same file).
    fn add_fmi3(&mut self, target: &Target, data: &[u8]) {
        let path = fmi3_path(target, &self.identifier);
        if !self.binaries3.iter().any(|(p, _)| *p == path) {
            self.binaries3.push((path, data.to_vec()));
        }
    }
}

/// `binaries/<folder>/<modelIdentifier>.<suffix>` of an FMI 2.0 FMU.
fn fmi2_path(platform: &Platform, identifier: &str) -> String {
    format!(
        "binaries/{}/{}",
        platform.fmi2_folder,
        platform::binary_name(identifier, platform.targets[0])
    )
}

/// `binaries/<tuple>/<modelIdentifier>.<suffix>` of an FMI 3.0 FMU.
fn fmi3_path(target: &Target, identifier: &str) -> String {
    format!(
        "binaries/{}/{}",
        target.fmi3_tuple,
        platform::binary_name(identifier, target)
    )
}

/// The install name of a darwin binary: its own name in the FMU.
fn install_name(identifier: &str) -> String {
    format!("@rpath/{identifier}.dylib")
}

/// Builds the binaries of `platforms` (none of them this machine's): one
/// cargo call for the gcc-linked targets, one for the zig-linked ones
/// (`identifiers`: each crate's modelIdentifier, for the install names).
/// Returns each target's libraries in the order of `crates`.
fn build_others(
    cargo: &str,
    root: &Path,
    target_dir: &Path,
    crates: &[FmuCrate],
    identifiers: &[String],
    platforms: &[&Platform],
) -> Result<std::collections::HashMap<&'static str, Vec<PathBuf>>, String> {
    let targets = targets_of(platforms);
    let names: Vec<&str> = platforms.iter().map(|p| p.fmi2_folder).collect();
    let mut built = std::collections::HashMap::new();
    let gcc: Vec<&Target> = targets
        .iter()
        .copied()
        .filter(|t| matches!(t.linker, Linker::Gcc { .. }))
        .collect();
    if !gcc.is_empty() {
        let started = std::time::Instant::now();
        let cross = platform::cross_cargo(cargo, root, target_dir, &gcc, &names)?;
        for (target, libraries) in gcc.iter().zip(build_cross(&cross, root, crates, &gcc)?) {
            built.insert(target.triple, libraries);
        }
        eprintln!(
            "cargo fmu: built {} in {:.0} s",
            triples(&gcc),
            started.elapsed().as_secs_f64()
        );
    }
    let zig: Vec<&Target> = targets.iter().copied().filter(|t| t.linker == Linker::Zig).collect();
    if !zig.is_empty() {
        let started = std::time::Instant::now();
        let mut cross = platform::cross_cargo(cargo, root, target_dir, &zig, &names)?;
        // Each darwin binary names itself as the FMU names it (zig's linker
        // would take the build's path): a linker argument per crate, for
        // every target of the one call, through the (unstable, as is the
        // std's build from source) rustflags of a profile's package.
        cross.args.push("-Zprofile-rustflags".into());
        for (spec, identifier) in crates.iter().zip(identifiers) {
            cross.args.push("--config".into());
            cross.args.push(format!(
                "profile.release.package.{}.rustflags=[\"-Clink-arg=-Wl,-install_name,{}\"]",
                spec.package,
                install_name(identifier)
            ));
        }
        for (target, libraries) in zig.iter().zip(build_cross(&cross, root, crates, &zig)?) {
            built.insert(target.triple, libraries);
        }
        eprintln!(
            "cargo fmu: built {} in {:.0} s",
            triples(&zig),
            started.elapsed().as_secs_f64()
        );
    }
    Ok(built)
}

/// The Rust targets of `platforms`, each once (darwin64 and aarch64-darwin
/// share aarch64-apple-darwin), in the platforms' order.
fn targets_of(platforms: &[&Platform]) -> Vec<&'static Target> {
    let mut targets: Vec<&'static Target> = Vec::new();
    for t in platforms.iter().flat_map(|p| p.targets.iter().copied()) {
        if !targets.contains(&t) {
            targets.push(t);
        }
    }
    targets
}

fn triples(targets: &[&Target]) -> String {
    targets.iter().map(|t| t.triple).collect::<Vec<_>>().join(", ")
}

/// The checked binary of `platform` for one FMU (`library` gives each
/// target's file), as its entry in the FMI 2.0 archive (darwin64's is
/// universal), and the thin binaries of its targets, in their order.
fn platform_binary<'a>(
    platform: &Platform,
    fmu: &Fmu,
    library: impl Fn(&Target) -> &'a PathBuf,
) -> Result<(Entry, Vec<Vec<u8>>), String> {
    let minimum = std::env::var("MACOSX_DEPLOYMENT_TARGET").unwrap_or_else(|_| platform::MACOS_MINIMUM.into());
    let mut thin = Vec::new();
    for target in platform.targets {
        let path = library(target);
        let data = std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let report =
            binary::check(&data, target, &fmu.reference, &minimum, &install_name(&fmu.identifier)).map_err(|e| {
                format!(
                    "the {} binary of {} ({}) {e}",
                    target.triple,
                    fmu.identifier,
                    path.display()
                )
            })?;
        eprintln!("cargo fmu: {} {}: {report}", fmu.identifier, target.triple);
        thin.push(data);
    }
    let data = if let [only] = thin.as_slice() {
        only.clone()
    } else {
        let slices: Vec<&[u8]> = thin.iter().map(Vec::as_slice).collect();
        binary::universal(&slices).map_err(|e| format!("{} {}: {e}", fmu.identifier, platform.fmi2_folder))?
    };
    Ok(((fmi2_path(platform, &fmu.identifier), data), thin))
}

/// `cargo fmu --platforms LIST --cargo ARGS...`: cargo with the cross setup
/// of the listed platforms, once per kind of linker.
fn run_cargo(
    cargo: &str,
    root: &Path,
    target_dir: &Path,
    platforms: &[&Platform],
    arguments: &[String],
) -> Result<ExitCode, String> {
    let Some((subcommand, rest)) = arguments.split_first() else {
        return Err(format!("--cargo needs cargo's arguments; {USAGE}"));
    };
    if platforms.is_empty() {
        return Err("--cargo is for the cross platforms: name some with --platforms".into());
    }
    let names: Vec<&str> = platforms.iter().map(|p| p.fmi2_folder).collect();
    let targets = targets_of(platforms);
    for zig in [false, true] {
        let group: Vec<&Target> = targets
            .iter()
            .copied()
            .filter(|t| (t.linker == Linker::Zig) == zig)
            .collect();
        if group.is_empty() {
            continue;
        }
        let cross = platform::cross_cargo(cargo, root, target_dir, &group, &names)?;
        let subcommand = if zig && subcommand == "build" {
            "zigbuild"
        } else {
            subcommand.as_str()
        };
        let status = std::process::Command::new(&cross.program)
            .arg(subcommand)
            .args(&cross.args)
            .args(rest)
            .envs(cross.env.iter().map(|(k, v)| (k, v)))
            .current_dir(root)
            .status()
            .map_err(|e| format!("cannot run {}: {e}", cross.program.display()))?;
        if !status.success() {
            eprintln!(
                "cargo fmu: cargo {subcommand} for {} failed ({status})",
                triples(&group)
            );
            return Ok(ExitCode::FAILURE);
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// `--write-generated`: the crate's committed description and README table.
fn write_generated(spec: &FmuCrate, described: &fmu_framework::ffi::Described) -> Result<(), String> {
    let path = spec.manifest_dir.join(&spec.committed_description);
    if let Some(parent) = path.parent() {
        std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
    }
    std::fs::write(&path, &described.model_description).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    if let Some(fmi3) = &described.fmi3_model_description {
        let path = spec
            .manifest_dir
            .join(fmi3_description_path(&spec.committed_description));
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
        }
        std::fs::write(&path, fmi3).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    if spec.readme_table {
        let readme_path = spec.manifest_dir.join("README.md");
        let updated = std::fs::read_to_string(&readme_path)
            .ok()
            .and_then(|r| readme_with(&r, &described.readme_table))
            .ok_or_else(|| format!("cannot update {} (are its table markers there?)", readme_path.display()))?;
        std::fs::write(&readme_path, updated).map_err(|e| e.to_string())?;
        println!("wrote the variable table of {}", readme_path.display());
    }
    Ok(())
}
