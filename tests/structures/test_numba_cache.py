"""A numba cache write under aselib.structures.numba_cache.cache_lock waits while another holds the lock (so two
processes saving specialisations of one function keep both entries); the lock ends with its context."""
from __future__ import annotations

import fcntl
import os
import threading

from numba.core.caching import IndexDataCacheFile

from aselib.structures.numba_cache import cache_lock


def test_a_cache_write_waits_for_the_lock(tmp_path):
    lock_file = tmp_path / "cache.lock"
    cache = IndexDataCacheFile(str(tmp_path), "kernel-1.py311", ("stamp", 1))
    plain = IndexDataCacheFile.save
    holder = os.open(lock_file, os.O_RDWR | os.O_CREAT)      # another process's hold of the lock
    with cache_lock(lock_file):
        fcntl.flock(holder, fcntl.LOCK_EX)
        writer = threading.Thread(target=cache.save, args=(("real",), "real code"))
        writer.start()
        writer.join(0.5)
        assert writer.is_alive(), "the cache write did not wait for the lock"
        fcntl.flock(holder, fcntl.LOCK_UN)
        writer.join(10)
        assert not writer.is_alive()
        cache.save(("complex",), "complex code")
        assert cache.load(("real",)) == "real code" and cache.load(("complex",)) == "complex code"
    os.close(holder)
    assert IndexDataCacheFile.save is plain, "the lock outlived its context"
