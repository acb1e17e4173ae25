#!/usr/bin/env python3
"""Embeds GLSL stage files into C++ at build time (viewer/CMakeLists.txt runs it).

Each stage file (NAME.vert.glsl, NAME.frag.glsl, NAME.geom.glsl, NAME.comp.glsl) is
expanded: a line `#include "FILE.glsl"` is replaced by that file, searched in the include
directories, and a file already included in the same stage is skipped (like #pragma
once). `#line LINE FILE_INDEX` directives keep the compiler's line numbers pointing at the
original files; FILE_INDEX is the file's position in the set's file table, which each
StageSource carries and viewer/gl/program.cpp uses to name files in compile errors.

Writes, under --out:
  NAME.h / NAME.cpp     a StageSource per stage (`shaders::wedge_hull_vert`) and the
                        list of every stage (`NAME_stages()`);
  expanded/STAGE_FILE   each expanded stage, exactly what GL compiles, for glslangValidator.

With --interface FILE it also turns the shared-constant table (viewer/shaders/
interface.def) into OUT/shader_interface.h for C++ and OUT/include/interface.glsl for
GLSL, so both languages read the same numbers from one list.
"""

import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
STAGES = ("vert", "frag", "geom", "comp")


def fail(message):
    sys.exit(f"embed_shaders.py: {message}")


