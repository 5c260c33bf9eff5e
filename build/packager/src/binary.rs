//! Checks of the FMU binaries as files, for every platform (the binaries of
//! other platforms cannot be loaded here), and the universal Mach-O of
//! `darwin64`.
//!
//! Each binary must be a shared library of its target's format and
//! architecture that exports exactly what the linux64 binary exports (its
//! `fmi2*` functions and `fmu_framework_describe`) and nothing else that
//! could clash with another FMU or the importer (a Mach-O: but for the four
//! symbols zig's linker adds to every dylib, [`MACHO_LINKER_EXPORTS`]); it must need only libraries
//! every machine of its platform has (Windows' system DLLs, not MinGW's
//! runtime); a Mach-O must say its minimum macOS, name itself
//! `@rpath/<modelIdentifier>.dylib` (its install name: no path of the build
//! machine), and carry a code signature on arm64, without which macOS does
//! not load it.

use crate::platform::{Format, Target};
use fmu_framework::ffi::FMI3_FUNCTIONS;
use object::macho;
use object::read::macho::{FatArch, MachOFatFile32, MachOFile64};
use object::{Endianness, NameOrOrdinal, Object, ObjectKind};
use std::collections::BTreeSet;

/// The names a library exports, as C names them (without Mach-O's `_`).
pub fn exports(data: &[u8]) -> Result<BTreeSet<String>, String> {
    let file = object::File::parse(data).map_err(|e| format!("not an object file: {e}"))?;
    let strip = file.format() == object::BinaryFormat::MachO;
    let mut names = BTreeSet::new();
    for export in file.exports().map_err(|e| format!("cannot read its exports: {e}"))? {
        let export = export.map_err(|e| format!("cannot read its exports: {e}"))?;
        if let NameOrOrdinal::Name(name) = export.name() {
            let name = String::from_utf8_lossy(name);
            let name = if strip {
                name.strip_prefix('_').unwrap_or(&name)
            } else {
                &name
            };
            names.insert(name.to_owned());
        }
    }
    Ok(names)
}

/// The FMI 2.0 functions of a Co-Simulation FMU and the common ones: every
/// binary exports at least these.
pub const MINIMUM_FMI2_EXPORTS: usize = 34;

/// Checks the reference export list (the linux64 binary's): at least
/// [`MINIMUM_FMI2_EXPORTS`] `fmi2*` functions, either none or every one of
/// FMI 3.0's functions ([`FMI3_FUNCTIONS`]: an FMU offered as FMI 3.0 has
/// them all), and nothing but those and the framework's `fmu_framework_*`
/// symbols.
pub fn check_reference_exports(exports: &BTreeSet<String>) -> Result<(), String> {
    let fmi2 = exports.iter().filter(|n| n.starts_with("fmi2")).count();
    if fmi2 < MINIMUM_FMI2_EXPORTS {
        return Err(format!(
            "exports {fmi2} fmi2* functions, fewer than FMI 2.0's {MINIMUM_FMI2_EXPORTS}"
        ));
    }
    if exports.iter().any(|n| n.starts_with("fmi3")) {
        let missing: Vec<&str> = FMI3_FUNCTIONS
            .iter()
            .copied()
            .filter(|f| !exports.contains(*f))
            .collect();
        if !missing.is_empty() {
            return Err(format!(
                "exports FMI 3.0 functions but not {} of them: {}",
                missing.len(),
                missing.join(", ")
            ));
        }
    }
    let other: Vec<&str> = exports
        .iter()
        .filter(|n| !n.starts_with("fmi2") && !FMI3_FUNCTIONS.contains(&n.as_str()) && !n.starts_with("fmu_framework_"))
        .map(String::as_str)
        .collect();
    if !other.is_empty() {
        return Err(format!(
            "exports {} besides the FMI functions: {}",
            other.len(),
            sample(&other)
        ));
    }
    Ok(())
}

/// At most five of `names`, then how many more.
fn sample(names: &[&str]) -> String {
    let mut text = names.iter().take(5).copied().collect::<Vec<_>>().join(", ");
    if names.len() > 5 {
        text.push_str(&format!(" and {} more", names.len() - 5));
    }
    text
}

