//! The platforms each .fmu carries binaries for, and how cargo builds them on this Linux machine.
//!
//! | FMI 2.0 folder | Rust target(s) | linker |
//! |---|---|---|
//! | `binaries/linux64` | the host (x86_64-unknown-linux-gnu) | the host's |
//! | `binaries/win64` | x86_64-pc-windows-gnu | MinGW-w64 (`x86_64-w64-mingw32-gcc`, Debian's gcc-mingw-w64-x86-64) |
//! | `binaries/darwin64` | x86_64-apple-darwin + aarch64-apple-darwin, merged into one universal (fat) Mach-O | zig through `cargo zigbuild` (PyPI ziglang, cargo-zigbuild) |
//!
//! FMI 2.0 names no folder for Apple silicon; its importers (FMPy, Dymola, OpenModelica) load
//! `darwin64` on both kinds of Mac, so that folder holds both architectures in one file, the way
//! macOS itself ships universal binaries.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A platform whose binaries the FMUs carry.
pub struct Platform {
    /// The FMI 2.0 folder under `binaries/`.
    pub folder: &'static str,
    /// The library of model `<id>` is `binaries/<folder>/<id>.<extension>`.
    pub extension: &'static str,
    /// The Rust targets built for it (empty: the host); two are merged into one universal file.
    pub targets: &'static [&'static str],
    build: Build,
}

enum Build {
    /// `cargo build` for the host, into target/<profile>: what the other tests load.
    Host,
    /// `cargo build --target`, with the target's default linker (a command on PATH).
    Cargo {
        linker: &'static str,
        package: &'static str,
    },
    /// `cargo zigbuild --target` (cargo-zigbuild links with zig's bundled macOS libSystem stubs,
    /// so no macOS SDK is needed: the FMUs use no system framework).
    Zig,
}

pub static LINUX64: Platform = Platform {
    folder: "linux64",
    extension: "so",
    targets: &[],
    build: Build::Host,
};

pub static WIN64: Platform = Platform {
    folder: "win64",
    extension: "dll",
    targets: &["x86_64-pc-windows-gnu"],
    build: Build::Cargo {
        linker: "x86_64-w64-mingw32-gcc",
        package: "gcc-mingw-w64-x86-64",
    },
};

pub static DARWIN64: Platform = Platform {
    folder: "darwin64",
    extension: "dylib",
    targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
    build: Build::Zig,
};

/// Every platform, in the order of their folders in an archive.
pub static PLATFORMS: [&Platform; 3] = [&LINUX64, &WIN64, &DARWIN64];

/// Where `setup-system.sh` and `python-env.sh` are told about in messages.
const HOW: &str = "scripts/setup-system.sh installs the Rust targets and the MinGW linker, \
                   scripts/python-env.sh ziglang and cargo-zigbuild";

impl Platform {
    /// The platform named by its folder (`linux64`, `win64`, `darwin64`).
    pub fn by_folder(folder: &str) -> Option<&'static Platform> {
        PLATFORMS.iter().copied().find(|p| p.folder == folder)
    }

    /// What this machine lacks to build for the platform (`None`: nothing).
    pub fn missing_tools(&self) -> Option<String> {
        let mut missing: Vec<String> = self
            .targets
            .iter()
            .filter(|t| !rust_target_installed(t))
            .map(|t| format!("the Rust target {t} (rustup target add {t})"))
            .collect();
        match self.build {
            Build::Host => {}
            Build::Cargo { linker, package } => {
                if !runs(Command::new(linker).arg("--version")) {
                    missing.push(format!("the linker {linker} (Debian: {package})"));
                }
            }
            Build::Zig => {
                if !runs(zigbuild().arg("--version")) {
                    missing.push("cargo-zigbuild (PyPI cargo-zigbuild, in .venv)".into());
                }
                if !runs(Command::new("zig").arg("version"))
                    && !runs(venv_python().args(["-m", "ziglang", "version"]))
                {
                    missing.push("zig (PyPI ziglang, in .venv)".into());
                }
            }
        }
        (!missing.is_empty())
            .then(|| format!("{} needs {}; {HOW}", self.folder, missing.join(", ")))
    }

    /// Build the cdylibs of `packages` for this platform in cargo `profile` and return, for each
    /// `[lib] name` in `lib_names`, the library file (for darwin64, the universal file this
    /// function writes from the two single-architecture builds).
    pub fn build(
        &self,
        profile: &str,
        packages: &[&str],
        lib_names: &[String],
    ) -> Result<Vec<PathBuf>, String> {
        let target_dir = target_dir();
        let profile_dir = if profile == "dev" { "debug" } else { profile };
        let mut args: Vec<&str> = vec!["--quiet", "--profile", profile, "--lib"];
        for p in packages {
            args.extend(["-p", p]);
        }
        match self.build {
            Build::Host => {
                run_build(Command::new(cargo()).arg("build").args(&args), "linux64")?;
                let dir = target_dir.join(profile_dir);
                Ok(lib_names
                    .iter()
                    .map(|n| dir.join(format!("lib{n}.so")))
                    .collect())
            }
            Build::Cargo { .. } => {
                let target = self.targets[0];
                let mut cmd = Command::new(cargo());
                cmd.arg("build").args(&args).args(["--target", target]);
                run_build(&mut cmd, self.folder)?;
                let dir = target_dir.join(target).join(profile_dir);
                Ok(lib_names
                    .iter()
                    .map(|n| dir.join(format!("{n}.dll")))
                    .collect())
            }
            Build::Zig => {
                // One build per architecture, merged here by library name: cargo-zigbuild's own
                // universal2 target pairs the slices of different libraries when it builds
                // several packages at once (seen with 0.24.1).
                let mut cmd = zigbuild();
                cmd.arg("zigbuild").args(&args);
                for t in self.targets {
                    cmd.args(["--target", t]);
                }
                run_build(&mut cmd, self.folder)?;
                let out_dir = target_dir.join("universal-apple-darwin").join(profile_dir);
                std::fs::create_dir_all(&out_dir)
                    .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
                lib_names
                    .iter()
                    .map(|n| {
                        let file = format!("lib{n}.dylib");
                        let slices: Vec<PathBuf> = self
                            .targets
                            .iter()
                            .map(|t| target_dir.join(t).join(profile_dir).join(&file))
                            .collect();
                        let out = out_dir.join(&file);
                        merge_universal(&slices, &out)?;
                        Ok(out)
                    })
                    .collect()
            }
        }
    }
}

