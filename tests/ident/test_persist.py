"""Model directories: save -> load gives the same predictions bit for bit; bad dirs fail clearly."""

import json
import subprocess
import sys

import numpy as np
import pytest

from evtorque.ident.errors import ModelFormatError, NotFittedError
from evtorque.ident.models import ArxModel, NarxModel
from evtorque.ident.persist import FORMAT_VERSION, load_model, save_model


def test_save_load_bit_identical(small_narx, narx_data, tmp_path):
    _, val = narx_data
    prov = {"datasets": [{"name": "narx-train", "content_hash": "abc"}]}
    save_model(small_narx, tmp_path / "m", prov)
    loaded = load_model(tmp_path / "m")
    assert isinstance(loaded, NarxModel)
    np.testing.assert_array_equal(loaded.simulate(val), small_narx.simulate(val))
    np.testing.assert_array_equal(loaded.predict(val, k=3), small_narx.predict(val, k=3))
    assert loaded.orders_ == small_narx.orders_
    as_json = lambda p: json.loads(json.dumps(p))  # noqa: E731  (tuples come back as lists)
    assert as_json(loaded.get_params()) == as_json(small_narx.get_params())
    doc = json.loads((tmp_path / "m" / "model.json").read_text())
    assert doc["provenance"]["datasets"][0]["content_hash"] == "abc"
    assert doc["provenance"]["seed"] == small_narx.seed
    assert doc["provenance"]["software"]["numpy"] == np.__version__
    assert doc["structure"]["n_params"] == small_narx.n_params_


def test_save_replaces_and_leaves_no_temporary(arx_data, tmp_path):
    m1 = ArxModel(na=1, nb=1, nk=1).fit(arx_data)
    m2 = ArxModel(na=2, nb=2, nk=1).fit(arx_data)
    save_model(m1, tmp_path / "m")
    save_model(m2, tmp_path / "m")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m"]
    loaded = load_model(tmp_path / "m")
    np.testing.assert_array_equal(loaded.a_, m2.a_)
    np.testing.assert_array_equal(loaded.simulate(arx_data), m2.simulate(arx_data))


def test_missing_dir_wrong_version_and_tampering(small_narx, tmp_path):
    with pytest.raises(ModelFormatError, match=r"does not exist; expected a directory"):
        load_model(tmp_path / "nope")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ModelFormatError, match=r"no model.json"):
        load_model(tmp_path / "empty")
    save_model(small_narx, tmp_path / "m")
    path = tmp_path / "m" / "model.json"
    doc = json.loads(path.read_text())
    doc["format_version"] = FORMAT_VERSION + 1
    path.write_text(json.dumps(doc))
    with pytest.raises(ModelFormatError, match=rf"format_version {FORMAT_VERSION + 1}; expected "
                                               rf"{FORMAT_VERSION}"):
        load_model(tmp_path / "m")
    save_model(small_narx, tmp_path / "m")
    weights = tmp_path / "m" / "weights.safetensors"
    raw = bytearray(weights.read_bytes())
    raw[-1] ^= 0xFF
    weights.write_bytes(bytes(raw))
    with pytest.raises(ModelFormatError, match=r"sha256 differs"):
        load_model(tmp_path / "m")


def test_unfitted_model_cannot_be_saved(tmp_path):
    with pytest.raises(NotFittedError, match=r"before save_model"):
        save_model(NarxModel(), tmp_path / "m")


def test_inference_needs_no_torch(small_narx, narx_data, tmp_path):
    """Loading and simulating work with torch made unimportable."""
    _, val = narx_data
    save_model(small_narx, tmp_path / "m")
    np.save(tmp_path / "u.npy", val.u)
    np.save(tmp_path / "y.npy", val.y)
    np.save(tmp_path / "expected.npy", small_narx.simulate(val))
    code = f"""
import sys
sys.modules["torch"] = None  # any 'import torch' now raises ImportError
import numpy as np
from evtorque.ident import IdentData, load_model
m = load_model({str(tmp_path / "m")!r})
d = IdentData(np.load({str(tmp_path / "u.npy")!r}), np.load({str(tmp_path / "y.npy")!r}), "v",
              input_names=("u1", "u2"), output_name="y")
assert np.array_equal(m.simulate(d), np.load({str(tmp_path / "expected.npy")!r}))
print("ok")
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"
