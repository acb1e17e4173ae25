#!/usr/bin/env python3
"""The include layering of docs/architecture.md ("Rooms"), enforced: each room's sources
include only its own headers and those of the rooms its row says it depends on, and no
room includes another room's private headers (ROOM/detail/). The table is read from the
page itself, so the page and the code cannot drift apart. Prints every breach and exits 1
when there is one.

Usage: check_layering.py SOURCE_DIR"""
import os
import re
import sys

root = sys.argv[1]
page = open(os.path.join(root, "docs", "architecture.md"), encoding="utf-8").read()
section = page[page.index("## Rooms"):page.index("\n## ", page.index("## Rooms") + 1)]
rooms = {}
for line in section.splitlines():
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) != 3 or not cells[0].startswith("`"):
        continue
    name = re.match(r"`([a-z]+)/`", cells[0])
    if not name:
        continue
    depends = cells[2]
    if depends.startswith("nothing") or depends.startswith("none") or depends == "everything":
        allowed = set() if depends != "everything" else None
    else:
        allowed = {d.strip() for d in depends.split(",")}
    rooms[name.group(1)] = allowed
code_rooms = [r for r, allowed in rooms.items() if allowed is not None
              and os.path.isdir(os.path.join(root, r))]
if len(code_rooms) < 5:
    sys.exit(f"check_layering: read only {sorted(code_rooms)} from docs/architecture.md")

include = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/([^"]+)"', re.M)
breaches = []
checked = 0
for room in code_rooms:
    for folder, _, files in os.walk(os.path.join(root, room)):
        for name in files:
            if not name.endswith((".h", ".cpp", ".glsl")):
                continue
            path = os.path.join(folder, name)
            relative = os.path.relpath(path, root)
            text = open(path, encoding="utf-8", errors="replace").read()
            for target_room, rest in include.findall(text):
                if target_room not in rooms:
                    continue
                checked += 1
                if target_room != room and target_room not in rooms[room]:
                    breaches.append(f"{relative}: includes {target_room}/{rest}, but {room}/ "
                                    f"depends only on {', '.join(sorted(rooms[room])) or 'nothing'}")
                elif target_room != room and rest.startswith("detail/"):
                    breaches.append(f"{relative}: includes {target_room}/{rest}, a private "
                                    f"header of {target_room}/")
for breach in breaches:
    print(breach)
print(f"check_layering: {checked} includes across {len(code_rooms)} rooms, "
      f"{len(breaches)} breaches")
sys.exit(1 if breaches else 0)
