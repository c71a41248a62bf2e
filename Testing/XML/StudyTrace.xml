<?xml version="1.0" ?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- The clicks the GUI's trace records (Testing/Python/TestTraceReplay.py): Sources > Synthetic
     Angiogram, Apply, and the MRNav toolbar's study button; then Sources > Sphere, the end of the
     recording. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SyntheticAngiogram" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/MRNavToolbar/MRNavStudy" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="SphereSource" />
</pqevents>
