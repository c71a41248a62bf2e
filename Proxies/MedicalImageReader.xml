<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="MedicalImageReader" class="vtkMRNavMedicalImageReader" label="Medical Image Reader">
      <Documentation
        long_help="Reads NIfTI, NRRD, MetaImage and DICOM series with ITK, in patient coordinates (LPS mm, or RAS)."
        short_help="NIfTI, NRRD, MetaImage and DICOM images in patient coordinates.">
        ITK-based: .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, and DICOM series (a folder, or one file
        of the series). The image keeps ITK's origin, spacing and direction matrix in LPS mm, as
        ITK and DICOM use them, or RAS (3D Slicer's and VMTK's frame) with Output RAS. ParaView
        5.11 draws images along their axes, ignoring the direction matrix, but MRNav's filters
        use it. Damaged files (truncated, absurd sizes, unknown type, a missing series file)
        give one error and no image.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The image file, or a DICOM folder.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutputRAS" label="Output RAS" command="SetOutputRAS" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Output in RAS (x and y negated) instead of ITK's LPS.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz nrrd nhdr mha mhd dcm" file_description="MRNav medical image (ITK)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
