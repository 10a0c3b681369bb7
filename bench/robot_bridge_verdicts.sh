#!/usr/bin/env bash
# Verdict agreement of the robot bridge: the same seeds of bottle, door and microwave run in
# process and through `--robot spawn` (every worker starts its own robot-server), then every
# episode's outcome is compared. SELF_MASK (auto, draw, off) is the bridge run's --self-mask: draw
# has the client draw the arm into every frame from its joints in place of the simulator's own mask.
#   usage: bench/robot_bridge_verdicts.sh [ADARPG] [EPISODES] [WORKERS] [SELF_MASK]
set -euo pipefail
ADARPG=${1:-build/bin/adarpg}
EPISODES=${2:-20}
WORKERS=${3:-2}
SELF_MASK=${4:-auto}
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
"$ADARPG" bench --tasks bottle,door,microwave --episodes "$EPISODES" --workers "$WORKERS" --out "$OUT/local.json" >/dev/null
"$ADARPG" bench --tasks bottle,door,microwave --episodes "$EPISODES" --workers "$WORKERS" --robot spawn \
  --self-mask "$SELF_MASK" --out "$OUT/bridge.json" >/dev/null
python3 - "$OUT/local.json" "$OUT/bridge.json" <<'PY'
import json, sys
def outcomes(path):
    return {(e["task"], e["seed"]): (e["success"], e.get("reason", "")) for e in json.load(open(path))["episodes"]}
a, b = outcomes(sys.argv[1]), outcomes(sys.argv[2])
same = sum(1 for k in a if k in b and a[k] == b[k])
for k in sorted(a):
    if a[k] != b.get(k):
        print(f"differs: {k[0]} seed {k[1]}: in process {a[k]}, through the bridge {b.get(k)}")
for task in sorted({k[0] for k in a}):
    n = sum(1 for k in a if k[0] == task)
    print(f"{task}: {sum(1 for k in a if k[0] == task and a[k] == b.get(k))}/{n} agree "
          f"(success in process {sum(a[k][0] for k in a if k[0] == task)}, through the bridge "
          f"{sum(b[k][0] for k in b if k[0] == task)})")
print(f"verdict agreement: {same}/{len(a)}")
sys.exit(0 if same == len(a) else 1)
PY
