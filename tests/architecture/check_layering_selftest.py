#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""check_layering.py on a made-up tree: every include the design forbids is reported, every allowed one is not."""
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
    # forbidden, one per rule
    "core/bad.cpp": '#include "sdk/s.h"\n',
    "sdk/bad.cpp": '#include "app/gui/w.h"\n',
    "plugins/two/bad.cpp": '#include "plugins/one/p.h"\n',
    "app/cli/bad.cpp": '#include "plugins/one/p.h"\n',
    "bench/bad.cpp": '#include "tests/t.h"\n',
    "firmware/app/bad.cpp": '#include "sdk/s.h"\n',
    "robotlink/bad.cpp": '#include "app/gui/w.h"\n',
    "app/gui/world/bad.cpp": '#include "app/gui/run/v.h"\n',
    "app/gui/robot/bad.cpp": '#include "app/gui/reports/e.h"\n',
}
for name, text in FILES.items():
    path = work / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
result = subprocess.run([sys.executable, checker, str(work)], capture_output=True, text=True)
reported = {line.split(":")[0] for line in result.stdout.splitlines() if ": includes " in line}
expected = {name for name in FILES if "bad" in name}
ok = result.returncode == 1 and reported == expected
if not ok:
    print(f"exit {result.returncode}; reported {sorted(reported)}; expected {sorted(expected)}")
    print(result.stdout)
sys.exit(0 if ok else 1)
