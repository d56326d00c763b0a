import os
import pathlib
import tempfile

import pytest

# Keep the suite's assembled-state cache inside the test session, never the user's.
os.environ.setdefault("HCM_SWIM_CACHE", tempfile.mkdtemp(prefix="hcm-swim-test-cache-"))

REPO = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture
def repo() -> pathlib.Path:
    return REPO
