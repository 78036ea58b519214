"""numba's on-disk cache shared by processes that compile at the same time (the set-up step's kernel compilation).

numba keeps, per compiled function, an index file of its cached specialisations beside the source
(``__pycache__/<module>.<function>-<line>.py311.nbi``) and one data file per specialisation. Saving one is a
read-modify-write of the index (read it, add the new key under the first free data-file number, write it back):
two processes saving specialisations of the same function at the same time can each write an index without the
other's entry, or the same data-file number for different specialisations. :func:`cache_lock` makes every cache
read and write of this process exclusive against the other processes holding it (an ``flock`` on one lock file),
so that the set-up step can compile the real and the complex specialisations in two processes.
"""
from __future__ import annotations

import contextlib
import fcntl
import os
from pathlib import Path

#: the lock file (in the package's __pycache__, beside the kernels' caches; created on first use)
LOCK_FILE = Path(__file__).resolve().parent / "__pycache__" / "numba-cache.lock"


@contextlib.contextmanager
def cache_lock(lock_file: Path = LOCK_FILE):
    """While in the context, numba's cache index and data files are read and written under an exclusive lock.

    Parameters
    ----------
    lock_file : pathlib.Path, optional
        The lock file the cooperating processes share.

    Yields
    ------
    None
    """
    from numba.core.caching import IndexDataCacheFile

    lock_file = Path(lock_file)
    lock_file.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(lock_file, os.O_RDWR | os.O_CREAT, 0o644)
    plain_save, plain_load = IndexDataCacheFile.save, IndexDataCacheFile.load

    def locked(method):
        def call(self, *args, **kwargs):
            fcntl.flock(fd, fcntl.LOCK_EX)
            try:
                return method(self, *args, **kwargs)
            finally:
                fcntl.flock(fd, fcntl.LOCK_UN)
        return call

    IndexDataCacheFile.save, IndexDataCacheFile.load = locked(plain_save), locked(plain_load)
    try:
        yield
    finally:
        IndexDataCacheFile.save, IndexDataCacheFile.load = plain_save, plain_load
        os.close(fd)
