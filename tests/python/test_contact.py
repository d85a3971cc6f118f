"""The contact analysis from Python: feet, the analysis, its JSON and errors."""

import math

import numpy as np
import pytest

import foothold


def _disk(radius=0.2):
    return foothold.Patch(foothold.SurfaceType.plane, [0, 0], foothold.Boundary.circle(radius),
                          foothold.Pose([0.1, 0.0, 0.0], [0.5, 0.0, -0.8]))


def test_feet_from_text_and_constructors():
    rect = foothold.parse_foot("rect:0.20x0.10")
    assert isinstance(rect, foothold.RectangularFoot)
    assert rect.kind == "rect" and rect.length_m == 0.2 and rect.width_m == 0.1
    assert foothold.parse_foot(rect.description()).description() == rect.description()
    ball = foothold.SphericalFoot(0.05)
    assert isinstance(foothold.parse_foot("sphere:0.05"), foothold.SphericalFoot)
    assert ball.footprint_outline(16).shape == (16, 2)
    assert rect.corners_S().shape == (4, 2)
    assert "rect:LxW" in foothold.foot_forms()
    with pytest.raises(ValueError, match="boot:1"):
        foothold.parse_foot("boot:1")
    with pytest.raises(ValueError):
        foothold.RectangularFoot(-0.2, 0.1)


def test_a_sole_on_a_disk_rests_on_its_whole_footprint():
    patch = _disk()
    analysis = foothold.analyze_contact(patch, foothold.parse_foot("rect:0.20x0.10"))
    assert analysis.contained and analysis.reason == ""
    assert len(analysis.yaw_intervals) == 1
    assert (analysis.yaw_intervals[0].lo, analysis.yaw_intervals[0].hi) == (0.0, 2 * math.pi)
    contact = analysis.contact
    assert contact.set.type == foothold.ContactType.surface and contact.stable
    assert contact.set.delta_m == 0.0 and contact.yaw_rad == 0.0
    assert contact.set.surface_L.shape == (4, 3) and contact.points_W.shape == (4, 3)
    np.testing.assert_allclose(contact.points_W, [patch.pose.to_world(p) for p in contact.set.all_points()])
    assert contact.support.area_m2 == pytest.approx(0.02) and contact.support.centre_inside
    assert contact.residual is None
    as_json = analysis.to_json()
    assert as_json["contact"]["type"] == "surface" and as_json["reason"] is None


def test_a_sole_too_large_has_no_contact_and_a_reason():
    analysis = foothold.analyze_contact(_disk(0.05), foothold.parse_foot("rect:0.20x0.10"))
    assert not analysis.contained and analysis.contact is None and analysis.reason
    assert analysis.yaw_intervals == []


def test_yaw_heading_and_offset():
    patch = _disk()
    foot = foothold.parse_foot("rect:0.20x0.10")
    at_yaw = foothold.analyze_contact(patch, foot, yaw_rad=1.0, offset_L=[0.01, 0.02])
    assert at_yaw.contact.yaw_rad == 1.0
    np.testing.assert_array_equal(at_yaw.contact.offset_L, [0.01, 0.02])
    pose = foothold.contact_pose(patch, 1.0, [0.01, 0.02], at_yaw.contact.set.delta_m)
    np.testing.assert_allclose(pose.t, at_yaw.contact.X_WS.t)
    heading = foothold.analyze_contact(patch, foot, heading_W=patch.pose.R[:, 1])
    assert heading.contact.yaw_rad == pytest.approx(math.pi / 2)
    with pytest.raises(ValueError, match="heading"):
        foothold.analyze_contact(patch, foot, heading_W=[0, 0, 0])
    with pytest.raises(ValueError, match="yaw"):
        foothold.analyze_contact(patch, foot, yaw_rad=math.nan)


def test_positive_residual_from_a_cloud_or_an_array():
    patch = _disk()
    foot = foothold.parse_foot("rect:0.20x0.10")
    rng = np.random.default_rng(5)
    u = rng.uniform(-0.15, 0.15, size=(2000, 2))
    bumps = np.where(rng.uniform(size=2000) < 0.1, 0.01, 0.0)
    points = np.array([patch.pose.to_world([x, y, h]) for (x, y), h in zip(u, bumps)], dtype=np.float32)
    cloud = foothold.PointCloud(points)
    from_cloud = foothold.analyze_contact(patch, foot, cloud=cloud).contact.residual
    from_array = foothold.analyze_contact(patch, foot, cloud=points).contact.residual
    from_f64 = foothold.analyze_contact(patch, foot, cloud=points.astype(np.float64)).contact.residual
    for other in (from_array, from_f64):
        assert (other.rms_m, other.points_above, other.points_in_footprint) == (
            from_cloud.rms_m, from_cloud.points_above, from_cloud.points_in_footprint)
    assert from_cloud.risky and from_cloud.points_above > 0
    assert from_cloud.max_height_m == pytest.approx(0.01, abs=1e-6)
    direct = foothold.compute_positive_residual(foot, foothold.contact_pose(patch, 0.0, [0, 0], 0.0), cloud)
    assert direct.rms_m == from_cloud.rms_m


def test_yaw_intervals_and_support_polygons():
    square = foothold.Boundary.rectangle(0.1, 0.1)
    intervals = foothold.rectangle_yaw_intervals(square, 0.05, 0.02, [0, 0])
    assert intervals == [foothold.YawInterval(0.0, 2 * math.pi)]
    assert foothold.yaw_in_intervals(intervals, 7.0)
    assert not foothold.rectangle_contained(square, 0.2, 0.02, 0.0, [0, 0])
    assert foothold.disk_contained(square, 0.1, [0, 0]) and not foothold.disk_contained(square, 0.11, [0, 0])
    support = foothold.compute_support_polygon(np.array([[0, 0], [1, 0], [0, 1], [0.2, 0.2]]))
    assert support.vertices_S.shape == (3, 2) and support.area_m2 == pytest.approx(0.5)


def test_contact_document_lists_each_analysis_with_its_patch_index():
    foot = foothold.parse_foot("rect:0.2x0.1")
    patches = [foothold.Patch(foothold.SurfaceType.plane, [0, 0], foothold.Boundary.circle(r),
                              foothold.Pose([0, 0, 0], [0, 0, 0])) for r in (0.15, 0.05)]
    analyses = [foothold.analyze_contact(p, foot) for p in patches]
    doc = foothold.contact_document_to_json(foot, analyses)
    assert doc["foot"] == foot.description()
    assert doc["contacts"] == [dict(a.to_json(), patch=i) for i, a in enumerate(analyses)]
    assert doc["contacts"][1]["contact"] is None
