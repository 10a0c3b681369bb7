"""Camera-to-robot calibration: the camera's pose in the robot base frame, as the 16 numbers
(row-major) of T_world_cam, read from this server's JSON file or from the YAML that
easy_handeye (and MoveIt's hand-eye calibration) writes.

JSON (calibration.json):
    {"T_world_cam": [16 numbers, row-major]}
  or
    {"translation": {"x": .., "y": .., "z": ..}, "rotation": {"x": .., "y": .., "z": .., "w": ..}}

YAML (easy_handeye, eye-on-base):
    transformation:
      qw: 0.70  qx: ...  qy: ...  qz: ...
      x: 0.50   y: ...   z: ...
  or (MoveIt calibration, ROS 2 easy_handeye2) a translation / rotation pair of mappings.

The YAML is read without a YAML library: nested "key: value" mappings by indentation, scalars
only, comments and blank lines skipped; anything else is an error naming the line."""
import json
import math


class CalibrationError(Exception):
    pass


def _mapping_from_yaml(text, path):
    root, stack = {}, [(-1, None)]  # (indent, dict) of the open mappings
    stack[0] = (-1, root)
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip() or line.strip() in ("---", "..."):
            continue
        indent = len(line) - len(line.lstrip(" "))
        if "\t" in line[:indent]:
            raise CalibrationError("%s:%d: tabs are not allowed for indentation" % (path, n))
        body = line.strip()
        if body.startswith("- ") or ":" not in body:
            raise CalibrationError("%s:%d: expected 'key: value', got %r" % (path, n, body))
        key, _, value = body.partition(":")
        key, value = key.strip().strip("'\""), value.strip()
        while stack and indent <= stack[-1][0]:
            stack.pop()
        if not stack:
            raise CalibrationError("%s:%d: bad indentation" % (path, n))
        parent = stack[-1][1]
        if value == "":
            child = {}
            parent[key] = child
            stack.append((indent, child))
        else:
            parent[key] = value.strip("'\"")
    return root


def _number(m, key, path):
    if key not in m:
        raise CalibrationError("%s: '%s' is missing" % (path, key))
    try:
        v = float(m[key])
    except (TypeError, ValueError):
        raise CalibrationError("%s: '%s' is not a number: %r" % (path, key, m[key]))
    if not math.isfinite(v):
        raise CalibrationError("%s: '%s' is not finite" % (path, key))
    return v


def matrix_from(t, q, path):
    """Row-major 4x4 of translation t (x, y, z) and unit quaternion q (w, x, y, z)."""
    w, x, y, z = q
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if n < 1e-9:
        raise CalibrationError("%s: the rotation quaternion is zero" % path)
    if abs(n - 1) > 1e-3:
        raise CalibrationError("%s: the rotation quaternion has norm %.4g, not 1" % (path, n))
    w, x, y, z = w / n, x / n, y / n, z / n
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
         [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
         [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]
    return [r[0][0], r[0][1], r[0][2], t[0], r[1][0], r[1][1], r[1][2], t[1],
            r[2][0], r[2][1], r[2][2], t[2], 0.0, 0.0, 0.0, 1.0]


def _from_mapping(m, path):
    if "T_world_cam" in m:
        T = m["T_world_cam"]
        if not isinstance(T, list) or len(T) != 16:
            raise CalibrationError("%s: 'T_world_cam' is 16 numbers, row-major" % path)
        return [_number({"T_world_cam": v}, "T_world_cam", path) for v in T]
    if "transformation" in m and isinstance(m["transformation"], dict):  # easy_handeye
        tf = m["transformation"]
        return matrix_from([_number(tf, k, path) for k in ("x", "y", "z")],
                           [_number(tf, k, path) for k in ("qw", "qx", "qy", "qz")], path)
    if isinstance(m.get("translation"), dict) and isinstance(m.get("rotation"), dict):
        t, r = m["translation"], m["rotation"]
        return matrix_from([_number(t, k, path) for k in ("x", "y", "z")],
                           [_number(r, k, path) for k in ("w", "x", "y", "z")], path)
    raise CalibrationError("%s: no calibration found: expected 'T_world_cam', 'transformation' (easy_handeye) "
                           "or 'translation' and 'rotation'" % path)


def read_calibration(path):
    """T_world_cam (16 numbers, row-major) from a .json or a .yaml/.yml file."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read(1 << 20)
    except OSError as e:
        raise CalibrationError("%s: cannot be read: %s" % (path, e.strerror))
    if path.endswith(".json"):
        try:
            m = json.loads(text)
        except ValueError as e:
            raise CalibrationError("%s: not JSON: %s" % (path, e))
        if not isinstance(m, dict):
            raise CalibrationError("%s: not a JSON object" % path)
    else:
        m = _mapping_from_yaml(text, path)
    return _from_mapping(m, path)
