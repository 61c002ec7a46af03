# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""What the crawlerlab module's tests share: the built CLI, the test agents, and a virtual crawler to drive.

ctest runs each test_*.py with PYTHONPATH=build/python and CRAWLERLAB_BINARY_DIR / CRAWLERLAB_SOURCE_DIR set
(tests/python/CMakeLists.txt).
"""
import json
import os
import pathlib
import subprocess
import tempfile
import time

import pytest

BINARY_DIR = pathlib.Path(os.environ["CRAWLERLAB_BINARY_DIR"])
SOURCE_DIR = pathlib.Path(os.environ["CRAWLERLAB_SOURCE_DIR"])
CLI = BINARY_DIR / "bin" / "crawlerlab-cli"
VCRAWLER = BINARY_DIR / "bin" / "crawlerlab-vcrawler"
AGENTS = SOURCE_DIR / "tests" / "python" / "agents"
TEMPLATE = SOURCE_DIR / "templates" / "python-agent" / "q_learning_agent.py"


def run_cli(*args):
    """crawlerlab-cli with `args`: (exit code, stdout, stderr); English messages whatever the machine's locale."""
    result = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, timeout=300,
                            env={**os.environ, "LANGUAGE": "en"})
    return result.returncode, result.stdout, result.stderr


def cli_json(*args):
    code, out, err = run_cli(*args, "--json")
    assert code in (0, 3), err
    return json.loads(out)


@pytest.fixture(scope="module")
def virtual_crawler():
    """crawlerlab-vcrawler at full speed on a pseudo-terminal; yields its port, once it answers Hello."""
    if not VCRAWLER.exists():
        pytest.fail(f"{VCRAWLER} is not built (CRAWLERLAB_BUILD_FIRMWARE=ON builds it)")
    folder = tempfile.TemporaryDirectory()
    port = pathlib.Path(folder.name) / "crawler0"
    process = subprocess.Popen([str(VCRAWLER), "--pty", str(port), "--speed", "max"], stdout=subprocess.DEVNULL)
    try:
        for _ in range(400):
            if port.exists():
                break
            time.sleep(0.05)
        # Ready when the firmware answers, not after a fixed sleep.
        for _ in range(50):
            if run_cli("robot", "--port", port, "hello")[0] == 0:
                break
            time.sleep(0.1)
        else:
            pytest.fail("the virtual crawler did not answer Hello")
        yield str(port)
    finally:
        process.kill()
        process.wait(timeout=10)
        folder.cleanup()
