// SPDX-License-Identifier: BSD-3-Clause
#include "ImageHeaders.h"

#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrnav::headers
{
namespace
{
// A header longer than this is not a header: reading stops there rather than scanning a large
// binary file line by line.
constexpr std::size_t LongestHeader = 1 << 16;

std::string Number(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string Trim(const std::string& text)
{
  const std::size_t first = text.find_first_not_of(" \t\r");
  const std::size_t last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

double Determinant(const double m[3][3])
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
    m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Reads the header lines of `stream` (at most LongestHeader bytes in all) into `line` one by one.
class HeaderLines
{
public:
  HeaderLines(std::istream& stream, const std::string& name, const char* format)
    : Stream(stream)
    , Name(name)
    , Format(format)
  {
  }
  bool Next(std::string& line)
  {
    line.clear();
    char c;
    while (this->Stream.get(c))
    {
      if (++this->Read > LongestHeader)
      {
        throw std::invalid_argument(this->Name + ": its " + this->Format + " header does not end within " +
          std::to_string(LongestHeader / 1024) + " KiB; the file is damaged or not a " + this->Format +
          " file.");
      }
      if (c == '\n')
      {
        return true;
      }
      line += c;
    }
    this->Stream.clear(); // a last line without a newline: the stream stays at the end, not failed
    return !line.empty();
  }

private:
  std::istream& Stream;
  const std::string& Name;
  const char* Format;
  std::size_t Read = 0;
};

// The whitespace-separated numbers of a header value, each checked to be finite and within
// `largest`; `field` names it in the error.
std::vector<double> Numbers(const std::string& value, const std::string& field, double largest,
  const std::string& name, bool nanAllowed = false)
{
  std::vector<double> numbers;
  std::istringstream tokens(value);
  std::string token;
  while (tokens >> token)
  {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0')
    {
      throw std::invalid_argument(name + ": its header's " + field + " holds '" + token + "', not a number.");
    }
    if (!(nanAllowed && std::isnan(v)) && !(std::isfinite(v) && std::abs(v) <= largest))
    {
      throw std::invalid_argument(name + ": its header's " + field + " holds " + Number(v) +
        (std::isfinite(v) ? ", beyond any image" : ", not a finite number") + "; the header is damaged.");
    }
    numbers.push_back(v);
  }
  return numbers;
}

// The one whole number of a header value, within [lowest, highest]; `what` says what it must be.
double WholeNumber(const std::string& value, const std::string& field, double lowest, double highest,
  const char* what, const std::string& name)
{
  const std::vector<double> n = Numbers(value, field, std::numeric_limits<double>::max(), name);
  if (n.size() != 1 || !(n[0] >= lowest && n[0] <= highest) || n[0] != std::floor(n[0]))
  {
    throw std::invalid_argument(name + ": its header's " + field + ", '" + value + "', is not " + what + ".");
  }
  return n[0];
}

void CheckSizes(
  const std::vector<double>& sizes, std::size_t expected, const std::string& field, const std::string& name)
{
  if (expected && sizes.size() != expected)
  {
    throw std::invalid_argument(name + ": its header's " + field + " gives " + std::to_string(sizes.size()) +
      " sizes for " + std::to_string(expected) + " dimensions; the header is damaged.");
  }
  for (double s : sizes)
  {
    if (!(s >= 1.0) || s != std::floor(s))
    {
      throw std::invalid_argument(name + ": its header's " + field + " holds " + Number(s) +
        ", not a voxel count; the header is damaged.");
    }
  }
}

void CheckSpacings(const std::vector<double>& spacings, const std::string& field, const std::string& name)
{
  for (double s : spacings)
  {
    if (s == 0.0)
    {
      throw std::invalid_argument(
        name + ": its header's " + field + " holds a voxel size of 0; the header is damaged.");
    }
  }
}
} // namespace

NiftiLayout CheckNiftiHeader(const unsigned char* header, std::size_t size, const std::string& name)
{
  NiftiLayout layout;
  if (size < 348)
  {
    throw std::invalid_argument(name + " is too short for a NIfTI header (" + std::to_string(size) +
      " of 348 bytes; a corrupt .gz reads short too).");
  }
  std::int32_t first;
  std::memcpy(&first, header, 4);
  if (first == 540 || first == 0x1C020000)
  {
    return layout; // NIfTI-2: its header is left to ITK
  }
  const bool swap = first != 348;
  // A field's bytes in this machine's order.
  auto bytesAt = [&](std::size_t offset, std::size_t bytes)
  {
    std::array<unsigned char, 4> b{};
    std::memcpy(b.data(), header + offset, bytes);
    if (swap)
    {
      std::reverse(b.begin(), b.begin() + bytes);
    }
    return b;
  };
  auto real = [&](std::size_t offset)
  {
    float f;
    std::memcpy(&f, bytesAt(offset, 4).data(), 4);
    return static_cast<double>(f);
  };
  auto shortInt = [&](std::size_t offset)
  {
    std::int16_t v;
    std::memcpy(&v, bytesAt(offset, 2).data(), 2);
    return static_cast<int>(v);
  };
  if (swap)
  {
    std::int32_t swapped;
    std::memcpy(&swapped, bytesAt(0, 4).data(), 4);
    if (swapped != 348)
    {
      throw std::invalid_argument(name + ": its header's sizeof_hdr is " + std::to_string(first) +
        ", not 348; it is not a NIfTI-1 file (or its header is corrupt).");
    }
  }
  auto refuse = [&](const std::string& field, const std::string& why)
  {
    throw std::invalid_argument(name + ": the NIfTI header's " + field + " " + why +
      "; the header is corrupt (fix it, or set its sform_code and qform_code as the data allow).");
  };
  const int dims = shortInt(40);
  if (dims < 1 || dims > 7)
  {
    refuse("dim[0]", "is " + std::to_string(dims) + ", not 1 to 7");
  }
  double voxel[3] = { 1.0, 1.0, 1.0 }, extent[3] = { 0.0, 0.0, 0.0 };
  for (int d = 1; d <= std::min(dims, 3); ++d)
  {
    const double spacing = real(76 + 4 * d);
    if (!std::isfinite(spacing) || spacing == 0.0 || std::abs(spacing) > LargestVoxel)
    {
      refuse("pixdim[" + std::to_string(d) + "]", "is " + Number(spacing) + " mm, not a voxel size");
    }
    voxel[d - 1] = spacing;
    extent[d - 1] = std::max(0, shortInt(40 + 2 * d) - 1);
  }
  const int qformCode = shortInt(252), sformCode = shortInt(254);
  for (const auto& [field, code] :
    { std::pair<const char*, int>{ "qform_code", qformCode }, { "sform_code", sformCode } })
  {
    if (code < 0 || code > 5)
    {
      refuse(field, "is " + std::to_string(code) + ", not a NIfTI transform code (0 to 5)");
    }
  }
  double sform[3][4] = {};
  if (sformCode > 0)
  {
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 4; ++c)
      {
        sform[r][c] = real(280 + 16 * r + 4 * c);
        if (!std::isfinite(sform[r][c]) || std::abs(sform[r][c]) > FarthestMillimetres)
        {
          refuse(std::string("srow_") + "xyz"[r] + "[" + std::to_string(c) + "]",
            "is " + Number(sform[r][c]) +
              (std::isfinite(sform[r][c]) ? " mm, beyond any image" : ", not a number"));
        }
      }
    }
    const double m[3][3] = { { sform[0][0], sform[0][1], sform[0][2] },
      { sform[1][0], sform[1][1], sform[1][2] }, { sform[2][0], sform[2][1], sform[2][2] } };
    if (!(std::abs(Determinant(m)) > 1e-12))
    {
      refuse("sform", "is singular (its 3 x 3 part has no volume)");
    }
  }
  double qform[3][4] = {};
  if (qformCode > 0)
  {
    const double b = real(256), c = real(260), d = real(264);
    if (!std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d) || b * b + c * c + d * d > 1.0 + 1e-5)
    {
      refuse("qform quaternion (quatern_b, c, d)", "is not a rotation");
    }
    for (int k = 0; k < 3; ++k)
    {
      qform[k][3] = real(268 + 4 * k);
      if (!std::isfinite(qform[k][3]) || std::abs(qform[k][3]) > FarthestMillimetres)
      {
        refuse(std::string("qoffset_") + "xyz"[k], "is " + Number(qform[k][3]) + ", beyond any image");
      }
    }
    // NIfTI-1's quaternion to matrix, columns scaled by the voxel sizes (the third by qfac).
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    const double R[3][3] = { { a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c) },
      { 2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b) },
      { 2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b } };
    const double scale[3] = { std::abs(voxel[0]), std::abs(voxel[1]),
      (real(76) < 0.0 ? -1.0 : 1.0) * std::abs(voxel[2]) };
    for (int r = 0; r < 3; ++r)
    {
      for (int k = 0; k < 3; ++k)
      {
        qform[r][k] = R[r][k] * scale[k];
      }
    }
  }
  if (qformCode == 0 && sformCode == 0)
  {
    layout.Warnings.push_back(name +
      ": its NIfTI header sets neither a qform nor an sform, so the image is placed by its voxel sizes "
      "alone, "
      "at the origin, in no known orientation; positions and directions in the scanner are unknown.");
  }
  else if (qformCode > 0 && sformCode > 0)
  {
    // The farthest the two maps put one corner of the image apart.
    double apart = 0.0;
    for (int corner = 0; corner < 8; ++corner)
    {
      const double ijk[3] = { corner & 1 ? extent[0] : 0.0, corner & 2 ? extent[1] : 0.0,
        corner & 4 ? extent[2] : 0.0 };
      double squared = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        double difference = sform[r][3] - qform[r][3];
        for (int k = 0; k < 3; ++k)
        {
          difference += (sform[r][k] - qform[r][k]) * ijk[k];
        }
        squared += difference * difference;
      }
      apart = std::max(apart, std::sqrt(squared));
    }
    const double tolerance = 0.5 * std::min({ std::abs(voxel[0]), std::abs(voxel[1]), std::abs(voxel[2]) });
    if (apart > tolerance)
    {
      layout.Warnings.push_back(name + ": its NIfTI header's sform and qform disagree by up to " +
        Number(apart) +
        " mm at a corner of the image; the sform is used. If the qform is the right one, set sform_code to "
        "0.");
    }
  }
  layout.Nifti1 = true;
  layout.Swap = swap;
  layout.Datatype = shortInt(70);
  layout.VoxOffset = real(108);
  return layout;
}

