#!/usr/bin/env bash
# foothold's main job on its built-in simulated scene: installs what is missing, builds, renders
# the rough-terrain scene through a simulated 640x480 depth camera, then runs the whole pipeline
# on it for a 20 x 10 cm sole with the defaults (up found, 300 ground seeds, fitted patches,
# contacts with positive residuals, scores and the patch map, with an HTML view and a PNG picture
# of it), and judges the map against the scene's truth. Outputs go to out/demo/.
# It installs only what the library and CLI need (scripts/setup.sh --demo) and builds only them,
# in a folder of their own (build-demo: no tests, benchmarks or Python module, whose
# dependencies it does not install; build/ stays the full build of scripts/test.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh" --demo
"$root/scripts/build.sh" "$root/build-demo" -DFOOTHOLD_BUILD_TESTS=OFF \
  -DFOOTHOLD_BUILD_BENCHMARKS=OFF -DFOOTHOLD_BUILD_PYTHON=OFF -DFOOTHOLD_BUILD_CLI=ON \
  -DFOOTHOLD_BUILD_ROS=OFF >/dev/null
cli="$root/build-demo/foothold"
out="$root/out/demo"
mkdir -p "$out"

echo "== the built-in rough-terrain scene through a simulated 640x480 depth camera"
"$cli" scene --out "$out/scene.pcd" --truth "$out/scene_truth.json"
"$cli" info "$out/scene.pcd"

echo "== footholds of a 20 x 10 cm sole: seeds, patches, contacts, positive residuals, the map"
"$cli" run "$out/scene.pcd" --foot rect:0.20x0.10 \
  --out "$out/map.json" --view "$out/map.html" --png "$out/map.png"

python3 - "$out/map.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
print(f"foot {doc['foot']}, {doc['seeds']} seeds: {doc['outcomes']}")
best = sorted(doc["patches"], key=lambda p: -p["score"])[:5]
for p in best:
    c = p["contact"]
    print(f"  score {p['score']:.3f}: {p['surface']} at ({p['t'][0]:.2f}, {p['t'][1]:.2f}, "
          f"{p['t'][2]:.2f}) m, residual {p['residual']*1000:.1f} mm, {c['type']} contact, "
          f"stable {c['stable']}, positive residual {c['positive_residual']*1000:.2f} mm")
PY
echo "== the stable footholds against the scene's truth: truly safe? how much seen ground covered?"
"$cli" evaluate "$out/map.json" --truth "$out/scene_truth.json" --json "$out/evaluation.json"
echo "== a footstep plan across the scene for the default robot (docs/planner.md)"
"$cli" plan "$out/scene.pcd" --start 0.55,-0.25,0 --start-z 0 --goal 2.2,-0.1 \
  --out "$out/plan.json" --view "$out/plan.html" --png "$out/plan.png"
echo "== a walk: 12 frames of a camera carried across the scene, fused into one map (docs/mapping.md)"
"$cli" scene --walk 12 --out "$out/walk" >/dev/null
"$cli" map "$out"/walk/frame-*.pcd --foot rect:0.20x0.10 --poses "$out/walk/trajectory.txt" \
  --quiet --out "$out/walk_map.json" --png "$out/walk_map.png"
"$cli" evaluate "$out/walk_map.json" --truth "$out/walk/truth.json"
echo "wrote $out/map.json, $out/map.html (open it in a browser), $out/map.png,"
echo "      $out/plan.{json,html,png} and $out/walk_map.{json,png}"
