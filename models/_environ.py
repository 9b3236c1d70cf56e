"""Importing a project package leaves ``os.environ`` as it found it.

Some dependencies set variables when they are imported (threadpoolctl sets
``KMP_DUPLICATE_LIB_OK``, gymnasium ``PYGAME_HIDE_SUPPORT_PROMPT``); a library must not make
such choices for the whole process, so the packages' ``__init__`` import them inside
:func:`unchanged_environ`, which puts every variable back on exit."""

from __future__ import annotations

import contextlib
import os


@contextlib.contextmanager
def unchanged_environ():
    """Restore ``os.environ`` (added, removed and changed keys) when the block ends."""
    saved = dict(os.environ)
    try:
        yield
    finally:
        for k in set(os.environ) - set(saved):
            del os.environ[k]
        for k, v in saved.items():
            if os.environ.get(k) != v:
                os.environ[k] = v
