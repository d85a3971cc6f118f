"""foothold_node end to end: a ROS master, the node (by its launch file, and on its own), and
the real bag played into it with `rosbag play`. What the node publishes must be what `foothold run` gives on the same message:
the same footholds in the latched ~map, and the markers drawn from that map. Sent faster than
the node works, clouds are dropped, the node says so, and every map it publishes is right.
A cloud without a pose is skipped with tf2's reason, and a bad parameter stops the node. In
map mode, with poses on /tf, the node's map is `foothold map`'s on the same bag.

Run by ctest with Debian's python3 (rospy, rosbag), and FOOTHOLD_NODE_PATH, FOOTHOLD_CLI_PATH and
FOOTHOLD_ROS_PACKAGE_PATH (the build tree's ROS package folder) set;
the bag follows tests/support/test_data.h: $FOOTHOLD_REAL_DATA, else
$FOOTHOLD_DEFAULT_REAL_DATA, skipped when missing unless FOOTHOLD_REQUIRE_REAL_DATA=1.
"""

import json
import os
import pathlib
import socket
import subprocess
import tempfile
import threading
import time

import pytest

BAG = "bags/PointCloud2.bag"
TOPIC = "/pointcloud2"
FOOT = "rect:0.20x0.10"
# The fields the node adds to the map file (frame_processor.h).
NODE_FIELDS = ("frame_id", "stamp", "cloud", "dropped")


def real_bag():
    for folder in (os.environ.get("FOOTHOLD_REAL_DATA"), os.environ.get("FOOTHOLD_DEFAULT_REAL_DATA")):
        if folder and (pathlib.Path(folder) / BAG).is_file():
            return pathlib.Path(folder) / BAG
    if os.environ.get("FOOTHOLD_REQUIRE_REAL_DATA") == "1":
        pytest.fail(f"real data file {BAG} is missing (FOOTHOLD_REQUIRE_REAL_DATA=1)")
    pytest.skip(f"real data file {BAG} not found: set FOOTHOLD_REAL_DATA")


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def ros():
    """A ROS master on a free port, for this process (rospy) and the ones it starts."""
    home = tempfile.mkdtemp(prefix="foothold_node_test_")
    port = free_port()
    os.environ.update({
        "ROS_MASTER_URI": f"http://localhost:{port}",
        "ROS_HOSTNAME": "localhost",
        "ROS_HOME": home,
        "ROS_LOG_DIR": home,
        "ROSCONSOLE_STDOUT_LINE_BUFFERED": "1",
    })
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], stdout=subprocess.DEVNULL,
                              stderr=subprocess.STDOUT)
    import rosgraph
    deadline = time.monotonic() + 30
    while not rosgraph.is_master_online():
        assert master.poll() is None, "rosmaster exited"
        assert time.monotonic() < deadline, "rosmaster did not come up in 30 s"
        time.sleep(0.1)
    import rospy
    rospy.init_node("foothold_node_test", anonymous=True, disable_signals=True)
    yield home
    rospy.signal_shutdown("done")
    master.terminate()
    master.wait(timeout=10)


