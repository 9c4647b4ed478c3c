//! Tests only: see tests/. The packed FMUs must exist (`cargo run -p packer` writes them to
//! target/fmu/; the README's test command does that first).
