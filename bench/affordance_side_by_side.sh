#!/bin/bash
# Times the affordance network in this project's libtorch C++ (`adarpg affordance bench`)
# and the same architecture in PyTorch (bench/affordance_torch_reference.py), in one run,
# with the same points and threads, and prints both and their ratios as JSON.
# Needs Debian's python3-torch for /usr/bin/python3 (not installed by scripts/install-deps.sh,
# since nothing else needs it): sudo apt-get install python3-torch
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${ADARPG_BIN:-$here/build/bin/adarpg}"
points="${POINTS:-2048}" threads="${THREADS:-2}" runs="${RUNS:-10}"
# Both sides run under the same OpenMP wait policy: adarpg sets PASSIVE for itself when neither
# it nor GOMP_SPINCOUNT is given (app/OpenMpWaitPolicy.cpp); PyTorch's libgomp would otherwise spin between regions.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-PASSIVE}"
if ! /usr/bin/python3 -c "import torch" 2>/dev/null; then
  echo "affordance_side_by_side: /usr/bin/python3 has no torch; install Debian's python3-torch (apt-get install python3-torch)" >&2
  exit 3
fi
ours=$("$bin" affordance bench --points "$points" --threads "$threads" --runs "$runs" --json 2>/dev/null)
ref=$(/usr/bin/python3 "$here/bench/affordance_torch_reference.py" --points "$points" --threads "$threads" --runs "$runs")
/usr/bin/python3 - "$ours" "$ref" <<'PY'
import json, os, sys
ours, ref = json.loads(sys.argv[1]), json.loads(sys.argv[2])
print(json.dumps({"ours": ours, "pytorch": ref, "omp_wait_policy": os.environ.get("OMP_WAIT_POLICY"),
                  "inference_speedup": ref["inference_ms_median"] / ours["inference_ms_median"],
                  "training_speedup": ours["train_clouds_per_s"] / ref["train_clouds_per_s"]}))
PY