/// The symbols zig's linker exports from every Mach-O dylib, besides the
/// library's own (C names, without Mach-O's leading `_`).
pub const MACHO_LINKER_EXPORTS: [&str; 4] = [
    "__dso_handle",
    "_mh_dylib_header",
    "__isOSVersionAtLeast",
    "__isPlatformVersionAtLeast",
];

/// Windows DLLs a Rust DLL may import: Windows' own (Rust's std for
/// windows-gnu links MinGW's runtime statically). `bcryptprimitives.dll`
/// is Windows 10's and later.
const WINDOWS_SYSTEM_DLLS: [&str; 9] = [
    "kernel32.dll",
    "msvcrt.dll",
    "ntdll.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "shell32.dll",
    "ole32.dll",
];

/// glibc's libraries and libgcc's unwinder, which every glibc Linux has.
const LINUX_SYSTEM_LIBRARIES: [&str; 8] = [
    "libc.so.6",
    "libm.so.6",
    "libgcc_s.so.1",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
    "ld-linux-aarch64.so.1",
    "ld-linux-x86-64.so.2",
];

/// What one check of a binary found, for the one-line report.
#[derive(Debug, Default)]
pub struct Report {
    pub exports: usize,
    pub libraries: Vec<String>,
    /// Mach-O: the minimum macOS and the install name.
    pub macos: Option<(String, String)>,
}

impl std::fmt::Display for Report {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "exports {} symbols as linux64's; needs {}",
            self.exports,
            self.libraries.join(" ")
        )?;
        if let Some((minimum, name)) = &self.macos {
            write!(f, "; macOS {minimum} or later; install name {name}")?;
        }
        Ok(())
    }
}

/// Checks one thin binary of `target` against the reference exports; for a
/// Mach-O also the minimum macOS and that it names itself `install_name`.
pub fn check(
    data: &[u8],
    target: &Target,
    reference: &BTreeSet<String>,
    macos_minimum: &str,
    install_name: &str,
) -> Result<Report, String> {
    let file = object::File::parse(data).map_err(|e| format!("not an object file: {e}"))?;
    let format = match file.format() {
        object::BinaryFormat::Elf => Format::Elf,
        object::BinaryFormat::Pe => Format::Pe,
        object::BinaryFormat::MachO => Format::MachO,
        other => return Err(format!("a {other:?} file")),
    };
    if format != target.format || file.architecture() != target.architecture {
        return Err(format!(
            "a {format:?} file for {:?}, not {:?} for {:?}",
            file.architecture(),
            target.format,
            target.architecture
        ));
    }
    if file.kind() != ObjectKind::Dynamic {
        return Err(format!("a {:?} file, not a shared library", file.kind()));
    }
    let mut exported = exports(data)?;
    if format == Format::MachO {
        // What zig's linker adds to every dylib and does not hide (ld64 would,
        // from rustc's list of exports): the image's own header and handle,
        // and compiler-rt's OS version checks. macOS binds every symbol to
        // the image it was found in (two-level namespace), so these clash
        // with no other FMU's or the importer's.
        for name in MACHO_LINKER_EXPORTS {
            exported.remove(name);
        }
    }
    if &exported != reference {
        let extra: Vec<&str> = exported.difference(reference).map(String::as_str).collect();
        let missing: Vec<&str> = reference.difference(&exported).map(String::as_str).collect();
        return Err(format!(
            "exports {} symbols, not linux64's {}: {} more ({}), {} missing ({})",
            exported.len(),
            reference.len(),
            extra.len(),
            sample(&extra),
            missing.len(),
            sample(&missing)
        ));
    }
    let mut libraries = Vec::new();
    for library in file
        .import_libraries()
        .map_err(|e| format!("cannot read the libraries it needs: {e}"))?
    {
        let library = library.map_err(|e| format!("cannot read the libraries it needs: {e}"))?;
        libraries.push(String::from_utf8_lossy(library.name()).into_owned());
    }
    let foreign: Vec<&str> = libraries
        .iter()
        .map(String::as_str)
        .filter(|l| match format {
            Format::Pe => {
                let l = l.to_ascii_lowercase();
                !WINDOWS_SYSTEM_DLLS.contains(&l.as_str()) && !l.starts_with("api-ms-win-")
            }
            Format::Elf => !LINUX_SYSTEM_LIBRARIES.contains(l),
            Format::MachO => !l.starts_with("/usr/lib/") && !l.starts_with("/System/Library/"),
        })
        .collect();
    if !foreign.is_empty() {
        return Err(format!(
            "needs libraries a user's machine may not have: {} (link them statically)",
            foreign.join(", ")
        ));
    }
    let macos = match format {
        Format::MachO => Some(check_macho(data, target, macos_minimum, install_name)?),
        _ => None,
    };
    Ok(Report {
        exports: exported.len(),
        libraries,
        macos,
    })
}

