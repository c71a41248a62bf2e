# SPDX-License-Identifier: BSD-3-Clause
"""The study's output folder rule (mrnav/output.py), without ParaView: a user's file survives
every way of naming the output; an earlier study gets a numbered folder beside it, or with
--force its own files replaced; stale partial folders of killed runs are removed, a running
one's and any other folder are not."""
import json
import os
import subprocess
import sys
import tempfile

from mrnav import output
from mrnav.output import MARKER, Output, OutputRefused

failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def write(path, text="user data"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as stream:
        stream.write(text)


def study(path, force=False, files=("study.json", "figures/line-0/report.html")):
    """A study as the command writes it; returns the folder it landed in."""
    with Output(path, force) as out:
        for name in files:
            write(os.path.join(out.partial, name), "new")
        return out.install("test")


def refused(path, force=False, fragment=""):
    try:
        Output(path, force)
    except OutputRefused as error:
        return fragment in str(error)
    return False


work = tempfile.mkdtemp(prefix="mrnav output test ü-")  # a space and a non-ASCII character
user_file = os.path.join(work, "notes", "patient.txt")
write(user_file)

# A new folder, then the same again: a numbered folder beside it, the first untouched.
first = study(os.path.join(work, "out"))
check(first == os.path.join(work, "out") and os.path.isfile(os.path.join(first, MARKER)), "a new folder is written")
with open(os.path.join(first, MARKER)) as stream:
    check(sorted(json.load(stream)["files"]) == ["figures/line-0/report.html", "study.json"],
          "the marker lists the files MRNav wrote")
decision = Output(os.path.join(work, "out"))
check(decision.target == os.path.join(work, "out-2") and "out-2" in decision.note,
      f"an earlier study gets a numbered folder, and the note says which ({decision.note})")
second = study(os.path.join(work, "out"))
check(second == os.path.join(work, "out-2") and os.path.isfile(os.path.join(first, "study.json")),
      "the earlier study is left as it was")
check(study(os.path.join(work, "out")) == os.path.join(work, "out-3"), "and the next one gets -3")

# --force replaces an earlier study's own files, and only those.
write(os.path.join(first, "figures", "line-0", "old-only.png"), "old")  # not listed: foreign
check(refused(first, force=True, fragment="old-only.png"), "--force refuses a study folder holding another file")
check(os.path.isfile(os.path.join(first, "figures", "line-0", "old-only.png")), "and that file survives")
os.remove(os.path.join(first, "figures", "line-0", "old-only.png"))
replaced = study(first, force=True, files=("study.json",))
check(replaced == first and sorted(os.listdir(first)) == [MARKER, "study.json"],
      f"--force replaces the earlier study's files ({sorted(os.listdir(first))})")

# A user's folder, the current folder, a file: refused, nothing changed, with or without --force.
for force in (False, True):
    check(refused(os.path.join(work, "notes"), force, "MRNav did not write"), f"a user's folder is refused (force {force})")
    check(refused(user_file, force, "is a file"), f"a file is refused (force {force})")
    here = os.getcwd()
    os.chdir(os.path.join(work, "notes"))
    try:
        check(refused(".", force, "MRNav did not write"), f"--output . in a user's folder is refused (force {force})")
    finally:
        os.chdir(here)
    link = os.path.join(work, "link")
    if not os.path.lexists(link):
        os.symlink(os.path.join(work, "notes"), link)
    check(refused(link, force, "link"), f"a link to a user's folder is refused (force {force})")
check(open(user_file).read() == "user data" and os.listdir(os.path.join(work, "notes")) == ["patient.txt"],
      "the user's file survives every refusal")
check(refused(os.path.join(work, "missing", "out"), fragment="not a writable folder"), "a missing parent is refused")
forged = os.path.join(work, "forged")
write(os.path.join(forged, MARKER), json.dumps({"files": ["../notes/patient.txt", "x"]}))
write(os.path.join(forged, "x"), "ours")
study(forged, force=True)
check(os.path.isfile(user_file), "a marker listing files outside its folder deletes nothing outside it")

# An empty folder, also as `.`: written into.
empty = os.path.join(work, "empty")
os.mkdir(empty)
check(study(empty) == empty and os.path.isfile(os.path.join(empty, "study.json")), "an empty folder is written into")
here = os.getcwd()
os.mkdir(os.path.join(work, "cwd"))
os.chdir(os.path.join(work, "cwd"))
try:
    check(study(".") == os.path.join(work, "cwd") and os.path.isfile("study.json"), "an empty `.` is written into")
finally:
    os.chdir(here)

# A failure inside the block removes its partial folder and writes nothing.
try:
    with Output(os.path.join(work, "failed")) as out:
        write(os.path.join(out.partial, "study.json"))
        raise RuntimeError("the study failed")
except RuntimeError:
    pass
check(not os.path.exists(os.path.join(work, "failed")) and not [f for f in os.listdir(work) if ".partial-" in f],
      "a failed study leaves no folder and no partial folder")

# A killed run's partial folder is removed on the next run; a live one's and a user's are kept.
dead = subprocess.Popen([sys.executable, "-c", "pass"])
dead.wait()
for name, pid in (("out.partial-dead", dead.pid), ("out.partial-live", os.getpid())):
    write(os.path.join(work, name, MARKER), json.dumps({"partial": True, "pid": pid, "host": output.socket.gethostname()}))
write(os.path.join(work, "user.partial-data", "mine.txt"))
Output(os.path.join(work, "new"))
check(not os.path.exists(os.path.join(work, "out.partial-dead")), "a killed run's partial folder is removed")
check(os.path.isdir(os.path.join(work, "out.partial-live")), "a running study's partial folder is kept")
check(os.path.isfile(os.path.join(work, "user.partial-data", "mine.txt")), "a user's *.partial-* folder is kept")

# SIGTERM during a study: the partial folder goes with it.
script = ("import sys, time; sys.path[:0] = %r; from mrnav.output import Output\n"
          "with Output(%r) as out:\n    print(out.partial, flush=True); time.sleep(60)\n") % (
    sys.path[:2], os.path.join(work, "terminated"))
child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
partial = child.stdout.readline().strip()
existed = os.path.isdir(partial)
child.terminate()
child.wait(timeout=30)
check(existed and not os.path.exists(partial), "a terminated study removes its partial folder")

if not failures:
    import shutil
    shutil.rmtree(work)
print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
