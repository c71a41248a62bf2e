// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavCenterlineExtraction
 * @brief Centerlines of a vessel label image: minimal paths through the lumen.
 *
 * Input: a label image (the Label array of VesselSegmentation, or the first point scalars;
 * voxels > 0.5 are lumen). The distance to the wall D (mm: to the nearest background voxel,
 * ITK's Danielsson distance map)
 * sets the speed (D / Dmax)^CostPower of a fast-marching front from the source (ITK's
 * FastMarchingImageFilter); each target is joined to the source by steepest descent on the
 * arrival time, so every line runs from the source to its target and the lines share their
 * trunk, as VMTK's centerlines do. SourcePoint and the TargetPoints (mm, the image's physical
 * frame) snap to the nearest lumen voxel. Without a source, the source is one end of the longest
 * geodesic path. Without targets every outlet of the tree reached from the source is a target, as
 * VMTK's network extraction finds them (mrnav::Outlets): the farthest end first (line 0, the
 * longest), then each end whose branch runs at least MinimumBranchLength beyond the lumen the
 * lines before it claim, twice as long as it is wide, with a median radius of at least
 * MinimumBranchRadius; field data OutletsPassedOver counts the ends passed over. Automatic ends
 * (the farthest voxels, on the tips' walls) are moved in off the wall and across the tip's cap, to
 * within half the local radius (mrnav::TrimAutomaticEnds). Each point is then centred: it
 * climbs the trilinear D across the vessel (within the plane normal to the path) by at most a voxel. Point
 * array MaximumInscribedSphereRadius (mm): D there less half the largest voxel spacing, because D reaches the
 * first background voxel's centre and the lumen's surface lies up to half a voxel nearer. Cell array Length
 * (mm). The output feeds CenterlinePCHIP. Only the label's bounding box (with one voxel of background around
 * it) is used, so a vessel that fills a small part of a large image costs that part. In parallel (one piece
 * per process, as pvbatch and pvserver under MPI ask) each process takes its piece of the label, the bounding
 * box is reduced over the processes, and process 0 gathers just that box — the label at one byte per voxel,
 * and the LumenLevel when there is one — and outputs the lines, the others nothing (a minimal path is
 * global). The Vessel Segmentation upstream thus stays spread over the processes.
 */
#ifndef vtkMRNavCenterlineExtraction_h
#define vtkMRNavCenterlineExtraction_h

#include "MRNavImagingModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <array>
#include <string>
#include <vector>

namespace mrnav
{
struct ExtractionOptions; // CenterlinePaths.h (ITK: not for this header's users)
}

class MRNAVIMAGING_EXPORT vtkMRNavCenterlineExtraction : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavCenterlineExtraction* New();
  vtkTypeMacro(vtkMRNavCenterlineExtraction, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The source (mm); without UseSourcePoint one end of the longest geodesic path.
  vtkSetMacro(UseSourcePoint, bool);
  vtkBooleanMacro(UseSourcePoint, bool);
  vtkGetMacro(UseSourcePoint, bool);
  vtkSetVector3Macro(SourcePoint, double);
  vtkGetVector3Macro(SourcePoint, double);
  ///@}
  ///@{
  /// Targets (mm); none: every outlet of the tree reached from the source.
  void AddTargetPoint(double x, double y, double z);
  void RemoveAllTargetPoints();
  ///@}
  ///@{
  /// Without targets: the shortest branch (mm beyond the lumen the other lines claim) and the
  /// narrowest (its median radius, mm) that counts as an outlet. Both are ignored with targets.
  vtkSetMacro(MinimumBranchLength, double);
  vtkGetMacro(MinimumBranchLength, double);
  vtkSetMacro(MinimumBranchRadius, double);
  vtkGetMacro(MinimumBranchRadius, double);
  ///@}
  /// Exponent p of the speed (D / Dmax)^p: larger keeps the paths nearer the lumen's middle.
  vtkSetMacro(CostPower, double);
  vtkGetMacro(CostPower, double);

protected:
  vtkMRNavCenterlineExtraction();
  ~vtkMRNavCenterlineExtraction() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The sentence refusing a bad setting, empty when they are good.
  std::string SettingsProblem() const;
  /// The settings for the algorithm, with a warning for each that is set but ignored.
  void ReadSettings(mrnav::ExtractionOptions& options);

  bool UseSourcePoint = false;
  double SourcePoint[3] = { 0.0, 0.0, 0.0 };
  std::vector<std::array<double, 3>> TargetPoints;
  double CostPower = 2.0;
  double MinimumBranchLength = 5.0;
  double MinimumBranchRadius = 0.0;

private:
  vtkMRNavCenterlineExtraction(const vtkMRNavCenterlineExtraction&) = delete;
  void operator=(const vtkMRNavCenterlineExtraction&) = delete;
};

#endif