/// The minimum macOS (LC_BUILD_VERSION), the install name (LC_ID_DYLIB) and,
/// on arm64, the code signature (LC_CODE_SIGNATURE) of a thin Mach-O.
fn check_macho(
    data: &[u8],
    target: &Target,
    macos_minimum: &str,
    install_name: &str,
) -> Result<(String, String), String> {
    let file = MachOFile64::<Endianness>::parse(data).map_err(|e| format!("not a 64-bit Mach-O: {e}"))?;
    let endian = file.endian();
    let mut minimum = None;
    let mut name = None;
    let mut signed = false;
    let mut commands = file.macho_load_commands().map_err(|e| e.to_string())?;
    while let Some(command) = commands.next().map_err(|e| e.to_string())? {
        match command.cmd() {
            macho::LC_BUILD_VERSION => {
                if let Some((version, _)) = command.build_version(endian).map_err(|e| e.to_string())? {
                    if version.platform.get(endian) != macho::PLATFORM_MACOS {
                        return Err(format!(
                            "built for Apple platform {}, not macOS",
                            version.platform.get(endian)
                        ));
                    }
                    minimum = Some(version.minos.get(endian).to_string());
                }
            }
            macho::LC_ID_DYLIB => {
                if let Ok(object::read::macho::LoadCommandVariant::IdDylib(dylib)) = command.variant() {
                    let text = command.string(endian, dylib.dylib.name).map_err(|e| e.to_string())?;
                    name = Some(String::from_utf8_lossy(text).into_owned());
                }
            }
            macho::LC_CODE_SIGNATURE => signed = true,
            _ => {}
        }
    }
    let minimum = minimum.ok_or("has no LC_BUILD_VERSION (minimum macOS)")?;
    let wanted = format!("{macos_minimum}.0");
    if minimum != wanted && minimum != macos_minimum {
        return Err(format!("needs macOS {minimum}, not {macos_minimum}"));
    }
    let name = name.ok_or("has no LC_ID_DYLIB (install name)")?;
    if name != install_name {
        return Err(format!("names itself {name}, not {install_name}"));
    }
    if target.architecture == object::Architecture::Aarch64 && !signed {
        return Err("has no code signature, without which macOS on arm64 does not load it".into());
    }
    Ok((minimum, name))
}

/// Alignment of the slices of a universal Mach-O: 2^14 = 16 KiB, arm64's
/// page size (and a multiple of x86_64's 4 KiB).
const SLICE_ALIGN: u32 = 14;

/// A universal ("fat") Mach-O of thin ones, as `lipo -create` makes it: the
/// big-endian fat header, one `fat_arch` per slice with its CPU type from
/// its own header, the slices at 16-KiB-aligned offsets.
pub fn universal(slices: &[&[u8]]) -> Result<Vec<u8>, String> {
    let header_size = 8 + 20 * slices.len();
    let align = 1usize << SLICE_ALIGN;
    let mut arches = Vec::new();
    let mut offset = header_size.next_multiple_of(align);
    for slice in slices {
        let file =
            MachOFile64::<Endianness>::parse(*slice).map_err(|e| format!("a slice is not a 64-bit Mach-O: {e}"))?;
        let header = file.macho_header();
        let endian = file.endian();
        arches.push((
            header.cputype.get(endian).0,
            header.cpusubtype.get(endian).0,
            offset,
            slice.len(),
        ));
        offset = (offset + slice.len()).next_multiple_of(align);
    }
    let mut out = Vec::with_capacity(offset);
    out.extend_from_slice(&macho::FAT_MAGIC.to_be_bytes());
    out.extend_from_slice(&(slices.len() as u32).to_be_bytes());
    for &(cputype, cpusubtype, offset, size) in &arches {
        for field in [cputype, cpusubtype, offset as u32, size as u32, SLICE_ALIGN] {
            out.extend_from_slice(&field.to_be_bytes());
        }
    }
    for (slice, &(_, _, offset, _)) in slices.iter().zip(&arches) {
        out.resize(offset, 0);
        out.extend_from_slice(slice);
    }
    // Read back: each slice where the header says, byte for byte.
    let fat = MachOFatFile32::parse(&*out).map_err(|e| format!("the universal Mach-O does not parse: {e}"))?;
    if fat.arches().len() != slices.len() {
        return Err("the universal Mach-O lost a slice".into());
    }
    for (arch, slice) in fat.arches().iter().zip(slices) {
        if arch.data(&*out).map_err(|e| e.to_string())? != *slice {
            return Err("a slice of the universal Mach-O differs from its thin binary".into());
        }
    }
    Ok(out)
}