def read_interface(path):
    """[group] comment lines open a group; `name value comment` lines add a constant."""
    groups = []
    with open(path, encoding="utf-8") as source:
        for number, raw in enumerate(source, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            header = re.match(r"^\[(\w+)\]\s*(.*)$", line)
            if header:
                groups.append((header.group(1), header.group(2), []))
                continue
            entry = re.match(r"^(\w+)\s+(-?\d+)\s*(.*)$", line)
            if not entry or not groups:
                fail(f"{path}:{number}: expected '[group] comment' or 'name value comment'")
            groups[-1][2].append((entry.group(1), int(entry.group(2)), entry.group(3)))
    return groups


def write_interface(groups, out, source_name):
    cpp = [
        f"// Generated from {source_name} by viewer/shaders/embed_shaders.py: do not edit.",
        "// The numbers C++ and GLSL share; the shaders see them as macros of",
        "// interface.glsl (GROUP_NAME).",
        "#pragma once",
        "",
        "namespace wedge::viewer::gpu {",
    ]
    glsl = [f"// Generated from {source_name}: the numbers C++ and GLSL share."]
    for group, comment, entries in groups:
        cpp += ["", f"/// {comment}", f"namespace {group} {{"]
        glsl += ["", f"// {comment}"]
        for name, value, description in entries:
            cpp.append(f"inline constexpr int {name} = {value};  ///< {description}")
            glsl.append(f"#define {group.upper()}_{name.upper()} {value}")
        cpp.append(f"}}  // namespace {group}")
    cpp += ["", "}  // namespace wedge::viewer::gpu", ""]
    write_if_changed(os.path.join(out, "shader_interface.h"), "\n".join(cpp))
    os.makedirs(os.path.join(out, "include"), exist_ok=True)
    write_if_changed(os.path.join(out, "include", "interface.glsl"), "\n".join(glsl) + "\n")


def write_if_changed(path, text):
    """Leaves an unchanged file alone so its dependents are not rebuilt."""
    if os.path.exists(path):
        with open(path, encoding="utf-8") as existing:
            if existing.read() == text:
                return
    with open(path, "w", encoding="utf-8") as target:
        target.write(text)


class Expander:
    def __init__(self, include_dirs):
        self.include_dirs = include_dirs
        self.files = []  # display names, indexed by #line's source-string number

    def file_index(self, path):
        name = os.path.basename(path)
        if name not in self.files:
            self.files.append(name)
        return self.files.index(name)

    def find(self, name, including):
        for directory in [os.path.dirname(including)] + self.include_dirs:
            candidate = os.path.join(directory, name)
            if os.path.isfile(candidate):
                return candidate
        fail(f"{including}: #include \"{name}\" not found in {self.include_dirs}")

    def expand(self, path, seen, depth=0):
        if depth > 16:
            fail(f"{path}: includes nest deeper than 16")
        index = self.file_index(path)
        out = []
        with open(path, encoding="utf-8") as source:
            lines = source.read().splitlines()
        for number, line in enumerate(lines, 1):
            match = INCLUDE.match(line)
            if not match:
                out.append(line)
                # After #version (which must come first), say which file this is.
                if number == 1 and line.startswith("#version") and depth == 0:
                    out.append(f"#line 2 {index}")
                continue
            included = self.find(match.group(1), path)
            key = os.path.realpath(included)
            if key in seen:
                continue
            seen.add(key)
            out.append(f"#line 1 {self.file_index(included)}")
            out.extend(self.expand(included, seen, depth + 1))
            out.append(f"#line {number + 1} {index}")
        return out


def symbol(stage_file):
    base = os.path.basename(stage_file)
    match = re.match(r"^(\w+)\.(%s)\.glsl$" % "|".join(STAGES), base)
    if not match:
        fail(f"{stage_file}: a stage file is NAME.STAGE.glsl with STAGE one of {STAGES}")
    return f"{match.group(1)}_{match.group(2)}"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True)
    parser.add_argument("--name", required=True, help="base name of the generated .h/.cpp")
    parser.add_argument("--include", action="append", default=[])
    parser.add_argument("--interface")
    parser.add_argument("stages", nargs="+")
    args = parser.parse_args()
    os.makedirs(os.path.join(args.out, "expanded"), exist_ok=True)
    include_dirs = list(args.include)
    if args.interface:
        write_interface(read_interface(args.interface), args.out,
                        "viewer/shaders/" + os.path.basename(args.interface))
    include_dirs.append(os.path.join(args.out, "include"))

    expander = Expander(include_dirs)
    stages = []
    for stage_file in args.stages:
        text = "\n".join(expander.expand(stage_file, set())) + "\n"
        if not text.startswith("#version"):
            fail(f"{stage_file}: a stage file starts with #version")
        if ")wedge_glsl\"" in text:
            fail(f"{stage_file}: contains the raw-string delimiter )wedge_glsl\"")
        stages.append((symbol(stage_file), os.path.basename(stage_file), text))
        write_if_changed(os.path.join(args.out, "expanded", os.path.basename(stage_file)), text)

    header = [
        "// Generated by viewer/shaders/embed_shaders.py from the .glsl files: do not edit.",
        "#pragma once",
        "",
        "#include <span>",
        "",
        '#include "viewer/shaders/stage_source.h"',
        "",
        "namespace wedge::viewer::shaders {",
        "",
    ]
    for name, file, _ in stages:
        header.append(f"/// {file}, includes expanded.")
        header.append(f"extern const StageSource {name};")
    header += [
        "",
        "/// Every stage file embedded in this set.",
        f"std::span<const StageSource* const> {args.name}_stages();",
        "",
        "}  // namespace wedge::viewer::shaders",
        "",
    ]
    source = [
        "// Generated by viewer/shaders/embed_shaders.py: do not edit.",
        f'#include "{args.name}.h"',
        "",
        "namespace wedge::viewer::shaders {",
        "",
        "namespace {",
        "const std::string_view kFiles[] = {",
    ]
    source += [f'    "{file}",' for file in expander.files]
    source += ["};", "}  // namespace", ""]
    for name, file, text in stages:
        source.append(
            f'const StageSource {name} = {{"{file}", R"wedge_glsl({text})wedge_glsl", kFiles}};')
    source.append("")
    source.append(f"std::span<const StageSource* const> {args.name}_stages() {{")
    source.append("  static const StageSource* const stages[] = {")
    source += [f"      &{name}," for name, _, _ in stages]
    source += ["  };", "  return stages;", "}", "", "}  // namespace wedge::viewer::shaders", ""]
    write_if_changed(os.path.join(args.out, f"{args.name}.h"), "\n".join(header))
    write_if_changed(os.path.join(args.out, f"{args.name}.cpp"), "\n".join(source))


if __name__ == "__main__":
    main()
