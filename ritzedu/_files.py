"""Reading the files a model names: inside an allowed folder, regular, bounded, never echoed.

A model file may name other files (a tabulated bearing's ``file = "table.csv"``). Whoever
wrote the model file chose those paths, not necessarily whoever runs it, so every such path
must resolve (symbolic links followed) inside the model file's folder, or inside one of the
folders listed in the environment variable ``RITZEDU_FILE_ROOTS`` (separated by
``os.pathsep``); a model built in Python (no model file) reads from the working directory.
Only regular files are read (a FIFO, ``/dev/stdin`` or ``/dev/zero`` would hang or never
end), and only up to a stated size, checked before reading; the size of what is read is
bounded too, in case the file grows meanwhile. Error messages name the path, never its content.
:func:`read_model_file` does both (the public form, for plugins that read their own files:
``ritzedu.bearings.read_model_file``).

:func:`root` is the folder that relative paths are read from and must stay inside; the model
loader sets it (:func:`reading_from`) while it builds a model from a file.

Writing: every file ritzedu writes (a model file, a CSV, a figure) goes through :func:`writing`,
which writes a temporary file in the same folder and renames it over the target only once it is
complete, so that a failed write (a full disk, a file-size limit) leaves the previous file as it
was. Within :func:`recording_inputs` (the command line), every file read is remembered and
:func:`writing` refuses to write over one of them.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
import stat
from pathlib import Path

from .errors import ModelFileError

__all__ = ["read_bounded", "resolve_inside", "read_model_file", "reading_from", "root", "TABLE_FILE_BYTES",
           "ROOTS_VARIABLE", "writing", "write_text", "recording_inputs"]

#: largest table file (bytes): a table of a thousand speeds is under 200 kB
TABLE_FILE_BYTES = 10_000_000
#: the environment variable listing further folders that model files may read from
ROOTS_VARIABLE = "RITZEDU_FILE_ROOTS"

_root = contextvars.ContextVar("ritzedu_file_root", default=None)
_inputs = contextvars.ContextVar("ritzedu_file_inputs", default=None)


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
        if _inputs.get() is not None:
            _inputs.get().add((info.st_dev, info.st_ino))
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


def read_model_file(path, what: str, limit: int = TABLE_FILE_BYTES) -> bytes:
    """The bytes of a file that a model names, read safely: for bearing plugins that read their own
    files (a table, a map of coefficients).

    ``path`` is resolved as the model file wrote it: relative to the model file's folder (a model
    built in Python: the working directory), symbolic links followed, and it must lie inside that
    folder or one listed in ``RITZEDU_FILE_ROOTS``. Only a regular file is read (a FIFO, a
    terminal or a device is refused, never waited on), of at most ``limit`` bytes (checked
    before reading). ``what`` names the field in the errors, e.g. ``"bearing 'my-model': file"``.

    Parameters
    ----------
    path : str or os.PathLike
        The file as the model wrote it (relative to the model file's folder, or absolute).
    what : str
        The field, for the messages (``"bearing 'my-model': file"``).
    limit : int, optional
        The largest size read, in bytes, >= 0 (default ``TABLE_FILE_BYTES``).

    Returns
    -------
    bytes
        The whole content of the file.

    Raises
    ------
    ritzedu.errors.ModelFileError
        (a ``ValueError``) naming ``what`` and the path, never the file's content: outside the
        allowed folders, missing, unreadable, a directory, not a regular file, beyond ``limit``.
    """
    real = resolve_inside(path, what)
    return read_bounded(real, limit, f"{what} {str(path)!r}")


@contextlib.contextmanager
def recording_inputs():
    """Within this block every file read by :func:`read_bounded` is remembered, and :func:`writing`
    refuses to write over one of them (the command line: ``--csv model.toml``)."""
    token = _inputs.set(set())
    try:
        yield
    finally:
        _inputs.reset(token)


def _identity(path):
    try:
        info = os.stat(path)
    except (OSError, ValueError):
        return None
    return info.st_dev, info.st_ino


def is_input(path) -> bool:
    """True within :func:`recording_inputs` when ``path`` is a file read there."""
    seen = _inputs.get()
    return bool(seen) and _identity(path) in seen


@contextlib.contextmanager
def writing(path, what: str, error=None):
    """Write ``path`` atomically: yields the path of a new temporary file in the same folder, to be
    written by the caller (``fig.savefig(tmp)``, ``frame.to_csv(tmp)``); when the block ends
    normally, the temporary file replaces ``path`` (``os.replace``: readers see the old file or
    the new one, never a part); when it raises, the temporary file is removed and ``path`` is as
    it was. A symbolic link is followed (its target is replaced). The new file gets the old
    file's permissions, or the usual ones (``0o666`` less the umask) for a new file. A path that
    is not a regular file (``/dev/null``, ``/dev/stdout``, a FIFO) is written directly.

    ``what`` names the output in errors (e.g. ``"--csv out.csv"``). An ``OSError`` on the way (a
    full disk, a file-size limit, a folder that cannot be written) becomes ``error`` (default
    :class:`~ritzedu.errors.OutputError`, also an ``OSError``) naming ``what`` and saying that the
    previous file is unchanged. Within :func:`recording_inputs`, a ``path`` that was read as an
    input is refused before anything is written.
    """
    from .errors import OutputError

    error = error or OutputError
    text = str(path)
    if is_input(text):
        raise error(f"{what}: {text!r} is a file this command reads (an input); give another file name")
    target = os.path.realpath(text)
    folder, name = os.path.split(target)
    if _special(text):  # /dev/null, /dev/stdout, a FIFO: a stream, not a file to keep; written directly
        try:
            yield text
        except OSError as exc:
            raise error(f"{what}: cannot write {text!r}: {getattr(exc, 'strerror', None) or exc}") from None
        return
    tmp = None
    try:
        fd, tmp = _temporary(folder, name)
        os.close(fd)
        try:
            os.chmod(tmp, stat.S_IMODE(os.stat(target).st_mode))
        except FileNotFoundError:
            pass
        yield tmp
        os.replace(tmp, target)
        tmp = None
    except OSError as exc:
        reason = getattr(exc, "strerror", None) or exc
        kept = "the previous file is unchanged" if os.path.exists(target) else "nothing was written"
        raise error(f"{what}: cannot write {text!r}: {reason}; {kept}") from None
    finally:
        if tmp is not None:
            with contextlib.suppress(OSError):
                os.unlink(tmp)


def _special(path) -> bool:
    """True when ``path`` exists and is not a regular file (a device such as /dev/null or
    /dev/stdout, a FIFO): there is no previous file to keep, and no folder to rename in."""
    try:
        return not stat.S_ISREG(os.stat(path).st_mode) and not stat.S_ISDIR(os.stat(path).st_mode)
    except (OSError, ValueError):
        return False


def _temporary(folder, name):
    """``(fd, path)`` of a new file ``.name.XXXXXXXX.tmp`` in ``folder``, created exclusively with
    mode 0o666 (the umask applies, as for any new file)."""
    import secrets

    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0)
    for _ in range(100):
        tmp = os.path.join(folder or ".", f".{name}.{secrets.token_hex(4)}.tmp")
        try:
            return os.open(tmp, flags, 0o666), tmp
        except FileExistsError:
            continue
    raise FileExistsError(f"no free temporary name in {folder!r}")


def write_text(path, text: str, what: str, error=None) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically (:func:`writing`)."""
    with writing(path, what, error) as tmp, open(tmp, "w", encoding="utf-8") as handle:
        handle.write(text)
