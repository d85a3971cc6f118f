#!/usr/bin/env bash
# foothold's main job on its built-in simulated scene: installs what is missing, builds, renders
# the rough-terrain scene through a simulated depth camera and describes the cloud, then scans a
# terrain of known patches and analyzes the contact of a 20 x 10 cm sole on each. Outputs go to
# out/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build" >/dev/null
cli="$root/build/foothold"
out="$root/out/demo"
mkdir -p "$out"

echo "== the built-in rough-terrain scene through a simulated 640x480 depth camera"
"$cli" scene --out "$out/scene.pcd" --truth "$out/scene_truth.json"
"$cli" info "$out/scene.pcd"

# A small terrain of known patches: a flat rectangle, a saddle, a dome (docs/patch-json.md).
cat >"$out/terrain.json" <<'JSON'
{"patches": [
  {"surface": "plane", "boundary": "rectangle", "k": [0, 0], "d": [0.15, 0.08],
   "r": [0, 0, 0.3], "t": [0, 0, 0], "id": "flat"},
  {"surface": "hyperbolic_paraboloid", "boundary": "ellipse", "k": [2.0, -3.0], "d": [0.14, 0.1],
   "r": [0.1, 0, 0], "t": [0.5, 0, 0.05], "id": "saddle"},
  {"surface": "sphere", "boundary": "circle", "k": [-3.0], "d": [0.15],
   "r": [0, 0, 0], "t": [1.0, 0, 0.1], "id": "dome"}
]}
JSON

echo "== a simulated scan of the terrain (2 mm noise along the normal)"
"$cli" patch sample "$out/terrain.json" --out "$out/terrain.pcd" --points 4000 --noise 0.002
"$cli" info "$out/terrain.pcd"

echo "== footholds of a 20 x 10 cm sole on each patch, with positive residuals from the scan"
"$cli" contact --patch "$out/terrain.json" --foot rect:0.20x0.10 --cloud "$out/terrain.pcd" \
  >"$out/contacts.json"
python3 - "$out/contacts.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
for i, c in enumerate(doc["contacts"]):
    k = c.get("contact")
    if k is None:
        print(f"patch {i}: no contact ({c.get('reason')})")
        continue
    print(f"patch {i}: yaw {k['yaw']:.3f} rad, {k['type']} contact, delta {k['delta']*1000:.2f} mm, "
          f"stable {k['stable']}, positive residual {k['positive_residual']*1000:.2f} mm")
PY
echo "wrote $out/contacts.json"
