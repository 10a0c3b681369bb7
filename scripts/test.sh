#!/usr/bin/env bash
# The second README command: run every test through ctest. GL-labelled tests need a display
# and run under Xvfb when it is installed; without it they skip. It builds what changed first, so
# a failed build fails the tests instead of testing stale binaries.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
if command -v xvfb-run >/dev/null 2>&1; then
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j2 "$@"
else
  ctest --output-on-failure -j2 "$@"
fi
