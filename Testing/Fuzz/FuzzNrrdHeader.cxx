// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a NRRD file through the reader's header check. Only the check's own error
// (std::invalid_argument) may leave it.
#include "ImageHeaders.h"

#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data), size));
  try
  {
    mrnav::headers::CheckNrrdHeader(stream, "fuzz.nrrd");
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