class Listener:
    """Collects the node's ~map and ~markers messages."""

    def __init__(self, namespace):
        import rospy
        from std_msgs.msg import String
        from visualization_msgs.msg import MarkerArray
        self.maps = []
        self.markers = []
        self.lock = threading.Lock()
        self.subscribers = [
            rospy.Subscriber(f"{namespace}/map", String, self._on_map),
            rospy.Subscriber(f"{namespace}/markers", MarkerArray, self._on_markers),
        ]

    def _on_map(self, message):
        with self.lock:
            self.maps.append(json.loads(message.data))

    def _on_markers(self, message):
        with self.lock:
            self.markers.append(message)

    def wait(self, count, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            with self.lock:
                if len(self.maps) >= count and len(self.markers) >= count:
                    return
            time.sleep(0.05)
        raise AssertionError(f"{len(self.maps)} maps, {len(self.markers)} markers after {timeout_s} s")

    def quiet_maps(self, quiet_s, timeout_s):
        """The maps received once none has come for quiet_s seconds (within timeout_s)."""
        deadline = time.monotonic() + timeout_s
        count, since = -1, time.monotonic()
        while time.monotonic() < deadline:
            with self.lock:
                if len(self.maps) != count:
                    count, since = len(self.maps), time.monotonic()
                elif time.monotonic() - since >= quiet_s:
                    return list(self.maps)
            time.sleep(0.05)
        raise AssertionError(f"maps still coming after {timeout_s} s")

    def close(self):
        for s in self.subscribers:
            s.unregister()


def start_node(name, log, *params):
    node = os.environ["FOOTHOLD_NODE_PATH"]
    return subprocess.Popen([node, f"__name:={name}", f"points:={TOPIC}", f"_foot:={FOOT}", *params],
                            stdout=log, stderr=subprocess.STDOUT)


def launch_node(name, log, *args):
    """The node by its launch file (apps/foothold_node/launch/foothold.launch), found as the ROS
    package in the build tree."""
    env = dict(os.environ, ROS_PACKAGE_PATH=os.environ["FOOTHOLD_ROS_PACKAGE_PATH"])
    return subprocess.Popen(["roslaunch", "foothold", "foothold.launch", f"name:={name}",
                             f"points:={TOPIC}", f"foot:={FOOT}", *args],
                            stdout=log, stderr=subprocess.STDOUT, env=env)


def wait_subscribed(name, timeout_s=30):
    """Until the node subscribes to the cloud topic (so that rosbag play's message reaches it)."""
    import rosgraph
    master = rosgraph.Master("/foothold_node_test")
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        _, subscribers, _ = master.getSystemState()
        if any(topic == TOPIC and f"/{name}" in nodes for topic, nodes in subscribers):
            return
        time.sleep(0.1)
    raise AssertionError(f"/{name} did not subscribe to {TOPIC} in {timeout_s} s")


def stop(process):
    process.send_signal(2)  # SIGINT: ros::spin returns, the worker finishes
    try:
        return process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
        raise


def cli_map(bag, out):
    cli = os.environ["FOOTHOLD_CLI_PATH"]
    subprocess.run([cli, "run", str(bag), "--topic", TOPIC, "--foot", FOOT, "--quiet", "--out",
                    str(out)], check=True)
    return json.loads(out.read_text())


def test_node_publishes_the_footholds_of_foothold_run(ros):
    bag = real_bag()
    log_path = pathlib.Path(ros) / "node.log"
    with open(log_path, "w") as log:
        node = launch_node("foothold", log)
        try:
            listener = Listener("/foothold")
            wait_subscribed("foothold")
            subprocess.run(["rosbag", "play", "-q", "-d", "0.5", str(bag)], check=True,
                           stdout=subprocess.DEVNULL)
            listener.wait(1, timeout_s=60)
        finally:
            assert stop(node) == 0, log_path.read_text()
    listener.close()
    published = listener.maps[0]
    assert published["frame_id"] == "near_field"
    assert published["stamp"] == "1495810421.650581000"
    assert published["cloud"] == 0
    assert published["dropped"] == 0
    expected = cli_map(bag, pathlib.Path(ros) / "cli.json")
    for field in NODE_FIELDS:
        published.pop(field)
    assert len(expected["patches"]) > 20
    assert published == expected

    # The markers: five, in the cloud's frame, drawn from that map (view/map_markers.h).
    markers = listener.markers[0].markers
    assert [m.ns for m in markers] == ["patches", "soles", "left_soles", "right_soles",
                                       "contact_points"]
    assert all(m.header.frame_id == "near_field" for m in markers)
    assert all(m.id == i for i, m in enumerate(markers))
    patches = len(expected["patches"])
    # Each patch is MakeMesh's 48 (2 6 - 1) triangles (resolution 6); each rectangular sole two.
    assert len(markers[0].points) == 3 * 48 * 11 * patches
    with_contact = sum(1 for p in expected["patches"] if "contact" in p)
    assert len(markers[1].points) == 6 * with_contact
    contact_xyz = [x for p in expected["patches"]
                   for q in p.get("contact", {}).get("points_world", []) for x in q]
    assert len(contact_xyz) > 0
    assert [x for c in markers[4].points for x in (c.x, c.y, c.z)] == contact_xyz
    assert (markers[0].color.r, markers[0].color.g, markers[0].color.b) == pytest.approx(
        (212 / 255, 42 / 255, 30 / 255))
    log = log_path.read_text()
    assert "cloud 0 (1495810421.650581000): 230 seeds" in log


def burst_bag(bag, path, copies, period_s):
    """A bag of the real bag's message `copies` times, `period_s` apart (raw: no message classes)."""
    import rosbag
    import rospy
    with rosbag.Bag(str(bag)) as source:
        _, raw, t = next(source.read_messages(topics=[TOPIC], raw=True))
    with rosbag.Bag(str(path), "w") as out:
        for k in range(copies):
            out.write(TOPIC, raw, t + rospy.Duration.from_sec(k * period_s), raw=True)
    return path


def test_node_drops_clouds_it_cannot_keep_up_with(ros):
    # One thread: 35-110 ms a cloud on the 2-core CI machine, while the bag sends 30 clouds at
    # 100 a second: at most about a third can be worked on.
    bag = burst_bag(real_bag(), pathlib.Path(ros) / "burst.bag", copies=30, period_s=0.01)
    log_path = pathlib.Path(ros) / "drops.log"
    with open(log_path, "w") as log:
        node = start_node("foothold_drops", log, "_threads:=1")
        try:
            listener = Listener("/foothold_drops")
            wait_subscribed("foothold_drops")
            # -k: rosbag play stays alive past the bag's end, or it may exit with the last
            # messages still unsent.
            player = subprocess.Popen(["rosbag", "play", "-q", "-k", "-d", "0.5", str(bag)],
                                      stdout=subprocess.DEVNULL)
            try:
                # The burst ends 0.8 s in; the worker then has one cloud in hand and one waiting.
                # Wait for the first map, then until no new one comes for 3 s: on a loaded
                # machine the worker can take seconds (a fixed 3 s wait once saw no map at all).
                listener.wait(1, timeout_s=60)
                maps = listener.quiet_maps(quiet_s=3.0, timeout_s=60)
            finally:
                player.terminate()
                player.wait(timeout=10)
        finally:
            assert stop(node) == 0, log_path.read_text()
    listener.close()
    log = log_path.read_text()
    indices = [m["cloud"] for m in maps]
    # Newer clouds only, fewer maps than clouds received, and the mailbox's drops counted (ROS's
    # own subscriber queue may drop some too, before the node sees them).
    assert indices[0] == 0 and indices == sorted(set(indices)), indices
    assert len(maps) < indices[-1] + 1
    assert 0 < maps[-1]["dropped"] <= 30 - len(maps), (len(maps), maps[-1]["dropped"])
    assert "clouds so far: the pipeline is slower than the sensor" in log, log
    # Every map is the same footholds (the same message), whichever clouds were dropped.
    first = {k: v for k, v in maps[0].items() if k not in NODE_FIELDS}
    assert all({k: v for k, v in m.items() if k not in NODE_FIELDS} == first for m in maps)


def test_node_skips_a_cloud_without_a_pose_and_says_why(ros):
    bag = real_bag()
    log_path = pathlib.Path(ros) / "no_pose.log"
    with open(log_path, "w") as log:
        # The bag has no /tf: its cloud has no pose in odom.
        node = start_node("foothold_no_pose", log, "_world_frame:=odom", "_threads:=1")
        try:
            listener = Listener("/foothold_no_pose")
            wait_subscribed("foothold_no_pose")
            subprocess.run(["rosbag", "play", "-q", "-d", "0.5", str(bag)], check=True,
                           stdout=subprocess.DEVNULL)
            deadline = time.monotonic() + 30
            while "skipped" not in log_path.read_text() and time.monotonic() < deadline:
                time.sleep(0.1)
        finally:
            assert stop(node) == 0, log_path.read_text()
    listener.close()
    assert listener.maps == []
    assert "cloud 0 skipped: no pose of near_field in odom: " in log_path.read_text()


def test_a_bad_parameter_stops_the_node_naming_it(ros):
    result = subprocess.run([os.environ["FOOTHOLD_NODE_PATH"], "__name:=foothold_bad",
                             "_mode:=walk", f"_foot:={FOOT}"], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 2
    assert '~mode = walk: must be "frames" or "map"' in result.stdout + result.stderr


def posed_bag(bag, path, frames, period_s):
    """The real bag's cloud `frames` times, `period_s` apart, from a sensor that moves 0.4 m
    along x and turns 5 degrees a frame: world -> base on /tf at each cloud's stamp, and the
    mount base -> near_field on /tf_static. The clouds' header stamps are rewritten in place
    (the serialized Header starts with seq, then the stamp's sec and nsec)."""
    import math
    import struct
    import rosbag
    import rospy
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage
    with rosbag.Bag(str(bag)) as source:
        _, raw, t0 = next(source.read_messages(topics=[TOPIC], raw=True))

    def transform(parent, child, stamp, x, y, z, yaw):
        t = TransformStamped()
        t.header.frame_id = parent
        t.header.stamp = stamp
        t.child_frame_id = child
        t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = x, y, z
        t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
        return t

    with rosbag.Bag(str(path), "w") as out:
        out.write("/tf_static", TFMessage([transform("base", "near_field", t0, 0.1, 0.0, 0.05, 0.0)]),
                  t0)
        for k in range(frames):
            stamp = t0 + rospy.Duration.from_sec(k * period_s)
            out.write("/tf", TFMessage([transform("world", "base", stamp, 0.4 * k, 0.0, 0.0,
                                                  math.radians(5 * k))]), stamp)
            data = bytearray(raw[1])
            data[4:12] = struct.pack("<II", stamp.secs, stamp.nsecs)
            out.write(TOPIC, (raw[0], bytes(data), raw[2], raw[3], raw[4]),
                      stamp + rospy.Duration.from_sec(1e-3), raw=True)
    return path


def test_node_maps_posed_clouds_as_foothold_map_does(ros):
    # Poses from tf as the clouds arrive, one map in the world frame: the same as `foothold map`
    # on the same bag (its own tf2 buffer), patch for patch. A frame a second, so that none is
    # dropped.
    bag = posed_bag(real_bag(), pathlib.Path(ros) / "posed.bag", frames=3, period_s=1.0)
    log_path = pathlib.Path(ros) / "map.log"
    with open(log_path, "w") as log:
        # The bag's cloud is in a local world frame whose origin is some 1.3 km from its points:
        # a region of 5 km keeps them.
        node = start_node("foothold_map", log, "_mode:=map", "_world_frame:=world",
                          "_region_m:=5000.0")
        try:
            listener = Listener("/foothold_map")
            wait_subscribed("foothold_map")
            subprocess.run(["rosbag", "play", "-q", "-d", "0.5", str(bag)], check=True,
                           stdout=subprocess.DEVNULL)
            listener.wait(3, timeout_s=60)
        finally:
            assert stop(node) == 0, log_path.read_text()
    listener.close()
    published = listener.maps[-1]
    assert [m["cloud"] for m in listener.maps] == [0, 1, 2], log_path.read_text()
    assert published["dropped"] == 0
    assert published["frame_id"] == "world"
    assert all(m.header.frame_id == "world" for m in listener.markers[-1].markers)
    cli = os.environ["FOOTHOLD_CLI_PATH"]
    out = pathlib.Path(ros) / "cli_map.json"
    subprocess.run([cli, "map", str(bag), "--topic", TOPIC, "--world-frame", "world", "--foot",
                    FOOT, "--region", "5000", "--quiet", "--out", str(out)], check=True)
    expected = json.loads(out.read_text())
    assert expected["frames"] == 3
    assert len(expected["patches"]) > 20
    for field in ("patches", "up", "up_source", "frames", "foot", "cell_size", "radius"):
        assert published[field] == expected[field], field
    update = {k: v for k, v in published["update"].items() if k not in ("ms", "fusion_ms")}
    last = {k: v for k, v in expected["updates"][-1].items() if k not in ("ms", "fusion_ms", "cloud")}
    assert update == last