std::size_t CountNonFiniteVoxels(const unsigned char* bytes, std::size_t count, int datatype, bool swap)
{
  const std::size_t width = datatype == 16 ? 4 : (datatype == 64 ? 8 : 0);
  if (width == 0)
  {
    return 0; // integer voxels are always finite
  }
  std::size_t nonFinite = 0;
  unsigned char v[8];
  for (std::size_t at = 0; at + width <= count; at += width)
  {
    std::memcpy(v, bytes + at, width);
    if (swap)
    {
      std::reverse(v, v + width);
    }
    double value;
    if (width == 4)
    {
      float f;
      std::memcpy(&f, v, 4);
      value = f;
    }
    else
    {
      std::memcpy(&value, v, 8);
    }
    nonFinite += std::isfinite(value) ? 0 : 1;
  }
  return nonFinite;
}

MetaImageLayout ReadMetaImageHeader(std::istream& stream, const std::string& name)
{
  MetaImageLayout layout;
  HeaderLines lines(stream, name, "MetaImage");
  std::string line;
  std::size_t dims = 0;
  while (lines.Next(line))
  {
    const std::size_t equals = line.find('=');
    const std::string key = Trim(line.substr(0, equals));
    const std::string value = equals == std::string::npos ? "" : Trim(line.substr(equals + 1));
    if (key == "NDims")
    {
      dims =
        static_cast<std::size_t>(WholeNumber(value, key, 1, 16, "a number of dimensions (1 to 16)", name));
    }
    else if (key == "DimSize")
    {
      CheckSizes(Numbers(value, key, 2147483647.0, name), dims, key, name);
    }
    else if (key == "ElementSpacing" || key == "ElementSize")
    {
      CheckSpacings(Numbers(value, key, LargestVoxel, name), key, name);
    }
    else if (key == "Offset" || key == "Position" || key == "Origin" || key == "CenterOfRotation")
    {
      Numbers(value, key, FarthestMillimetres, name);
    }
    else if (key == "TransformMatrix" || key == "Rotation" || key == "Orientation")
    {
      const std::vector<double> m = Numbers(value, key, 1e3, name);
      if (m.size() == 9)
      {
        const double matrix[3][3] = { { m[0], m[1], m[2] }, { m[3], m[4], m[5] }, { m[6], m[7], m[8] } };
        if (!(std::abs(Determinant(matrix)) > 1e-6))
        {
          throw std::invalid_argument(
            name + ": its header's " + key + " is singular, not a direction matrix; the header is damaged.");
        }
      }
    }
    else if (key == "CompressedData")
    {
      layout.Compressed = value == "True" || value == "true";
    }
    else if (key == "CompressedDataSize")
    {
      layout.CompressedSize =
        static_cast<unsigned long long>(WholeNumber(value, key, 0, 1e18, "a byte count", name));
    }
    else if (key == "ElementDataFile")
    {
      layout.DataFile = value;
      return layout;
    }
  }
  throw std::invalid_argument(
    name + ": its MetaImage header has no ElementDataFile line; the file is damaged or not a MetaImage.");
}

