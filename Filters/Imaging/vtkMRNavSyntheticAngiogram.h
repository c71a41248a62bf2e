// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavSyntheticAngiogram
 * @brief A synthetic angiogram of known geometry, and its true centerlines.
 *
 * The core's SyntheticAngiogram: a trunk (radius 4 mm x RadiusScale) along x through the
 * middle of the box, forking at 40 % into branches of 2.5 and 1.5 mm towards opposite corners,
 * bright (1000) on dark (100) with a one-voxel partial-volume wall and Gaussian noise. Output 0:
 * the image (point scalars Intensity; origin 0, Spacing mm). Output 1: the true centerlines, one
 * polyline from the trunk's inlet to each outlet, with MaximumInscribedSphereRadius (mm).
 */
#ifndef vtkMRNavSyntheticAngiogram_h
#define vtkMRNavSyntheticAngiogram_h

#include "MRNavImagingModule.h"
#include "vtkImageAlgorithm.h"

class MRNAVIMAGING_EXPORT vtkMRNavSyntheticAngiogram : public vtkImageAlgorithm
{
public:
  static vtkMRNavSyntheticAngiogram* New();
  vtkTypeMacro(vtkMRNavSyntheticAngiogram, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  vtkSetMacro(Spacing, double);
  vtkGetMacro(Spacing, double);
  vtkSetMacro(RadiusScale, double);
  vtkGetMacro(RadiusScale, double);
  vtkSetMacro(Noise, double);
  vtkGetMacro(Noise, double);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);

protected:
  vtkMRNavSyntheticAngiogram();
  ~vtkMRNavSyntheticAngiogram() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Dimensions[3] = { 128, 96, 64 };
  double Spacing = 0.4, RadiusScale = 1.0, Noise = 50.0;
  int Seed = 1;

private:
  vtkMRNavSyntheticAngiogram(const vtkMRNavSyntheticAngiogram&) = delete;
  void operator=(const vtkMRNavSyntheticAngiogram&) = delete;
};

#endif
