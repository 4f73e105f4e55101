"""pytest set-up for tmprl's Python tests: the module comes from PYTHONPATH (build/python, set by
ctest); the source tree and the tmprl program from the environment ctest gives."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("TMPRL_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
TMPRL = os.environ.get("TMPRL_PROGRAM", str(SOURCE / "build" / "bin" / "tmprl"))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def tmprl_program():
    return TMPRL
