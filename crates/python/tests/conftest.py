"""Shared helpers: the repository root and the `mrdamp` binary to compare against."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def cli_path() -> pathlib.Path:
    """The CLI binary: $MRDAMP_CLI, else target/debug/mrdamp of the repository."""
    if "MRDAMP_CLI" in os.environ:
        return pathlib.Path(os.environ["MRDAMP_CLI"])
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "debug" / "mrdamp"


@pytest.fixture(scope="session")
def cli():
    """Runs `mrdamp ARGS…` and returns (exit code, stdout, stderr). Skips only when
    MRDAMP_CLI is unset and no binary was built (.ci/run sets it, so CI never skips)."""
    path = cli_path()
    if not path.exists():
        if "MRDAMP_CLI" in os.environ:
            pytest.fail(f"MRDAMP_CLI = {path}: no such binary")
        pytest.skip(f"no CLI binary at {path} (cargo build -p mrdamp-cli, or set MRDAMP_CLI)")

    def run(*args):
        p = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """`mrdamp ARGS… --format json` parsed; fails on a non-zero exit."""

    def run(*args):
        code, out, err = cli(*args, "--format", "json")
        assert code == 0, err
        return json.loads(out)

    return run
