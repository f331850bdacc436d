"""Reads one trial's bag into a Trial: the landing result, the state transitions,
and the time series the plots need (ground truth, raw and filtered vision)."""
import bisect
import math

import rosbag
from scipy.spatial.transform import Rotation


class Trial:
    def __init__(self):
        self.index = 0
        self.seed = 0
        self.success = False
        self.reason = "no landing result"
        self.error_x_cm = None
        self.error_y_cm = None
        self.error_radial_cm = None
        self.vision_error_x_cm = None
        self.vision_error_y_cm = None
        self.touchdown_speed = None
        self.flight_time_s = None
        self.result_stamp = None
        self.wall_time_s = 0.0
        self.retries = 0
        self.transitions = []
        # safety facts (make faults)
        self.disarm_height = float("nan")
        self.setpoint_timeouts = 0
        self.offboard_after_takeover = 0
        self.final_state = None
        self.final_reason = ""
        self.modes = []        # autopilot modes in order of appearance
        self.commands = []     # (stamp, vx, vy, vz) of mavros/setpoint_velocity/cmd_vel
        # time series: lists of tuples
        self.vehicle_gt = []   # (t, x, y, z) world
        self.pad_gt = []       # (t, x, y, z, yaw) world
        # (t, x, y, z, visible) pad relative to vehicle: pad_estimator/target, level frame
        # (ENU axes); in bags from before pad_estimator, tag_servo/target in base_stabilized
        self.filtered = []
        # (t_capture, x, y, z) pad relative to vehicle, in the filtered estimate's axes:
        # tag_servo/pad_measurement, or in older bags the detections in base_stabilized
        self.raw = []

    @property
    def sim_time_s(self):
        return self.flight_time_s  # the simulator's flight time is the simulated trial


def _rotation(q):
    """A geometry_msgs/Quaternion or an (x, y, z, w) tuple as scipy's Rotation."""
    return Rotation.from_quat(q if isinstance(q, tuple) else (q.x, q.y, q.z, q.w))


def _yaw(q):
    # Intrinsic z-y-x (ROS' RPY read backwards): the first angle is the heading.
    return float(_rotation(q).as_euler("ZYX")[0])


class _StaticChain:
    """Composes the static camera mount (base_link -> camera_optical_frame) and the
    latest base_link -> base_stabilized rotation before a stamp, enough to express
    a raw tag detection in base_stabilized the way tag_servo does."""

    def __init__(self):
        self.static = {}     # child -> (parent, t, q)
        self.stab_t, self.stab_q = [], []  # base_link -> base_stabilized, in stamp order

    def add(self, tf, static):
        child, parent = tf.child_frame_id, tf.header.frame_id
        tr, rq = tf.transform.translation, tf.transform.rotation
        entry = (parent, (tr.x, tr.y, tr.z), (rq.x, rq.y, rq.z, rq.w))
        if static:
            self.static[child] = entry
        elif child.endswith("base_stabilized"):
            self.stab_t.append(tf.header.stamp.to_sec())
            self.stab_q.append(entry[2])

    def optical_in_base_link(self):
        frame, t, q = None, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)
        for child in self.static:
            if child.endswith("camera_optical_frame"):
                frame = child
        if frame is None:
            return None
        while frame in self.static:
            parent, tp, qp = self.static[frame]
            r = _rotation(qp)
            t = tuple(a + b for a, b in zip(r.apply(t), tp))
            q = tuple((r * _rotation(q)).as_quat())
            if parent.endswith("base_link"):
                return t, q
            frame = parent
        return None

    def stab_at(self, stamp):
        i = bisect.bisect_right(self.stab_t, stamp)
        return self.stab_q[i - 1] if i else None


