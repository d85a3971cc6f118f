"""foothold.plan_footsteps over the built-in scene's map and cloud, and the robot model."""

import numpy as np
import pytest

import foothold


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    import os
    import subprocess

    cli = os.environ.get("FOOTHOLD_CLI_PATH")
    if not cli:
        pytest.skip("the foothold CLI is not built")
    path = tmp_path_factory.mktemp("plan") / "scan.pcd"
    subprocess.run([cli, "scene", "--out", str(path)], check=True, capture_output=True)
    return foothold.read_cloud(str(path))


def test_plans_over_the_cloud_and_over_a_map(scene):
    foot = foothold.parse_foot("rect:0.2x0.1")
    from_cloud = foothold.plan_footsteps(scene, foot, (0.55, -0.25, 0.0), (2.2, -0.1), start_z=0.0)
    assert from_cloud["status"] == "found", from_cloud["reason"]
    positions = from_cloud["positions_W"]
    assert positions.shape == (len(from_cloud["steps"]), 3)
    assert positions.dtype == np.float64
    np.testing.assert_allclose(positions[-1], from_cloud["steps"][-1]["pose"]["t"])
    sides = [s["side"] for s in from_cloud["steps"]]
    assert sides[:2] == ["left", "right"]
    assert all(a != b for a, b in zip(sides[2:], sides[3:]))
    assert np.linalg.norm(positions[-2:, :2].mean(axis=0) - [2.2, -0.1]) <= 0.15 + 1e-9

    options = foothold.PipelineOptions(seed_count=3000, cell_size_m=0.05)
    result = foothold.run_pipeline(scene, foot, options)
    from_map = foothold.plan_footsteps(result.map, foot, (0.55, -0.25, 0.0), (2.2, -0.1),
                                       start_z=0.0)
    assert from_map["status"] == "found", from_map["reason"]
    assert all(s["map_index"] is not None for s in from_map["steps"])


def test_no_plan_says_why(scene):
    foot = foothold.parse_foot("rect:0.2x0.1")
    plan = foothold.plan_footsteps(scene, foot, (0.55, -0.25, 0.0), (9.0, 9.0))
    assert plan["status"] == "goal_cut_off"
    assert "no stable foothold within" in plan["reason"]


def test_robot_model_and_bad_inputs(scene):
    robot = foothold.parse_robot_model("max_forward_m: 0.3\ncost:\n  step_cost: 0.5\n")
    assert robot.max_forward_m == 0.3 and robot.cost.step_cost == 0.5
    assert robot.foot == "rect:0.2x0.1"
    assert foothold.parse_robot_model(robot.to_yaml()).to_yaml() == robot.to_yaml()
    with pytest.raises(foothold.ParseError, match="key 'max_forward': unknown key"):
        foothold.parse_robot_model("max_forward: 1\n")
    bad = foothold.RobotModel()
    bad.max_step_up_m = -1.0
    with pytest.raises(ValueError, match="max_step_up_m = -1"):
        bad.validate()
    foot = foothold.parse_foot("rect:0.2x0.1")
    options = foothold.PlannerOptions()
    options.heuristic_weight = 0.5
    with pytest.raises(ValueError, match="heuristic_weight = 0.5"):
        foothold.plan_footsteps(scene, foot, (0.5, 0, 0), (1, 0), options=options)
    with pytest.raises(ValueError, match="goal"):
        foothold.plan_footsteps(scene, foot, (0.5, 0, 0), (1,))
