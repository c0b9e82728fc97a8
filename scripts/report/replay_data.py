"""The data of a run's replay, from trajectory.csv, metrics.json and diagnostics.jsonl, packed
for report.html: lengths in integer centimetres (poses in millimetres), returns and paths
as differences from the point before, all as one gzipped JSON document in base64, which
replay.js unpacks with the browser's DecompressionStream. Packing keeps a twelve-minute,
five-robot run's page under 5 MB; the units are written into the document's keys.
"""
import base64
import gzip
import io
import json
import math
import os

import page

SAFE_STOP_NONE = "none"


def centimetres(values):
    return [round(v * 100.0) for v in values]


def differences(flat_cm):
    """[x0, y0, x1, y1, ...] in cm as [x0, y0, x1-x0, y1-y0, ...]."""
    out = []
    px = py = 0
    for i in range(0, len(flat_cm) - 1, 2):
        out += [flat_cm[i] - px, flat_cm[i + 1] - py]
        px, py = flat_cm[i], flat_cm[i + 1]
    return out


def map_background(metrics):
    """The world map as a gray PNG (base64) with its placement, or None when the image is not found."""
    placed = page.map_image(metrics)
    if placed is None:
        return None
    import matplotlib.image as mpimg
    picture = placed["picture"]
    gray = picture if picture.ndim == 2 else picture[..., 0]
    buffer = io.BytesIO()
    mpimg.imsave(buffer, gray, cmap="gray", vmin=0, vmax=255 if gray.max() > 1 else 1, format="png")
    return {"png_base64": base64.b64encode(buffer.getvalue()).decode("ascii"),
            "origin_m": placed["origin_m"], "size_m": placed["size_m"]}


def read_diagnostics(run_dir):
    """diagnostics.jsonl's records by kind, or None when the run did not record them."""
    path = os.path.join(run_dir, "diagnostics.jsonl")
    if not os.path.exists(path):
        return None
    records = {"header": None, "plan": [], "people": [], "cycle": []}
    with open(path) as f:
        for line in f:
            record = json.loads(line)
            kind = record["record"]
            if kind == "header":
                records["header"] = record
            elif kind in records:
                records[kind].append(record)
    return records


def pack(metrics, rows, run_dir):
    """The replay document (a dict) of one run. `rows` are trajectory.csv's rows by robot."""
    names = list(rows)
    diagnostics = read_diagnostics(run_dir)
    header = diagnostics["header"] if diagnostics else None
    doc = {
        "scenario": metrics["scenario"],
        "robots": names,
        "leader": header["leader"] if header else names[0],
        "footprint_m": [header["footprint_m"]["length"], header["footprint_m"]["width"]] if header else None,
        "links": [[names.index(l["a"]), names.index(l["b"]), l["rest_distance_m"]] for l in header["links"]]
        if header else [],
        "goal_m": header["goal_world_m"] if header else None,
        "map": map_background(metrics),
        "has_diagnostics": diagnostics is not None,
    }
    # Poses: one row per robot and cycle, the same times for every robot.
    doc["time_ms"] = [round(s["time_s"] * 1000.0) for s in rows[names[0]]]
    doc["poses"] = [{
        "x_mm": [round(s["x_m"] * 1000.0) for s in rows[n]],
        "y_mm": [round(s["y_m"] * 1000.0) for s in rows[n]],
        "heading_mrad": [round(s["theta_rad"] * 1000.0) for s in rows[n]],
        "v_cmps": [round(s["v_mps"] * 100.0) for s in rows[n]],
        "w_mradps": [round(s["w_radps"] * 1000.0) for s in rows[n]],
        "clearance_mm": [round(s["clearance_m"] * 1000.0) if math.isfinite(s["clearance_m"]) else None for s in rows[n]],
    } for n in names]
    at = metrics.get("min_clearance_at") or {}
    if metrics.get("min_clearance_m") is not None and at:
        doc["closest"] = {"x_m": at["x_m"], "y_m": at["y_m"], "time_s": at["time_s"], "robot": at["robot"],
                          "clearance_m": metrics["min_clearance_m"]}
    contact = metrics.get("collision_at")
    if metrics.get("collision_free") is False and contact:
        doc["contact"] = {"description": metrics.get("collision", ""), "x_m": contact["x_m"], "y_m": contact["y_m"],
                          "time_s": contact["time_s"]}
    if diagnostics:
        doc["plans"] = [{"time_ms": round(p["t"] * 1000.0), "replans": p["replans"],
                         "path_dcm": differences(centimetres(p["path_world_m"]))} for p in diagnostics["plan"]]
        doc["people"] = {"radius_m": header["person_radius_m"],
                         "time_ms": [round(p["t"] * 1000.0) for p in diagnostics["people"]],
                         "positions_cm": [centimetres(p["positions_world_m"]) for p in diagnostics["people"]]}
        stops = [SAFE_STOP_NONE]
        per_robot = [{"time_ms": [], "structure_cN": [], "environment_cN": [], "attraction_cN": [], "total_cN": [],
                      "free_ahead_cm": [], "free_left_mrad": [], "free_right_mrad": [],
                      "returns_dcm": [], "segments_cm": [], "safe_stop": [], "giving_way": [], "stall_relief": [],
                      "turning_round": [], "sweep_limited": []}
                     for _ in names]
        for c in diagnostics["cycle"]:
            r = per_robot[names.index(c["robot"])]
            r["time_ms"].append(round(c["t"] * 1000.0))
            for key in ("structure", "environment", "attraction", "total"):
                r[key + "_cN"] += centimetres(c[key + "_world_N"])
            for key, source, scale in (("free_ahead_cm", "free_distance_ahead_m", 100.0),
                                       ("free_left_mrad", "free_turn_left_rad", 1000.0),
                                       ("free_right_mrad", "free_turn_right_rad", 1000.0)):
                value = c.get(source)
                r[key].append(None if value is None else round(value * scale))
            r["returns_dcm"].append(differences(centimetres(c["returns_robot_m"])))
            r["segments_cm"].append([v for s in c["segments_robot_m"] for v in centimetres(s)])
            if c["safe_stop"] not in stops:
                stops.append(c["safe_stop"])
            r["safe_stop"].append(stops.index(c["safe_stop"]))
            r["giving_way"].append(c["giving_way"])
            r["stall_relief"].append(c["stall_relief"])
            r["turning_round"].append(c.get("turning_round", 0))
            r["sweep_limited"].append(c.get("sweep_limited", 0))
        doc["safe_stop_names"] = stops
        doc["cycles"] = per_robot
    return doc


def encode(doc):
    """The document as gzipped JSON in base64; mtime 0, so the same run gives the same page."""
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    return base64.b64encode(gzip.compress(text, compresslevel=9, mtime=0)).decode("ascii")
