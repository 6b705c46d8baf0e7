"""Shared fixtures: the repository, the CLI binary (the independent reference the
Python results must equal), the golden thesis inputs."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
GOLDEN = ROOT / "crates" / "airspring" / "tests" / "data" / "golden"


@pytest.fixture(scope="session")
def cli() -> pathlib.Path:
    """The `airspring` binary: $AIRSPRING_BIN, else target/release/airspring (built if missing)."""
    env = os.environ.get("AIRSPRING_BIN")
    path = pathlib.Path(env) if env else ROOT / "target" / "release" / "airspring"
    if not path.exists():
        subprocess.run(["cargo", "build", "--release", "-p", "airspring-cli"], cwd=ROOT, check=True)
    return path


def run_cli(cli: pathlib.Path, *args: str, cwd: pathlib.Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(cli), *map(str, args)], cwd=cwd, capture_output=True, text=True, check=True)


def cli_json(cli: pathlib.Path, *args: str) -> dict:
    return json.loads(run_cli(cli, "simulate", *args, "--json").stdout)
