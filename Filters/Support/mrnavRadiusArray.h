// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helper shared by MRNav's filters: the lumen radius array a filter reads.
#ifndef mrnavRadiusArray_h
#define mrnavRadiusArray_h

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkPointData.h"

#include <string>

namespace mrnav
{
/// The radius point array: the one selected as input array 0 of `algorithm`, none when the
/// selection is "None", else (empty or "Automatic", the GUI's first entry) the first of VMTK's
/// and MRNav's names that exists. Sets `error` (and returns null) when a named array is missing
/// or has more than one component.
inline vtkDataArray* FindRadiusArray(vtkAlgorithm* algorithm, vtkDataSet* input, std::string& error)
{
  const char* selected = nullptr;
  if (vtkInformation* info = algorithm->GetInputArrayInformation(0))
  {
    if (info->Has(vtkDataObject::FIELD_NAME()))
    {
      selected = info->Get(vtkDataObject::FIELD_NAME());
    }
  }
  vtkDataArray* radius = nullptr;
  const bool automatic = !selected || !*selected || std::string(selected) == "Automatic";
  if (!automatic && std::string(selected) != "None")
  {
    radius = input->GetPointData()->GetArray(selected);
    if (!radius)
    {
      error = std::string("The radius array '") + selected +
        "' is not a point array of the input; pick an existing point array, or None.";
      return nullptr;
    }
  }
  else if (automatic)
  {
    for (const char* name : { "Radius", "MaximumInscribedSphereRadius" })
    {
      if ((radius = input->GetPointData()->GetArray(name)))
      {
        break;
      }
    }
  }
  if (radius && radius->GetNumberOfComponents() != 1)
  {
    error = std::string("The radius array '") + radius->GetName() + "' has " +
      std::to_string(radius->GetNumberOfComponents()) +
      " components; it must have one (the lumen radius in mm).";
    return nullptr;
  }
  return radius;
}
} // namespace mrnav

#endif
