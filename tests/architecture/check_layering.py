#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Checks the layering of docs/architecture.md over the includes of the tree.

    check_layering.py ROOT                      every #include written in a source file of ROOT
    check_layering.py ROOT --compiled BUILDDIR  every header each object of a Ninja build really compiled with

Each folder may include only the folders its rule names (a prefix of the included file's path in the tree).
The written check reads the directives as the preprocessor does (comments, line continuations, "%:" digraphs,
a byte-order mark, "..", angle brackets, #include_next) and resolves a name to the file of the tree it means;
an include through a macro cannot be resolved and is refused. A source file in a folder no rule covers is
refused too, so a new folder must get its rule. The compiled check reads Ninja's dependency log, which also
sees what include paths and macros resolve to, and every header reached through other headers.
Exits 1 and names every file, line and include that breaks a rule.
"""
import os
import pathlib
import posixpath
import re
import subprocess
import sys

# Checked in order: the first prefix that matches a file's path is its rule. "{own}" is the file's top two
# folders (plugins/<name>, python/<part>), so a plugin may include its own files and no other plugin's.
# The rules are closed under inclusion: what a folder may include only includes what that folder may include,
# so the compiled check (which sees every header reached) uses the same table.
_SESSION_FILE = ["app/gui/session/session_choice.h", "app/gui/session/session_file.h"]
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
        ("run", ["painting", "world"], _SESSION_FILE + ["app/charts/", "app/export/", "app/experiment/"]),
        ("robot", ["painting", "world", "run"], _SESSION_FILE + ["app/charts/", "app/export/", "app/experiment/",
                                                               "robotlink/"]),
        ("reports", ["painting", "world", "session", "run"], ["app/charts/", "app/export/", "app/experiment/"]),
    ]
] + [
    ("app/", ["core/", "sdk/", "robotlink/", "app/"]),
    ("python/", ["core/", "sdk/", "robotlink/", "python/"]),
    ("firmware/", ["core/", "firmware/"]),
    ("fuzz/", ["core/", "sdk/", "robotlink/", "plugins/", "app/", "fuzz/"]),
    ("bench/", ["core/", "sdk/", "robotlink/", "plugins/", "app/", "python/", "bench/", "firmware/"]),
    ("packaging/", ["core/", "sdk/", "app/", "packaging/"]),
    ("templates/", ["core/", "sdk/"]),
    ("tests/", None),  # tests may include anything
]
SOURCE_SUFFIXES = {".h", ".hh", ".hpp", ".hxx", ".h++", ".inl", ".ipp", ".tcc", ".c", ".cc", ".cpp", ".cxx",
                   ".c++", ".C", ".H", ".CPP"}
DIRECTIVE = re.compile(r"^\s*(?:#|%:)\s*(include_next|include|import)\b\s*(.*)$")
OPERAND = re.compile(r'^"([^"]*)"|^<([^>]*)>')
# Files generated next to the sources by moc or uic.
GENERATED = re.compile(r"(\.moc|^moc_.*|^ui_.*)$")


def skipped(relative):
    """Build trees and hidden folders (.git) hold no sources of the design."""
    top = relative.split("/")[0]
    return top.startswith(("build", ".")) or top == "CMakeFiles"


def rule_for(relative):
    """(rule's prefix, allowed): allowed is None for a folder that may include anything; prefix None: no rule."""
    for prefix, allowed in RULES:
        if relative.startswith(prefix):
            if allowed is None:
                return prefix, None
            own = "/".join(relative.split("/")[:2]) + "/"
            return prefix, [own if a == "{own}" else a for a in allowed]
    return None, None


def without_comments(text):
    """The text with each comment replaced by a space, its newlines kept, string and character literals intact."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == "/" and text.startswith("//", i):
            end = text.find("\n", i)
            i = n if end < 0 else end
            out.append(" ")
        elif c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            body = text[i:n if end < 0 else end + 2]
            out.append(" " + "\n" * body.count("\n"))
            i += len(body)
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def logical_lines(text):
    """(first physical line number, logical line) after splicing backslash-newlines, as translation phase 2 does."""
    number, pending, start = 0, "", 0
    for number, line in enumerate(text.split("\n"), 1):
        if not pending:
            start = number
        if line.endswith("\\"):
            pending += line[:-1]
            continue
        yield start, pending + line
        pending = ""
    if pending:
        yield start, pending


def directives(path):
    """(line, kind, name or None for a macro) of every include directive of one file."""
    text = path.read_bytes().decode("utf-8", errors="replace").lstrip("\ufeff")
    text = text.replace("\r\n", "\n")
    for number, line in logical_lines(without_comments(text)):
        match = DIRECTIVE.match(line)
        if not match:
            continue
        operand = OPERAND.match(match.group(2).strip())
        if operand is None:
            yield number, match.group(1), None, match.group(2).strip()
        else:
            quoted = operand.group(1) is not None
            yield number, "quoted" if quoted else "angle", operand.group(1) if quoted else operand.group(2), None


class Tree:
    def __init__(self, root):
        self.root = root
        self.files = []
        for dirpath, dirnames, filenames in os.walk(root):
            relative_dir = pathlib.Path(dirpath).relative_to(root).as_posix()
            dirnames[:] = sorted(d for d in dirnames if not skipped(d if relative_dir == "." else f"{relative_dir}/{d}"))
            for name in sorted(filenames):
                relative = name if relative_dir == "." else f"{relative_dir}/{name}"
                self.files.append(relative)
        self.file_set = set(self.files)
        self.by_name = {}
        for relative in self.files:
            self.by_name.setdefault(posixpath.basename(relative), []).append(relative)

    def resolve(self, including, kind, name):
        """The files of the tree an include may mean: beside the including file, from the root, or through an
        include path (any file whose path ends with the name); [] for a system or generated header."""
        candidates = []
        if kind == "quoted":
            candidates.append(posixpath.normpath(posixpath.join(posixpath.dirname(including), name)))
        candidates.append(posixpath.normpath(name))
        for candidate in candidates:
            if candidate in self.file_set:
                return [candidate]
        if kind == "angle" and "/" in name:
            return []  # <QtCore/QString>, <sys/stat.h>: a system header; a tree path would have matched above
        tail = posixpath.normpath(name)
        return [f for f in self.by_name.get(posixpath.basename(tail), []) if f == tail or f.endswith("/" + tail)]


def allowed_text(prefix, allowed):
    return f"{prefix} may include " + ", ".join(allowed)


def written_violations(root):
    tree, found = Tree(root), []
    for relative in tree.files:
        if pathlib.PurePosixPath(relative).suffix not in SOURCE_SUFFIXES:
            continue
        prefix, allowed = rule_for(relative)
        if prefix is None:
            found.append(f"{relative}:1: includes nothing checked; no layering rule covers {relative.split('/')[0]}/ "
                         "(add it to RULES in this script and to docs/architecture.md)")
            continue
        if allowed is None:
            continue
        for number, kind, name, macro in directives(root / relative):
            if name is None:
                found.append(f"{relative}:{number}: includes through a macro ({macro}), which the layering check cannot "
                             "follow; write the file's path")
                continue
            if GENERATED.search(posixpath.basename(name)):
                continue
            targets = tree.resolve(relative, kind, name)
            if targets and not any(t.startswith(a) for t in targets for a in allowed):
                found.append(f"{relative}:{number}: includes \"{name}\" ({targets[0]}); {allowed_text(prefix, allowed)}")
    return found


def dependency_log(build):
    """{object: [dependency paths as Ninja recorded them]} from `ninja -t deps`."""
    result = subprocess.run(["ninja", "-C", str(build), "-t", "deps"], capture_output=True, text=True, check=True)
    log, current = {}, None
    for line in result.stdout.splitlines():
        if line and not line[0].isspace():
            current = line.split(": #deps")[0]
            log[current] = []
        elif line.strip() and current is not None:
            log[current].append(line.strip())
    return log


def compiled_violations(root, build):
    log = dependency_log(build)
    sources = 0
    found = set()
    for obj, deps in log.items():
        if not deps:
            continue
        inside = []
        for dep in deps:
            try:
                relative = pathlib.Path(os.path.normpath(build / dep)).relative_to(root).as_posix()
            except ValueError:
                continue  # a system header
            if not skipped(relative):
                inside.append(relative)
        source = pathlib.Path(os.path.normpath(build / deps[0]))
        if not source.is_relative_to(root) or skipped(source.relative_to(root).as_posix()):
            continue  # compiled from the build tree (moc, resources): its project headers are checked where written
        source = source.relative_to(root).as_posix()
        sources += 1
        prefix, allowed = rule_for(source)
        if prefix is None:
            found.add(f"{source}:1: compiled, but no layering rule covers {source.split('/')[0]}/")
            continue
        if allowed is None:
            continue
        for header in (h for h in inside if h != source):
            if not any(header.startswith(a) for a in allowed):
                found.add(f"{source}:1: compiles with {header} (through its includes); {allowed_text(prefix, allowed)}")
    return sorted(found), sources


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else ".").resolve()
    if not (root / "core").is_dir():
        print(f"{root}: not a CrawlerLab source tree (no core/)", file=sys.stderr)
        return 2
    if len(argv) > 3 and argv[2] == "--compiled":
        build = pathlib.Path(argv[3]).resolve()
        found, sources = compiled_violations(root, build)
        if sources == 0:
            print(f"{build}: Ninja's dependency log names no compiled source of {root}; build it first", file=sys.stderr)
            return 2
        what = f"the headers of {sources} compiled sources follow"
    else:
        found, what = written_violations(root), "every include follows"
    for v in found:
        print(v)
    if found:
        print(f"{len(found)} include(s) break the layering of docs/architecture.md")
        return 1
    print(f"layering: {what} docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
