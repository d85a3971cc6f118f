"""Makes the pictures of docs/tutorial.md from the real scan tilted-steps.pcd.

    PYTHONPATH=build/python python3 docs/images/make_tutorial_images.py [REAL_DATA_DIR]

REAL_DATA_DIR defaults to $FOOTHOLD_REAL_DATA, else ../shared/data/real from the repository's
root. Writes tutorial-cloud.png (the scan), tutorial-footholds.png (the accepted patches and
their contacts) and tutorial-pipeline.png (the pipeline's patch map) next to this script, and
prints what the tutorial quotes.
"""

import os
import pathlib
import sys

import numpy as np

import foothold

HERE = pathlib.Path(__file__).resolve().parent
SENSOR_W = [0.248, 0.012, 1.806]  # the lidar's position in the scan's frame (SOURCES.md)


def footholds(cloud, seeds=200):
    """The tutorial's Python section: fit at spread seeds, keep accepted patches with a contact."""
    foot = foothold.parse_foot("rect:0.20x0.10")
    radius = foothold.neighborhood_radius_for_foot(0.20, 0.10)
    index = foothold.NeighborhoodIndex(cloud)
    options = foothold.FitOptions()
    options.viewpoint_W = SENSOR_W
    found = []
    rejections = {}
    for seed in foothold.spread_seeds(cloud, seeds, random_seed=0):
        neighbors = index.radius(cloud.points[seed].astype(np.float64), radius)
        fit = foothold.fit_patch(cloud.points[neighbors], options)
        rejections[fit.rejection.name] = rejections.get(fit.rejection.name, 0) + 1
        # Footholds face up: the patch normal within 30 degrees of +z (the scan's z is up).
        if not fit.accepted or fit.patch.apex_normal_W[2] < np.cos(np.radians(30)):
            continue
        analysis = foothold.analyze_contact(fit.patch, foot, heading_W=[1, 0, 0], cloud=cloud,
                                            residual_threshold_m=0.01)
        if analysis.contact is not None and analysis.contact.stable:
            found.append((fit, analysis))
    return found, rejections


def pipeline(cloud, seeds=200):
    """The tutorial's pipeline section: run_pipeline at spread seeds, the map file's JSON."""
    foot = foothold.parse_foot("rect:0.20x0.10")
    options = foothold.PipelineOptions(seed_count=seeds, viewpoint_W=SENSOR_W, threads=0)
    return foothold.run_pipeline(cloud, foot, options).to_json(foot)


def close_up(cloud, points_W, half_size_m):
    """The cloud within half_size_m (horizontally) of the points' centre, below 1 m."""
    centre = np.asarray(points_W).mean(axis=0)
    near = (np.abs(cloud.points[:, :2] - centre[:2]).max(axis=1) < half_size_m) & (cloud.points[:, 2] < 1.0)
    part = foothold.PointCloud(cloud.points[near])
    part.sensor_origin = SENSOR_W
    part.has_viewpoint = True
    return part


def main():
    default = HERE.parents[1] / ".." / "shared" / "data" / "real"
    folder = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else os.environ.get("FOOTHOLD_REAL_DATA", default))
    cloud = foothold.read_cloud(folder / "tilted-steps.pcd")
    cloud.sensor_origin = SENSOR_W  # the file has no VIEWPOINT; the pictures look from the lidar
    cloud.has_viewpoint = True
    found, rejections = footholds(cloud)
    print(f"{len(cloud)} points; fits by outcome: {rejections}")
    print(f"{len(found)} stable footholds facing up; risky: {sum(a.contact.residual.risky for _, a in found)}")
    for fit, analysis in found[:3]:
        print(fit.patch.surface.name, fit.patch.apex_W, analysis.contact.set.type.name,
              analysis.contact.residual.rms_m, analysis.contact.residual.points_in_footprint)
    residuals = np.array([a.contact.residual.rms_m for _, a in found])
    print("positive residual (m): median", np.median(residuals), "max", residuals.max())
    patches = []
    for fit, analysis in found:
        entry = fit.patch.to_json()
        entry["contact"] = analysis.to_json()["contact"]
        patches.append(entry)
    foothold.write_png_view(HERE / "tutorial-cloud.png", cloud, None, 640, 480)
    foothold.write_png_view(HERE / "tutorial-footholds.png",
                            close_up(cloud, [fit.patch.apex_W for fit, _ in found], 2.0),
                            {"foot": "rect:0.20x0.10", "up": [0, 0, 1], "patches": patches}, 640, 480)

    patch_map = pipeline(cloud)
    scores = np.array([p["score"] for p in patch_map["patches"]])
    heights = np.array([p["foothold"]["p"][2] for p in patch_map["patches"]])
    print(f"pipeline: {patch_map['outcomes']}; scores median {np.median(scores):.3f}, "
          f"max {scores.max():.3f}; {np.sum(heights > 0.05)} footholds above the floor")
    foothold.write_png_view(HERE / "tutorial-pipeline.png",
                            close_up(cloud, [p["foothold"]["p"] for p in patch_map["patches"]], 2.5),
                            patch_map, 640, 480)


if __name__ == "__main__":
    main()