void CheckInflatesTo(
  std::istream& data, unsigned long long limit, unsigned long long expected, const std::string& name)
{
  z_stream z{};
  inflateInit2(&z, 47); // zlib or gzip header, as MetaIO reads them
  std::vector<unsigned char> in(1 << 16), out(1 << 18);
  unsigned long long left = limit;
  int status = Z_OK;
  while (status == Z_OK && left > 0)
  {
    data.read(reinterpret_cast<char*>(in.data()),
      static_cast<std::streamsize>(std::min<unsigned long long>(left, in.size())));
    const auto got = static_cast<unsigned long long>(data.gcount());
    if (got == 0)
    {
      break;
    }
    left -= got;
    z.next_in = in.data();
    z.avail_in = static_cast<uInt>(got);
    do
    {
      z.next_out = out.data();
      z.avail_out = static_cast<uInt>(out.size());
      status = inflate(&z, Z_NO_FLUSH);
    } while (status == Z_OK && z.avail_out == 0 && z.total_out <= expected);
    if (z.total_out > expected)
    {
      break; // more than declared: no need to inflate the rest
    }
  }
  const unsigned long long inflated = z.total_out;
  inflateEnd(&z);
  if (status != Z_STREAM_END || inflated != expected)
  {
    const bool zlibData = status == Z_STREAM_END || status == Z_OK || status == Z_BUF_ERROR;
    throw std::invalid_argument(name + ": its compressed image data " +
      (zlibData ? (inflated > expected ? "inflates to more than"
                                       : "inflates to " + std::to_string(inflated) + " of") +
            std::string(" the ") + std::to_string(expected) + " bytes its header declares"
                : std::string("is not zlib data (or is corrupt)")) +
      "; the file is damaged.");
  }
}

