# Shared fixtures of the Python module's tests. A test that pytest leaves out prints its reason
# after the prefix of docs/reliability.md, so that ctest reports the file as not passed
# (tests/python/CMakeLists.txt).
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FUZZYTRACK_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
DATA_DIR = pathlib.Path(os.environ.get("FUZZYTRACK_DATA_DIR", SOURCE_DIR / "tests" / "data"))


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def data_dir():
    return DATA_DIR


def pytest_runtest_logreport(report):
    if report.skipped:
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        if reason.startswith("Skipped: "):
            reason = reason[len("Skipped: "):]
        print()
        print(f"skipped: {reason} ({report.nodeid})")
