# SPDX-License-Identifier: MIT
import os

import pytest


@pytest.fixture(scope="session")
def src():
    return os.environ.get("LEAPFLAP_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("LEAPFLAP_CLI")
    if not path:
        pytest.fail("LEAPFLAP_CLI (the leapflap binary) is not set; run through ctest")
    return path
