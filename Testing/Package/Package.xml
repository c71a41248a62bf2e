<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The installed package's GUI: Sources > Synthetic Angiogram, applied; the MRNav toolbar's
     study button on it (the installed mrnav.pipeline, run in ParaView's Python); then Filters >
     MRNav > Centerline PCHIP on the navigation, applied. None of them exists unless the
     MRNav plugin was loaded at start-up. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SyntheticAngiogram" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MRNavToolbar/MRNavStudy" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/MRNav" command="activate" arguments="CenterlinePCHIP" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
</pqevents>
