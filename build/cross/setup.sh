#!/usr/bin/env bash
# Prepares this machine to build (and, with --run, to run) the FMU binaries of
# other platforms than the host's linux64: `bash build/cross/setup.sh [--run] PLATFORM...`
# with PLATFORM one of win64, aarch64-linux, darwin64, aarch64-darwin (default:
# all four). `cargo fmu --platforms ...` then finds what this prepared.
#
#   win64           x86_64-pc-windows-gnu: Debian's mingw-w64 gcc links; --run adds wine64
#   aarch64-linux   aarch64-unknown-linux-gnu: Debian's aarch64 cross gcc links; --run adds qemu-user
#   darwin64        x86_64-apple-darwin + aarch64-apple-darwin (one universal dylib),
#   aarch64-darwin  aarch64-apple-darwin: zig (PyPI's ziglang) links, through cargo-zigbuild
#                   (PyPI), in target/cross/venv; never run here, only checked
#
# The standard library of each target: where it is installed (`rustup target
# add TRIPLE`) it is used as it is (but for darwin, whose std must be built
# with every Rust symbol hidden, as zig ignores rustc's list of the symbols
# to export). Otherwise it is built from source with the
# project (`-Zbuild-std=std,panic_unwind`, unlocked on the stable compiler by
# RUSTC_BOOTSTRAP=1), from Debian's `rust-src` package of exactly this
# rustc's version, found through a private apt configuration in
# target/cross/apt (the machine's apt sources are not changed; its mirror is
# taken from them) and unpacked into target/cross/sysroot: a hard-linked copy
# of the rustc's sysroot with lib/rustlib/src/rust/library added (the rustup
# toolchain itself is not touched). No toolchain is downloaded.
#
# Debian packages that are missing are installed with apt-get when this runs
# as root (CI does); otherwise it stops with the apt-get command to run.
# Each step prints one line with its time; a second run does nothing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cross="${CARGO_TARGET_DIR:-$root/target}/cross"
start=$SECONDS
step() { echo "cross setup: $* ($((SECONDS - start)) s)" >&2; }
die() { echo "cross setup: error: $*" >&2; exit 1; }

run=0
platforms=()
for a in "$@"; do
    case "$a" in
    --run) run=1 ;;
    win64 | aarch64-linux | darwin64 | aarch64-darwin) platforms+=("$a") ;;
    linux64) ;;
    -h | --help) sed -n '2,26p' "$0"; exit 0 ;;
    *) die "unknown argument $a (platforms: win64 aarch64-linux darwin64 aarch64-darwin; --run)" ;;
    esac
done
[ ${#platforms[@]} -gt 0 ] || platforms=(win64 aarch64-linux darwin64 aarch64-darwin)

# ---------------------------------------------------------------- what is needed
debs=()
triples=()
zig=0
for p in "${platforms[@]}"; do
    case "$p" in
    win64)
        debs+=(gcc-mingw-w64-x86-64)
        [ $run = 1 ] && debs+=(wine64)
        triples+=(x86_64-pc-windows-gnu) ;;
    aarch64-linux)
        debs+=(gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
        [ $run = 1 ] && debs+=(qemu-user)
        triples+=(aarch64-unknown-linux-gnu) ;;
    darwin64)
        zig=1
        triples+=(x86_64-apple-darwin aarch64-apple-darwin) ;;
    aarch64-darwin)
        zig=1
        triples+=(aarch64-apple-darwin) ;;
    esac
done

mkdir -p "$cross"

