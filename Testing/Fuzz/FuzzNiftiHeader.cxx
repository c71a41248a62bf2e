// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a NIfTI file's first bytes through the reader's header check and its count
// of non-finite voxels. Only the check's own error (std::invalid_argument) may leave it.
#include "ImageHeaders.h"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const mrnav::headers::NiftiLayout layout = mrnav::headers::CheckNiftiHeader(data, size, "fuzz.nii");
    if (layout.Nifti1 && layout.VoxOffset >= 348.0 && layout.VoxOffset < double(size))
    {
      const auto offset = static_cast<std::size_t>(layout.VoxOffset);
      mrnav::headers::CountNonFiniteVoxels(data + offset, size - offset, layout.Datatype, layout.Swap);
    }
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
