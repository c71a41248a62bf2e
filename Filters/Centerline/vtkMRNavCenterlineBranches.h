// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavCenterlineBranches
 * @brief Splits centerlines that share a trunk into branches, with VMTK's branch arrays.
 *
 * Lines from one source to several targets (Centerline Extraction's, VMTK's) share their trunk.
 * Each line is cut into tracts where it parts from another line (within SharedTolerance mm) and
 * where it leaves the other's lumen (its radius); tracts that the same lines run through form a
 * group, as vmtkbranchextractor groups them. The numerics live in mrnav::SplitBranches.
 *
 * Output 0: one polyline per tract, with the input's point arrays and the cell arrays
 * CenterlineIds (the input line), TractIds (the index along it), GroupIds (the branch),
 * Blanking (1 for a bifurcation) and Length (mm). Output 1: the bifurcation points (vertices)
 * with the GroupIds of their blanked group.
 */
#ifndef vtkMRNavCenterlineBranches_h
#define vtkMRNavCenterlineBranches_h

#include "MRNavCenterlineModule.h"
#include "vtkDataObject.h"
#include "vtkPolyDataAlgorithm.h"

class MRNAVCENTERLINE_EXPORT vtkMRNavCenterlineBranches : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavCenterlineBranches* New();
  vtkTypeMacro(vtkMRNavCenterlineBranches, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The radius point array by name (input array 0): empty looks for Radius, then VMTK's
  /// MaximumInscribedSphereRadius; "None": a bifurcation ends where the lines part.
  void SetRadiusArrayName(const char* name)
  {
    this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name ? name : "");
  }
  ///@{
  /// Lines closer than this (mm) are one: their shared trunk.
  vtkSetMacro(SharedTolerance, double);
  vtkGetMacro(SharedTolerance, double);
  ///@}

protected:
  vtkMRNavCenterlineBranches();
  ~vtkMRNavCenterlineBranches() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  double SharedTolerance = 0.05;

private:
  vtkMRNavCenterlineBranches(const vtkMRNavCenterlineBranches&) = delete;
  void operator=(const vtkMRNavCenterlineBranches&) = delete;
};

#endif
