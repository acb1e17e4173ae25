#!/usr/bin/env python3
"""Runs every example command of the READMEs, in the order shown, and checks or rewrites
the sample output shown under each one.

The examples are the lines of ```sh blocks in README.md, docs/lutgen.md, docs/meshprep.md,
docs/wedgeview.md, meshprep/README.md and viewer/README.md, in that order (```text blocks are synopses and are not run). A line starting with "$ "
is a command whose output follows it in the block, up to the next command; any other line
of a sh block is a command whose output is not shown. A trailing backslash continues a
command; "  # comment" ends one; "# exit N" in the comment says the command must exit
with N (else it must exit 0). A shown output may hold a line "..." that stands for any
number of lines.

The commands run in WORKDIR, a fresh folder with `data` linked to the repository's, with
the built tools first on PATH: exactly what a user has on a fresh clone after `make demo`.

--check (the test): every command exits as stated and prints what its block shows: the
same text, the same integers, decimals within 2%, and lines that report times, memory or
speed-ups with their numbers masked.
--update: rewrite the shown outputs from the runs (keeping any "..." elision).

Usage: readme_examples.py --check|--update REPO BUILD_DIR WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

READMES = ["README.md", "docs/lutgen.md", "docs/meshprep.md", "docs/wedgeview.md",
           "meshprep/README.md", "viewer/README.md"]
VOLATILE = re.compile(r"( ms\b| s \(| s$|tri/s|peak memory|faster|\d+(\.\d+)?x\b|frame |stages \(s\))")
NUMBER = re.compile(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?")


class Example:
    def __init__(self, readme, line, command, exit_code, shown, show_output):
        self.readme, self.line, self.command = readme, line, command
        self.exit_code, self.shown, self.show_output = exit_code, shown, show_output


def parse(readme_path, readme):
    """The examples of one README, with the line ranges of their shown outputs."""
    lines = open(readme_path).read().split("\n")
    examples, in_sh, i = [], False, 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            in_sh = (not in_sh) and line.strip() == "```sh"
            i += 1
            continue
        if not in_sh or not line.strip():
            i += 1
            continue
        start = i
        shows = line.startswith("$ ")
        text = line[2:] if shows else line
        while text.rstrip().endswith("\\") and i + 1 < len(lines):
            i += 1
            text = text.rstrip()[:-1] + " " + lines[i].strip()
        comment = re.search(r"\s+#\s(.*)$", text)
        exit_code = 0
        if comment:
            wanted = re.search(r"exit (\d+)", comment.group(1))
            exit_code = int(wanted.group(1)) if wanted else 0
            text = text[: comment.start()]
        i += 1
        first = i
        if shows:
            while i < len(lines) and not lines[i].startswith("$ ") and not lines[i].startswith("```"):
                i += 1
        examples.append(Example(readme, start + 1, text.strip(), exit_code, (first, i), shows))
    return lines, examples


def masked(line):
    return NUMBER.sub("#", line) if VOLATILE.search(line) else line


def same_line(shown, actual):
    """Equal text; integers equal; decimals within 2% (last digits of measured errors may
    move with the CPU's libm variant); lines of times and speeds with numbers masked."""
    shown, actual = masked(shown), masked(actual)
    if NUMBER.sub("#", shown) != NUMBER.sub("#", actual):
        return False
    for a, b in zip(NUMBER.finditer(shown), NUMBER.finditer(actual)):
        x, y = a.group(0), b.group(0)
        if x == y:
            continue
        if not any(c in x + y for c in ".e"):
            return False
        if abs(float(x) - float(y)) > 0.02 * max(abs(float(x)), abs(float(y))):
            return False
    return True


def matches(shown, actual):
    """Whether `shown` (with an optional "..." line) describes `actual`."""
    def same(lines_a, lines_b):
        return len(lines_a) == len(lines_b) and all(same_line(a, b) for a, b in zip(lines_a, lines_b))
    if "..." in shown:
        cut = shown.index("...")
        head, tail = shown[:cut], shown[cut + 1:]
        return (len(actual) >= len(head) + len(tail) and same(head, actual[: len(head)])
                and (not tail or same(tail, actual[-len(tail):])))
    return same(shown, actual)


def updated(shown, actual):
    if "..." in shown:
        cut = shown.index("...")
        head, tail = cut, len(shown) - cut - 1
        return actual[:head] + ["..."] + (actual[-tail:] if tail else [])
    return actual


def main():
    mode, repo, build, work = sys.argv[1:5]
    if os.path.exists(work):
        shutil.rmtree(work)
    os.makedirs(work)
    os.symlink(os.path.join(repo, "data"), os.path.join(work, "data"))
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join(os.path.join(build, d) for d in ("lutgen", "meshprep", "viewer")) + \
        os.pathsep + env["PATH"]
    failures, total = [], 0
    for readme in READMES:
        path = os.path.join(repo, readme)
        if not os.path.exists(path):
            continue
        lines, examples = parse(path, readme)
        replacements = []
        for example in examples:
            total += 1
            run = subprocess.run(example.command, shell=True, cwd=work, env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            actual = run.stdout.rstrip("\n").split("\n") if run.stdout.strip() else []
            where = "%s:%d: %s" % (readme, example.line, example.command)
            if run.returncode != example.exit_code:
                failures.append("%s\n  exited %d, expected %d:\n%s" % (where, run.returncode, example.exit_code, run.stdout[-3000:]))
                continue
            if not example.show_output:
                continue
            first, end = example.shown
            shown = lines[first:end]
            if mode == "--update":
                replacements.append((first, end, updated(shown, actual)))
            elif not matches(shown, actual):
                failures.append("%s\n  shows:\n    %s\n  printed:\n    %s" % (where, "\n    ".join(shown), "\n    ".join(actual)))
        if mode == "--update" and replacements:
            for first, end, new in reversed(replacements):
                lines[first:end] = new
            open(path, "w").write("\n".join(lines))
    for failure in failures:
        print(failure + "\n")
    print("%d of %d README examples %s" % (total - len(failures), total, "ran as written" if mode == "--check" else "updated"))
    if not failures:
        shutil.rmtree(work)  # a passing run leaves no scratch folder behind
    sys.exit(1 if failures else 0)


main()
