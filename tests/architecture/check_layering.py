#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Checks the layering of docs/architecture.md over every #include "..." of the tree.

Each folder may include only the folders its rule names (a prefix of the included path); an include without a
folder part ("arguments.h") is a file of the same folder. Exits 1 and names every file, line and include that
breaks a rule, so a new violation fails the test that runs this script.
"""
import pathlib
import re
import sys

# Checked in order: the first prefix that matches a file's path is its rule. "{own}" is the file's top two
# folders (plugins/<name>, app/<room>), so a plugin may include its own files and no other plugin's.
RULES = [
    ("core/", ["core/"]),
    ("sdk/", ["core/", "sdk/"]),
    ("robotlink/", ["core/", "sdk/", "robotlink/"]),
    ("plugins/", ["core/", "sdk/", "robotlink/", "{own}"]),
] + [
    # app/gui's rooms (app/gui/CMakeLists.txt), from the bottom up: a room includes only the rooms below it,
    # never one above or beside it; the window (app/gui/window/) composes them all under the app/ rule.
    (f"app/gui/{room}/", ["core/", "sdk/"] + extra + [f"app/gui/{r}/" for r in below + [room]])
    for room, below, extra in [
        ("painting", [], []),
        ("world", ["painting"], []),
        ("session", ["painting", "world"], []),
        ("run", ["painting", "world", "session"], ["app/charts/", "app/export/"]),
        ("robot", ["painting", "world", "session", "run"], ["robotlink/"]),
        ("reports", ["painting", "world", "session", "run"], ["app/charts/", "app/export/", "app/experiment/"]),
    ]
] + [
    ("app/", ["core/", "sdk/", "robotlink/", "app/"]),
    ("firmware/", ["core/", "firmware/"]),
    ("fuzz/", ["core/", "sdk/", "robotlink/", "app/", "fuzz/"]),
    ("bench/", ["core/", "sdk/", "robotlink/", "plugins/", "app/", "bench/", "firmware/"]),
    ("templates/", ["core/", "sdk/"]),
    ("tests/", None),  # tests may include anything
]
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".c"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
# Files generated next to the sources by moc or uic.
GENERATED = re.compile(r"(\.moc|^moc_.*|^ui_.*)$")


def rule_for(relative):
    for prefix, allowed in RULES:
        if relative.startswith(prefix):
            return allowed
    return None


def violations(root):
    found = []
    for path in sorted(root.rglob("*")):
        if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
            continue
        relative = path.relative_to(root).as_posix()
        if relative.startswith(("build", ".git/")):
            continue
        allowed = rule_for(relative)
        if allowed is None:
            continue
        own = "/".join(relative.split("/")[:2]) + "/"
        allowed = [own if a == "{own}" else a for a in allowed]
        for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            match = INCLUDE.match(line)
            if not match:
                continue
            included = match.group(1)
            if "/" not in included or GENERATED.search(included):
                continue  # a file of the same folder, or one moc made
            if not any(included.startswith(a) for a in allowed):
                found.append(f"{relative}:{number}: includes \"{included}\"; {relative.split('/')[0]}/ may include "
                             + ", ".join(allowed))
    return found


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    if not (root / "core").is_dir():
        print(f"{root}: not a CrawlerLab source tree (no core/)", file=sys.stderr)
        return 2
    found = violations(root)
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) break the layering of docs/architecture.md")
        return 1
    print("layering: every include follows docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
