"""Output files that are either complete or absent, and a manifest that says which.

Every output of the package's commands goes through :func:`atomic_write`:

* the bytes are written to a hidden temporary file in the same folder
  (``.rowcouple-<name>.<random>.part``, created with ``O_EXCL``, so never through
  a link), flushed to disk, then moved over the final name with :func:`os.replace`
  (atomic on one file system). A run killed at any moment leaves the previous
  file or the new one under a final name, never a partial one; a leftover
  ``.part`` file is removed by the next run (:func:`remove_parts`);
* a final name that is a symbolic link, a directory or anything but a regular
  file is refused (:func:`check_target`), before any work when the caller checks
  its planned names first, so nothing is ever written outside the output folder;
* the manifest (:data:`MANIFEST`: every file's name, size and SHA-256, the
  command and the package version) is written last (:func:`write_manifest`) and
  removed first (:func:`start_run`), so a folder with a manifest that verifies
  (:func:`verify_manifest`) is a complete run, and any other is not.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as d:
...     _ = atomic_write(d, "a.txt", lambda fh: fh.write(b"hello"))
...     _ = write_manifest(d, ["a.txt"], command=["demo"], version="0")
...     print(verify_manifest(d))
[]
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import tempfile

__all__ = ["MANIFEST", "MANIFEST_FORMAT", "PART_PREFIX", "PART_SUFFIX", "check_target", "atomic_write",
           "remove_parts", "start_run", "write_manifest", "read_manifest", "verify_manifest", "sha256_of"]

#: Name of the manifest written last into an output folder.
MANIFEST = "manifest.json"
#: Value of the manifest's ``format`` field.
MANIFEST_FORMAT = "rowcouple-manifest-1"
#: Temporary files are ``PART_PREFIX + name + "." + random + PART_SUFFIX``.
PART_PREFIX = ".rowcouple-"
PART_SUFFIX = ".part"


def sha256_of(path) -> str:
    """SHA-256 hex digest of a file's bytes (read in 1 MiB blocks)."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def check_target(out_dir, name) -> str:
    """The path of output ``name`` in ``out_dir``, refusing a name that cannot be replaced safely.

    Raises
    ------
    ValueError
        ``name`` is not a plain file name (a separator, ``.`` or ``..``), or the
        path exists and is a symbolic link, a directory or not a regular file.
    """
    name = os.fspath(name)
    if not name or name in (".", "..") or os.sep in name or (os.altsep and os.altsep in name):
        raise ValueError(f"output name {name!r} must be a plain file name inside the output directory")
    path = os.path.join(os.fspath(out_dir), name)
    try:
        info = os.lstat(path)
    except FileNotFoundError:
        return path
    except OSError as exc:
        raise ValueError(f"cannot use the output {path!r}: {exc.strerror or exc}") from None
    if stat.S_ISLNK(info.st_mode):
        raise ValueError(f"the output {path!r} is a symbolic link: refusing to write through it "
                         f"(remove it or choose another --out)")
    if stat.S_ISDIR(info.st_mode):
        raise ValueError(f"the output {path!r} is a directory: it cannot be replaced by a file "
                         f"(remove it or choose another --out)")
    if not stat.S_ISREG(info.st_mode):
        raise ValueError(f"the output {path!r} is not a regular file: refusing to replace it")
    return path


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write(out_dir, name, write, *, text=False) -> str:
    """Write output ``name`` of ``out_dir`` completely or not at all; return its path.

    Parameters
    ----------
    out_dir : str or path
        The output directory (must exist).
    name : str
        Plain file name (see :func:`check_target`).
    write : callable
        ``write(fh)`` writes the content to the open temporary file ``fh`` (binary,
        or text with ``newline=""`` when ``text``).
    text : bool, optional
        Open the temporary file in text mode (UTF-8).
    """
    path = check_target(out_dir, name)
    fd, tmp = tempfile.mkstemp(dir=os.fspath(out_dir), prefix=f"{PART_PREFIX}{name}.", suffix=PART_SUFFIX)
    try:
        with (os.fdopen(fd, "w", encoding="utf-8", newline="") if text else os.fdopen(fd, "wb")) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_umask())
        check_target(out_dir, name)  # a link made meanwhile is refused, not replaced
        os.replace(tmp, path)        # replaces a name, never writes through it
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    return path


def remove_parts(out_dir) -> list:
    """Remove the temporary ``.part`` files an interrupted run left in ``out_dir``; return their names."""
    removed = []
    for entry in os.scandir(os.fspath(out_dir)):
        if entry.name.startswith(PART_PREFIX) and entry.name.endswith(PART_SUFFIX) \
                and entry.is_file(follow_symlinks=False):
            try:
                os.unlink(entry.path)
                removed.append(entry.name)
            except FileNotFoundError:
                pass
    return removed


def start_run(out_dir) -> None:
    """Before writing anything: remove the manifest (the folder is partial from now on)
    and the leftovers of an interrupted run."""
    path = check_target(out_dir, MANIFEST)
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass
    remove_parts(out_dir)


def write_manifest(out_dir, names, *, command, version, **extra) -> str:
    """Write :data:`MANIFEST` (last): each file's name, size and SHA-256, the command and version.

    ``extra`` adds fields (e.g. ``variant``). Returns the manifest's path.
    """
    files = []
    for name in names:
        path = check_target(out_dir, name)
        files.append({"name": name, "size": os.path.getsize(path), "sha256": sha256_of(path)})
    record = {"format": MANIFEST_FORMAT, "version": str(version), "command": [str(c) for c in command],
              **extra, "files": files}
    body = json.dumps(record, indent=1) + "\n"
    return atomic_write(out_dir, MANIFEST, lambda fh: fh.write(body), text=True)


def read_manifest(out_dir) -> dict:
    """The manifest of ``out_dir`` as a dict; ValueError if missing or malformed."""
    path = os.path.join(os.fspath(out_dir), MANIFEST)
    if not os.path.isdir(os.fspath(out_dir)):
        raise ValueError(f"{os.fspath(out_dir)!r} is not a directory")
    try:
        with open(path, encoding="utf-8") as fh:
            record = json.load(fh)
    except FileNotFoundError:
        raise ValueError(f"{path!r} is missing: the run into {os.fspath(out_dir)!r} did not finish "
                         f"(or the folder is not an output folder)") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path!r} cannot be read: {exc}") from None
    if not isinstance(record, dict) or record.get("format") != MANIFEST_FORMAT \
            or not isinstance(record.get("files"), list):
        raise ValueError(f"{path!r} is not a manifest of format {MANIFEST_FORMAT}")
    return record


def verify_manifest(out_dir) -> list:
    """Problems of ``out_dir`` against its manifest (an empty list when complete).

    Each problem is one line: a file missing, of another size or another SHA-256,
    a link or not a regular file. Raises ValueError when there is no readable manifest.
    """
    record = read_manifest(out_dir)
    problems = []
    for item in record["files"]:
        if not isinstance(item, dict) or not {"name", "size", "sha256"} <= set(item):
            problems.append(f"malformed manifest entry {item!r}")
            continue
        name = str(item["name"])
        try:
            path = check_target(out_dir, name)
        except ValueError as exc:
            problems.append(str(exc))
            continue
        if not os.path.exists(path):
            problems.append(f"{name}: missing")
        elif os.path.getsize(path) != item["size"]:
            problems.append(f"{name}: {os.path.getsize(path)} bytes, the manifest says {item['size']}")
        elif sha256_of(path) != item["sha256"]:
            problems.append(f"{name}: SHA-256 differs from the manifest's")
    return problems
