// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavMedicalImageReader
 * @brief Reads NIfTI, NRRD, MetaImage and DICOM series with ITK into patient coordinates.
 *
 * FileName is a .nii / .nii.gz / .nrrd / .nhdr / .mha / .mhd file, or a DICOM file or folder
 * (the series it holds is read). The output vtkImageData carries ITK's physical frame: origin,
 * spacing and direction in LPS mm (as ITK and DICOM use them), or in RAS with OutputRAS (3D
 * Slicer's and VMTK's frame: x and y negated). The scalars are the voxel intensities as float
 * (point array "ImageScalars"). The header is read first: an image of more than
 * MaximumVoxels voxels, or of more than 3 dimensions, is refused before any allocation (a 2-D
 * image is read as one slice). Under MPI each process reads its piece of the extent.
 */
#ifndef vtkMRNavMedicalImageReader_h
#define vtkMRNavMedicalImageReader_h

#include "MRNavImagingModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class MRNAVIMAGING_EXPORT vtkMRNavMedicalImageReader : public vtkImageAlgorithm
{
public:
  static vtkMRNavMedicalImageReader* New();
  vtkTypeMacro(vtkMRNavMedicalImageReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  /// Output in RAS (x and y negated) instead of ITK's LPS.
  vtkSetMacro(OutputRAS, bool);
  vtkGetMacro(OutputRAS, bool);
  vtkBooleanMacro(OutputRAS, bool);

  /// Whether this reader can read the file (for ParaView's reader factory).
  int CanReadFile(const char* name);

  static constexpr double MaximumVoxels = 2.0e9;

protected:
  vtkMRNavMedicalImageReader();
  ~vtkMRNavMedicalImageReader() override = default;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  bool OutputRAS = false;
  std::string InformationError; ///< set when the header could not be read

private:
  vtkMRNavMedicalImageReader(const vtkMRNavMedicalImageReader&) = delete;
  void operator=(const vtkMRNavMedicalImageReader&) = delete;
};

#endif