void CheckNrrdHeader(std::istream& stream, const std::string& name)
{
  HeaderLines lines(stream, name, "NRRD");
  std::string line;
  if (!lines.Next(line) || line.rfind("NRRD000", 0) != 0)
  {
    throw std::invalid_argument(
      name + " does not begin with NRRD's magic (NRRD0001 to NRRD0005); it is not a NRRD file.");
  }
  std::size_t dims = 0;
  while (lines.Next(line) && !Trim(line).empty())
  {
    const std::size_t colon = line.find(": "), pair = line.find(":=");
    if (line[0] == '#' || colon == std::string::npos || pair < colon)
    {
      continue; // a comment or a key/value pair (key:=value)
    }
    const std::string field = line.substr(0, colon), value = line.substr(colon + 2);
    if (field == "dimension")
    {
      dims =
        static_cast<std::size_t>(WholeNumber(value, field, 1, 16, "a number of dimensions (1 to 16)", name));
    }
    else if (field == "sizes")
    {
      CheckSizes(Numbers(value, field, 2147483647.0, name), dims, field, name);
    }
    else if (field == "spacings")
    {
      // NaN is NRRD's "no spacing" (a non-spatial axis).
      CheckSpacings(Numbers(value, field, LargestVoxel, name, true), field, name);
    }
    else if (field == "space directions" || field == "space origin")
    {
      const bool origin = field == "space origin";
      std::vector<std::vector<double>> vectors;
      std::istringstream tokens(value);
      std::string token;
      while (tokens >> token)
      {
        if (token == "none" && !origin)
        {
          continue;
        }
        if (token.size() < 2 || token.front() != '(' || token.back() != ')')
        {
          throw std::invalid_argument(name + ": its header's " + field + " holds '" + token +
            "', not a vector such as (1,0,0); the header is damaged.");
        }
        std::string inside = token.substr(1, token.size() - 2);
        std::replace(inside.begin(), inside.end(), ',', ' ');
        vectors.push_back(Numbers(inside, field, origin ? FarthestMillimetres : LargestVoxel, name));
        if (!origin &&
          std::all_of(vectors.back().begin(), vectors.back().end(), [](double v) { return v == 0.0; }))
        {
          throw std::invalid_argument(name +
            ": its header's space directions hold a zero vector (a voxel of no size); the header is "
            "damaged.");
        }
      }
      if (!origin && vectors.size() == 3 && vectors[0].size() == 3 && vectors[1].size() == 3 &&
        vectors[2].size() == 3)
      {
        const double m[3][3] = { { vectors[0][0], vectors[1][0], vectors[2][0] },
          { vectors[0][1], vectors[1][1], vectors[2][1] }, { vectors[0][2], vectors[1][2], vectors[2][2] } };
        if (!(std::abs(Determinant(m)) > 1e-12))
        {
          throw std::invalid_argument(name +
            ": its header's space directions are singular (the voxels have no volume); the header is "
            "damaged.");
        }
      }
    }
  }
}

