//! The packaged FMU's shared library loaded and unloaded 100 times in one process (issue 8):
//! each time it is opened, an instance is made, initialized, stepped and freed, and the library
//! closed; every load gives the same results bit for bit.

mod master2;
mod packaged;

use aeroelastic_wing_fmu::WingFmu;
use fmi_tandem::fmi2::*;
use master2::{vr, Master};
use std::ffi::{c_char, CString};
use std::path::{Path, PathBuf};

const LOADS: usize = 100;

/// The FMU's binary, extracted once into the target directory.
fn binary() -> PathBuf {
    let fmu = packaged::packaged_fmu();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("shared_library");
    std::fs::create_dir_all(&dir).unwrap();
    let mut archive = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut entry = archive
        .by_name("binaries/linux64/AeroelasticWing.so")
        .unwrap();
    let path = dir.join("AeroelasticWing.so");
    let mut out = std::fs::File::create(&path).unwrap();
    std::io::copy(&mut entry, &mut out).unwrap();
    path
}

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type Mode = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type Version = unsafe extern "C" fn() -> *const c_char;

/// One load: open, run the Fig. 8 case for 200 steps, free, close; the pitch at the end.
fn load_and_run(path: &Path, guid: &CString, master: &Master) -> u64 {
    // SAFETY: the FMU's binary, with the signatures of fmi2Functions.h.
    unsafe {
        let lib = libloading::Library::new(path).expect("the FMU's binary loads");
        let version: libloading::Symbol<Version> = lib.get(b"fmi2GetVersion").unwrap();
        assert_eq!(std::ffi::CStr::from_ptr(version()), c"2.0");
        let instantiate: libloading::Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<Mode> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Mode> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let set_real: libloading::Symbol<SetReal> = lib.get(b"fmi2SetReal").unwrap();
        let get_real: libloading::Symbol<GetReal> = lib.get(b"fmi2GetReal").unwrap();
        let do_step: libloading::Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let free: libloading::Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();
        let c = instantiate(
            c"wing".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &master.functions,
            0,
            0,
        );
        assert!(!c.is_null(), "{:?}", master.messages());
        let names = [vr("xi"), vr("zeta")];
        let springs = [0.09, 50.0];
        assert_eq!(
            set_real(c, names.as_ptr(), 2, springs.as_ptr()),
            fmi2Status::fmi2OK
        );
        assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(enter(c), fmi2Status::fmi2OK);
        assert_ne!(exit(c), fmi2Status::fmi2Error);
        assert_eq!(set_real(c, &vr("V_inf"), 1, &15.0), fmi2Status::fmi2OK);
        for n in 0..200 {
            assert_ne!(do_step(c, n as f64 * 1e-3, 1e-3, 1), fmi2Status::fmi2Error);
        }
        let mut pitch = f64::NAN;
        assert_eq!(get_real(c, &vr("alpha"), 1, &mut pitch), fmi2Status::fmi2OK);
        free(c);
        lib.close().expect("the FMU's binary unloads");
        pitch.to_bits()
    }
}

#[test]
fn the_shared_library_loads_and_unloads_a_hundred_times() {
    let path = binary();
    let guid = CString::new(fmi_tandem::variables::token::<WingFmu>()).unwrap();
    let master = Master::new();
    let first = load_and_run(&path, &guid, &master);
    assert!(f64::from_bits(first).is_finite());
    for k in 1..LOADS {
        assert_eq!(load_and_run(&path, &guid, &master), first, "load {k}");
    }
    // Whether the loader really unmapped the library after the last close (glibc keeps a
    // library with live thread-local destructors mapped; that is no error, but worth knowing).
    let maps = std::fs::read_to_string("/proc/self/maps").unwrap_or_default();
    let mapped = maps.contains(path.to_str().unwrap());
    eprintln!(
        "after {LOADS} loads the library is {}mapped",
        if mapped { "still " } else { "un" }
    );
}
