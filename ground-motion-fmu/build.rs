//! macOS: the library's install name (LC_ID_DYLIB) is the file it is shipped as in the FMU,
//! binaries/darwin64/<modelIdentifier>.dylib, found through @rpath, not the absolute path it
//! was linked at (packer/tests/platforms.rs checks the name against the model's identifier).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_VENDOR").as_deref() == Ok("apple") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-install_name,@rpath/GroundMotion.dylib");
    }
}