void CheckFrame(
  const double spacing[3], const double origin[3], const double direction[9], const std::string& name)
{
  for (int k = 0; k < 3; ++k)
  {
    if (!(spacing[k] > 0.0 && spacing[k] <= LargestVoxel))
    {
      throw std::invalid_argument(name + ": its voxel size along axis " + std::to_string(k) + " is " +
        Number(spacing[k]) + " mm, not a voxel size; the header is damaged.");
    }
    if (!(std::abs(origin[k]) <= FarthestMillimetres))
    {
      throw std::invalid_argument(name + ": its origin's coordinate " + std::to_string(k) + " is " +
        Number(origin[k]) + " mm, beyond any image; the header is damaged.");
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a; b < 3; ++b)
    {
      double dot = 0.0;
      for (int r = 0; r < 3; ++r)
      {
        dot += direction[3 * r + a] * direction[3 * r + b];
      }
      if (!(std::abs(dot - (a == b ? 1.0 : 0.0)) <= 1e-3))
      {
        throw std::invalid_argument(name + ": its direction matrix is not a rotation (columns " +
          std::to_string(a) + " and " + std::to_string(b) + " have the product " + Number(dot) +
          "); the header's orientation is damaged.");
      }
    }
  }
}

double MemoryBudget()
{
  if (const char* text = std::getenv("MRNAV_MEMORY_BUDGET_GB"))
  {
    char* end = nullptr;
    const double gigabytes = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(gigabytes > 0.0) || !std::isfinite(gigabytes))
    {
      throw std::invalid_argument(std::string("MRNAV_MEMORY_BUDGET_GB is '") + text +
        "', not a number of gigabytes > 0; set it to one (e.g. 16) or unset it for half of this machine's "
        "memory.");
    }
    return gigabytes * 1e9;
  }
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? 0.5 * double(pages) * double(page) : 8.0 * 1073741824.0;
}

void CheckMemoryBudget(double voxels, int componentBytes, double compressedBytes, const std::string& name)
{
  const double needed = voxels * (componentBytes + 2.0 * sizeof(float)) + compressedBytes;
  const double budget = MemoryBudget();
  if (needed > budget)
  {
    std::ostringstream s;
    s.precision(3);
    s << name << ": reading it takes about " << needed / 1e9 << " GB (" << voxels << " voxels of "
      << componentBytes << " bytes, converted to float and copied out), beyond the memory budget of "
      << budget / 1e9
      << " GB; crop or downsample the image first, or raise the budget with MRNAV_MEMORY_BUDGET_GB.";
    throw std::invalid_argument(s.str());
  }
}

