// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helper shared by MRNav's filters: one-value field data arrays (the summaries).
#ifndef mrnavFieldData_h
#define mrnavFieldData_h

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <string>

namespace mrnav
{
inline void AddFieldValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

inline void AddFieldText(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}
} // namespace mrnav

#endif