# ---------------------------------------------------------------- 1. Debian packages
[ ${#debs[@]} -eq 0 ] || LOG="$cross/apt-install.log" bash "$root/build/debian_packages.sh" "${debs[@]}" >/dev/null ||
    die "Debian packages for ${platforms[*]}: see above"
step "Debian packages: ${debs[*]:-none needed}"

# ---------------------------------------------------------------- 2. the standard library of each target
rustc="${RUSTC:-rustc}"
build_std=()
for t in $(printf '%s\n' "${triples[@]}" | sort -u); do
    # zig ignores rustc's list of exports: the darwin std is built with the
    # project, every Rust symbol hidden (see build/packager/src/platform.rs).
    if [[ $t == *-apple-darwin ]]; then
        build_std+=("$t")
    elif compgen -G "$("$rustc" --print target-libdir --target "$t")/libstd-*.rlib" >/dev/null; then
        step "std for $t: installed, used as it is"
    else
        build_std+=("$t")
    fi
done
if [ ${#build_std[@]} -gt 0 ]; then
    base="$("$rustc" --print sysroot)"
    release="$("$rustc" -vV | sed -n 's/^release: //p')"
    hash="$("$rustc" -vV | sed -n 's/^commit-hash: //p')"
    sysroot="$cross/sysroot"
    if [ "$(cat "$sysroot/.prepared" 2>/dev/null)" = "$hash" ]; then
        step "std for ${build_std[*]}: built from the source in $sysroot (rustc $release)"
    else
        step "std for ${build_std[*]}: not installed; getting Debian's rust-src $release"
        # A private apt configuration: its own lists and cache, the machine's
        # mirror, and the suites that carry recent rustc versions.
        apt_dir="$cross/apt"
        mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
        mirror="$( { sed -n 's/^URIs:[[:space:]]*//p' /etc/apt/sources.list.d/*.sources 2>/dev/null
                     sed -E -n 's/^deb[[:space:]]+(\[[^]]*\][[:space:]]+)?([^[:space:]]+).*/\2/p' \
                        /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null; } |
                   tr ' ' '\n' | grep -E '/debian/?$' | head -n 1 || true)"
        [ -n "$mirror" ] || die "no Debian mirror in /etc/apt/sources.list*; or install the target's std: rustup target add ${build_std[*]}"
        keyring=/usr/share/keyrings/debian-archive-keyring.gpg
        [ -f "$keyring" ] || die "no $keyring: apt-get install debian-archive-keyring"
        for suite in trixie-backports sid experimental; do
            echo "deb [signed-by=$keyring] $mirror $suite main"
        done >"$apt_dir/sources.list"
        cat >"$apt_dir/apt.conf" <<CONF
Dir::Etc::sourcelist "$apt_dir/sources.list";
Dir::Etc::sourceparts "/nonexistent";
Dir::State::Lists "$apt_dir/lists";
Dir::Cache "$apt_dir/cache";
Dir::State::status "/var/lib/dpkg/status";
APT::Architectures { "amd64"; };
APT::Sandbox::User "root";
Acquire::Languages "none";
CONF
        export APT_CONFIG="$apt_dir/apt.conf"
        apt-get update -qq || die "apt-get update (private configuration $APT_CONFIG) failed"
        version="$(apt-cache madison rust-src | awk -F'|' '{gsub(/ /, "", $2); print $2}' |
                   grep -E "^${release//./\\.}\+" | head -n 1 || true)"
        if [ -z "$version" ]; then
            apt-cache madison rust-src >&2 || true
            die "Debian has no rust-src of rustc $release (above: what it has); install the target's std instead: rustup target add ${build_std[*]}"
        fi
        rm -rf "$cross/debs" && mkdir -p "$cross/debs"
        (cd "$cross/debs" && apt-get download -qq "rust-src=$version") || die "apt-get download rust-src=$version failed"
        unset APT_CONFIG
        step "unpacking rust-src $version into $sysroot"
        rm -rf "$sysroot" "$cross/unpack" && mkdir -p "$cross/unpack"
        dpkg-deb --fsys-tarfile "$cross"/debs/rust-src_*.deb |
            tar -x -C "$cross/unpack" --wildcards './usr/src/rustc-*/library/*'
        library="$(ls -d "$cross"/unpack/usr/src/rustc-*/library | head -n 1)"
        [ -f "$library/Cargo.lock" ] || die "rust-src $version has no library/Cargo.lock"
        # The sysroot: hard links to the installed one (a copy across file systems).
        cp -al "$base" "$sysroot" 2>/dev/null || { rm -rf "$sysroot"; cp -a "$base" "$sysroot"; }
        mkdir -p "$sysroot/lib/rustlib/src/rust"
        mv "$library" "$sysroot/lib/rustlib/src/rust/library"
        rm -rf "$cross/unpack" "$cross/debs"
        [ "$("$sysroot/bin/rustc" --print sysroot)" = "$sysroot" ] || die "$sysroot/bin/rustc does not see its own sysroot"
        echo "$version" >"$sysroot/.rust-src-version"
        echo "$hash" >"$sysroot/.prepared"
        step "std for ${build_std[*]}: will be built from Debian's rust-src $version ($sysroot)"
    fi
fi

# ---------------------------------------------------------------- 3. zig for the darwin targets (PyPI)
if [ $zig = 1 ]; then
    venv="$cross/venv"
    requirements="$root/build/cross/requirements.txt"
    wanted="$(sha256sum "$requirements" | cut -d' ' -f1)"
    if [ "$(cat "$venv/.requirements.sha256" 2>/dev/null)" != "$wanted" ]; then
        step "installing ziglang and cargo-zigbuild (PyPI) into $venv"
        python="$(command -v python3.11 || command -v python3)"
        rm -rf "$venv"
        "$python" -m venv "$venv"
        "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements" ||
            die "pip install -r $requirements failed"
        echo "$wanted" >"$venv/.requirements.sha256"
    fi
    step "zig $("$venv/bin/python-zig" version) and $("$venv/bin/cargo-zigbuild" --version) in $venv"
fi

# ---------------------------------------------------------------- 4. --run: the Wine prefix
if [ $run = 1 ] && printf '%s\n' "${platforms[@]}" | grep -qx win64; then
    prefix="$cross/wine/prefix"
    shim="$prefix/drive_c/windows/system32/bcryptprimitives.dll"
    if [ ! -f "$shim" ] || [ "$root/build/cross/bcryptprimitives.c" -nt "$shim" ]; then
        step "Wine prefix $prefix"
        mkdir -p "$cross/wine"
        WINEPREFIX="$prefix" WINEDEBUG=-all WINEDLLOVERRIDES="mscoree,mshtml=" /usr/lib/wine/wine64 wineboot --init \
            >"$cross/wine/wineboot.log" 2>&1 || { cat "$cross/wine/wineboot.log" >&2; die "wineboot failed"; }
        WINEPREFIX="$prefix" /usr/lib/wine/wineserver -w # until wineboot's server has stopped
        # Wine 8 has no bcryptprimitives.dll, which Rust's std needs (see the file).
        x86_64-w64-mingw32-gcc -O2 -Wall -Wextra -Werror -shared -o "$shim" "$root/build/cross/bcryptprimitives.c" -ladvapi32 ||
            die "cannot build build/cross/bcryptprimitives.c"
    fi
    step "Wine $(/usr/lib/wine/wine64 --version) with prefix $prefix"
fi
if [ $run = 1 ] && printf '%s\n' "${platforms[@]}" | grep -qx aarch64-linux; then
    step "$(qemu-aarch64 --version | head -n 1)"
fi
step "ready for ${platforms[*]}"