/// Write the universal (fat) Mach-O `out` holding the single-architecture files `slices`.
pub fn merge_universal(slices: &[PathBuf], out: &Path) -> Result<(), String> {
    let mut fat = fat_macho::FatWriter::new();
    for s in slices {
        let bytes = std::fs::read(s).map_err(|e| format!("cannot read {}: {e}", s.display()))?;
        fat.add(bytes)
            .map_err(|e| format!("{}: {e}", s.display()))?;
    }
    fat.write_to_file(out)
        .map_err(|e| format!("cannot write {}: {e}", out.display()))
}

fn cargo() -> String {
    std::env::var("CARGO").unwrap_or_else(|_| "cargo".into())
}

/// The target folder cargo builds into (the default, or `$CARGO_TARGET_DIR`).
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::repo_root().join("target"))
}

fn venv_bin() -> PathBuf {
    crate::repo_root().join(".venv/bin")
}

fn venv_python() -> Command {
    Command::new(venv_bin().join("python"))
}

/// `cargo-zigbuild` from .venv (else from PATH), with .venv/bin first on PATH so that it finds
/// `python3 -m ziglang` there.
fn zigbuild() -> Command {
    let local = venv_bin().join("cargo-zigbuild");
    let mut cmd = Command::new(if local.exists() {
        local
    } else {
        "cargo-zigbuild".into()
    });
    let mut path = vec![venv_bin()];
    path.extend(std::env::split_paths(
        &std::env::var_os("PATH").unwrap_or_default(),
    ));
    if let Ok(joined) = std::env::join_paths(path) {
        cmd.env("PATH", joined);
    }
    cmd.env("CARGO", cargo());
    cmd
}

fn runs(cmd: &mut Command) -> bool {
    cmd.stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// Whether the standard library of `target` is installed (rustup puts it in the sysroot).
fn rust_target_installed(target: &str) -> bool {
    Command::new(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()))
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .is_some_and(|root| {
            Path::new(root.trim())
                .join("lib/rustlib")
                .join(target)
                .join("lib")
                .is_dir()
        })
}

/// Run a cargo build from the repository root; its warnings pass through, except rustc's
/// "no macOS SDK found" block, said once instead (a cross build has none, and needs none).
fn run_build(cmd: &mut Command, folder: &str) -> Result<(), String> {
    let out = cmd
        .current_dir(crate::repo_root())
        .stdout(std::process::Stdio::inherit())
        .output()
        .map_err(|e| {
            format!(
                "cannot run the {folder} build ({:?}): {e}",
                cmd.get_program()
            )
        })?;
    let stderr = String::from_utf8_lossy(&out.stderr);
    let (kept, sdk_notes) = drop_sdk_warnings(&stderr);
    eprint!("{kept}");
    if sdk_notes > 0 {
        eprintln!(
            "pack: note: {folder}: built without a macOS SDK (rustc's warnings about it left out); \
             the libraries link only macOS's /usr/lib system libraries, through zig's stubs"
        );
    }
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "the {folder} build of the FMU libraries failed ({})",
            out.status
        ))
    }
}

/// `stderr` without rustc's "invoking xcrun to find MacOSX.sdk failed" warnings (each a block up
/// to its blank line), and how many there were.
fn drop_sdk_warnings(stderr: &str) -> (String, usize) {
    let (mut kept, mut count, mut skipping) = (String::new(), 0, false);
    for line in stderr.lines() {
        if line.starts_with("warning: invoking `\"xcrun\"") && line.contains("MacOSX.sdk") {
            skipping = true;
            count += 1;
        } else if skipping && line.trim().is_empty() {
            skipping = false;
        } else if !skipping {
            kept.push_str(line);
            kept.push('\n');
        }
    }
    (kept, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sdk_warning_blocks_are_dropped_and_counted_and_other_lines_kept() {
        let stderr = "warning: invoking `\"xcrun\" \"--sdk\" \"macosx\" \"--show-sdk-path\"` to find MacOSX.sdk failed: No such file or directory (os error 2)\n  |\n  = note: the SDK is needed\n  = help: pass\n\nwarning: unused variable `x`\n  --> a.rs:1\n\n";
        let (kept, n) = drop_sdk_warnings(&format!("{stderr}{stderr}"));
        assert_eq!(n, 2);
        assert_eq!(
            kept,
            "warning: unused variable `x`\n  --> a.rs:1\n\nwarning: unused variable `x`\n  --> a.rs:1\n\n"
        );
    }
}
