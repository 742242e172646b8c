"""Model caches are pickles signed with this user's key: a file planted in the cache directory is
never unpickled, so it cannot run code (issue 18)."""
import pickle
import stat

import pytest

from grounding import store
from grounding.object_index import ObjectIndex, object_index
from nlu import model as nlu_model


class _Payload:
    """Unpickling this creates a file: the proof that a pickle ran code."""

    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (open, (str(self.marker), "w"))


@pytest.fixture
def own_key(tmp_path, monkeypatch):
    """A key of the test's own, so nothing is signed with the user's."""
    monkeypatch.setenv("HANDOVER_CONFIG", str(tmp_path / "config"))
    return tmp_path / "config" / "cache.key"


def test_a_sealed_model_round_trips_and_the_key_is_private(tmp_path, monkeypatch):
    index = object_index()  # read with the user's key; sealed below with the test's own
    monkeypatch.setenv("HANDOVER_CONFIG", str(tmp_path / "config"))
    own_key = tmp_path / "config" / "cache.key"
    blob = store.seal(index)
    assert store.unseal(blob, ObjectIndex).names == index.names
    assert store.unseal(blob, nlu_model.NluModel) is None  # signed, but not what was asked for
    assert stat.S_IMODE(own_key.stat().st_mode) == 0o600


def test_a_planted_pickle_never_runs(own_key, tmp_path):
    marker = tmp_path / "ran"
    planted = pickle.dumps(_Payload(marker))
    assert store.unseal(planted, object) is None
    assert store.unseal(store.SEAL + b"\0" * 32 + planted, object) is None  # a forged seal
    path = tmp_path / "nlu-model.pkl"
    path.write_bytes(planted)
    assert nlu_model._read(path) is None
    assert not marker.exists()


def test_one_flipped_byte_or_another_users_key_is_refused(own_key, tmp_path, monkeypatch):
    blob = bytearray(store.seal({"weights": [1.0, 2.0]}))
    assert store.unseal(bytes(blob), dict) == {"weights": [1.0, 2.0]}
    blob[-3] ^= 1
    assert store.unseal(bytes(blob), dict) is None
    sealed = store.seal([1, 2, 3])
    monkeypatch.setenv("HANDOVER_CONFIG", str(tmp_path / "someone-else"))
    assert store.unseal(sealed, list) is None


def test_a_cut_key_file_is_replaced(own_key):
    store.seal(1)
    own_key.write_bytes(b"short")
    blob = store.seal(1)
    assert len(own_key.read_bytes()) == store.KEY_BYTES and store.unseal(blob, int) == 1
