"""Fitting from numpy arrays: ground truth, the array forms, NaN rows and errors."""

import math

import numpy as np
import pytest

import foothold


def _noisy(patch, n=800, sigma=5e-4, seed=2):
    cloud = foothold.sample_patch_cloud([patch], n, sigma, seed)
    return cloud.points.astype(np.float64)


def _dome():
    # A convex rock top 1 m below the sensor at the origin, seen from above (+z toward it).
    return foothold.Patch(foothold.SurfaceType.elliptic_paraboloid, [-3.0, -8.0],
                          foothold.Boundary.ellipse(0.12, 0.08),
                          foothold.Pose([0.0, 0.0, 0.4], [0.1, 0.0, -1.0]))


def test_fit_patch_recovers_a_plane():
    truth = foothold.Patch(foothold.SurfaceType.plane, [0, 0], foothold.Boundary.circle(0.12),
                           foothold.Pose([0.25, -0.1, 0.0], [0.2, -0.1, -1.0]))
    fit = foothold.fit_patch(_noisy(truth, 600, 1e-3))
    assert fit.accepted, fit.message
    assert fit.rejection == foothold.PatchRejection.none and fit.message == "accepted"
    assert fit.patch.surface == foothold.SurfaceType.plane
    assert np.dot(fit.patch.apex_normal_W, truth.apex_normal_W) > math.cos(0.01)
    # Boundaries are sized for an even spread and shrunk by sqrt(coverage probability 0.95).
    assert fit.patch.boundary.parameters[0] == pytest.approx(0.12 * math.sqrt(0.95), rel=0.05)
    assert fit.rms_distance_m == pytest.approx(1e-3, rel=0.15)
    assert fit.surface.status in (foothold.FitStatus.converged, foothold.FitStatus.max_iterations)
    assert fit.surface.num_points == 600 and fit.surface.num_dropped == 0


def test_fit_patch_recovers_a_dome_with_its_covariance():
    fit = foothold.fit_patch(_noisy(_dome()))
    assert fit.accepted, fit.message
    assert fit.patch.surface == foothold.SurfaceType.elliptic_paraboloid
    k = fit.patch.k
    sigma = np.sqrt(np.diag(fit.surface.covariance))
    assert fit.surface.has_covariance and fit.surface.covariance.shape == (8, 8)
    assert abs(k[0] + 3.0) < 5 * sigma[0] + 0.05 and abs(k[1] + 8.0) < 5 * sigma[1] + 0.05


def test_array_forms_give_the_same_fit_bit_for_bit():
    points = _noisy(_dome(), 600)
    reference = foothold.fit_patch(points)
    grid = points.reshape(20, 30, 3)  # organized (H, W, 3)
    fortran = np.asfortranarray(points)  # converted to C order
    float32 = points.astype(np.float32)  # converted to float64 (the values are float32 already)
    strided = np.repeat(points, 2, axis=0)[::2]  # a non-contiguous view
    for other in (grid, fortran, float32, strided, points.tolist()):
        fit = foothold.fit_patch(other)
        np.testing.assert_array_equal(fit.patch.k, reference.patch.k)
        np.testing.assert_array_equal(fit.patch.pose.t, reference.patch.pose.t)


def test_nan_rows_are_dropped_by_the_library():
    points = _noisy(_dome(), 600)
    with_nan = np.insert(points, [0, 100, 350], np.nan, axis=0)
    with_nan[200, 1] = np.inf
    fit = foothold.fit_patch(with_nan)
    clean = foothold.fit_patch(with_nan[np.isfinite(with_nan).all(axis=1)])
    assert fit.surface.num_dropped == 4 and fit.surface.num_points == 599
    np.testing.assert_array_equal(fit.patch.k, clean.patch.k)
    options = foothold.FitOptions()
    options.drop_non_finite = False
    strict = foothold.fit_patch(with_nan, options)
    assert strict.surface.status == foothold.FitStatus.non_finite_points
    assert strict.rejection == foothold.PatchRejection.surface_fit and strict.patch is None


