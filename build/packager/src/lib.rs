//! `cargo fmu`: finds the workspace's FMU crates (members with a
//! `[package.metadata.fmu]` table), builds their `cdylib`s in one release
//! build, reads each binary's generated files from the binary itself
//! (`fmu_framework::ffi::describe_library`) and writes the `.fmu` archives.
//! It links no model: two models' `fmi2*` symbols cannot share one program.

#![forbid(unsafe_code)]

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// The repository root (two levels above this crate).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// Committed C header of the exported functions.
pub const COMMITTED_HEADER: &str = "build/fmu_framework.h";

/// One FMU crate of the workspace.
#[derive(Clone, Debug)]
pub struct FmuCrate {
    pub package: String,
    pub manifest_dir: PathBuf,
    /// Where its committed modelDescription.xml lives, relative to `manifest_dir`.
    pub committed_description: PathBuf,
    /// Whether the workspace README carries its variable table.
    pub readme_table: bool,
}

/// The workspace's FMU crates, from `cargo metadata`.
pub fn fmu_crates(cargo: &str, root: &Path) -> Result<Vec<FmuCrate>, String> {
    let output = Command::new(cargo)
        .args(["metadata", "--format-version", "1", "--no-deps", "--offline"])
        .current_dir(root)
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run cargo metadata: {e}"))?;
    if !output.status.success() {
        return Err("cargo metadata failed".into());
    }
    let metadata: serde_json::Value =
        serde_json::from_slice(&output.stdout).map_err(|e| format!("cargo metadata: {e}"))?;
    let mut found = Vec::new();
    for package in metadata["packages"].as_array().into_iter().flatten() {
        let Some(fmu) = package["metadata"].get("fmu") else {
            continue;
        };
        let manifest = PathBuf::from(package["manifest_path"].as_str().unwrap_or_default());
        found.push(FmuCrate {
            package: package["name"].as_str().unwrap_or_default().to_owned(),
            manifest_dir: manifest.parent().map(Path::to_path_buf).unwrap_or_default(),
            committed_description: PathBuf::from(
                fmu["committed-description"]
                    .as_str()
                    .unwrap_or("modelDescription/modelDescription.xml"),
            ),
            readme_table: fmu["readme-table"].as_bool().unwrap_or(false),
        });
    }
    found.sort_by(|a, b| a.package.cmp(&b.package));
    Ok(found)
}

pub mod binary;
pub mod platform;

use platform::{CrossCargo, Target};

/// Builds the release `cdylib`s of `crates` for this machine in one cargo
/// call (so that a second call with nothing changed does nothing) and
/// returns each library.
pub fn build(cargo: &str, root: &Path, crates: &[FmuCrate]) -> Result<Vec<PathBuf>, String> {
    let mut command = Command::new(cargo);
    command.arg("build");
    let built = run_build(command, root, crates, &[platform::host()?.targets[0]])?;
    Ok(built.into_iter().next().unwrap_or_default())
}

/// Builds the release `cdylib`s of `crates` for `targets` in one call of
/// the cross cargo `cross` and returns each target's libraries, in the
/// order of `crates`.
pub fn build_cross(
    cross: &CrossCargo,
    root: &Path,
    crates: &[FmuCrate],
    targets: &[&Target],
) -> Result<Vec<Vec<PathBuf>>, String> {
    let mut command = Command::new(&cross.program);
    command.arg(&cross.subcommand).args(&cross.args);
    command.envs(cross.env.iter().map(|(k, v)| (k, v)));
    run_build(command, root, crates, targets)
}

/// Runs `command` (a cargo build) for the release `cdylib`s of `crates` and
/// finds each crate's library for each of `targets` in its messages.
fn run_build(
    mut command: Command,
    root: &Path,
    crates: &[FmuCrate],
    targets: &[&Target],
) -> Result<Vec<Vec<PathBuf>>, String> {
    command.args(["--release", "--lib", "--message-format=json-render-diagnostics"]);
    for c in crates {
        command.args(["-p", &c.package]);
    }
    let output = command
        .current_dir(root)
        .stderr(Stdio::inherit())
        .output()
        .map_err(|e| format!("cannot run {}: {e}", command.get_program().to_string_lossy()))?;
    // What is not one of cargo's JSON messages (a wrapper's own words).
    for line in output.stdout.split(|&b| b == b'\n') {
        if !line.is_empty() && serde_json::from_slice::<serde_json::Value>(line).is_err() {
            eprintln!("{}", String::from_utf8_lossy(line));
        }
    }
    if !output.status.success() {
        let names: Vec<&str> = targets.iter().map(|t| t.triple).collect();
        return Err(format!("the release build for {} failed", names.join(", ")));
    }
    let artifacts: Vec<PathBuf> = output
        .stdout
        .split(|&b| b == b'\n')
        .filter_map(|line| serde_json::from_slice::<serde_json::Value>(line).ok())
        .filter(|m| m["reason"] == "compiler-artifact")
        .flat_map(|m| m["filenames"].as_array().cloned().unwrap_or_default())
        .filter_map(|f| f.as_str().map(PathBuf::from))
        .collect();
    let cross = targets.len() > 1 || targets.iter().any(|t| t.linker != platform::Linker::Host);
    targets
        .iter()
        .map(|target| {
            crates
                .iter()
                .map(|c| {
                    let wanted = format!(
                        "{}{}.{}",
                        target.cargo_prefix,
                        c.package.replace('-', "_"),
                        target.suffix
                    );
                    artifacts
                        .iter()
                        .filter(|f| !cross || f.components().any(|part| part.as_os_str() == target.triple))
                        .find(|f| f.file_name().is_some_and(|n| n == wanted.as_str()))
                        .cloned()
                        .ok_or_else(|| format!("cargo built no {wanted} for {} ({})", c.package, target.triple))
                })
                .collect()
        })
        .collect()
}