def read_trial(path, ns):
    trial = Trial()
    # rosbag record stores relative topic names as given; absolute ones keep the
    # namespace. Both are reduced to the name inside the vehicle namespace.
    pre = "/" + ns.strip("/") + "/" if ns else "/"
    chain = _StaticChain()
    detections = []
    pad_poses = []
    last_state = None
    start = None
    try:
        bag = rosbag.Bag(path)
    except Exception as e:  # a truncated bag must not stop the evaluation
        trial.reason = "unreadable bag %s: %s" % (path, e)
        return trial
    with bag:
        for topic, msg, t in bag.read_messages():
            now = t.to_sec()
            if topic.startswith(pre):
                topic = topic[len(pre):]
            topic = topic.lstrip("/")
            if start is None:
                start = now
            if topic in ("tf", "tf_static"):
                static = topic.endswith("tf_static")
                for tf in msg.transforms:
                    chain.add(tf, static)
                    child = tf.child_frame_id
                    tr, rq = tf.transform.translation, tf.transform.rotation
                    if child.endswith("base_link_gt"):
                        trial.vehicle_gt.append((now, tr.x, tr.y, tr.z))
                    elif child.endswith("pad_gt"):
                        trial.pad_gt.append((now, tr.x, tr.y, tr.z, _yaw(rq)))
            elif topic == "sim/landing_result":
                trial.success = bool(msg.success)
                trial.reason = msg.reason
                trial.error_x_cm = 100.0 * msg.error_x
                trial.error_y_cm = 100.0 * msg.error_y
                trial.error_radial_cm = 100.0 * math.hypot(msg.error_x, msg.error_y)
                trial.touchdown_speed = msg.touchdown_speed
                trial.flight_time_s = msg.flight_time
                trial.result_stamp = msg.header.stamp.to_sec()
                trial.disarm_height = msg.disarm_height
                trial.setpoint_timeouts = msg.setpoint_timeouts
                trial.offboard_after_takeover = msg.offboard_requests_after_takeover
            elif topic == "mavros/setpoint_velocity/cmd_vel":
                v = msg.twist.linear
                trial.commands.append((msg.header.stamp.to_sec(), v.x, v.y, v.z))
            elif topic == "mavros/state":
                if not trial.modes or trial.modes[-1] != msg.mode:
                    trial.modes.append(msg.mode)
            elif topic == "landing_fsm/status":
                trial.retries = msg.retries
                trial.final_state, trial.final_reason = msg.state, msg.reason
                if msg.state != last_state:
                    trial.transitions.append("t=%6.2f s  %s -> %s  (%s)" % (
                        now - start, last_state or "start", msg.state, msg.reason))
                    last_state = msg.state
            elif topic == "pad_estimator/target":
                if msg.position_valid:
                    p = msg.position
                    trial.filtered.append((msg.header.stamp.to_sec(), p.x, p.y, p.z, msg.visible))
            elif topic == "tag_servo/target":  # bags from before pad_estimator
                p = msg.position
                trial.filtered.append((msg.header.stamp.to_sec(), p.x, p.y, p.z, msg.visible))
            elif topic == "tag_servo/pad_measurement":
                p = msg.position
                pad_poses.append((msg.header.stamp.to_sec(), p.x, p.y, p.z))
            elif topic == "tag_servo/detections" and msg.detections:
                detections.append(msg)
    if pad_poses:
        trial.raw = sorted(pad_poses)
    else:
        _raw_from_detections(trial, chain, detections)
    _vision_error(trial)
    return trial


def _raw_from_detections(trial, chain, detections):
    mount = chain.optical_in_base_link()
    if mount is None:
        return
    t_mount, q_mount = mount
    for msg in detections:
        stamp = msg.header.stamp.to_sec()
        q_stab = chain.stab_at(stamp)
        if q_stab is None:
            continue
        # The first detection with a pose is the landing tag (or the board's
        # reference); the bag keeps the tag centre, not the fused pad centre.
        det = next((d for d in msg.detections if d.pose_valid), None)
        if det is None:
            continue
        p = det.pose.position
        in_base = _rotation(q_mount).apply((p.x, p.y, p.z)) + t_mount
        # base_link -> base_stabilized rotation: express a base_link vector in
        # base_stabilized with the inverse rotation.
        x, y, z = (float(c) for c in _rotation(q_stab).inv().apply(in_base))
        trial.raw.append((stamp, x, y, z))


def _vision_error(trial):
    """The paper measured landing error with its own filtered vision: the last
    visible filtered estimate before touchdown, vehicle minus tag."""
    if trial.result_stamp is None:
        return
    last = None
    for t, x, y, z, visible in trial.filtered:
        if t <= trial.result_stamp and visible:
            last = (x, y)
    if last is not None:
        trial.vision_error_x_cm = -100.0 * last[0]
        trial.vision_error_y_cm = -100.0 * last[1]
