# SPDX-License-Identifier: BSD-3-Clause
"""An X display for the study's rendering: the one the user has when it answers, else a private
`Xvfb -displayfd` of the study's own (never shared with another run), stopped at the end."""
import os
import shutil
import signal
import subprocess
import sys

from mrnav.options import FAILED, StudyError


def x_display_answers(attempts=5):
    """Whether the X server of $DISPLAY accepts a connection (tried a few times: a busy server can
    refuse one, and VTK aborts the process when its window cannot connect)."""
    import ctypes
    import ctypes.util
    import time
    library = ctypes.util.find_library("X11")
    if not library:
        return True  # cannot check here; VTK will try
    x11 = ctypes.cdll.LoadLibrary(library)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    for attempt in range(attempts):
        display = x11.XOpenDisplay(None)
        if display:
            x11.XCloseDisplay(display)
            return True
        time.sleep(0.5 * (attempt + 1))
    return False


def start_private_display():
    """Starts an Xvfb of this study's own (Xvfb picks a free display and tells it through
    -displayfd, so parallel runs never share or race for one); returns the server's process."""
    import select
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        raise StudyError("no X display for the pictures: set DISPLAY or install xvfb (apt-get install xvfb).")
    read, write = os.pipe()
    # -noreset: an X server resets when its last client leaves, and one that connects meanwhile
    # fails (VTK aborts); ParaView closes a probe window just before it opens its real one.
    server = subprocess.Popen([xvfb, "-displayfd", str(write), "-screen", "0", "1600x1000x24", "-nolisten", "tcp",
                               "-noreset"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    number = b""
    while not number.endswith(b"\n") and select.select([read], [], [], 10)[0]:
        chunk = os.read(read, 16)
        if not chunk:
            break
        number += chunk
    os.close(read)
    display = f":{number.strip().decode()}"
    os.environ["DISPLAY"] = display  # this process only: to see that the server answers
    if not (number.strip().isdigit() and x_display_answers(attempts=10)):
        server.kill()
        raise StudyError("Xvfb did not start (or answer) within 10 s; set DISPLAY to a running X server.")
    return server, display


def ensure_display(argv, destination):
    """Rendering needs an X server: when $DISPLAY has none that answers, re-run the study with a
    private Xvfb and stop that server afterwards (and remove what a killed run left)."""
    if os.environ.get("MRNAV_PRIVATE_DISPLAY") or (os.environ.get("DISPLAY") and x_display_answers()):
        return
    pvpython = shutil.which("pvpython") or sys.executable
    server, display = start_private_display()
    environment = dict(os.environ, DISPLAY=display, MRNAV_PRIVATE_DISPLAY="1")
    study = subprocess.Popen([pvpython, "-m", "mrnav.study"] + argv, env=environment)
    signal.signal(signal.SIGTERM, lambda signum, frame: sys.exit(128 + signum))  # so that `finally` runs
    try:
        code = study.wait()
    finally:
        if study.poll() is None:
            study.terminate()
            study.wait()
        server.terminate()
        server.wait()
        destination.clean()
    if code < 0:  # killed by a signal: the study itself failed
        print(f"mrnav.study: the study's process was ended by signal {signal.Signals(-code).name}; no output was "
              "written.", file=sys.stderr)
        code = FAILED
    sys.exit(code)