/// The thin slices of a universal Mach-O, with their architectures.
pub fn slices(data: &[u8]) -> Result<Vec<(object::Architecture, &[u8])>, String> {
    let fat = MachOFatFile32::parse(data).map_err(|e| format!("not a universal Mach-O: {e}"))?;
    fat.arches()
        .iter()
        .map(|arch| Ok((arch.architecture(), arch.data(data).map_err(|e| e.to_string())?)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_reference_exports_are_fmi_functions_only() {
        let mut names: BTreeSet<String> = (0..34).map(|i| format!("fmi2F{i}")).collect();
        names.insert("fmu_framework_describe".into());
        assert!(check_reference_exports(&names).is_ok());
        names.insert("_ZN4core3fmt5write17h0123456789abcdefE".into());
        let error = check_reference_exports(&names).unwrap_err();
        assert!(error.contains("exports 1 besides the FMI functions"), "{error}");
        let few: BTreeSet<String> = (0..33).map(|i| format!("fmi2F{i}")).collect();
        assert!(check_reference_exports(&few).unwrap_err().contains("fewer than"));
        names.remove("_ZN4core3fmt5write17h0123456789abcdefE");
        names.extend(FMI3_FUNCTIONS.iter().map(|f| f.to_string()));
        assert!(check_reference_exports(&names).is_ok());
        names.remove("fmi3DoStep");
        let error = check_reference_exports(&names).unwrap_err();
        assert!(error.contains("not 1 of them: fmi3DoStep"), "{error}");
        names.insert("fmi3NotAFunction".into());
        names.insert("fmi3DoStep".into());
        let error = check_reference_exports(&names).unwrap_err();
        assert!(
            error.contains("exports 1 besides the FMI functions: fmi3NotAFunction"),
            "{error}"
        );
    }

    /// A Mach-O dylib header without load commands, of `cputype`.
    fn thin(cputype: u32, filler: u8) -> Vec<u8> {
        let mut data = Vec::new();
        for field in [macho::MH_MAGIC_64, cputype, 3, macho::MH_DYLIB.0, 0, 0, 0, 0] {
            data.extend_from_slice(&field.to_le_bytes());
        }
        data.extend(std::iter::repeat_n(filler, 5000));
        data
    }

    #[test]
    fn a_universal_mach_o_holds_each_slice_aligned() {
        let (x86, arm) = (thin(macho::CPU_TYPE_X86_64.0, 1), thin(macho::CPU_TYPE_ARM64.0, 2));
        let fat = universal(&[&x86, &arm]).unwrap();
        assert_eq!(fat[..4], [0xca, 0xfe, 0xba, 0xbe]);
        let found = slices(&fat).unwrap();
        assert_eq!(found.len(), 2);
        assert_eq!(found[0], (object::Architecture::X86_64, x86.as_slice()));
        assert_eq!(found[1], (object::Architecture::Aarch64, arm.as_slice()));
        for (_, slice) in found {
            let offset = slice.as_ptr() as usize - fat.as_ptr() as usize;
            assert_eq!(offset % (1 << SLICE_ALIGN), 0, "slice at {offset}");
        }
    }

    #[test]
    fn non_object_files_are_refused() {
        assert!(exports(b"not a binary").is_err());
        assert!(universal(&[b"not a Mach-O".as_slice()]).is_err());
        assert!(slices(b"\xca\xfe").is_err());
    }
}
