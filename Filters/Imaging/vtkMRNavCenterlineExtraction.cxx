#include "vtkMRNavCenterlineExtraction.h"

#include "CenterlinePaths.h"
#include "LumenWall.h"
#include "mrnavITKBridge.h"

#include "itkBinaryThresholdImageFilter.h"
#include "itkDanielssonDistanceMapImageFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkMRNavCenterlineExtraction);

using mrnav::BackgroundDistance;
using mrnav::Centre;
using mrnav::Descend;
using mrnav::Farthest;
using mrnav::FloatImage;
using mrnav::Index;
using mrnav::March;
using mrnav::MaskImage;
using mrnav::Snap;
using mrnav::TrimAutomaticEnds;

vtkMRNavCenterlineExtraction::vtkMRNavCenterlineExtraction() = default;

void vtkMRNavCenterlineExtraction::AddTargetPoint(double x, double y, double z)
{
  this->TargetPoints.push_back({ x, y, z });
  this->Modified();
}

void vtkMRNavCenterlineExtraction::RemoveAllTargetPoints()
{
  this->TargetPoints.clear();
  this->Modified();
}

int vtkMRNavCenterlineExtraction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

int vtkMRNavCenterlineExtraction::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  mrnav::RequestWholeInput(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkMRNavCenterlineExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (outputVector->GetInformationObject(0)->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // the lines are process 0's; the others would only repeat them
  }
  vtkDataArray* labels = input ? input->GetPointData()->GetArray("Label") : nullptr;
  if (!labels && input)
  {
    labels = input->GetPointData()->GetScalars();
  }
  if (!labels)
  {
    vtkErrorMacro(
      "CenterlineExtraction: the input has no label array: connect VesselSegmentation's label image.");
    return 1;
  }
  // A label is 0 (background) and 1 (lumen): anything else gives plausible nonsense (the raw
  // angiogram connected directly reads as one lumen filling the image).
  vtkIdType lumen = 0, background = 0, invalid = 0;
  double largest = 0.0;
  for (vtkIdType i = 0, n = labels->GetNumberOfTuples(); i < n; ++i)
  {
    const double value = labels->GetComponent(i, 0);
    if (!std::isfinite(value))
    {
      ++invalid;
      continue;
    }
    largest = std::max(largest, value);
    ++(value > 0.5 ? lumen : background);
  }
  const std::string name = labels->GetName() ? labels->GetName() : "scalars";
  if (invalid > 0 || largest > 1.5)
  {
    vtkErrorMacro("CenterlineExtraction: the input's '"
      << name << "' is not a label of 0 and 1 (" << invalid << " NaN or infinite voxels, largest value "
      << largest << "): connect the Vessel Segmentation's output, not the angiogram itself.");
    return 1;
  }
  if (background == 0)
  {
    vtkErrorMacro(
      "CenterlineExtraction: the label has no background voxel (every voxel is lumen), so no radius "
      "can be measured: connect the Vessel Segmentation's output, not the angiogram itself.");
    return 1;
  }
  if (lumen == 0)
  {
    vtkErrorMacro("CenterlineExtraction: the label image has no lumen voxel (no value above 0.5): check the "
                  "segmentation's seed point and threshold.");
    return 1;
  }
  if (lumen < 8)
  {
    vtkErrorMacro("CenterlineExtraction: the label holds "
      << lumen
      << " lumen voxels, too few for a centerline (at least 8): "
         "check the segmentation's seed point and threshold.");
    return 1;
  }
  if (!(this->CostPower >= 0.0) || !std::isfinite(this->CostPower))
  {
    vtkErrorMacro("CenterlineExtraction: CostPower is "
      << this->CostPower << "; it must be a finite power >= 0 (2 by default).");
    return 1;
  }
  try
  {
    FloatImage::Pointer label = mrnav::ToITK(input, labels);
    // The distance (mm) from each voxel to the nearest background voxel: Danielsson's map of the
    // background (ITK 5.2's signed Maurer map gave inside distances short by about a voxel here).
    auto background = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
    background->SetInput(label);
    background->SetUpperThreshold(0.5f);
    background->SetInsideValue(1);
    background->SetOutsideValue(0);
    auto map = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::New();
    map->SetInput(background->GetOutput());
    map->InputIsBinaryOn();
    map->SetUseImageSpacing(true);
    mrnav::ForwardProgress(map, this, 0.0, 0.2);
    map->Update();
    FloatImage::Pointer distance = map->GetOutput();

    // Speed (D / Dmax)^p inside, 0 outside (the front never leaves the lumen).
    double largest = 0.0;
    Index deepest;
    itk::ImageRegionConstIteratorWithIndex<FloatImage> it(distance, distance->GetLargestPossibleRegion());
    for (; !it.IsAtEnd(); ++it)
    {
      if (it.Get() > largest)
      {
        largest = it.Get();
        deepest = it.GetIndex();
      }
    }
    if (!(largest > 0.0))
    {
      throw std::invalid_argument("the label image has no lumen voxel (no value above 0.5).");
    }
    auto speed = FloatImage::New();
    speed->CopyInformation(distance);
    speed->SetRegions(distance->GetLargestPossibleRegion());
    speed->Allocate();
    const auto count = distance->GetLargestPossibleRegion().GetNumberOfPixels();
    const float* d = distance->GetBufferPointer();
    float* v = speed->GetBufferPointer();
    for (std::size_t i = 0; i < count; ++i)
    {
      v[i] = d[i] > 0 ? static_cast<float>(std::max(std::pow(d[i] / largest, this->CostPower), 1e-6)) : 0.0f;
    }

    const std::string ignored =
      this->UseSourcePoint ? "" : mrnav::IgnoredPoint("SourcePoint", this->SourcePoint, "UseSourcePoint");
    if (!ignored.empty())
    {
      vtkWarningMacro("CenterlineExtraction: " << ignored);
    }
    const Index source = this->UseSourcePoint ? Snap(distance, this->SourcePoint, "source point")
                                              : Farthest(March(speed, deepest), distance);
    this->UpdateProgress(0.4);
    FloatImage::Pointer time = March(speed, source);
    this->UpdateProgress(0.8);
    std::vector<Index> targets;
    for (const auto& p : this->TargetPoints)
    {
      targets.push_back(Snap(distance, p.data(), "target point"));
    }
    if (targets.empty())
    {
      targets.push_back(Farthest(time, distance));
    }

    auto* toBackground = map->GetVectorDistanceMap();
    const auto& spacing = distance->GetSpacing();
    const double wallOffset = 0.5 * std::max({ spacing[0], spacing[1], spacing[2] });
    const double minimumRadius = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkDoubleArray> radius, length;
    radius->SetName("MaximumInscribedSphereRadius");
    length->SetName("Length");
    // With Vessel Segmentation's lumen level the wall is found to a fraction of a voxel: each
    // point is centred on it and its radius is the shortest ray to it (LumenWall.h).
    vtkDataArray* levelArray = input->GetPointData()->GetArray("LumenLevel");
    vtkDataArray* edgeArray = input->GetFieldData()->GetArray("EdgeFraction");
    FloatImage::Pointer level = levelArray && edgeArray ? mrnav::ToITK(input, levelArray) : nullptr;
    mrnav::WallOptions wall;
    if (level)
    {
      wall.Edge = edgeArray->GetTuple1(0);
    }
    for (const Index& target : targets)
    {
      std::vector<Index> path = Descend(time, target);
      std::reverse(path.begin(), path.end()); // source to target
      TrimAutomaticEnds(path, distance, !this->UseSourcePoint, this->TargetPoints.empty());
      lines->InsertNextCell(static_cast<vtkIdType>(path.size()));
      double total = 0.0;
      auto centred = Centre(distance, path);
      std::vector<double> radii(centred.size());
      for (std::size_t i = 0; i < centred.size(); ++i)
      {
        FloatImage::PointType q;
        std::copy(centred[i].begin(), centred[i].end(), q.Begin());
        // The lumen's surface lies up to half a voxel nearer than the first background voxel's
        // centre, between it and the last lumen voxel.
        const double voxelRadius = BackgroundDistance(toBackground, q);
        radii[i] = std::max(voxelRadius - wallOffset, minimumRadius);
        if (level)
        {
          // the tangent over a few voxels: the voxel path's own steps zigzag
          const auto& before = centred[i >= 3 ? i - 3 : 0];
          const auto& after = centred[std::min(i + 3, centred.size() - 1)];
          wall.MaximumRadius = 2.0 * voxelRadius + 4.0 * wallOffset;
          const mrnav::WallProfile profile = mrnav::ProfileWall(
            level, centred[i], { after[0] - before[0], after[1] - before[1], after[2] - before[2] }, wall);
          if (profile.Found)
          {
            // The rays see the cross-section; a wall ahead or behind (a carina, a bend's inner
            // side) can be nearer, and is never beyond the nearest background voxel's centre.
            FloatImage::PointType c;
            std::copy(profile.Centre.begin(), profile.Centre.end(), c.Begin());
            centred[i] = profile.Centre;
            radii[i] = std::max(std::min(profile.Radius, BackgroundDistance(toBackground, c)), minimumRadius);
          }
        }
      }
      for (std::size_t i = 0; i < centred.size(); ++i)
      {
        const double* p = centred[i].data();
        if (i > 0)
        {
          total += std::sqrt(vtkMath::Distance2BetweenPoints(p, centred[i - 1].data()));
        }
        lines->InsertCellPoint(points->InsertNextPoint(p));
        radius->InsertNextValue(radii[i]);
      }
      length->InsertNextValue(total);
    }
    output->SetPoints(points);
    output->SetLines(lines);
    output->GetPointData()->AddArray(radius);
    output->GetPointData()->SetActiveScalars(radius->GetName());
    output->GetCellData()->AddArray(length);
    // The voxel size travels with the lines: Centerline PCHIP's spline smooths at its scale.
    vtkNew<vtkDoubleArray> imageSpacing;
    imageSpacing->SetName("ImageSpacing");
    imageSpacing->SetNumberOfComponents(3);
    imageSpacing->InsertNextTuple3(spacing[0], spacing[1], spacing[2]);
    output->GetFieldData()->AddArray(imageSpacing);
  }
  catch (const itk::ExceptionObject& e)
  {
    output->Initialize();
    vtkErrorMacro("CenterlineExtraction: " << mrnav::ITKFailure(e));
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("CenterlineExtraction: " << e.what());
  }
  return 1;
}

void vtkMRNavCenterlineExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Targets: " << this->TargetPoints.size() << "\n"
     << indent << "CostPower: " << this->CostPower << "\n";
}
