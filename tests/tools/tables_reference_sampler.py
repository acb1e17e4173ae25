#!/usr/bin/env python3
"""Runs the reference sampler that docs/tables.md gives for sector-triangle ama4d tables
(the first ```python block after "A reference sampler") on a table and points given as
JSON, and prints its E at each point as a JSON list.

Usage: tables_reference_sampler.py DOCS/tables.md INPUT.json
INPUT.json: {"n": N, "coverage": [[row 0], [row 1], ...], "sector": [...],
             "points": [[ax, ay, bx, by], ...]}"""
import json
import sys

text = open(sys.argv[1], encoding="utf-8").read()
start = text.index("```python", text.index("A reference sampler")) + len("```python")
code = text[start:text.index("```", start)]
namespace = {}
exec(code, namespace)  # noqa: S102 - the documentation's own example, run as written
table = json.load(open(sys.argv[2], encoding="utf-8"))
values = [namespace["E"]((p[0], p[1]), (p[2], p[3]), table["coverage"], table["sector"], table["n"])
          for p in table["points"]]
print(json.dumps(values))
