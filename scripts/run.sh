#!/usr/bin/env bash
# The project's main job: build and pack the FMUs, then simulate the plant FMU under the
# built-in band-limited random excitation (0-20 Hz, 0.5 m/s2 RMS, seed 1, 60 s at 1 kHz) and
# write every output to out/plant_random.csv.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-system.sh
bash scripts/python-env.sh

cargo run --release --quiet -p packer
cargo run --release --quiet -p master --bin cosim -- plant --fmu target/fmu/IsolatedStructure.fmu --out out/plant_random.csv "$@"
echo "FMUs are in target/fmu/; the plant's outputs are in out/plant_random.csv"