/// The `modelIdentifier` of a modelDescription.xml.
pub fn model_identifier(description: &str) -> Result<&str, String> {
    let key = "modelIdentifier=\"";
    let start = description.find(key).ok_or("the description has no modelIdentifier")? + key.len();
    let end = description[start..].find('"').ok_or("unterminated modelIdentifier")? + start;
    Ok(&description[start..end])
}

/// Writes an `.fmu` (a zip): its `description` (modelDescription.xml), its
/// `documentation` (documentation/index.html) and its `binaries`, each a path
/// in the archive (`binaries/<folder>/<file>`) with its bytes. The same for
/// FMI 2.0 and FMI 3.0: only the description and the binaries' folders differ.
pub fn package(
    description: &str,
    documentation: &str,
    binaries: &[(String, Vec<u8>)],
    fmu: &Path,
) -> std::io::Result<()> {
    if let Some(parent) = fmu.parent() {
        fs::create_dir_all(parent)?;
    }
    let mut zip = zip::ZipWriter::new(fs::File::create(fmu)?);
    let file = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut entries: Vec<(&str, &[u8], u32)> = vec![("modelDescription.xml", description.as_bytes(), 0o644)];
    entries.extend(
        binaries
            .iter()
            .map(|(name, data)| (name.as_str(), data.as_slice(), 0o755)),
    );
    entries.push(("documentation/index.html", documentation.as_bytes(), 0o644));
    for (name, data, mode) in entries {
        zip.start_file(name, file.unix_permissions(mode))
            .map_err(std::io::Error::other)?;
        zip.write_all(data)?;
    }
    zip.finish().map_err(std::io::Error::other)?;
    Ok(())
}

/// Where a crate's committed FMI 3.0 description lives, beside its FMI 2.0 one.
pub fn fmi3_description_path(committed_description: &Path) -> std::path::PathBuf {
    committed_description
        .parent()
        .unwrap_or(Path::new(""))
        .join("fmi3/modelDescription.xml")
}

/// The C header of the framework's exported function types, by cbindgen,
/// prefixed `rs_` so that it compiles beside the standard's headers, which
/// supply the FMI types: tests/c/harness.c checks each of our function types
/// against the standard's `fmi2...TYPE`.
pub fn header(root: &Path) -> String {
    let ffi = root.join("framework/src/ffi");
    // The function types are referenced by no exported item, so name them.
    let exports = fs::read_to_string(ffi.join("exports.rs")).expect("framework/src/ffi/exports.rs");
    let function_types: Vec<String> = exports
        .lines()
        .filter_map(|l| l.strip_prefix("pub type "))
        .filter_map(|l| l.split([' ', '=']).next())
        .filter(|name| !name.is_empty())
        .map(str::to_owned)
        .collect();
    let config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some("FMU_FRAMEWORK_FMI2_H".into()),
        header: Some(
            "/* Generated by cbindgen from framework/src/ffi (cargo fmu --write-generated); do not edit. */".into(),
        ),
        sys_includes: vec![
            "fmi2TypesPlatform.h".into(),
            "fmi2FunctionTypes.h".into(),
            "stddef.h".into(),
        ],
        no_includes: true,
        usize_is_size_t: true,
        export: cbindgen::ExportConfig {
            rename: function_types.iter().map(|t| (t.clone(), format!("rs_{t}"))).collect(),
            include: function_types,
            exclude: [
                "fmi2Component",
                "fmi2ComponentEnvironment",
                "fmi2FMUstate",
                "fmi2ValueReference",
                "fmi2Real",
                "fmi2Integer",
                "fmi2Boolean",
                "fmi2Char",
                "fmi2String",
                "fmi2Byte",
                "fmi2Status",
                "fmi2Type",
                "fmi2StatusKind",
                "fmi2CallbackLogger",
                "fmi2CallbackAllocateMemory",
                "fmi2CallbackFreeMemory",
                "fmi2StepFinished",
                "fmi2CallbackFunctions",
                "fmi2True",
                "fmi2False",
                "Api",
                "Described",
            ]
            .map(String::from)
            .to_vec(),
            ..Default::default()
        },
        ..Default::default()
    };
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(ffi.join("exports.rs"))
        .generate()
        .expect("cbindgen reads the FFI layer")
        .write(&mut out);
    String::from_utf8(out).expect("cbindgen writes UTF-8")
}
