"""Patches, boundaries and poses from Python, against the geometry they describe."""

import math

import numpy as np
import pytest

import foothold


def _bowl():
    return foothold.Patch(foothold.SurfaceType.elliptic_paraboloid, [2.0, 5.0],
                          foothold.Boundary.ellipse(0.2, 0.1),
                          foothold.Pose([0.1, -0.2, 0.3], [1.0, 0.5, -0.3]))


def test_pose_maps_points_and_composes():
    X = foothold.Pose([0.0, 0.0, math.pi / 2], [1.0, 2.0, 3.0])
    np.testing.assert_allclose(X.to_world([1, 0, 0]), [1, 3, 3], atol=1e-15)
    np.testing.assert_allclose(X.to_local(X.to_world([0.3, -0.1, 2])), [0.3, -0.1, 2], atol=1e-15)
    identity = X * X.inverse()
    np.testing.assert_allclose(identity.t, 0, atol=1e-15)
    np.testing.assert_allclose(foothold.exp_so3([0, 0, math.pi / 2]), X.R)
    np.testing.assert_allclose(foothold.log_so3(X.R), X.r, atol=1e-15)
    with pytest.raises(ValueError):
        foothold.Pose([math.nan, 0, 0], [0, 0, 0])


def test_patch_height_follows_eq_1_and_world_points_use_the_pose():
    patch = _bowl()
    u = np.array([0.05, -0.03])
    assert patch.height(u) == pytest.approx((2.0 * 0.05**2 + 5.0 * 0.03**2) / 2)
    p_W = patch.surface_point_world(u)
    np.testing.assert_allclose(p_W, patch.pose.to_world([*u, patch.height(u)]))
    np.testing.assert_allclose(patch.apex_W, [1.0, 0.5, -0.3])
    np.testing.assert_allclose(patch.apex_normal_W, patch.pose.R[:, 2])
    assert patch.to_json()["surface"] == "elliptic_paraboloid"
    assert foothold.Patch.from_json(patch.to_json()).to_json() == patch.to_json()


def test_invalid_patches_raise_the_library_message():
    with pytest.raises(ValueError, match=r"d\[4\] = 1.6: quad half-angle gamma must satisfy"):
        foothold.Boundary.quad(0.1, 0.1, 0.1, 0.1, 1.6)
    with pytest.raises(ValueError, match="boundary"):
        foothold.Patch(foothold.SurfaceType.sphere, [2.0], foothold.Boundary.rectangle(0.1, 0.1),
                       foothold.Pose())


def test_boundaries():
    quad = foothold.Boundary.quad(0.12, 0.18, 0.1, 0.15, 0.6)
    assert quad.is_polygon and quad.vertices().shape == (4, 2)
    np.testing.assert_allclose(quad.vertices()[0], 0.12 * np.array([math.cos(0.6), math.sin(0.6)]))
    circle = foothold.Boundary.circle(0.1)
    assert circle.area() == pytest.approx(math.pi * 0.01)
    assert circle.vertices().shape == (0, 2)
    assert circle.contains([0.05, 0.05]) and not circle.contains([0.1, 0.01])
    assert circle.sample_perimeter(16).shape == (16, 2)
    assert foothold.Boundary.from_parameters(foothold.BoundaryType.circle, [0.1]) == circle
    assert circle.parameters == [0.1]


def test_distances_against_the_closest_point_and_sampling():
    patch = _bowl()
    rng = np.random.default_rng(1)
    q_W = patch.apex_W + rng.normal(scale=0.1, size=(200, 3))
    signed = foothold.signed_distances(patch, q_W)
    assert signed.shape == (200,)
    for i in range(0, 200, 17):
        closest = foothold.closest_point_on_surface(patch, q_W[i])
        # The batch and the single-point paths may round differently in the last bits.
        assert signed[i] == pytest.approx(closest.signed_distance_m, rel=1e-12, abs=1e-15)
        assert abs(signed[i]) == pytest.approx(foothold.distance_to_surface(patch, q_W[i]), rel=1e-12, abs=1e-15)
    assert foothold.rms_distance(patch, q_W) == pytest.approx(math.sqrt(np.mean(signed**2)), rel=1e-12)
    # float32 points (a cloud's) take the library's single-precision path, computed in double.
    q32 = q_W.astype(np.float32)
    np.testing.assert_allclose(foothold.signed_distances(patch, q32),
                               foothold.signed_distances(patch, q32.astype(np.float64)), rtol=1e-12, atol=1e-15)
    assert foothold.rms_distance(patch, q32) == pytest.approx(foothold.rms_distance(patch, q32.astype(np.float64)), rel=1e-12)
    assert foothold.rms_distance(patch, q_W.tolist()) == foothold.rms_distance(patch, q_W)
    on = foothold.sample_uniform(patch, 500, seed=3)
    assert on.shape == (500, 3)
    assert np.abs(foothold.signed_distances(patch, on)).max() < 1e-12
    np.testing.assert_array_equal(on, foothold.sample_uniform(patch, 500, seed=3))
    vertices, triangles = foothold.make_mesh(patch, 4)
    assert vertices.shape == (1 + 8 * 4 * 4, 3) and triangles.shape == (8 * 4 * 7, 3)
    assert triangles.dtype == np.int32 and triangles.max() == len(vertices) - 1
    with pytest.raises(ValueError, match=r"q_W\[0\] = \[0, 0, nan\]: must be finite"):
        foothold.signed_distances(patch, np.array([[0, 0, math.nan]]))


def test_ray_hits_the_plane_at_its_apex():
    plane = foothold.Patch(foothold.SurfaceType.plane, [0, 0], foothold.Boundary.circle(0.2),
                           foothold.Pose([0, 0, 0], [0, 0, 1]))
    hit = foothold.intersect_ray(plane, [0, 0, 3], [0, 0, -1])
    assert hit is not None and hit.range_m == pytest.approx(2.0)
    np.testing.assert_allclose(hit.p_W, [0, 0, 1])
    assert foothold.intersect_ray(plane, [1, 0, 3], [0, 0, -1]) is None


def test_canonical_form_swaps_curvatures():
    patch = foothold.Patch(foothold.SurfaceType.elliptic_paraboloid, [5.0, 2.0],
                           foothold.Boundary.ellipse(0.1, 0.2), foothold.Pose())
    assert not foothold.is_canonical(patch)
    canonical = foothold.canonicalize(patch)
    np.testing.assert_array_equal(canonical.k, [2.0, 5.0])
    assert canonical.boundary.parameters == [0.2, 0.1]