// The checks of whole files (ImageHeaders.h says what each does).

bool EndsWith(const std::string& name, const char* tail)
{
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.size() >= std::strlen(tail) &&
    lower.compare(lower.size() - std::strlen(tail), std::string::npos, tail) == 0;
}

// The data block's length: after the header in a LOCAL file, else the raw file's.
unsigned long long CheckMetaImageFile(const std::string& name, unsigned long long expected)
{
  std::ifstream stream(name, std::ios::binary);
  const MetaImageLayout layout = ReadMetaImageHeader(stream, name);
  std::ifstream detached;
  unsigned long long available = 0;
  if (layout.DataFile == "LOCAL")
  {
    available = std::filesystem::file_size(name) - static_cast<unsigned long long>(stream.tellg());
  }
  else if (!layout.DataFile.empty() && layout.DataFile.find('%') == std::string::npos &&
    layout.DataFile != "LIST")
  {
    const std::string raw =
      std::filesystem::absolute(std::filesystem::path(name).parent_path() / layout.DataFile)
        .lexically_normal();
    if (!std::filesystem::exists(raw))
    {
      throw std::invalid_argument("the data file " + raw + " of " + name + " is missing.");
    }
    available = std::filesystem::file_size(raw);
    detached.open(raw, std::ios::binary);
  }
  else
  {
    return 0; // a list of slice files: ITK checks them
  }
  const unsigned long long declared =
    layout.Compressed && layout.CompressedSize ? layout.CompressedSize : expected;
  if (available < declared)
  {
    throw std::invalid_argument(name + " is truncated: its image data holds " + std::to_string(available) +
      " of the " + std::to_string(declared) + " bytes its header declares.");
  }
  if (layout.Compressed)
  {
    CheckInflatesTo(detached.is_open() ? detached : stream,
      layout.CompressedSize ? layout.CompressedSize : available, expected, name);
    return layout.CompressedSize ? layout.CompressedSize : available;
  }
  return 0;
}

NiftiLayout CheckNiftiFile(const std::string& name)
{
  if (!(EndsWith(name, ".nii") || EndsWith(name, ".nii.gz") || EndsWith(name, ".hdr")))
  {
    return {};
  }
  unsigned char header[348] = {};
  gzFile file = gzopen(name.c_str(), "rb"); // reads plain files as they are
  const int got = file ? gzread(file, header, sizeof(header)) : -1;
  if (file)
  {
    gzclose(file);
  }
  NiftiLayout layout = CheckNiftiHeader(header, static_cast<std::size_t>(std::max(got, 0)), name);
  layout.Nifti1 = layout.Nifti1 && !EndsWith(name, ".hdr"); // voxels in the file itself
  return layout;
}

void CheckTextHeaderFile(const std::string& name)
{
  std::ifstream stream(name, std::ios::binary);
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    CheckNrrdHeader(stream, name);
  }
  else if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    ReadMetaImageHeader(stream, name);
  }
}

std::size_t CountNonFiniteNiftiFileVoxels(const std::string& name)
{
  const NiftiLayout layout = CheckNiftiFile(name);
  if (!layout.Nifti1 || !(layout.VoxOffset >= 348.0))
  {
    return 0;
  }
  gzFile file = gzopen(name.c_str(), "rb");
  if (!file)
  {
    return 0;
  }
  std::size_t count = 0;
  if (gzseek(file, static_cast<z_off_t>(layout.VoxOffset), SEEK_SET) >= 0)
  {
    std::vector<unsigned char> chunk(1 << 21); // a multiple of every voxel size
    int got;
    while ((got = gzread(file, chunk.data(), static_cast<unsigned>(chunk.size()))) > 0)
    {
      count +=
        CountNonFiniteVoxels(chunk.data(), static_cast<std::size_t>(got), layout.Datatype, layout.Swap);
    }
  }
  gzclose(file);
  return count;
}
} // namespace mrnav::headers
