import ctypes.util
import os
import pathlib
import tempfile

# Headless rendering: MuJoCo picks its GL backend at import, and test modules import mujoco before
# hcm_swim; choose EGL here first, as hcm_swim does (CI installs libEGL: scripts/system-packages.sh).
if "MUJOCO_GL" not in os.environ and ctypes.util.find_library("EGL"):
    os.environ["MUJOCO_GL"] = "egl"

import pytest  # noqa: E402

# Keep the suite's assembled-state cache inside the test session, never the user's.
os.environ.setdefault("HCM_SWIM_CACHE", tempfile.mkdtemp(prefix="hcm-swim-test-cache-"))

REPO = pathlib.Path(__file__).resolve().parent.parent


@pytest.fixture
def repo() -> pathlib.Path:
    return REPO
