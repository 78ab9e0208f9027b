"""Where the analysis scripts write, with the rules of the aquasim program
(src/io/output_paths.h), checked before anything is written:

- an output must not be empty, must be in an existing directory, and must
  not name a file the script reads (its results files, the viewer bundle, a
  height map): the same file by device and inode when it exists, the same
  normalised path otherwise, so also through hard and symbolic links;
- outputs are written to a temporary file in the target's directory and
  renamed into place, so an existing output must be a regular file: a
  directory, device (/dev/null), FIFO or socket is refused, never renamed
  over;
- an output reached through a symbolic link is written through it: the link
  stays and its target is replaced.

write_output() is the one function every script writes a file through;
claim_output() is its check, which scripts also call before doing the work,
so that a refused output costs nothing. Both raise OutputError, whose text
names the option and the path. checked_output() and save_figure() are the
scripts' forms: they exit 1 with the message (aquasim.fail) instead.
"""
import hashlib
import os
import stat

from .files import fail

class OutputError(Exception):
    """An output path that may not be written (or could not be)."""


def _kind(mode):
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISCHR(mode):
        return "a character device"
    if stat.S_ISBLK(mode):
        return "a block device"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _follow_links(option, path):
    """`path` with every symbolic link at its end followed (also a dangling
    one: its target is where the file will be made)."""
    current = path
    for _ in range(40):
        try:
            if not stat.S_ISLNK(os.lstat(current).st_mode):
                return current
        except OSError:
            return current
        try:
            target = os.readlink(current)
        except OSError as e:
            raise OutputError(f"{option} {path}: cannot read the link: {e.strerror}") from e
        current = target if os.path.isabs(target) else os.path.join(
            os.path.dirname(current), target)
    raise OutputError(f"{option}: '{path}': too many levels of symbolic links")


def _stat(path):
    try:
        return os.stat(path)
    except OSError:
        return None


def claim_output(option, path, inputs=(), figure=False):
    """Checks `path`, given to `option` ("--output"), against the rules
    above and the files the script reads (`inputs`); returns where it is
    written (a symbolic link's final target, else `path`). With `figure`,
    the extension must name a figure format. Raises OutputError."""
    if not path:
        raise OutputError(f"{option}: the path is empty: name the file to write")
    def not_regular(mode):
        return OutputError(f"{option}: '{path}' is {_kind(mode)}: the analysis scripts write a "
                           "complete file and rename it into place, and never replace a "
                           "directory, device, FIFO or socket; give a regular file's path")

    # What the path reaches as the system follows its links (/dev/stdout on
    # a pipe ends at a pipe with no name to follow by hand).
    reached = _stat(path)
    if reached is not None and not stat.S_ISREG(reached.st_mode):
        raise not_regular(reached.st_mode)
    resolved = _follow_links(option, path)
    directory = os.path.dirname(resolved) or "."
    if not os.path.isdir(directory):
        raise OutputError(f"{option}: cannot write '{path}': directory '{directory}' does not "
                          "exist")
    info = _stat(resolved)
    if info is not None and not stat.S_ISREG(info.st_mode):
        raise not_regular(info.st_mode)
    name = os.path.basename(resolved).encode()
    longest = _name_max(directory)
    if len(name) > longest:
        raise OutputError(f"{option}: the file name '{name.decode()}' is {len(name)} bytes long; "
                          f"this file system allows {longest}: choose a shorter name")
    for read in inputs:
        if info is not None:
            other = _stat(read)
            same = other is not None and (other.st_dev, other.st_ino) == (info.st_dev,
                                                                           info.st_ino)
        else:
            same = os.path.realpath(read) == os.path.realpath(resolved)
        if same:
            raise OutputError(f"{option}: '{path}' is the input file '{read}': writing there "
                              "would destroy it; choose another output")
    if figure:
        from matplotlib.backend_bases import FigureCanvasBase
        extension = os.path.splitext(path)[1][1:].lower()
        if extension not in FigureCanvasBase.get_supported_filetypes():
            raise OutputError(f"{option}: '{path}': the figure's format is its extension: end "
                              "the name with .png, .pdf or .svg")
    return resolved


def _name_max(directory):
    try:
        return os.pathconf(directory, "PC_NAME_MAX")
    except (OSError, ValueError):
        return 255


def _temporary_name(directory, name):
    """'.NAME.tmp-' for mkstemp's prefix, the name shortened (with a hash of
    it) when the whole would not fit the directory's longest file name."""
    room = _name_max(directory) - len(".") - len(".tmp-") - 8  # mkstemp's 8 random characters
    if len(name.encode()) > room:
        digest = "~" + hashlib.sha1(name.encode()).hexdigest()[:16]
        keep = name.encode()[:room - len(digest)].decode(errors="ignore")
        name = keep + digest
    return f".{name}.tmp-"


def write_output(option, path, content, inputs=(), figure=False):
    """Writes `content` (str, bytes, or a function called with the open
    binary file) to `path` after claim_output(): into a temporary file next
    to the target, renamed over it when complete, so the target never holds
    a partial file and the temporary never stays. Returns the path written
    (a link's target). Raises OutputError, also for a failed write (with the
    system's reason)."""
    import tempfile
    target = claim_output(option, path, inputs, figure)
    directory = os.path.dirname(target) or "."
    try:
        fd, temporary = tempfile.mkstemp(
            dir=directory, prefix=_temporary_name(directory, os.path.basename(target)))
    except OSError as e:
        raise OutputError(f"{option}: cannot write '{path}': {e.strerror}") from e
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # as open() would make it, not mkstemp's 0600
        with os.fdopen(fd, "wb") as stream:
            if callable(content):
                content(stream)
            else:
                stream.write(content.encode() if isinstance(content, str) else content)
        os.replace(temporary, target)
    except OSError as e:
        os.unlink(temporary)
        raise OutputError(f"{option}: cannot write '{path}': {e.strerror or e}") from e
    except BaseException:
        os.unlink(temporary)
        raise
    return target


def checked_output(option, path, inputs=(), figure=False):
    """claim_output() for a script: exits 1 with the message on refusal."""
    try:
        return claim_output(option, path, inputs, figure)
    except OutputError as e:
        fail(str(e))


def write_or_fail(option, path, content, inputs=(), figure=False):
    """write_output() for a script: exits 1 with the message on failure."""
    try:
        return write_output(option, path, content, inputs, figure)
    except OutputError as e:
        fail(str(e))


def save_figure(fig, option, path, inputs=()):
    """A matplotlib figure written through write_output(), in the format its
    extension names; exits 1 with the message on failure."""
    extension = os.path.splitext(path)[1][1:].lower()
    return write_or_fail(option, path, lambda stream: fig.savefig(stream, format=extension),
                         inputs, figure=True)
