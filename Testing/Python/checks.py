"""Helpers shared by the Python tests: checks that are counted, not raised, so one run reports
every failure."""
import os
import sys

DATA = os.environ.get("PARTAWARE_DATA_DIR",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data"))
failures = []


def check(condition, message):
    """Records a failed check (and prints it)."""
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def finish():
    """Ends the test: exit status 1 when a check failed."""
    print("%d failed checks" % len(failures))
    sys.exit(1 if failures else 0)
