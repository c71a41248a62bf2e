# SPDX-License-Identifier: BSD-3-Clause
"""Where the study writes, without ever deleting a file that MRNav did not write.

Every folder MRNav writes holds a marker, `.mrnav-output.json`, that lists the files it wrote.
The output folder asked for is used as follows:

- it does not exist, or it is empty: the study is written there;
- it holds an earlier MRNav study: a new numbered folder beside it (`NAME-2`, `NAME-3`, ...)
  is written, and the study says so; with `force`, the earlier study's own files are replaced
  instead, but only when the folder holds nothing else;
- it is a file, or a folder with files that MRNav did not write: refused before anything runs.

The study is written under a temporary `*.partial-*` folder (with a marker naming its process)
and moved into place when complete. Partial folders of processes that no longer run, left by
killed runs, are removed on the next run; a run that is stopped (Ctrl-C, SIGTERM, SIGHUP)
removes its own.
"""
import json
import os
import shutil
import signal
import socket
import sys
import tempfile

MARKER = ".mrnav-output.json"
PARTIAL = ".partial-"


class OutputRefused(Exception):
    """The output folder cannot be used: the message says why and what to pass instead."""


def _read_marker(folder):
    try:
        with open(os.path.join(folder, MARKER)) as stream:
            marker = json.load(stream)
    except (OSError, ValueError):
        return None
    return marker if isinstance(marker, dict) else None


def _listed(folder):
    """The files an MRNav output folder's marker lists, or None when folder is not one."""
    files = (_read_marker(folder) or {}).get("files")
    return {f for f in files if isinstance(f, str)} if isinstance(files, list) else None


def _files(folder, skip=None):
    """Every file (and link) below folder, as paths relative to it; skip is a relative name
    whose subtree is left out (the running study's partial folder)."""
    found = []
    for root, dirs, names in os.walk(folder):
        relative = os.path.relpath(root, folder)
        if relative == ".":
            dirs[:] = [d for d in dirs if d != skip]
        found += [os.path.normpath(os.path.join(relative, n)) for n in names]
        found += [os.path.normpath(os.path.join(relative, d)) for d in dirs if os.path.islink(os.path.join(root, d))]
    return sorted(found)


def foreign_files(folder, skip=None):
    """The files below folder that its MRNav marker does not list (all of them without a marker)."""
    listed = _listed(folder)
    ours = listed | {MARKER} if listed is not None else set()
    return [f for f in _files(folder, skip) if f not in ours]


def _numbered(path):
    number = 2
    while os.path.lexists(f"{path}-{number}"):
        number += 1
    return f"{path}-{number}"


def _writable_parent(path):
    parent = os.path.dirname(path)
    if not os.path.isdir(parent) or not os.access(parent, os.W_OK):
        raise OutputRefused(f"cannot write the output folder {path}: {parent} is not a writable folder.")


def choose(path, force=False, skip=None):
    """The folder the study will be written to, and a sentence for the user when that is not
    path itself or replaces an earlier study (else None). Raises OutputRefused."""
    path = os.path.abspath(path)
    if os.path.lexists(path) and not os.path.isdir(path) or os.path.islink(path):
        raise OutputRefused(f"--output {path} is a file (or a link), not a folder; name a new or empty folder.")
    if not os.path.exists(path):
        _writable_parent(path)
        return path, None
    if not os.access(path, os.W_OK):
        raise OutputRefused(f"cannot write the output folder {path}: it is not writable.")
    if not _files(path, skip):
        return path, None
    foreign = foreign_files(path, skip)
    if _listed(path) is None:
        raise OutputRefused(f"--output {path} holds files that MRNav did not write ({foreign[0]}, ...); name a new "
                            "or empty folder (nothing was changed).")
    if not force:
        sibling = _numbered(path)
        _writable_parent(sibling)
        return sibling, f"{path} holds an earlier study; writing {sibling} instead (--force replaces the earlier one)."
    if foreign:
        raise OutputRefused(f"--force replaces only an earlier MRNav study, but {path} also holds {foreign[0]}, which "
                            "MRNav did not write; move it or name another folder (nothing was changed).")
    return path, f"replacing the earlier study in {path}."


