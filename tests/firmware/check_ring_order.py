#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""Checks in the firmware images' code that every UART ring keeps its stores in order.

firmware/hal/byte_ring.h publishes an element by storing it before the index the
other side reads: push() stores the element (an indirect `st`/`std`) before the
`sts` to head, pop() loads it (`ld`/`ldd`) before the `sts` to tail. This reads
`avr-objdump -d` of each image and, for every ring (a `...Ring` object of a power
of two plus two bytes, head and tail after the elements), finds each index store
and the access that must come between the index's load and that store, in the
same function. Every ring must show at least one push and one pop, so the check
cannot pass by finding nothing.

usage: check_ring_order.py AVR_NM AVR_OBJDUMP IMAGE.elf...
"""
import re
import subprocess
import sys

RAM_OFFSET = 0x800000  # avr-nm gives data addresses in the 0x800000 space, lds/sts operands without it
FUNCTION = re.compile(r"^([0-9a-f]+) <(.+)>:$")
INSTRUCTION = re.compile(r"^\s*[0-9a-f]+:\t(?:[0-9a-f]{2} )+\s*\t(\w+)\s*(.*?)(?:\s*;.*)?$")


def rings(nm, elf):
    """{name: (head address, tail address)} of the image's rings."""
    out = subprocess.run([nm, "-C", "-S", elf], check=True, capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        parts = line.split(None, 3)
        if len(parts) != 4 or not parts[3].endswith("Ring"):
            continue
        address, size = int(parts[0], 16) - RAM_OFFSET, int(parts[1], 16)
        elements = size - 2
        if elements < 2 or elements & (elements - 1):
            continue
        found["%s@0x%x" % (parts[3], address)] = (address + elements, address + elements + 1)
    return found


def functions(objdump, elf):
    """[(function name, [(mnemonic, operands)])] of the image's code."""
    out = subprocess.run([objdump, "-d", "-C", elf], check=True, capture_output=True, text=True).stdout
    result = []
    for line in out.splitlines():
        m = FUNCTION.match(line)
        if m:
            result.append((m.group(2), []))
            continue
        m = INSTRUCTION.match(line)
        if m and result:
            result[-1][1].append((m.group(1), m.group(2)))
    return result


def direct_address(mnemonic, operands):
    """The data address of an lds or sts, else None."""
    if mnemonic == "lds":
        return int(operands.split(",")[1].strip(), 0)
    if mnemonic == "sts":
        return int(operands.split(",")[0].strip(), 0)
    return None


def check(nm, objdump, elf):
    problems = []
    image_rings = rings(nm, elf)
    if not image_rings:
        return ["%s: no ring found (a ...Ring object of 2^n + 2 bytes)" % elf]
    code = functions(objdump, elf)
    for ring, (head, tail) in sorted(image_rings.items()):
        counts = {"push": 0, "pop": 0}
        for function, instructions in code:
            last_load = {head: None, tail: None}
            for at, (mnemonic, operands) in enumerate(instructions):
                address = direct_address(mnemonic, operands)
                if address not in (head, tail):
                    continue
                if mnemonic == "lds":
                    last_load[address] = at
                    continue
                kind, accesses = ("push", ("st", "std")) if address == head else ("pop", ("ld", "ldd"))
                start = last_load[address]
                if start is None:
                    problems.append("%s: %s in %s stores its index without loading it first" % (elf, ring, function))
                    continue
                if not any(m in accesses for m, _ in instructions[start + 1:at]):
                    problems.append("%s: %s in %s: the %s's index store at instruction %d is not preceded by the "
                                    "element's %s" % (elf, ring, function, kind, at, "/".join(accesses)))
                counts[kind] += 1
        for kind, n in counts.items():
            if n == 0:
                problems.append("%s: %s: no %s found in the code" % (elf, ring, kind))
        print("%s: %s: %d push and %d pop sites" % (elf, ring, counts["push"], counts["pop"]))
    return problems


def main(argv):
    if len(argv) < 4:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    nm, objdump, images = argv[1], argv[2], argv[3:]
    problems = []
    for elf in images:
        problems += check(nm, objdump, elf)
    for p in problems:
        print("FAIL " + p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
