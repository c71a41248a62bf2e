<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The GUI study: Sources > Synthetic Angiogram, Apply, then the MRNav toolbar's "MRNav Study"
     button builds segmentation, centerline, PCHIP path, corridor and navigation on it, with the
     line chart of the navigation beside the render view (Frame.1 of the split layout). The render
     view, framed on the white planned and red actual paths, is compared with the baseline at
     600x600, so that a changed trajectory fails the comparison. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SyntheticAngiogram" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MRNavToolbar/MRNavStudy" command="activate" arguments="" />
  <pqcompareview object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.1/CentralWidgetFrame/Viewport"
                 baseline="$PARAVIEW_DATA_ROOT/Baseline/StudyToolbar.png" width="600" height="600" />
</pqevents>
