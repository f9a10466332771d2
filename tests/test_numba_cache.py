"""The guard that clears stale Numba caches when any package source changes (numba_cache)."""
from __future__ import annotations

from discon_py.discon import numba_cache


def _fake_package(tmp_path):
    pkg = tmp_path / "pkg"
    (pkg / "__pycache__").mkdir(parents=True)
    (pkg / "law.py").write_text("X = 1\n")
    (pkg / "record.py").write_text("P = 2\n")
    return pkg


def _cache_files(pkg):
    for name in ("law.step-10.py311.nbi", "law.step-10.py311.1.nbc", "other.cpython-311.pyc"):
        (pkg / "__pycache__" / name).write_text("x")


def test_caches_are_cleared_when_any_source_changes(tmp_path, monkeypatch):
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    pkg = _fake_package(tmp_path)
    _cache_files(pkg)
    assert numba_cache.ensure_fresh(pkg) is True  # no stamp yet: clear
    left = sorted(p.name for p in (pkg / "__pycache__").iterdir())
    assert left == ["discon_py.sources.sha1", "other.cpython-311.pyc"]
    _cache_files(pkg)
    assert numba_cache.ensure_fresh(pkg) is False  # unchanged sources: caches kept
    assert (pkg / "__pycache__" / "law.step-10.py311.nbi").exists()
    (pkg / "record.py").write_text("P = 3\n")  # a constant the cached law froze
    assert numba_cache.ensure_fresh(pkg) is True
    assert not (pkg / "__pycache__" / "law.step-10.py311.nbi").exists()
    assert not (pkg / "__pycache__" / "law.step-10.py311.1.nbc").exists()


def test_source_hash_tracks_content_and_names(tmp_path):
    pkg = _fake_package(tmp_path)
    h0 = numba_cache.source_hash(pkg)
    (pkg / "law.py").write_text("X = 1\n")
    assert numba_cache.source_hash(pkg) == h0
    (pkg / "new.py").write_text("")
    assert numba_cache.source_hash(pkg) != h0
