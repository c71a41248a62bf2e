<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- MRNav 0.1's name of Centerline PCHIP (its label was Centerline PCHIP Resample), kept for one
       release so that old scripts, traces and menus still work: the same filter with every property
       inherited, and a warning with the new name each time one is made. ParaView gives every
       plugin filter a menu entry, so the old label shows in the Filters menu until then. To be
       removed in MRNav 0.3. -->
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlinePCHIPResample" class="vtkMRNavCenterlinePCHIP"
      label="Centerline PCHIP Resample" base_proxygroup="filters" base_proxyname="CenterlinePCHIP">
      <Deprecated deprecated_in="5.11 with MRNav 0.2" to_remove_in="5.11 with MRNav 0.3">CenterlinePCHIPResample is now CenterlinePCHIP, the same filter with the same properties: rename the call.</Deprecated>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
