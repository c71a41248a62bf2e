# SPDX-License-Identifier: BSD-3-Clause
"""MRNav pipeline helpers for pvpython and pvbatch.

    import mrnav
    mrnav.load_plugin()                      # finds MRNav.so (see plugin_path)
    from paraview.simple import *
    path = CenterlinePCHIP(Input=reader, StepLength=0.1)
"""
import glob
import os

_loaded = None
# The checkout this package sits in: pvpython/mrnav/__init__.py -> the project's root.
SOURCE_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
try:  # the Debian package's layout (written at install time)
    from mrnav import installed
except ImportError:  # a checkout: the build tree beside it
    installed = None


def plugin_path():
    """Where MRNav.so is: $MRNAV_PLUGIN, then each folder of $PV_PLUGIN_PATH (and its
    MRNav/ subfolder), then where the package installed it, or in a checkout the build tree
    beside this package (build/lib/.../paraview-*/plugins)."""
    explicit = os.environ.get("MRNAV_PLUGIN")
    if explicit:
        if not os.path.isfile(explicit):
            raise FileNotFoundError(f"MRNAV_PLUGIN names {explicit}, which is not a file; "
                                    "point it at the built MRNav.so or unset it.")
        return explicit
    candidates = []
    for folder in filter(None, os.environ.get("PV_PLUGIN_PATH", "").split(os.pathsep)):
        candidates += [os.path.join(folder, "MRNav.so"), os.path.join(folder, "MRNav", "MRNav.so")]
    if installed:
        candidates.append(installed.PLUGIN)
    else:
        candidates += sorted(glob.glob(os.path.join(SOURCE_ROOT, "build", "lib", "**", "paraview-*",
                                                    "plugins", "MRNav", "MRNav.so"), recursive=True))
    for candidate in candidates:
        if os.path.isfile(candidate):
            return candidate
    if installed:
        raise FileNotFoundError(f"MRNav.so is not at {installed.PLUGIN}, where the mrnav package "
                                "put it: reinstall the package, or set MRNAV_PLUGIN.")
    raise FileNotFoundError("MRNav.so was not found: build the project (the README's test "
                            "command, scripts/test.sh) or set MRNAV_PLUGIN or PV_PLUGIN_PATH.")


def load_plugin():
    """Loads the MRNav plugin once in this process and, in a remote session (pvbatch's own or a
    pvserver's), on every server process unless the server has it already (a --multi-clients
    server keeps it from an earlier client); returns its path."""
    global _loaded
    from paraview import simple
    if _loaded is None:
        _loaded = plugin_path()
        simple.LoadPlugin(_loaded, remote=False, ns=None)
    if simple.servermanager.ActiveConnection.IsRemote() and not _loaded_on_server():
        simple.LoadPlugin(_loaded, remote=True, ns=None)
    return _loaded


def _loaded_on_server(name="MRNav"):
    from paraview import servermanager
    manager = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager()
    server = manager.GetRemoteInformation(servermanager.ActiveConnection.Session)
    return any(server.GetPluginName(i) == name and server.GetPluginLoaded(i)
               for i in range(server.GetNumberOfPlugins()))


def data_dir():
    """The shared validation data: $MRNAV_DATA_DIR, default ../shared/data beside the checkout."""
    return os.environ.get("MRNAV_DATA_DIR", os.path.join(os.path.dirname(SOURCE_ROOT), "shared", "data"))


def sample_path(name):
    """A file of the project's own Data/ folder (installed: /usr/share/mrnav)."""
    return os.path.join(installed.SAMPLES_DIR if installed else os.path.join(SOURCE_ROOT, "Data"), name)


class PipelineError(Exception):
    """A filter refused its input: the message is the filter's own sentence, with where."""


def update_or_raise(proxy, what):
    """update(), but a filter's error raises PipelineError("what: the filter's sentence.")."""
    data, errors = update(proxy)
    if errors:
        text = errors[0]
        text = text.split(": ", 1)[-1] if text.split(": ", 1)[0].isidentifier() else text  # "Filter: ..."
        raise PipelineError(f"{what}: {text.rstrip('.')}.")
    return data


def update(proxy, warnings=None):
    """Updates a pipeline stage and returns its output and the error messages its filter reported,
    each as the filter's own sentence (VTK's file, line and object prefix dropped); the errors are
    not printed. With a list `warnings`, the filter's warnings are appended to it the same way
    (and not printed either). In a remote session (Connect) the filters run on the server: their
    messages are those the server sends to this process's output window while the stage updates
    (printed there too), and the output is fetched."""
    from paraview import servermanager
    from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow
    algorithm = proxy.GetClientSideObject()
    observed = algorithm if algorithm is not None else vtkOutputWindow.GetInstance()
    errors = []

    def recorder(messages):
        def record(caller, event, message=None):
            text = (message or "").strip().splitlines()[-1:] or [""]
            messages.append(text[0].split("): ", 1)[-1])  # drop "Class (0x...): "
        record.CallDataType = 13  # VTK_STRING: the observer receives the message
        return record
    tags = [observed.AddObserver(vtkCommand.ErrorEvent, recorder(errors))]
    if warnings is not None:
        tags.append(observed.AddObserver(vtkCommand.WarningEvent, recorder(warnings)))
    try:
        proxy.UpdatePipeline()
    finally:
        for tag in tags:
            observed.RemoveObserver(tag)
    if algorithm is None:
        return servermanager.Fetch(proxy), errors
    return algorithm.GetOutputDataObject(0), errors
