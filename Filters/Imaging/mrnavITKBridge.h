// SPDX-License-Identifier: BSD-3-Clause
// The one place MRNav maps images between VTK and ITK: origin, spacing and the direction matrix
// carried both ways (for an image, or a part of it that processes gather or hand on); ITK's
// exceptions and progress reported through the VTK algorithm.
#ifndef mrnavITKBridge_h
#define mrnavITKBridge_h

#include "itkCommand.h"
#include "itkImage.h"
#include "itkImageRegionConstIterator.h"
#include "itkProcessObject.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <string>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;

/// An ITK image (allocated, not filled) of the part `extent` of `image`'s grid, in its physical
/// frame.
template <class T = float>
typename itk::Image<T, 3>::Pointer ImageOfExtent(vtkImageData* image, const int extent[6])
{
  auto out = itk::Image<T, 3>::New();
  typename itk::Image<T, 3>::RegionType region;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, std::max(0, extent[2 * c + 1] - extent[2 * c] + 1));
  }
  out->SetRegions(region);
  out->SetSpacing(image->GetSpacing());
  // ITK's index 0 is the first voxel of the extent, which need not be VTK's index 0.
  double origin[3];
  image->TransformIndexToPhysicalPoint(extent[0], extent[2], extent[4], origin);
  out->SetOrigin(origin);
  typename itk::Image<T, 3>::DirectionType direction;
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      direction(r, c) = d->GetElement(r, c);
    }
  }
  out->SetDirection(direction);
  out->Allocate();
  return out;
}

/// A float ITK image of the first component of `scalars` on `image`'s grid (a copy), of the part
/// `extent` of it (by default all of it).
inline FloatImage::Pointer ToITK(vtkImageData* image, vtkDataArray* scalars, const int* extent = nullptr)
{
  const int* held = image->GetExtent();
  extent = extent ? extent : held;
  FloatImage::Pointer out = ImageOfExtent(image, extent);
  float* buffer = out->GetBufferPointer();
  const vtkIdType nx = held[1] - held[0] + 1, ny = held[3] - held[2] + 1;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      const vtkIdType row = ((k - held[4]) * ny + (j - held[2])) * nx - held[0];
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        *buffer++ = static_cast<float>(scalars->GetComponent(row + i, 0));
      }
    }
  }
  return out;
}

/// The ITK region of a VTK extent, for an image whose index 0 is the voxel `first` (x, -, y, -,
/// z, - as an extent's minima).
inline itk::ImageRegion<3> ExtentRegion(const int extent[6], const int first[6])
{
  itk::ImageRegion<3> region;
  for (int c = 0; c < 3; ++c)
  {
    region.SetIndex(c, extent[2 * c] - first[2 * c]);
    region.SetSize(c, static_cast<itk::SizeValueType>(std::max(0, extent[2 * c + 1] - extent[2 * c] + 1)));
  }
  return region;
}

/// Copies the voxels of `extent` from `image`, which covers `imageExtent` (its index 0 is the
/// extent's first voxel), into `array` (x fastest, as VTK lays out that extent).
template <class ImageT, class ArrayT>
void CopyExtent(ImageT* image, const int imageExtent[6], const int extent[6], ArrayT* array)
{
  const auto region = ExtentRegion(extent, imageExtent);
  array->SetNumberOfTuples(static_cast<vtkIdType>(region.GetNumberOfPixels()));
  auto* out = array->GetPointer(0);
  for (itk::ImageRegionConstIterator<ImageT> it(image, region); !it.IsAtEnd(); ++it)
  {
    *out++ = it.Get();
  }
}

/// Asks an input for an extent, as piece `piece` of `pieces`, without ghost levels.
inline void RequestInputExtent(vtkInformation* input, const int extent[6], int piece = 0, int pieces = 1)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  input->Set(Pipeline::UPDATE_EXTENT(), extent, 6);
  input->Set(Pipeline::UPDATE_PIECE_NUMBER(), piece);
  input->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
  input->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

/// Asks an input for the whole image in one piece (what global operations need on every process).
inline void RequestWholeInput(vtkInformation* input)
{
  RequestInputExtent(input, input->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()));
}

/// The extent an output is asked for: its piece of `whole` when the request is by pieces (as
/// ParaView's parallel requests are), else its update extent.
inline void RequestedPiece(vtkInformation* output, const int whole[6], int piece[6])
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  const int pieces =
    output->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) ? output->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) : 1;
  if (pieces <= 1)
  {
    output->Get(Pipeline::UPDATE_EXTENT(), piece);
    return;
  }
  vtkNew<vtkExtentTranslator> translator;
  translator->SetWholeExtent(const_cast<int*>(whole));
  translator->SetPiece(output->Get(Pipeline::UPDATE_PIECE_NUMBER()));
  translator->SetNumberOfPieces(pieces);
  translator->SetGhostLevel(0);
  translator->PieceToExtent();
  translator->GetExtent(piece);
}

/// One sentence for an ITK exception: that ParaView's abort stopped the filter (ProgressReporter's
/// ProcessAborted), or what ITK says.
inline std::string ITKFailure(const itk::ExceptionObject& e)
{
  return dynamic_cast<const itk::ProcessAborted*>(&e) ? std::string("aborted; the output is empty.")
                                                      : std::string("ITK failed: ") + e.GetDescription();
}

/// The warning for a point property that is set while the switch that uses it is off (empty when
/// the point is at its default, the origin): set from pvpython alone it would silently do nothing.
inline std::string IgnoredPoint(const char* point, const double p[3], const char* use)
{
  if (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0)
  {
    return "";
  }
  return std::string(point) + " (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
    std::to_string(p[2]) + ") is ignored while " + use + " is 0; set " + use + " to 1 to use it.";
}

/// Forwards an ITK filter's progress to a VTK algorithm, scaled into [start, start + span], and
/// the algorithm's abort (ParaView's) to the filter.
inline void ForwardProgress(itk::ProcessObject* filter, vtkAlgorithm* algorithm, double start, double span)
{
  auto forward = itk::CStyleCommand::New();
  struct Target
  {
    vtkAlgorithm* Algorithm;
    itk::ProcessObject* Filter;
    double Start, Span;
  };
  auto* target = new Target{ algorithm, filter, start, span };
  forward->SetClientData(target);
  // ITK invokes progress on the non-const filter, so the non-const callback is the one called.
  forward->SetCallback(
    [](itk::Object*, const itk::EventObject&, void* data)
    {
      auto* t = static_cast<Target*>(data);
      t->Algorithm->UpdateProgress(t->Start + t->Span * t->Filter->GetProgress());
      if (t->Algorithm->GetAbortExecute())
      {
        t->Filter->AbortGenerateDataOn(); // ParaView's abort: ITK stops with ProcessAborted
      }
    });
  forward->SetClientDataDeleteCallback([](void* data) { delete static_cast<Target*>(data); });
  filter->AddObserver(itk::ProgressEvent(), forward);
}
} // namespace mrnav

#endif
