<?xml version="1.0" ?>
<!-- The installed package's GUI: Sources > Synthetic Angiogram and Filters > MRNav > Vessel
     Segmentation, each applied; both exist only when the MRNav plugin was loaded at start-up. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SyntheticAngiogram" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/MRNav" command="activate" arguments="VesselSegmentation" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
