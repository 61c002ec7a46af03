# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: CrawlerLab developers
"""A Python agent learning on threads that Python started: the plugin must leave the thread states of Python's
own threads to Python. Each case runs in a process of its own, since the failure is an abort when a thread ends."""
import subprocess
import sys
import textwrap

from conftest import TEMPLATE


def run_python(code):
    """`code` in a fresh Python process: (exit code, stdout, stderr)."""
    result = subprocess.run([sys.executable, "-X", "faulthandler", "-c", textwrap.dedent(code)],
                            capture_output=True, text=True, timeout=300)
    return result.returncode, result.stdout, result.stderr


def test_learning_on_threads_that_start_and_end_one_after_another():
    code, out, err = run_python(f"""
        import crawlerlab, threading
        steps = []
        def job():
            steps.append(crawlerlab.learn("preset:cliff", {str(TEMPLATE)!r}, steps=200).steps)
        for _ in range(4):
            thread = threading.Thread(target=job)
            thread.start()
            thread.join()
        print(steps)
        """)
    assert (code, out.strip()) == (0, "[200, 200, 200, 200]"), err


def test_learning_on_a_thread_pool_equals_learning_on_the_main_thread():
    code, out, err = run_python(f"""
        import crawlerlab
        from concurrent.futures import ThreadPoolExecutor
        def job(seed):
            return crawlerlab.learn("preset:cliff", {str(TEMPLATE)!r}, steps=300, seed=seed).json
        with ThreadPoolExecutor(2) as pool:
            pooled = list(pool.map(job, range(4)))
        print(pooled == [job(seed) for seed in range(4)])
        """)
    assert (code, out.strip()) == (0, "True"), err