def test_rejections_are_results_and_bad_options_raise():
    points = _noisy(_dome(), 600)
    options = foothold.FitOptions()
    options.surface = foothold.SurfaceChoice.plane
    options.max_residual_m = 1e-4
    fit = foothold.fit_patch(points, options)
    assert not fit.accepted and fit.rejection == foothold.PatchRejection.residual
    assert fit.patch is not None and fit.rejected_threshold == 1e-4
    assert "max_residual_m" in fit.message
    few = foothold.fit_patch(points[:3])
    assert few.surface.status == foothold.FitStatus.too_few_points
    options.max_residual_m = -1.0
    with pytest.raises(ValueError, match="max_residual_m = -1"):
        foothold.fit_patch(points, options)
    with pytest.raises(ValueError, match=r"points_W.shape = \(600, 2\)"):
        foothold.fit_patch(points[:, :2])


def test_fit_surface_and_coverage():
    points = _noisy(_dome(), 600)
    surface = foothold.fit_surface(points)
    assert surface.has_surface and surface.surface == foothold.SurfaceType.elliptic_paraboloid
    patch = foothold.fit_patch(points).patch
    coverage = foothold.compute_coverage(patch, points)
    assert 0.75 <= coverage.coverage <= 1 and coverage.cells > 0
    # Points of a ball over the patch's middle: told the ball, the coverage leaves the empty
    # cells beyond its reach out (not holes) and is higher.
    centre = np.asarray(patch.pose.t)
    reach = 0.6 * np.max(np.linalg.norm(points - centre, axis=1))
    near = points[np.linalg.norm(points - centre, axis=1) <= reach]
    options = foothold.CoverageOptions()
    options.ball_center_W = centre
    options.ball_radius_m = reach
    plain = foothold.compute_coverage(patch, near)
    told = foothold.compute_coverage(patch, near, options)
    assert told.unreachable_cells > 0 and told.coverage > plain.coverage
    options.ball_radius_m = -1.0
    with pytest.raises(ValueError, match="ball_radius_m"):
        foothold.compute_coverage(patch, points, options)


def test_neighborhoods_match_brute_force_and_seeds_are_spread():
    rng = np.random.default_rng(4)
    points = rng.uniform(-1, 1, size=(3000, 3)).astype(np.float32)
    points[::97] = np.nan
    cloud = foothold.PointCloud(points)
    index = foothold.NeighborhoodIndex(cloud)
    assert index.method == foothold.NeighborhoodSearch.kd_tree
    assert index.valid_count == cloud.valid_count() and index.cloud_size == 3000
    for centre in rng.uniform(-1, 1, size=(20, 3)):
        found = index.radius(centre, 0.3)
        d2 = np.sum((points.astype(np.float64) - centre) ** 2, axis=1)
        expected = np.flatnonzero(d2 <= 0.09)
        # The library compares in its own arithmetic; points within rounding of the sphere may
        # differ, none other.
        assert set(found) ^ set(expected) <= set(np.flatnonzero(np.abs(d2 - 0.09) < 1e-6))
        assert found.dtype == np.uint64 and np.all(np.diff(found.astype(np.int64)) > 0)
    seeds = foothold.spread_seeds(cloud, 25, random_seed=1)
    assert len(seeds) == 25 and len(set(seeds)) == 25
    assert np.isfinite(points[seeds]).all()
    normal = foothold.estimate_normal(cloud, index.radius([0, 0, 0], 0.5), [0, 0, 5])
    assert normal.normal.shape == (3,)
    with pytest.raises(ValueError, match="radius"):
        index.radius([0, 0, 0], -1.0)
    assert foothold.neighborhood_radius_for_foot(0.2, 0.1) == pytest.approx(1.1 * math.hypot(0.2, 0.1) / 2)
