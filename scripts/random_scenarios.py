#!/usr/bin/python3
"""Random scenarios for make eval-random: the distribution users fly, and the physics
that rejects the impossible ones.

draw(rng, index) returns a scenario dict in the schema of ARCHITECTURE.md (plus the
optional keys of landing_sim/README.md); feasibility(scenario) returns None or the
reason no stack could land it. The distribution:

- camera: hfov U(60, 120) deg; resolution one of 640x480, 800x600, 1280x720, 1280x960,
  1920x1080; rate U(5, 30) Hz; latency U(0.05, 0.5) s; noise U(0, 4) grey levels.
- tag: family one of tag36h11, tag25h9, tag16h5 (the renderer's families that Debian's
  ViSP detects: it lacks tagStandard41h12), id U{0..9};
  70 % a single tag of edge U(0.15, 0.8) m (the `tag:` block), 30 % a board (the `board:`
  block, landing_geometry's schema): a main tag U(0.25, 0.6) m at the centre and 1-3 small
  tags U(0.05, 0.15) m beside its white border.
- pad: top U(0, 1) m above the ground, edge max(1 m, the board's printed extent + 10 cm).
- motion: static / line / circle / sine, one in four each; speed U(0.1, 2.0) m/s;
  circle radius U(3, 15) m; sine amplitude U(0.3, 2.0) m, period U(4, 20) s.
- vehicle: start 5-15 m from the pad in a random direction, at U(3, 8) m height;
  tau_s U(0.3, 1.0) s (PX4 through mavros reached 63 % of a velocity step in 0.9-1.0 s);
  max_speed U(2.5, 4) m/s, max_accel U(2.5, 5) m/s^2.
- UWB: U{4..8} anchors on the boundary of the area the pad and vehicle cover (its
  bounding box over the trial plus 3 m), heights U(0.2, 3) m, one layout in four nearly
  coplanar (heights U(0, 0.3) m), rejected unless 3 of them (the localizer's
  minimum) are within 100 m (its max_range) of the vehicle's start; range noise U(0.05, 0.15) m, NLOS probability
  U(0, 0.05) with bias U(0.2, 1.0) m, dropouts U(0, 0.1).
- wind: mean U(0, 3) m/s in a random direction, gusts U(0, 1) m/s.
"""
import math

FAMILIES = {  # name: (total width, black-square width) in bits, from the AprilTag library
    "tag36h11": (10, 8),
    "tag25h9": (9, 7),
    "tag16h5": (8, 6),
    "tagStandard41h12": (9, 5),
}
DETECTED_FAMILIES = ["tag16h5", "tag25h9", "tag36h11"]
RESOLUTIONS = [(640, 480), (800, 600), (1280, 720), (1280, 960), (1920, 1080)]
DURATION_S = 120.0

# Physics of feasibility (each rule derived in its comment):
# The detector decodes a tag whose black square spans at least this many pixels: 2 px per
# bit of the 8-bit square of tag36h11 after tag_servo's default quad decimation of 2.
MIN_TAG_PX = 16.0
# The vehicle must be able to out-run the pad to close the gap and follow its turns.
MAX_PAD_SPEED_SHARE = 0.7
MAX_PAD_ACCEL_SHARE = 0.5
# A landing on a pad whose every tag leaves the view higher than this is a blind
# descent longer than the estimator's prediction can carry (the vehicle tilts, the pad
# turns); none of the distribution's single tags needs more than ~2 m.
MAX_BLIND_HEIGHT_M = 3.0
# The search finds the pad only if the camera's footprint at a height where the tag is
# still decodable (80 % of the decode limit, landing_fsm's kDetectMargin) covers the UWB
# relative error (landing_fsm's kSearchUwbErrorM).
DETECT_MARGIN = 0.8
SEARCH_UWB_ERROR_M = 1.0
# UWB guidance needs a fix of the vehicle from its start: 3 anchors (the
# localizer's minimum; the mirror side from its half-space) within its max_range
# (uwb_localizer.yaml, 100 m: beyond it ranges are dropped as implausible). A fast line
# pad's 120 s path spans ~200 m, and anchors around that whole area can leave the start
# within reach of only two.
UWB_MAX_RANGE_M = 100.0
MIN_ANCHORS = 3


def printed_size(family, size):
    total, black = FAMILIES[family]
    return size * total / black


def focal_px(camera):
    return camera["width"] / 2.0 / math.tan(math.radians(camera["hfov_deg"]) / 2.0)


def footprint_half_per_m(camera):
    return min(camera["width"], camera["height"]) / 2.0 / focal_px(camera)


def fit_height(camera, half_extent):
    """Height at which an outline reaching half_extent from the optical axis just fits
    the narrower image side (a nadir camera, centred over it)."""
    f = focal_px(camera)
    half_px = min(camera["width"], camera["height"]) / 2.0
    return half_extent * f / half_px


def board_tags(scenario):
    """Every tag of the scenario's board: its `board:` block, else the one centred tag."""
    if "board" in scenario:
        return list(scenario["board"]["tags"])
    tag = scenario["tag"]
    return [{"id": tag["id"], "size": tag["size"], "x": 0.0, "y": 0.0}]


