"""What the command-line tests share: the femesh binary and the shared data
folder given on their command line, running femesh, reading a file's bytes.

Each test script ends with `cli_support.main(globals())`, which reads
--femesh and --data, sets the script's FEMESH and DATA, and runs its tests.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import SANITIZED  # noqa: E402,F401  (re-exported for the CLI tests)

FEMESH = None  # the femesh executable
DATA = None    # ../shared/data


def femesh(*args, check=False, timeout=600):
    """Runs femesh with these arguments; with check, a failure fails the test."""
    p = subprocess.run([FEMESH, *map(str, args)], capture_output=True, text=True,
                       timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"femesh {args} failed: {p.stderr}")
    return p


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


class TempDirCase(unittest.TestCase):
    """A test case with a fresh temporary folder per test (self.dir)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name):
        return os.path.join(self.dir, name)

    def run_ok(self, *args):
        """Runs femesh and fails the test, with its stderr, unless it succeeds."""
        p = femesh(*args)
        self.assertEqual(p.returncode, 0, f"{args}: {p.stderr}")
        return p


def main(test_globals, verbosity=2):
    global FEMESH, DATA
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", required=True)
    ap.add_argument("--data", required=True)
    args, rest = ap.parse_known_args()
    FEMESH, DATA = args.femesh, args.data
    test_globals["FEMESH"], test_globals["DATA"] = FEMESH, DATA
    unittest.main(argv=[sys.argv[0], *rest], verbosity=verbosity)
