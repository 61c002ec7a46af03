#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""check_layering.py on made-up trees: every include the design forbids is reported, every allowed one is not,
both as written and as a Ninja build compiled them."""
import pathlib
import shutil
import subprocess
import sys

checker, work = sys.argv[1], pathlib.Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
FILES = {
    # allowed
    "core/a.h": '#include "core/b.h"\n#include <stdint.h>\n',
    "sdk/s.cpp": '#include "core/a.h"\n#include "sdk/t.h"\n#include "s.moc"\n',
    "plugins/one/p.cpp": '#include "plugins/one/p.h"\n#include "sdk/s.h"\n#include "robotlink/l.h"\n#include "local.h"\n',
    "app/gui/w.cpp": '#include "app/charts/c.h"\n#include "robotlink/l.h"\n',
    "app/gui/run/v.cpp": '#include "app/gui/world/d.h"\n#include "app/gui/run/v.h"\n#include "app/charts/c.h"\n',
    "app/gui/window/m.cpp": '#include "app/gui/reports/e.h"\n#include "app/gui/robot/r.h"\n',
    "tests/t.cpp": '#include "plugins/one/p.h"\n#include "app/gui/w.h"\n',
    "bench/b.cpp": '#include "plugins/one/p.h"\n',
    "python/bindings/m.cpp": '#include "sdk/s.h"\n#include "robotlink/l.h"\n#include "python/bindings/b.h"\n',
    # forbidden, one per rule
    "core/bad.cpp": '#include "sdk/s.h"\n',
    "sdk/bad.cpp": '#include "app/gui/w.h"\n',
    "plugins/two/bad.cpp": '#include "plugins/one/p.h"\n',
    "app/cli/bad.cpp": '#include "plugins/one/p.h"\n',
    "bench/bad.cpp": '#include "tests/t.h"\n',
    "firmware/app/bad.cpp": '#include "sdk/s.h"\n',
    "robotlink/bad.cpp": '#include "app/gui/w.h"\n',
    "python/bindings/bad.cpp": '#include "plugins/one/p.h"\n',
    "python/bindings/bad_app.cpp": '#include "app/cli/c.h"\n',
    "sdk/bad_python.cpp": '#include "python/bindings/b.h"\n',
    "app/gui/world/bad.cpp": '#include "app/gui/run/v.h"\n',
    "app/gui/robot/bad.cpp": '#include "app/gui/reports/e.h"\n',
    # forbidden, written so that a line-by-line pattern would miss them
    "app/cli/bad_angle.cpp": '#include <plugins/one/p.h>\n',
    "app/cli/bad_dotdot.cpp": '#include "sdk/../plugins/one/p.h"\n',
    "app/cli/bad_nospace.cpp": '#include"plugins/one/p.h"\n',
    "app/cli/bad_digraph.cpp": '%:include "plugins/one/p.h"\n',
    "app/cli/bad_comment.cpp": '#/**/include /* x */ "plugins/one/p.h"\n/* a\n */ #include "plugins/one/p.h"\n',
    "app/cli/bad_macro.cpp": '#define P "plugins/one/p.h"\n#include P\n',
    "app/cli/bad_next.cpp": '#include_next "plugins/one/p.h"\n',
    "app/cli/bad_bom.cpp": '\ufeff#include "plugins/one/p.h"\n',
    "app/cli/bad_continued.cpp": '#include \\\n "plugins/one/p.h"\n',
    "app/cli/bad_suffix.inl": '#include "plugins/one/p.h"\n',
    "app/cli/bad_bare.cpp": '#include "only_in_two.h"\n',
    "plugins/two/only_in_two.h": '',
    "newfolder/bad.cpp": '#include "core/a.h"\n',
    # allowed: look like includes but are not
    "app/cli/fine.cpp": '// #include "plugins/one/p.h"\n/*\n#include "plugins/one/p.h"\n*/\n'
                        'const char* s = "#include \\"plugins/one/p.h\\"";\n#include "fine.h"\n',
}
for name, text in FILES.items():
    path = work / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
for header in ["core/b.h", "sdk/s.h", "sdk/t.h", "plugins/one/p.h", "plugins/one/local.h", "robotlink/l.h",
               "app/charts/c.h", "app/gui/w.h", "app/gui/world/d.h", "app/gui/run/v.h", "app/gui/reports/e.h",
               "app/gui/robot/r.h", "tests/t.h", "app/cli/fine.h", "app/cli/c.h", "python/bindings/b.h"]:
    (work / header).parent.mkdir(parents=True, exist_ok=True)
    (work / header).touch()
result = subprocess.run([sys.executable, checker, str(work)], capture_output=True, text=True)
reported = {line.split(":")[0] for line in result.stdout.splitlines() if ": includes " in line}
expected = {name for name in FILES if "bad" in name}
ok = result.returncode == 1 and reported == expected
if not ok:
    print(f"written: exit {result.returncode}; reported {sorted(reported)}; expected {sorted(expected)}")
    print(result.stdout)

# The compiled check on a real Ninja build of a second made-up tree: what a macro or another header brings in is
# found in the dependency log; a clean source is not reported.
tree = work / "compiled"
SOURCES = {
    "app/cli/macro.c": '#define P "plugins/one/p.h"\n#include P\n',
    "app/cli/through.c": '#include "sdk/leaky.h"\n',
    "app/cli/clean.c": '#include "sdk/s.h"\n',
}
for name, text in {**SOURCES, "core/c.h": "", "sdk/s.h": '#include "core/c.h"\n',
                   "sdk/leaky.h": '#include "plugins/one/p.h"\n', "plugins/one/p.h": ""}.items():
    (tree / name).parent.mkdir(parents=True, exist_ok=True)
    (tree / name).write_text(text)
(tree / "build").mkdir()
(tree / "build" / "build.ninja").write_text(
    "rule cc\n  command = cc -MD -MF $out.d -I.. -c $in -o $out\n  depfile = $out.d\n  deps = gcc\n"
    + "".join(f"build {pathlib.Path(n).stem}.o: cc ../{n}\n" for n in SOURCES))
subprocess.run(["ninja", "-C", str(tree / "build")], check=True, capture_output=True)
result = subprocess.run([sys.executable, checker, str(tree), "--compiled", str(tree / "build")], capture_output=True,
                        text=True)
reported = {line.split(":")[0] for line in result.stdout.splitlines() if " compiles with " in line}
expected = {"app/cli/macro.c", "app/cli/through.c"}
if result.returncode != 1 or reported != expected:
    ok = False
    print(f"compiled: exit {result.returncode}; reported {sorted(reported)}; expected {sorted(expected)}")
    print(result.stdout, result.stderr)
sys.exit(0 if ok else 1)
