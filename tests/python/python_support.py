"""What the Python module's tests share: the femesh executable (the CLI the
module must agree with), the shared data folder, temporary folders.

Each script ends with `python_support.main()`, which reads --femesh and
--data and runs the script's unittest cases. The module itself is found on
PYTHONPATH (build/python, set by ctest).
"""
import argparse
import os
import subprocess
import sys
import tempfile
import unittest

FEMESH = None  # the femesh executable
DATA = None    # ../shared/data


def femesh(*args, check=True, timeout=600):
    """Runs the CLI; with check, a failure fails the test with its stderr."""
    p = subprocess.run([FEMESH, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"femesh {' '.join(map(str, args))} failed: {p.stderr}")
    return p


def cli_error(*args):
    """The one-line message of a CLI run that must fail ("femesh: error: MSG")."""
    p = femesh(*args, check=False)
    assert p.returncode != 0, f"femesh {args} succeeded"
    lines = p.stderr.strip().splitlines()
    prefix = "femesh: error: "
    assert lines and lines[-1].startswith(prefix), p.stderr
    return lines[-1][len(prefix):]


def data(*parts):
    """A shared data file, or skips the test with a message if it is absent."""
    path = os.path.join(DATA, *parts)
    if not os.path.exists(path):
        raise unittest.SkipTest(f"shared data {path} is absent")
    return path


class TempDirCase(unittest.TestCase):
    """A test case with a fresh temporary folder per test (self.dir); the
    current directory is that folder, so relative paths stay inside it."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.cwd = os.getcwd()
        os.chdir(self.dir)

    def tearDown(self):
        os.chdir(self.cwd)
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)


def main():
    global FEMESH, DATA
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", required=True)
    ap.add_argument("--data", required=True)
    args, rest = ap.parse_known_args()
    FEMESH, DATA = os.path.abspath(args.femesh), os.path.abspath(args.data)
    unittest.main(module="__main__", argv=[sys.argv[0], *rest], verbosity=2)
