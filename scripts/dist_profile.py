"""Which cargo profile built the FMUs under dist/: `cargo xtask dist` names it in `dist/BUILD_PROFILE`. The
benchmark scripts call `require_optimised` first, because the README's test command packages its dev-profile build
(debug assertions, no optimisation) into the same folder, and timing those FMUs would give figures that mean nothing.
"""

import pathlib

OPTIMISED = ("release", "bench")


def profile(dist: pathlib.Path):
    """The profile named in `dist/BUILD_PROFILE`, or None if the file is missing."""
    marker = dist / "BUILD_PROFILE"
    return marker.read_text().strip() if marker.exists() else None


def require_optimised(dist: pathlib.Path) -> None:
    """Exit with a message unless the FMUs under `dist` come from an optimised build."""
    built = profile(dist)
    if built not in OPTIMISED:
        what = f"the '{built}' profile" if built else "an unknown profile (no BUILD_PROFILE)"
        raise SystemExit(
            f"{dist} holds FMUs built in {what}, not in {' or '.join(OPTIMISED)}: "
            "run `cargo xtask dist` to package the release build before benchmarking"
        )
