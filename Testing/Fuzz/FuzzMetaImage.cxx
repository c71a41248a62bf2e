// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a MetaImage file through the reader's header check and, for compressed LOCAL
// data, its inflation check. The first two bytes choose the byte count the image's dimensions
// would declare (ITK computes it in the reader), up to 64 KiB. Only the checks' own error
// (std::invalid_argument) may leave it.
#include "ImageHeaders.h"

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2)
  {
    return 0;
  }
  const unsigned long long expected = data[0] | (data[1] << 8);
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data) + 2, size - 2));
  try
  {
    const mrnav::headers::MetaImageLayout layout = mrnav::headers::ReadMetaImageHeader(stream, "fuzz.mha");
    if (layout.Compressed && layout.DataFile == "LOCAL")
    {
      const auto at = static_cast<unsigned long long>(stream.tellg());
      const unsigned long long available = size - 2 - at;
      mrnav::headers::CheckInflatesTo(stream,
        layout.CompressedSize ? std::min(layout.CompressedSize, available) : available, expected, "fuzz.mha");
    }
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}
