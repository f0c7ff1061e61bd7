"""Reading the files a model names: inside an allowed folder, regular, bounded, never echoed.

A model file may name other files (a tabulated bearing's ``file = "table.csv"``). Whoever
wrote the model file chose those paths, not necessarily whoever runs it, so every such path
must resolve (symbolic links followed) inside the model file's folder, or inside one of the
folders listed in the environment variable ``RITZEDU_FILE_ROOTS`` (separated by
``os.pathsep``); a model built in Python (no model file) reads from the working directory.
Only regular files are read (a FIFO, ``/dev/stdin`` or ``/dev/zero`` would hang or never
end), and only up to a stated size, checked before reading; the size of what is read is
bounded too, in case the file grows meanwhile. Error messages name the path, never its content.

:func:`root` is the folder that relative paths are read from and must stay inside; the model
loader sets it (:func:`reading_from`) while it builds a model from a file.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
import stat
from pathlib import Path

from .errors import ModelFileError

__all__ = ["read_bounded", "resolve_inside", "reading_from", "root", "TABLE_FILE_BYTES", "ROOTS_VARIABLE"]

#: largest table file (bytes): a table of a thousand speeds is under 200 kB
TABLE_FILE_BYTES = 10_000_000
#: the environment variable listing further folders that model files may read from
ROOTS_VARIABLE = "RITZEDU_FILE_ROOTS"

_root = contextvars.ContextVar("ritzedu_file_root", default=None)


def root() -> Path:
    """The folder relative paths are read from: the model file's folder while it loads, else the
    working directory."""
    folder = _root.get()
    return Path(folder) if folder is not None else Path.cwd()


@contextlib.contextmanager
def reading_from(folder):
    """Within this block, :func:`root` is ``folder`` (``None``: the working directory)."""
    token = _root.set(None if folder is None else str(folder))
    try:
        yield
    finally:
        _root.reset(token)


def _allowed() -> list[Path]:
    folders = [root()] + [Path(p) for p in os.environ.get(ROOTS_VARIABLE, "").split(os.pathsep) if p.strip()]
    return [Path(os.path.realpath(f)) for f in folders]


def resolve_inside(path, what: str) -> Path:
    """The real path of ``path`` (relative to :func:`root`), if it lies inside an allowed folder;
    else a :class:`~ritzedu.errors.ModelFileError` naming ``what`` and the folders allowed."""
    text = str(path)
    if not text.strip():
        raise ModelFileError(f"{what} = '': expected the path of a file in the model's folder")
    if "\x00" in text:
        raise ModelFileError(f"{what}: a path with a NUL character; expected the path of a file in the "
                             "model's folder")
    try:
        real = Path(os.path.realpath(root() / text))
    except (OSError, ValueError) as exc:
        raise ModelFileError(f"{what} = {text!r}: not a usable path ({exc})") from None
    allowed = _allowed()
    if not any(real == folder or folder in real.parents for folder in allowed):
        raise ModelFileError(f"{what} = {text!r}: outside the model's folder {str(allowed[0])!r}; a model may "
                             "read only files in its own folder (put the file there and give its name, "
                             f"or list further folders in the environment variable {ROOTS_VARIABLE})")
    return real


def read_bounded(path, limit: int, what: str) -> bytes:
    """The bytes of the regular file ``path``, at most ``limit`` of them, else a
    :class:`~ritzedu.errors.ModelFileError` naming ``what`` (e.g. ``"model file 'x.toml'"``):
    a missing or unreadable file, a directory, a device or FIFO, a file beyond ``limit``.
    Opened without blocking, so that a FIFO is refused rather than waited on."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        fd = os.open(path, flags)
    except FileNotFoundError:
        raise ModelFileError(f"{what} does not exist") from None
    except IsADirectoryError:
        raise ModelFileError(f"{what} is a directory, not a file") from None
    except (OSError, ValueError) as exc:
        raise ModelFileError(f"{what} cannot be read: {getattr(exc, 'strerror', None) or exc}") from None
    try:
        info = os.fstat(fd)
        if stat.S_ISDIR(info.st_mode):
            raise ModelFileError(f"{what} is a directory, not a file")
        if not stat.S_ISREG(info.st_mode):
            raise ModelFileError(f"{what} is not a regular file (a device, FIFO or socket); give a file")
        if info.st_size > limit:
            raise ModelFileError(f"{what}: {info.st_size} bytes, beyond the limit of {limit} bytes")
        os.set_blocking(fd, True)
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            raise ModelFileError(f"{what}: beyond the limit of {limit} bytes (it grew while being read)")
        return b"".join(chunks)
    except OSError as exc:
        raise ModelFileError(f"{what} cannot be read: {exc.strerror or exc}") from None
    finally:
        os.close(fd)
