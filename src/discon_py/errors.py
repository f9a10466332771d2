"""Errors raised by discon_py outside the per-step law."""
from __future__ import annotations

import contextlib
import contextvars
import io
import os
import stat


class ParameterError(ValueError):
    """Bad input in a parameter or data file.

    The message names the file, the key, what was expected and what was found,
    for example ``params/x.yaml: controller.schedule.kp: expected a list of
    finite numbers, found 'abc'``.
    """

    def __init__(self, source: str, key: str, expected: str, found: object, detail: str = ""):
        self.source, self.key, self.expected, self.found, self.detail = source, key, expected, found, detail
        found_text = found if isinstance(found, str) and found.startswith(("missing", "unknown", "a ")) else repr(found)
        msg = f"{source}: {key}: expected {expected}, found {found_text}"
        if detail:
            msg += f" ({detail})"
        super().__init__(msg)


#: the most an input file may hold, in bytes: a parameter file, a ROSCO DISCON.IN or its
#: companion file is a few kilobytes (a DISCON.IN about 10 kB), so 1 MiB is generous
MAX_INPUT_BYTES = 1 << 20
#: the most a rotor performance table may hold (ROSCO's Cp_Ct_Cq files are 0.1-0.5 MB)
MAX_TABLE_BYTES = 16 << 20

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


#: while :func:`recorded_reads` runs: (absolute path, :func:`file_identity`) of every file read
_READS: contextvars.ContextVar[list | None] = contextvars.ContextVar("discon_py_reads", default=None)


def _identity(st: os.stat_result) -> tuple:
    return (st.st_dev, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_mode)


def file_identity(path) -> tuple | None:
    """What tells a file's version apart (device, inode, size, modification and
    change times, mode); None if it does not exist or cannot be looked at."""
    try:
        return _identity(os.stat(path))
    except (OSError, ValueError):
        return None


@contextlib.contextmanager
def recorded_reads():
    """Collect (absolute path, :func:`file_identity`) of every file :func:`read_bytes` reads."""
    reads: list = []
    token = _READS.set(reads)
    try:
        yield reads
    finally:
        _READS.reset(token)


def read_bytes(path, what: str, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The content of the input file ``path``: a regular file of at most
    ``limit`` bytes.  Anything else (missing, unreadable, a directory, a FIFO,
    a device such as /dev/zero, a larger file) is a :class:`ParameterError`
    naming the file and the reason, raised at once: the file is opened without
    blocking (a FIFO without a writer would block the open) and never read past
    ``limit`` bytes (a file that grows while it is read)."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as e:
        raise ParameterError(str(path), "<file>", f"a readable {what}", e.strerror or str(e)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = next((name for test, name in _KINDS if test(st.st_mode)), "not a regular file")
            raise ParameterError(str(path), "<file>", f"a regular file (a {what})", kind)
        if st.st_size > limit:
            raise ParameterError(str(path), "<file>", f"a {what} of at most {limit} bytes",
                                 f"a file of {st.st_size} bytes")
        reads = _READS.get()
        if reads is not None:
            reads.append((os.path.abspath(os.fspath(path)), _identity(st)))
        chunks, n = [], 0
        while True:
            chunk = os.read(fd, min(limit + 1 - n, 1 << 20))
            if not chunk:
                break
            chunks.append(chunk)
            n += len(chunk)
            if n > limit:
                raise ParameterError(str(path), "<file>", f"a {what} of at most {limit} bytes",
                                     f"a file of more than {limit} bytes")
        return b"".join(chunks)
    except OSError as e:
        raise ParameterError(str(path), "<file>", f"a readable {what}", e.strerror or str(e)) from None
    finally:
        os.close(fd)


def read_text(path, what: str, errors: str = "strict", limit: int = MAX_INPUT_BYTES) -> str:
    """The text of the input file ``path`` (a regular file of at most ``limit``
    bytes, read with :func:`read_bytes`; decoded as ``open()`` would, universal
    newlines); if it cannot be read, a :class:`ParameterError` naming the file:
    "expected a readable <what>", "expected a regular file", "at most N bytes"."""
    data = read_bytes(path, what, limit)
    try:
        return io.TextIOWrapper(io.BytesIO(data), errors=errors).read()
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise ParameterError(str(path), f"line {line}", f"a {what} in {e.encoding} text",
                             f"a byte {data[e.start:e.start + 1]!r} that is not {e.encoding} "
                             f"(byte {e.start}: {e.reason})") from None


class TuningError(ValueError):
    """The tuning inputs cannot produce a valid controller (the message says why)."""


class StudyError(ValueError):
    """A study that cannot be run as asked (the message says why and what to change)."""


#: exit statuses of every ``discon-py`` command (documented in ``--help`` and the CLI reference)
EXIT_OK, EXIT_FAILURE, EXIT_USAGE = 0, 1, 2
EXIT_STATUS_HELP = """exit status:

  0  success
  1  failure: the work could not be done (an output not writable, no library built, a crash)
  2  usage or input error: bad arguments, or an input file, model or environment rejected
"""


def error_message(command: str | None, error: BaseException | str) -> str:
    """The one line every ``discon-py`` command prints for an error it reports:
    ``discon-py COMMAND: error: FILE: KEY: reason`` (a :class:`ParameterError`
    already reads ``FILE: KEY: expected ..., found ...``; other errors say what
    is wrong and what to change).  The same prefix as argparse's usage errors."""
    prog = f"discon-py {command}" if command else "discon-py"
    return f"{prog}: error: {error}"
