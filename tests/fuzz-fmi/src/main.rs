//! `fuzz-fmi`: a call-sequence fuzzing campaign over the packed FMUs (see the library docs).
//!
//! ```text
//! fuzz-fmi [--seed S] [--sequences N] [--first K] [--calls M] [--fmu-dir DIR]
//!          [--fmus IsolatedStructure,MRDamperController,MRDamper,GroundMotion] [--extreme]
//!          [--start FMU.NAME=VALUE ...]
//! ```
//! `--start` gives a Real parameter another start value for the campaign (repeatable; see
//! `Fmu::set_start`), after the library's `CAMPAIGN_STARTS` (GroundMotion.duration=2), e.g.
//! `--start GroundMotion.duration=60` for the FMU's own default.
//! Exits with status 1 if any call did not behave as the FMI 2.0 standard requires.

use fuzz_fmi::fmu::Fmu;
use fuzz_fmi::{campaign, default_fmu_dir, open_fmus, Config, DEFAULT_FMUS};

/// `FMU.NAME=VALUE`: the start value of one of `fmus`' Real parameters.
fn set_start(fmus: &mut [Fmu], spec: &str) -> Result<(), String> {
    let bad = || format!("--start {spec}: expected FMU.NAME=VALUE");
    let (target, value) = spec.split_once('=').ok_or_else(bad)?;
    let (fmu, name) = target.split_once('.').ok_or_else(bad)?;
    let value: f64 = value.parse().map_err(|_| bad())?;
    let f = fmus
        .iter_mut()
        .find(|f| f.name == fmu)
        .ok_or_else(|| format!("--start {spec}: {fmu} is not one of the FMUs fuzzed"))?;
    f.set_start(name, value)
}

fn main() {
    let mut cfg = Config {
        seed: 1,
        first: 0,
        sequences: 300,
        calls: 60,
        extreme: false,
    };
    let mut dir = default_fmu_dir();
    let mut names: Vec<String> = DEFAULT_FMUS.iter().map(|s| s.to_string()).collect();
    let mut args = std::env::args().skip(1);
    let usage = "usage: fuzz-fmi [--seed S] [--sequences N] [--first K] [--calls M] [--fmu-dir DIR] [--fmus A,B] [--extreme] [--start FMU.NAME=VALUE ...]";
    let mut starts: Vec<String> = Vec::new();
    while let Some(a) = args.next() {
        let mut val = |what: &str| {
            args.next()
                .unwrap_or_else(|| panic!("{what} needs a value\n{usage}"))
        };
        match a.as_str() {
            "--seed" => cfg.seed = val("--seed").parse().expect("--seed: an integer"),
            "--sequences" => {
                cfg.sequences = val("--sequences").parse().expect("--sequences: an integer")
            }
            "--first" => cfg.first = val("--first").parse().expect("--first: an integer"),
            "--calls" => cfg.calls = val("--calls").parse().expect("--calls: an integer"),
            "--fmu-dir" => dir = val("--fmu-dir").into(),
            "--fmus" => names = val("--fmus").split(',').map(String::from).collect(),
            "--extreme" => cfg.extreme = true,
            "--start" => starts.push(val("--start")),
            "-h" | "--help" => {
                println!("{usage}");
                return;
            }
            other => {
                eprintln!("unknown argument {other}\n{usage}");
                std::process::exit(2);
            }
        }
    }
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let fmus = match open_fmus(&dir, &refs).and_then(|mut fmus| {
        for s in &starts {
            set_start(&mut fmus, s)?;
        }
        Ok(fmus)
    }) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("fuzz-fmi: {e}");
            std::process::exit(2);
        }
    };
    let t0 = std::time::Instant::now();
    let report = campaign(&fmus, &cfg);
    println!(
        "fuzz-fmi: seed {}, FMUs {}, {:.1} s",
        cfg.seed,
        names.join(", "),
        t0.elapsed().as_secs_f64()
    );
    for f in &fmus {
        for (vr, value) in &f.setup {
            let name = f.var(*vr).map_or("?", |v| v.name.as_str());
            println!("start value set: {}.{name} = {value}", f.name);
        }
    }
    print!("{}", report.summary());
    drop(fmus);
    if !report.ok() {
        std::process::exit(1);
    }
}