def board_family(scenario):
    return (scenario.get("board") or scenario["tag"])["family"]


def heights(scenario):
    """(fit, detect): the lowest height some tag of the board still fits the image (its
    printed outline, centred under the camera) and the highest height some tag is still
    decoded from, for a nadir camera."""
    camera, family = scenario["camera"], board_family(scenario)
    f = focal_px(camera)
    fits = []
    detects = []
    for t in board_tags(scenario):
        half = printed_size(family, t["size"]) / 2.0 + math.hypot(t["x"], t["y"])
        fits.append(fit_height(camera, half))
        detects.append(f * t["size"] / MIN_TAG_PX)
    return min(fits), max(detects)


def pad_speed_accel(platform):
    motion, v = platform["motion"], platform.get("speed", 0.0)
    if motion == "static":
        return 0.0, 0.0
    if motion == "line":
        return v, 0.0
    if motion == "circle":
        return v, v * v / platform["radius"]
    w = 2.0 * math.pi / platform["period_s"]  # sine: lateral sway on the forward motion
    a = platform["amplitude"]
    return math.hypot(v, a * w), a * w * w


def feasibility(scenario, stack_max_speed=float("inf")):
    """None when a stack could land it, else the physical reason it cannot.
    stack_max_speed: the landing stack's own horizontal limit (landing_fsm's
    max_horizontal_speed), which caps the vehicle's speed like its airframe does."""
    vehicle = scenario["vehicle"]
    speed, accel = pad_speed_accel(scenario["platform"])
    max_speed = min(vehicle["max_speed"], stack_max_speed)
    if speed > MAX_PAD_SPEED_SHARE * max_speed:
        return ("pad faster than the vehicle: %.2f m/s > %.0f %% of its %.2f m/s "
                "(vehicle.max_speed %.2f, landing_fsm max_horizontal_speed %.2f)" %
                (speed, 100 * MAX_PAD_SPEED_SHARE, max_speed, vehicle["max_speed"],
                 stack_max_speed))
    if accel > MAX_PAD_ACCEL_SHARE * vehicle["max_accel"]:
        return ("pad accelerates faster than the vehicle: %.2f m/s^2 > %.0f %% of max_accel "
                "%.2f m/s^2" % (accel, 100 * MAX_PAD_ACCEL_SHARE, vehicle["max_accel"]))
    # Only the vehicle's start: without its own fix it hovers, then holds (uwb_stale);
    # a moving pad that starts out of reach drives into it (seed 2, random_015, landed).
    anchors = scenario["uwb"]["anchors"]
    reach = sum(1 for a in anchors if math.dist(a, vehicle["start"]) <= UWB_MAX_RANGE_M)
    if reach < MIN_ANCHORS:
        return ("UWB out of range: %d of %d anchors within %.0f m of the vehicle's start "
                "(a fix needs %d)" % (reach, len(anchors), UWB_MAX_RANGE_M, MIN_ANCHORS))
    fit, detect = heights(scenario)
    if detect < 1.2 * fit:
        return ("tag never detectable: every tag is smaller than %.0f px (detect below "
                "%.2f m) wherever it fits the image (above %.2f m)" % (MIN_TAG_PX, detect, fit))
    if fit > MAX_BLIND_HEIGHT_M:
        return "blind descent: no tag fits the image below %.2f m" % fit
    search = DETECT_MARGIN * detect
    if footprint_half_per_m(scenario["camera"]) * search < SEARCH_UWB_ERROR_M:
        return ("tag too small to be found: decodable below %.2f m, where the camera sees "
                "+-%.2f m, less than the UWB error (%.1f m)" % (
                    search, footprint_half_per_m(scenario["camera"]) * search,
                    SEARCH_UWB_ERROR_M))
    return None


def _board(rng, family, main):
    """1-3 small tags beside the main tag's printed border, on distinct sides."""
    main_half = printed_size(family, main) / 2.0
    sides = [(1, 0), (-1, 0), (0, 1), (0, -1)]
    rng.shuffle(sides)
    tags = []
    for k in range(rng.randint(1, 3)):
        size = round(rng.uniform(0.05, 0.15), 3)
        offset = main_half + printed_size(family, size) / 2.0 + 0.02
        sx, sy = sides[k]
        tags.append({"id": 10 + k, "size": size, "x": round(sx * offset, 3),
                     "y": round(sy * offset, 3)})
    return tags


def _pad_path(platform, duration, step=1.0):
    """Pad positions over the trial (for the anchors' area), integrating the motion."""
    x, y = platform["start"]
    heading = math.radians(platform.get("heading_deg", 0.0))
    v = platform.get("speed", 0.0)
    pts = [(x, y)]
    t = 0.0
    while t < duration:
        if platform["motion"] == "circle":
            heading += v / platform["radius"] * step
        x += v * math.cos(heading) * step
        y += v * math.sin(heading) * step
        pts.append((x, y))
        t += step
    if platform["motion"] == "sine":
        a = platform["amplitude"]
        pts += [(px - a * math.sin(heading), py + a * math.cos(heading)) for px, py in pts]
        pts += [(px + a * math.sin(heading), py - a * math.cos(heading)) for px, py in pts]
    return pts


