"""The benchmark scripts' guard against timing the dev-profile FMUs the test command packages into dist/
(`scripts/dist_profile.py`)."""

import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "scripts"))
from dist_profile import profile, require_optimised  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_a_release_package_passes(tmp_path):
    (tmp_path / "BUILD_PROFILE").write_text("release\n")
    assert profile(tmp_path) == "release"
    require_optimised(tmp_path)


@pytest.mark.parametrize("content", ["dev\n", None])
def test_a_dev_or_unnamed_package_is_refused_with_the_fix(tmp_path, content):
    if content is not None:
        (tmp_path / "BUILD_PROFILE").write_text(content)
    with pytest.raises(SystemExit) as refused:
        require_optimised(tmp_path)
    message = str(refused.value)
    assert "cargo xtask dist" in message
    assert ("'dev' profile" if content else "no BUILD_PROFILE") in message


def test_the_packaging_names_its_profile():
    """The test command packages the dev build just before these tests run, and says so."""
    assert profile(ROOT / "dist") is not None
