#!/usr/bin/env bash
# The first README command: install the packages, build, and run one headless episode on the
# embedded defaults (no network, no GPU, no downloads).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/bin/adarpg episode --task bottle --seed 0
