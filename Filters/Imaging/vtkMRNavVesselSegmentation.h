// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavVesselSegmentation
 * @brief Vessels of an MR (or CT) angiogram: Hessian vesselness, threshold, connected component.
 *
 * Multi-scale Hessian vesselness (the generalised Frangi measure of ITK's
 * HessianToObjectnessMeasureImageFilter, ObjectDimension 1, inside
 * MultiScaleHessianBasedMeasureImageFilter, computed by mrnav::Vesselness with closed-form
 * eigenvalues: equal to ITK's to 1e-5), then a
 * threshold (Otsu on the voxels with vesselness > 0, or ThresholdValue), the connected component
 * that holds SeedPoint (mm) or else the largest, grown to the lumen's half-maximum edge
 * (GrowToEdge), and optional hole filling. Output 0: the image
 * with point arrays Label (1 vessel, 0 else) and Vesselness, on the input's grid (origin,
 * spacing and direction kept). Output 1: the lumen surface (flying edges at 0.5 of Label, in the
 * same physical frame), optionally smoothed. With SigmaMinimum = SigmaMaximum = 1, one step,
 * Alpha = Beta = 0.5, Gamma = 5, ScaleVesselness off and BrightVessels on, the vesselness is
 * VMTK's vmtkimagevesselenhancement (Frangi) with its defaults (AutomaticScales off).
 *
 * By default the scales come from the image (AutomaticScales): from 1.5 voxels to a third of
 * the largest lumen radius found around the seed point (or in the brightest structures), on a
 * decimated copy (VesselScales.h). An image of two values (a binary label, e.g. a TOF-MRA's vessel label) is
 * taken as the lumen itself: its component holding the seed, with its wall blurred by half a
 * voxel, and no vesselness measured.
 *
 * In parallel (pvbatch or pvserver under MPI, one piece per process) the work is spread: each
 * process asks its input for a slab of the image along z and the few ghost planes that the
 * growth and the lumen level need (mrnav::GhostPlanes), computes the vesselness with every
 * Gaussian pass along whole lines (the z passes on slabs along y, exchanged between processes),
 * reduces Otsu's histogram, the medians and the connected components exactly over the processes,
 * and hands each process its piece of the result: the label equals one process's, voxel for
 * voxel, and a process holds about its share of the image rather than all of it.
 */
#ifndef vtkMRNavVesselSegmentation_h
#define vtkMRNavVesselSegmentation_h

#include "MRNavImagingModule.h"
#include "vtkImageAlgorithm.h"

namespace mrnav
{
struct SegmentationOptions; // LumenSegmentation.h (ITK: not for this header's users)
struct Segmentation;
}

class MRNAVIMAGING_EXPORT vtkMRNavVesselSegmentation : public vtkImageAlgorithm
{
public:
  static vtkMRNavVesselSegmentation* New();
  vtkTypeMacro(vtkMRNavVesselSegmentation, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ThresholdModes
  {
    OTSU = 0,
    VALUE = 1
  };

  ///@{
  /// Scales (mm) of the vesselness and the number of (logarithmic) steps between them.
  /// On (the default): the scales from the image (the lumen radii present, VesselScales.h), and
  /// SigmaMinimum, SigmaMaximum and NumberOfSigmaSteps unused; the scales used go to the output's
  /// field data (SigmaMinimumUsed, SigmaMaximumUsed, NumberOfSigmaStepsUsed).
  vtkSetMacro(AutomaticScales, bool);
  vtkGetMacro(AutomaticScales, bool);
  vtkBooleanMacro(AutomaticScales, bool);
  vtkSetMacro(SigmaMinimum, double);
  vtkGetMacro(SigmaMinimum, double);
  vtkSetMacro(SigmaMaximum, double);
  vtkGetMacro(SigmaMaximum, double);
  vtkSetMacro(NumberOfSigmaSteps, int);
  vtkGetMacro(NumberOfSigmaSteps, int);
  ///@}
  ///@{
  /// Frangi's parameters (ITK's Alpha, Beta, Gamma), ScaleObjectnessMeasure and bright vessels.
  vtkSetMacro(Alpha, double);
  vtkGetMacro(Alpha, double);
  vtkSetMacro(Beta, double);
  vtkGetMacro(Beta, double);
  vtkSetMacro(Gamma, double);
  vtkGetMacro(Gamma, double);
  vtkSetMacro(ScaleVesselness, bool);
  vtkGetMacro(ScaleVesselness, bool);
  vtkSetMacro(BrightVessels, bool);
  vtkGetMacro(BrightVessels, bool);
  ///@}
  ///@{
  /// Threshold of the vesselness: Otsu's, or ThresholdValue.
  vtkSetClampMacro(ThresholdMode, int, OTSU, VALUE);
  vtkGetMacro(ThresholdMode, int);
  vtkSetMacro(ThresholdValue, double);
  vtkGetMacro(ThresholdValue, double);
  ///@}
  ///@{
  /// The component kept: the one holding SeedPoint (mm) when UseSeedPoint, else the largest.
  vtkSetMacro(UseSeedPoint, bool);
  vtkGetMacro(UseSeedPoint, bool);
  vtkSetVector3Macro(SeedPoint, double);
  vtkGetVector3Macro(SeedPoint, double);
  ///@}
  ///@{
  /// Grow the vesselness core to the lumen's edge: into connected voxels within MaximumGrowth mm
  /// of it whose intensity passes the level EdgeFraction of the way from the background's median
  /// to the lumen's (0.5: the half-maximum edge; the lumen's from the core's interior or the
  /// vesselness's ridge, LumenSegmentation.h). The Hessian's response falls off inside
  /// the wall, so without it the label is the vessel's core (radius about 25 % short).
  vtkSetMacro(GrowToEdge, bool);
  vtkGetMacro(GrowToEdge, bool);
  vtkSetMacro(EdgeFraction, double);
  vtkGetMacro(EdgeFraction, double);
  vtkSetMacro(MaximumGrowth, double);
  vtkGetMacro(MaximumGrowth, double);
  ///@}
  ///@{
  /// Fill cavities inside the label.
  vtkSetMacro(FillHoles, bool);
  vtkGetMacro(FillHoles, bool);
  ///@}
  /// Windowed-sinc smoothing passes of the surface (0: none).
  vtkSetMacro(SurfaceSmoothingIterations, int);
  vtkGetMacro(SurfaceSmoothingIterations, int);

protected:
  vtkMRNavVesselSegmentation();
  ~vtkMRNavVesselSegmentation() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// This process's input extent when the work is spread over the processes (one piece per
  /// process, at least one z plane each): its slab and ghost planes; false when every process
  /// takes the whole image.
  bool SpreadExtent(vtkInformation* input, vtkInformation* output, int extent[6]) const;
  /// The settings for the algorithm, with a warning (from process 0: `speaks`) for an ignored seed.
  void ReadSettings(mrnav::SegmentationOptions& options, bool speaks);
  /// Warns when what was found may be no vessel: a tiny label component, a low contrast to noise.
  void WarnOfWeakResult(const mrnav::Segmentation& result);

  bool AutomaticScales = true;
  double SigmaMinimum = 1.0, SigmaMaximum = 3.0;
  int NumberOfSigmaSteps = 3;
  double Alpha = 0.5, Beta = 0.5, Gamma = 5.0;
  bool ScaleVesselness = false, BrightVessels = true;
  int ThresholdMode = OTSU;
  double ThresholdValue = 0.05;
  bool UseSeedPoint = false;
  double SeedPoint[3] = { 0.0, 0.0, 0.0 };
  bool GrowToEdge = true;
  double EdgeFraction = 0.5, MaximumGrowth = 2.0;
  bool FillHoles = true;
  int SurfaceSmoothingIterations = 0;

private:
  vtkMRNavVesselSegmentation(const vtkMRNavVesselSegmentation&) = delete;
  void operator=(const vtkMRNavVesselSegmentation&) = delete;
};

#endif
