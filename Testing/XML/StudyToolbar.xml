<?xml version="1.0" ?>
<!-- The GUI study: Sources > Synthetic Angiogram, Apply, then the MRNav toolbar's "MRNav Study"
     button builds segmentation, centerline, PCHIP path, corridor and navigation on it; the render
     view (vessel surface, white path and corridor, red actual path) is compared with the
     baseline, and the line chart of the navigation opens beside it. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SyntheticAngiogram" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MRNavToolbar/MRNavStudy" command="activate" arguments="" />
</pqevents>
