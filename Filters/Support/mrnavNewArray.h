// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helper shared by MRNav's filters: output arrays for large results.
#ifndef mrnavNewArray_h
#define mrnavNewArray_h

#include "vtkAbstractArray.h"
#include "vtkSmartPointer.h"

#include <cstdlib>

#include <sys/mman.h>

namespace mrnav
{
// Fresh memory costs a page fault per 4 KiB page on first touch; on the output arrays of a
// large resampling that was 90% of the filter's time (see the benchmark). Blocks of 2 MiB or
// more are therefore allocated 2 MiB-aligned and advised as transparent huge pages.
template <class ArrayT>
inline vtkSmartPointer<ArrayT> NewArray(const char* name, int components, vtkIdType tuples)
{
  using Value = typename ArrayT::ValueType;
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  const vtkIdType values = components * tuples;
  const std::size_t bytes = sizeof(Value) * static_cast<std::size_t>(values);
#ifdef MADV_HUGEPAGE
  constexpr std::size_t hugePage = std::size_t(2) << 20;
  void* memory = nullptr;
  if (bytes >= hugePage && posix_memalign(&memory, hugePage, bytes) == 0)
  {
    madvise(memory, bytes / hugePage * hugePage, MADV_HUGEPAGE);
    array->SetArray(static_cast<Value*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    return array;
  }
#endif
  array->SetNumberOfTuples(tuples);
  return array;
}

} // namespace mrnav

#endif
