#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Fails when a translatable text of the sources is missing from a .ts file or not translated there.

lupdate runs on a copy of the .ts (the original stays as it is): a text the sources have and the .ts has not
comes back as a new, unfinished message. Every message must then be finished and non-empty, and keep the
source's placeholders (%1, %n) and, where the source has one, a keyboard accelerator (&)."""
import argparse
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

PLACEHOLDER = re.compile(r"%(?:\d+|n)")


def accelerator(text):
    # "&&" is a literal ampersand, "&x" marks x.
    return re.search(r"&(?!&)\S", text.replace("&&", "")) is not None


def problems(ts_path):
    found = []
    for context in ET.parse(ts_path).getroot().iter("context"):
        name = context.findtext("name")
        for message in context.iter("message"):
            source = message.findtext("source") or ""
            translation = message.find("translation")
            where = f"{name}: {source!r}"
            kind = translation.get("type")
            if kind == "unfinished":
                found.append(f"{where} is not translated (new or unfinished)")
                continue
            if kind in ("vanished", "obsolete"):
                continue
            texts = [f.text or "" for f in translation.iter("numerusform")] or [translation.text or ""]
            for text in texts:
                if not text.strip() and source.strip():
                    found.append(f"{where} has an empty translation")
                elif sorted(set(PLACEHOLDER.findall(text))) != sorted(set(PLACEHOLDER.findall(source))):
                    found.append(f"{where}: the translation {text!r} changes the placeholders")
                elif accelerator(source) and not accelerator(text):
                    found.append(f"{where}: the translation {text!r} lost the & accelerator")
    return found


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--lupdate", required=True)
    parser.add_argument("--ts", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("lupdate_args", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    copy = Path(args.work) / Path(args.ts).name
    shutil.copyfile(args.ts, copy)
    lupdate_args = [a for a in args.lupdate_args if a != "--"]
    run = subprocess.run([args.lupdate, *lupdate_args, "-ts", str(copy)], capture_output=True, text=True)
    print(run.stdout.strip())
    if run.returncode != 0:
        print(run.stderr, file=sys.stderr)
        print(f"lupdate failed with exit code {run.returncode}", file=sys.stderr)
        return 1
    found = problems(copy)
    for line in found:
        print(f"{args.ts}: {line}", file=sys.stderr)
    if found:
        print(f"{len(found)} problem(s); run `cmake --build build --target crawlerlab_lupdate` and translate "
              f"the new texts (docs/user-guide.md, \"Translating CrawlerLab\")", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
