"""Shared fixtures of the Python tests: the modules (PYTHONPATH=<build>/python) and paths from CTest."""
import importlib
import os
import pathlib
import tomllib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DERIVE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[3]))
MODELS = sorted(p.stem for p in (SOURCE_DIR / "derive" / "models").glob("*.toml"))


@pytest.fixture(params=MODELS)
def model(request):
    """Each module built from derive/models, with its model file parsed independently (tomllib)."""
    module = importlib.import_module(request.param)
    with open(SOURCE_DIR / "derive" / "models" / f"{request.param}.toml", "rb") as f:
        module.model_file = tomllib.load(f)
    return module


@pytest.fixture
def furuta():
    return importlib.import_module("furuta_paper")
