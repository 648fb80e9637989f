#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reads a DXF-AAMA file with ezdxf (a reader independent of the writer's
dxflib) and prints what it holds as JSON: per block, the boundary and sew
line vertices, notch and point counts, the grain line and the texts; the
inserts and style texts of the entities; and what ezdxf's audit found.

    /usr/bin/python3 tests/cutting/read_dxf.py pattern.dxf
"""
import json
import sys

import ezdxf

doc = ezdxf.readfile(sys.argv[1])
auditor = doc.audit()
out = {
    "version": doc.dxfversion,
    "insunits": doc.header.get("$INSUNITS", None),
    "audit_errors": len(auditor.errors),
    "blocks": {},
    "inserts": [],
    "style_texts": [],
}
for block in doc.blocks:
    if block.name.startswith("*"):
        continue
    b = {"boundary": [], "sew": [], "notches": [], "grain": [], "texts": [], "turn_points": 0, "curve_points": 0}
    for e in block:
        layer = e.dxf.layer
        kind = e.dxftype()
        if kind == "POLYLINE":
            points = [[v.dxf.location.x, v.dxf.location.y] for v in e.vertices]
            if layer == "1":
                b["boundary"] = points
                b["boundary_closed"] = e.is_closed
            elif layer == "14":
                b["sew"] = points
        elif kind == "POINT":
            if layer == "2":
                b["turn_points"] += 1
            elif layer == "3":
                b["curve_points"] += 1
        elif kind == "LINE":
            line = [[e.dxf.start.x, e.dxf.start.y], [e.dxf.end.x, e.dxf.end.y]]
            if layer == "4":
                b["notches"].append(line)
            elif layer == "7":
                b["grain"] = line
        elif kind == "TEXT":
            b["texts"].append(e.dxf.text)
    out["blocks"][block.name] = b
for e in doc.modelspace():
    if e.dxftype() == "INSERT":
        out["inserts"].append(e.dxf.name)
    elif e.dxftype() == "TEXT":
        out["style_texts"].append(e.dxf.text)
json.dump(out, sys.stdout)