def _alive(marker):
    if marker.get("host") != socket.gethostname():
        return True  # another machine's run: cannot tell, leave it
    try:
        os.kill(int(marker.get("pid", -1)), 0)
    except ProcessLookupError:
        return False
    except (PermissionError, ValueError, OverflowError):
        return True
    return True


def clean_stale_partials(folder):
    """Removes the partial folders in folder that a killed MRNav run left (never another's)."""
    try:
        entries = os.listdir(folder)
    except OSError:  # not a folder (yet)
        return
    for name in entries:
        candidate = os.path.join(folder, name)
        marker = _read_marker(candidate) if PARTIAL in name and os.path.isdir(candidate) else None
        if marker and marker.get("partial") and not _alive(marker):
            shutil.rmtree(candidate, ignore_errors=True)


def _raise_exit(signum, frame):
    sys.exit(128 + signum)  # unwinds, so that the partial folder's `finally` removes it


class Output:
    """The study's output: `with Output(path, force) as out:` write into out.partial, then
    out.install() moves it to out.target. Leaving the block otherwise removes the partial folder."""

    def __init__(self, path, force=False):
        self.force, self.requested = force, os.path.abspath(path)
        self.clean()
        self.target, self.note = choose(self.requested, force)
        self.partial = None

    def clean(self):
        """Removes the partial folders that dead MRNav runs left beside or inside the output."""
        for folder in (os.path.dirname(self.requested), self.requested):
            clean_stale_partials(folder)

    def _partial_home(self):
        # Beside a new folder (renamed into place), inside an existing one (moved in entry by entry).
        return self.target if os.path.isdir(self.target) else os.path.dirname(self.target)

    def __enter__(self):
        self.partial = tempfile.mkdtemp(prefix=os.path.basename(self.target) + PARTIAL, dir=self._partial_home())
        with open(os.path.join(self.partial, MARKER), "w") as stream:
            json.dump({"partial": True, "pid": os.getpid(), "host": socket.gethostname()}, stream)
        self._handlers = {s: signal.signal(s, _raise_exit) for s in (signal.SIGTERM, signal.SIGHUP)}
        return self

    def __exit__(self, *exception):
        for s, handler in self._handlers.items():
            signal.signal(s, signal.SIG_DFL if handler is None else handler)  # None: set outside Python
        if self.partial and os.path.isdir(self.partial):
            shutil.rmtree(self.partial, ignore_errors=True)
        return False

    def install(self, version):
        """Writes the marker with the list of files and moves the study into place; returns the
        folder it is in (a numbered one when the target was taken meanwhile)."""
        files = [f for f in _files(self.partial) if f != MARKER]
        with open(os.path.join(self.partial, MARKER), "w") as stream:
            json.dump({"mrnav": version, "files": files}, stream, indent=1)
        os.chmod(self.partial, 0o755)  # mkdtemp makes it private
        skip = os.path.basename(self.partial)
        try:
            target, _ = choose(self.target, self.force, skip=skip)
        except OutputRefused:
            target = None  # a file appeared there during the run: keep both
        if target != self.target or not os.path.isdir(self.target):
            destination = target if target and not os.path.exists(target) else _numbered(self.target)
            os.rename(self.partial, destination)
            self.target = destination
            return destination
        self._replace_contents(skip)
        return self.target

    def _replace_contents(self, skip):
        """Empties self.target of the earlier study's files (choose() checked that its marker
        lists every one), then moves the new study's entries in."""
        for relative in sorted(_files(self.target, skip), key=lambda f: -f.count(os.sep)):
            victim = os.path.join(self.target, relative)
            os.remove(victim)
            parent = os.path.dirname(victim)
            while parent != self.target and os.path.isdir(parent) and not os.listdir(parent):
                os.rmdir(parent)
                parent = os.path.dirname(parent)
        for name in os.listdir(self.partial):
            os.replace(os.path.join(self.partial, name), os.path.join(self.target, name))
        os.rmdir(self.partial)
