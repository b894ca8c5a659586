"""Reading the user's files and writing ours, with one-line errors and no half files.

Every input file goes through :func:`read_text`, so a missing file, a folder,
a file that cannot be read or one that is not UTF-8 is an
:class:`~toolwise.core.errors.InputError` naming it. Every output goes through
:func:`check_output` before any work starts, and is written by
:func:`write_text` or :func:`write_bytes`: a temporary file beside the
target, flushed to disk and renamed over it, with the permissions a plain
``open`` would have given. A kill at any moment leaves the old file or the
new one, never a mix.

Plain ``os`` calls rather than :mod:`pathlib`, and :mod:`tempfile` only when
writing: ``toolwise plan`` reads its files through here, and its start-up is
benchmarked.
"""

from __future__ import annotations

import errno
import os

from toolwise.core.errors import InputError

PathLike = str | os.PathLike[str]


def read_text(path: PathLike, what: str = "file") -> str:
    """The text of ``path`` (UTF-8); any reason it cannot be read is an InputError naming it."""
    name = os.fspath(path)
    if os.path.isdir(name):
        raise InputError(f"{name}: is a folder, not a file")
    try:
        with open(name, encoding="utf-8") as handle:
            return handle.read()
    except FileNotFoundError:
        raise InputError(f"{name}: no such {what}") from None
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{name}: not a text {what}: byte {exc.start} is not UTF-8", source=name
        ) from None
    except OSError as exc:
        raise InputError(f"{name}: cannot read it ({exc.strerror or exc})") from None


def check_output(path: PathLike, flag: str, *, suffixes: tuple[str, ...] = ()) -> str:
    """Make sure a file can be written at ``path`` before the work that makes it starts.

    The folder must exist and take a new file (a trial file is made there and
    removed), ``path`` must not be a folder, and its name must end in one of
    ``suffixes`` when given. Errors start with ``flag`` (when not empty) and
    the path. Returns the path as a string.
    """
    name = os.fspath(path)
    where = f"{flag} {name}".lstrip()
    if not name:
        raise InputError(f"{flag or 'the output'}: needs a file name")
    if suffixes and not name.lower().endswith(suffixes):
        raise InputError(f"{where}: the name must end in {' or '.join(suffixes)}")
    if os.path.isdir(name):
        raise InputError(f"{where}: is a folder, not a file")
    _check_writable_folder(os.path.dirname(name) or ".", where)
    return name


def check_output_folder(path: PathLike, flag: str) -> str:
    """Make sure ``path`` is, or can become, a folder that takes new files."""
    name = os.fspath(path)
    where = f"{flag} {name}".lstrip()
    if not name:
        raise InputError(f"{flag or 'the output'}: needs a folder name")
    if os.path.exists(name) and not os.path.isdir(name):
        raise InputError(f"{where}: is a file, not a folder")
    existing = name
    while not os.path.isdir(existing):
        parent = os.path.dirname(os.path.abspath(existing))
        if parent == os.path.abspath(existing):
            break
        existing = parent
    _check_writable_folder(existing, where)
    return name


def _check_writable_folder(folder: str, what: str) -> None:
    if not os.path.isdir(folder):
        raise InputError(f"{what}: the folder {folder} does not exist")
    import tempfile  # only when writing: it costs start-up time

    try:
        fd, trial = tempfile.mkstemp(prefix=".toolwise-check.", dir=folder)
    except OSError as exc:
        why = "" if exc.errno == errno.ENOENT else f" ({exc.strerror or exc})"
        raise InputError(f"{what}: cannot write into {folder}{why}") from None
    os.close(fd)
    os.unlink(trial)


def write_text(path: PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) whole or not at all."""
    write_bytes(path, text.encode("utf-8"))


def write_bytes(path: PathLike, data: bytes) -> None:
    """Write ``data`` whole or not at all: a temporary file beside it, flushed, then renamed."""
    write_together({path: data})


def write_together(files: dict[PathLike, str | bytes]) -> None:
    """Write several files that must agree: every one is on disk before any is renamed.

    Only the renames, each atomic and a few microseconds apart, come after the
    last byte is safe, so a kill while writing leaves all the old files.
    """
    import tempfile

    staged: list[tuple[str, str]] = []
    try:
        for path, content in files.items():
            name = os.fspath(path)
            folder = os.path.dirname(name) or "."
            os.makedirs(folder, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(name)}.", dir=folder)
            staged.append((tmp, name))
            data = content.encode("utf-8") if isinstance(content, str) else content
            with os.fdopen(fd, "wb") as handle:
                handle.write(data)
                handle.flush()
                os.fsync(handle.fileno())
            os.chmod(tmp, _plain_mode())
        for tmp, name in staged:
            os.replace(tmp, name)
    except BaseException:
        for tmp, _ in staged:
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise


def _plain_mode() -> int:
    """The mode ``open(..., "w")`` would give a new file: 0o666 less the umask."""
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask
