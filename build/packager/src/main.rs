//! `cargo fmu [--write-generated]`: builds the release libraries, writes
//! target/fmu/BallScrewEHSA.fmu and target/fmu/QuarterCarRoad.fmu, and with `--write-generated` rewrites the
//! committed modelDescription.xml and C header from the code.

use ballscrew_ehsa::ExportedModel;
use fmu_packager::{COMMITTED_HEADER, COMMITTED_XML, fmus, header, model_description, package, platform, root};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn main() -> ExitCode {
    let root = root();
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(unknown) = args.iter().find(|a| *a != "--write-generated") {
        eprintln!("unknown argument {unknown}; usage: cargo fmu [--write-generated]");
        return ExitCode::FAILURE;
    }
    if args.iter().any(|a| a == "--write-generated") {
        for (path, text) in [(COMMITTED_XML, model_description()), (COMMITTED_HEADER, header(&root))] {
            if let Err(e) = std::fs::write(root.join(path), text) {
                eprintln!("cannot write {path}: {e}");
                return ExitCode::FAILURE;
            }
            println!("wrote {path}");
        }
        let readme_path = root.join("README.md");
        let updated = std::fs::read_to_string(&readme_path)
            .ok()
            .and_then(|r| ballscrew_ehsa::fmi::docs::readme_with_table::<ExportedModel>(&r));
        match updated.map(|text| std::fs::write(&readme_path, text)) {
            Some(Ok(())) => println!("wrote the variable table of README.md"),
            _ => {
                eprintln!("cannot update README.md (are its table markers there?)");
                return ExitCode::FAILURE;
            }
        }
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target"));
    let (_, prefix, suffix) = platform();
    for spec in fmus() {
        let built = Command::new(&cargo)
            .args(["build", "--quiet", "--release"])
            .args(spec.cargo_args)
            .current_dir(&root)
            .status();
        if !matches!(built, Ok(s) if s.success()) {
            eprintln!("cargo build --release {} failed", spec.cargo_args.join(" "));
            return ExitCode::FAILURE;
        }
        let artifact = Path::new(spec.artifact);
        let file = format!(
            "{prefix}{}.{suffix}",
            artifact.file_name().and_then(|n| n.to_str()).unwrap_or_default()
        );
        let library = target
            .join("release")
            .join(artifact.parent().unwrap_or(Path::new("")))
            .join(file);
        let fmu = target.join("fmu").join(format!("{}.fmu", spec.identifier));
        if let Err(e) = package(&spec, &library, &fmu) {
            eprintln!("cannot package {}: {e}", library.display());
            return ExitCode::FAILURE;
        }
        println!("{}", fmu.display());
    }
    ExitCode::SUCCESS
}
