"""Shared fixtures of the Python tests (scripts/test_python.sh runs them).

SKYHERD_BUILD_DIR names the build tree (default: build/ at the repository
root); its python/ folder must be on sys.path (the script sets PYTHONPATH)."""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("SKYHERD_BUILD_DIR", REPO / "build")).resolve()
CONTROLLERS = pathlib.Path(__file__).resolve().parent / "controllers"
PAPER = REPO / "scenarios" / "paper_dispersed.yaml"
PORT = REPO / "examples" / "python" / "centroid_port.py"


@pytest.fixture(scope="session")
def skyherd_bin():
    exe = BUILD / "skyherd"
    if not exe.exists():
        pytest.fail(f"{exe} is missing: build first (cmake --build build)")
    return exe


def run_cli(exe, *args, cwd=None):
    """Runs the skyherd executable; returns the CompletedProcess (text)."""
    return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, cwd=cwd)


def python_navigator(module, cls, **params):
    """--set overrides that make the navigator a python one."""
    sets = ["navigator.type=python", f"navigator.python.module={module}", f"navigator.python.class={cls}"]
    for k, v in params.items():
        sets.append(f"navigator.python.params.{k}={v}")
    return sets


def set_args(sets):
    out = []
    for s in sets:
        out += ["--set", s]
    return out


def one_sheep_text():
    """The paper scenario's YAML with one sheep at [0, 0, 30] (explicit
    placement: the clusters' keys are refused once the type is explicit)."""
    text = PAPER.read_text()
    start, end = text.index("  placement:\n"), text.index("\n\nnavigator:")
    return text[:start] + "  placement:\n    type: explicit\n    positions: [[0, 0, 30]]\n" + text[end + 1:]
