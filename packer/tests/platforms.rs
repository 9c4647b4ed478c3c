//! Every packed FMU carries a binary per platform (linux64, win64, darwin64 as a universal
//! x86_64 + arm64 Mach-O), each of the right format and architecture, exporting exactly the 34
//! FMI 2.0 Co-Simulation functions, named as the model's own library (on macOS the install name
//! `@rpath/<modelIdentifier>.dylib`, the file as shipped), and depending on nothing beyond the
//! operating system. The list of functions is the standard's (fmi2Functions.h), written
//! out here, not taken from the export layer.
//!
//! In CI a missing platform fails; elsewhere it is a skip (the packer leaves out a platform whose
//! tool chain is missing, and says so).

use goblin::mach::{cputype, Mach, SingleArch};
use goblin::Object;
use packer::{shipped_fmus, PLATFORMS};
use project_data::{packed_fmu, require};
use std::io::Read;

const FMI2_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// What the Linux library may link: glibc and the GCC runtime, on every Linux.
const LINUX_SYSTEM: [&str; 6] = [
    "libc.so.6",
    "libm.so.6",
    "libgcc_s.so.1",
    "libpthread.so.0",
    "libdl.so.2",
    "ld-linux-x86-64.so.2",
];
/// What the Windows DLL may import: DLLs of Windows itself (bcryptprimitives: Windows 10 on).
/// Not libgcc_s_seh-1.dll or libwinpthread-1.dll, which only a MinGW installation has.
const WINDOWS_SYSTEM: [&str; 8] = [
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "userenv.dll",
    "ws2_32.dll",
    "advapi32.dll",
    "bcryptprimitives.dll",
    "api-ms-win-core-synch-l1-2-0.dll",
];
/// What the Mach-O slices may load: macOS's C library, and the iconv that Rust's std links there.
const MACOS_SYSTEM: [&str; 3] = [
    "/usr/lib/libSystem.B.dylib",
    "/usr/lib/libiconv.2.dylib",
    "/usr/lib/libcharset.1.dylib",
];

fn sorted(names: impl IntoIterator<Item = String>) -> Vec<String> {
    let mut v: Vec<String> = names.into_iter().collect();
    v.sort();
    v
}

fn expected() -> Vec<String> {
    sorted(FMI2_CS_FUNCTIONS.map(String::from))
}

#[test]
fn every_packed_fmu_has_every_platform_with_the_34_functions_and_only_system_dependencies() {
    assert_eq!(
        sorted(FMI2_CS_FUNCTIONS.map(String::from))
            .windows(2)
            .filter(|w| w[0] == w[1])
            .count(),
        0
    );
    for spec in shipped_fmus() {
        let fmu = packed_fmu(&spec.file_stem);
        let lib = spec.model.lib_name().unwrap();
        let id = &spec.info.model_identifier;
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
        for platform in PLATFORMS {
            let entry = format!("binaries/{}/{id}.{}", platform.folder, platform.extension);
            let mut bytes = Vec::new();
            let found = zip
                .by_name(&entry)
                .ok()
                .map(|mut f| f.read_to_end(&mut bytes));
            let how = "the packer leaves out a platform whose tool chain is missing: run \
                       scripts/setup-system.sh and scripts/python-env.sh, then `cargo run --release -p packer`";
            if require(
                found.map(|_| fmu.clone()),
                &format!("{entry} in {}", fmu.display()),
                how,
            )
            .is_none()
            {
                continue;
            }
            let at = format!("{}: {entry}", spec.file_stem);
            match (
                platform.folder,
                Object::parse(&bytes).unwrap_or_else(|e| panic!("{at}: {e}")),
            ) {
                ("linux64", Object::Elf(elf)) => {
                    assert_eq!(elf.header.e_machine, goblin::elf::header::EM_X86_64, "{at}");
                    let exports = elf
                        .dynsyms
                        .iter()
                        .filter(|s| s.st_shndx != 0 && s.st_bind() == goblin::elf::sym::STB_GLOBAL);
                    let names = sorted(
                        exports
                            .filter_map(|s| elf.dynstrtab.get_at(s.st_name))
                            .filter(|n| n.starts_with("fmi2"))
                            .map(String::from),
                    );
                    assert_eq!(names, expected(), "{at}: exported fmi2 functions");
                    for needed in &elf.libraries {
                        assert!(LINUX_SYSTEM.contains(needed), "{at} needs {needed}");
                    }
                }
                ("win64", Object::PE(pe)) => {
                    assert_eq!(
                        pe.header.coff_header.machine,
                        goblin::pe::header::COFF_MACHINE_X86_64,
                        "{at}"
                    );
                    let names = sorted(pe.exports.iter().filter_map(|e| e.name).map(String::from));
                    assert_eq!(
                        names,
                        expected(),
                        "{at}: the DLL exports exactly the 34 functions"
                    );
                    let own = pe.export_data.as_ref().and_then(|d| d.name);
                    assert_eq!(
                        own,
                        Some(format!("{lib}.dll").as_str()),
                        "{at}: built from another library"
                    );
                    for dll in &pe.libraries {
                        assert!(
                            WINDOWS_SYSTEM.contains(&dll.to_ascii_lowercase().as_str()),
                            "{at} imports {dll}, which is not part of Windows (link it statically)"
                        );
                    }
                }
                ("darwin64", Object::Mach(Mach::Fat(fat))) => {
                    let mut arches = Vec::new();
                    for i in 0..fat.narches {
                        let Ok(SingleArch::MachO(macho)) = fat.get(i) else {
                            panic!("{at}: slice {i} is not a Mach-O file")
                        };
                        arches.push(macho.header.cputype());
                        let names = sorted(
                            macho
                                .exports()
                                .unwrap()
                                .into_iter()
                                .map(|e| e.name.trim_start_matches('_').to_string())
                                .filter(|n| n.starts_with("fmi2")),
                        );
                        assert_eq!(names, expected(), "{at} slice {i}: exported fmi2 functions");
                        // LC_ID_DYLIB: the file as shipped, not the build's absolute path (and
                        // not another model's library, which the merge could have paired).
                        let install_name = macho.name.unwrap_or_default();
                        assert_eq!(
                            install_name,
                            format!("@rpath/{id}.dylib"),
                            "{at} slice {i}: install name"
                        );
                        for dylib in macho
                            .libs
                            .iter()
                            .filter(|l| **l != "self" && **l != install_name)
                        {
                            assert!(MACOS_SYSTEM.contains(dylib), "{at} slice {i} loads {dylib}");
                        }
                    }
                    arches.sort();
                    let mut want = vec![cputype::CPU_TYPE_X86_64, cputype::CPU_TYPE_ARM64];
                    want.sort();
                    assert_eq!(arches, want, "{at}: a universal file of x86_64 and arm64");
                }
                (folder, other) => panic!("{at}: a {folder} library, but the file is {other:?}"),
            }
        }
    }
}
