// SPDX-License-Identifier: BSD-3-Clause
#ifndef MRNAV_IMAGE_HEADERS_H
#define MRNAV_IMAGE_HEADERS_H
/**
 * The Medical Image Reader's checks of image headers, made before ITK reads a file: ITK hands
 * a header's orientation to vnl, which aborts the process on a non-finite matrix and loops for
 * ever in its SVD on an absurd one, and several of its readers report damaged data only on the
 * console. Plain C++ on bytes and streams (no VTK, no ITK), so that the fuzz targets in
 * Testing/Fuzz run exactly what the reader runs. Each check throws std::invalid_argument with a
 * sentence that names the file, the field and what is wrong with it. The checks of whole files
 * (the last five) read them with the standard library and zlib.
 */

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace mrnav::headers
{
/// mm: 10 km, far beyond any scanner's field of view; a coordinate beyond it is a damaged header.
constexpr double FarthestMillimetres = 1e7;
/// mm: a voxel larger than a metre is a damaged header too.
constexpr double LargestVoxel = 1e6;

/// Where a NIfTI-1 file keeps its voxels, from its header, and what the reader should say.
struct NiftiLayout
{
  bool Nifti1 = false; ///< false for NIfTI-2, whose header is left to ITK
  bool Swap = false;   ///< the header's byte order is not this machine's
  int Datatype = 0;
  double VoxOffset = 0.0;
  std::vector<std::string> Warnings;
};

/// Checks the first `size` bytes of a NIfTI header (348 are needed): sizeof_hdr, dim[0], the voxel
/// sizes, the sform and qform codes, the sform rows (finite, within FarthestMillimetres, not
/// singular) and the qform (a rotation, finite offsets). Warns when both forms are set and
/// disagree by more than half a voxel at a corner of the image (ITK uses the sform).
NiftiLayout CheckNiftiHeader(const unsigned char* bytes, std::size_t size, const std::string& name);

/// The number of NaN and infinite voxels among `count` bytes of NIfTI float (16) or double (64)
/// voxels; 0 for other data types.
std::size_t CountNonFiniteVoxels(const unsigned char* bytes, std::size_t count, int datatype, bool swap);

/// What a MetaImage header says about its data.
struct MetaImageLayout
{
  bool Compressed = false;
  unsigned long long CompressedSize = 0; ///< 0 when the header does not say
  std::string DataFile;                  ///< LOCAL, a file name, LIST or a pattern
};

/// Reads a MetaImage header from `stream` up to its ElementDataFile line (the stream is then at
/// the data of a LOCAL file), checking the sizes, the spacing, the offset and the direction.
MetaImageLayout ReadMetaImageHeader(std::istream& stream, const std::string& name);

/// Inflates zlib or gzip data from `data` (at most `limit` bytes of it, into a scratch buffer) and
/// checks that it gives exactly `expected` bytes: MetaIO says so only on its console, and returns
/// zeros or garbage.
void CheckInflatesTo(
  std::istream& data, unsigned long long limit, unsigned long long expected, const std::string& name);

/// Checks a NRRD header read from `stream` (up to its blank line): the magic, the dimension, the
/// sizes, the spacings, the space directions and the space origin.
void CheckNrrdHeader(std::istream& stream, const std::string& name);

/// Checks the frame ITK read (all formats): finite positive spacing, a finite origin within
/// FarthestMillimetres, and a finite direction matrix whose columns are unit and orthogonal
/// within 1e-3.
void CheckFrame(
  const double spacing[3], const double origin[3], const double direction[9], const std::string& name);

/// Bytes: the memory budget of one image read (MRNAV_MEMORY_BUDGET_GB, else half of this machine's
/// memory, else 8 GiB when that is unknown); a variable that is no positive number is refused.
double MemoryBudget();

/// Refuses an image whose reading would take more than MemoryBudget(): `voxels` voxels of
/// `componentBytes` bytes in the file (read into a buffer of that type, converted to float by ITK,
/// then copied to VTK's float array), plus `compressedBytes` held while inflating.
void CheckMemoryBudget(double voxels, int componentBytes, double compressedBytes, const std::string& name);

/// True when `name` ends with `tail` (lower case), in any case.
bool EndsWith(const std::string& name, const char* tail);

/// The NIfTI-1 header of a .nii, .nii.gz or .hdr file (its first 348 bytes), checked as
/// CheckNiftiHeader does; other files pass with an empty layout.
NiftiLayout CheckNiftiFile(const std::string& name);

/// The text header of a NRRD (.nrrd, .nhdr) or MetaImage (.mha, .mhd) file, checked; other files pass.
void CheckTextHeaderFile(const std::string& name);

/// MetaImage's reader reports a short or damaged data block only on the console and returns
/// what it read: the header is checked, and the block's length (LOCAL or a raw file) and, when
/// compressed, what it inflates to, against the `expected` bytes. Returns the bytes of
/// compressed data (0 when uncompressed), which MetaIO holds while it inflates them.
unsigned long long CheckMetaImageFile(const std::string& name, unsigned long long expected);

/// ITK's NIfTI reader (nifti1_io) sets NaN and infinite float voxels to 0 without a word: they
/// are counted from the file itself, so that the reader can say so.
std::size_t CountNonFiniteNiftiFileVoxels(const std::string& name);
} // namespace mrnav::headers

#endif
