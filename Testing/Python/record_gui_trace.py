# SPDX-License-Identifier: BSD-3-Clause
"""Run by the ParaView GUI at start-up (`paraview --script=record_gui_trace.py --test-script=
StudyTrace.xml --exit`): starts the GUI's trace (what Tools > Start Trace starts) before the XML
plays the user's clicks. The XML's last click, Sources > Sphere, marks the end: when that sphere
becomes the active source, the trace so far (the study, complete; the sphere's own creation not
yet written) goes to $MRNAV_TRACE_OUTPUT (.py) and the navigation's results beside it (.json,
with whether the session is remote and its number of server processes).
(Stopping the trace there, inside a traced call, would break the call.)"""
import json
import os

from paraview import servermanager, simple, smtrace

RESULTS = ("Reached", "EndReason", "TimeToTarget", "RMSError", "MaxError", "WallContacts", "PeakGradient")
output = os.environ["MRNAV_TRACE_OUTPUT"]
smtrace.start_trace()
selection = servermanager.ProxyManager().GetSelectionModel("ActiveSources")


def study_built(model, event):
    marker = model.GetCurrentProxy()
    if marker is None or marker.GetXMLName() != "SphereSource":
        return
    model.RemoveObserver(observer)
    navigation = simple.FindSource("Navigation")
    with open(output, "w") as stream:
        stream.write(smtrace.get_current_trace_output())
    data = servermanager.Fetch(navigation)
    connection = servermanager.ActiveConnection
    with open(os.path.splitext(output)[0] + ".json", "w") as stream:
        json.dump(dict({n: str(data.GetFieldData().GetAbstractArray(n).GetValue(0)) for n in RESULTS},
                       remote=bool(connection.IsRemote()), partitions=connection.GetNumberOfDataPartitions()), stream)


observer = selection.AddObserver("CurrentChangedEvent", study_built)