def _anchors(rng, area):
    (x0, y0), (x1, y1) = area
    n = rng.randint(4, 8)
    coplanar = rng.random() < 0.25
    w, h = x1 - x0, y1 - y0
    perimeter = 2 * (w + h)
    # Spread around the boundary: evenly spaced start points, jittered.
    offset = rng.uniform(0, perimeter)
    anchors = []
    for i in range(n):
        s = (offset + (i + rng.uniform(-0.3, 0.3)) * perimeter / n) % perimeter
        if s < w:
            x, y = x0 + s, y0
        elif s < w + h:
            x, y = x1, y0 + s - w
        elif s < 2 * w + h:
            x, y = x1 - (s - w - h), y1
        else:
            x, y = x0, y1 - (s - 2 * w - h)
        z = rng.uniform(0.0, 0.3) if coplanar else rng.uniform(0.2, 3.0)
        anchors.append([round(x, 2), round(y, 2), round(z, 2)])
    return anchors


def draw(rng, index):
    """One scenario of the distribution above (not yet checked for feasibility)."""
    width, height = rng.choice(RESOLUTIONS)
    camera = {"width": width, "height": height, "hfov_deg": round(rng.uniform(60, 120), 1),
              "rate_hz": round(rng.uniform(5, 30), 1),
              "latency_s": round(rng.uniform(0.05, 0.5), 3),
              "noise_std": round(rng.uniform(0, 4), 2), "mount_rpy_deg": [0, 0, 0]}
    family = rng.choice(DETECTED_FAMILIES)
    tag = {"family": family, "id": rng.randint(0, 9)}
    board = None  # or the board block (landing_geometry's schema): the main tag + small ones
    if rng.random() < 0.7:
        tag["size"] = round(rng.uniform(0.15, 0.8), 3)
        extent = printed_size(family, tag["size"]) / 2.0
    else:
        tag["size"] = round(rng.uniform(0.25, 0.6), 3)
        small = _board(rng, family, tag["size"])
        board = {"family": family,
                 "tags": [{"id": tag["id"], "size": tag["size"], "x": 0.0, "y": 0.0}] + small}
        extent = max(abs(t["x"]) + abs(t["y"]) + printed_size(family, t["size"]) / 2.0
                     for t in small)
        extent = max(extent, printed_size(family, tag["size"]) / 2.0)
    motion = rng.choice(["static", "line", "circle", "sine"])
    platform = {"motion": motion, "speed": 0.0 if motion == "static" else
                round(rng.uniform(0.1, 2.0), 2),
                "heading_deg": round(rng.uniform(-180, 180), 1),
                "height": round(rng.uniform(0.0, 1.0), 2),
                "start": [0.0, 0.0], "size": round(max(1.0, 2 * extent + 0.1), 2)}
    if motion == "circle":
        platform["radius"] = round(rng.uniform(3, 15), 2)
    if motion == "sine":
        platform["amplitude"] = round(rng.uniform(0.3, 2.0), 2)
        platform["period_s"] = round(rng.uniform(4, 20), 2)
    bearing = rng.uniform(-math.pi, math.pi)
    distance = rng.uniform(5, 15)
    start = [round(distance * math.cos(bearing), 2), round(distance * math.sin(bearing), 2),
             round(platform["height"] + rng.uniform(3, 8), 2)]
    vehicle = {"start": start, "max_speed": round(rng.uniform(2.5, 4.0), 2),
               "tau_s": round(rng.uniform(0.3, 1.0), 3),
               "max_accel": round(rng.uniform(2.5, 5.0), 2)}
    path = _pad_path(platform, DURATION_S) + [tuple(start[:2])]
    xs, ys = [p[0] for p in path], [p[1] for p in path]
    area = ((min(xs) - 3, min(ys) - 3), (max(xs) + 3, max(ys) + 3))
    uwb = {"anchors": _anchors(rng, area), "rate_hz": 10,
           "range_std": round(rng.uniform(0.05, 0.15), 3),
           "nlos_prob": round(rng.uniform(0, 0.05), 3),
           "nlos_bias": round(rng.uniform(0.2, 1.0), 2),
           "dropout_prob": round(rng.uniform(0, 0.1), 3)}
    wind_dir = rng.uniform(-math.pi, math.pi)
    wind_speed = rng.uniform(0, 3)
    wind = {"mean": [round(wind_speed * math.cos(wind_dir), 2),
                     round(wind_speed * math.sin(wind_dir), 2)],
            "gust_std": round(rng.uniform(0, 1), 2)}
    scenario = {"seed": 1000 + index, "duration_s": DURATION_S, "vehicle": vehicle,
                "platform": platform, "camera": camera, "uwb": uwb, "wind": wind, "faults": []}
    if board:
        scenario["board"] = board
    else:
        scenario["tag"] = tag
    return scenario
