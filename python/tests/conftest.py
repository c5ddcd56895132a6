"""Shared fixtures: where the sources and the certimesh binary are (CTest sets them)."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("CERTIMESH_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir() -> pathlib.Path:
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("CERTIMESH_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("the certimesh binary is not known (CERTIMESH_CLI: CTest sets it)")
    return path
