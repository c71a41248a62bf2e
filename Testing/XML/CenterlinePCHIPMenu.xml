<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The GUI: a Line source, then Filters > MRNav > Centerline PCHIP from the menu,
     Apply, colour by the filter's own Abscissa array (the step fails if the filter did not
     run), and compare the render view with the baseline. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="LineSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/MRNav" command="activate" arguments="CenterlinePCHIP" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="set_string" arguments="Abscissa" />
</pqevents>
