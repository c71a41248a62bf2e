// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavCenterlineExtraction.h"

#include "CenterlinePaths.h"
#include "LumenWall.h"
#include "mrnavITKBridge.h"
#include "mrnavProcesses.h"

#include "itkDanielssonDistanceMapImageFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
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

using mrnav::Box;
using mrnav::ExtentBox;

int vtkMRNavCenterlineExtraction::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* input = inputVector[0]->GetInformationObject(0);
  vtkInformation* output = outputVector->GetInformationObject(0);
  if (mrnav::OnePiecePerProcess(output))
  {
    // This process's piece of the label, as the segmentation spreads it.
    int whole[6], piece[6];
    input->Get(Pipeline::WHOLE_EXTENT(), whole);
    mrnav::RequestedPiece(output, whole, piece);
    input->Set(Pipeline::UPDATE_EXTENT(), piece, 6);
    input->Set(Pipeline::UPDATE_PIECE_NUMBER(), output->Get(Pipeline::UPDATE_PIECE_NUMBER()));
    input->Set(Pipeline::UPDATE_NUMBER_OF_PIECES(), output->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()));
    input->Set(Pipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  }
  else
  {
    mrnav::RequestWholeInput(input);
  }
  return 1;
}

int vtkMRNavCenterlineExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool spread = mrnav::OnePiecePerProcess(outInfo);
  if (!spread && outInfo->Get(Pipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // the lines are process 0's; the others would only repeat them
  }
  mrnav::ControllerProcesses many(vtkMultiProcessController::GetGlobalController());
  mrnav::Processes one;
  mrnav::Processes& group = spread ? static_cast<mrnav::Processes&>(many) : one;
  vtkDataArray* labels = input ? input->GetPointData()->GetArray("Label") : nullptr;
  if (!labels && input)
  {
    labels = input->GetPointData()->GetScalars();
  }
  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  inputVector[0]->GetInformationObject(0)->Get(Pipeline::WHOLE_EXTENT(), whole);
  const Box held = input ? ExtentBox(input->GetExtent(), whole) : Box();
  std::vector<Box> pieces(group.Count(), held); // every process's, for the gathering below
  const std::vector<long> all = mrnav::GatherAll(
    group, std::vector<long>{ held.Lo[0], held.Lo[1], held.Lo[2], held.Hi[0], held.Hi[1], held.Hi[2] });
  for (int r = 0; r < group.Count(); ++r)
  {
    std::copy(all.begin() + 6 * r, all.begin() + 6 * r + 3, pieces[r].Lo.begin());
    std::copy(all.begin() + 6 * r + 3, all.begin() + 6 * r + 6, pieces[r].Hi.begin());
  }
  // A label is 0 (background) and 1 (lumen): anything else gives plausible nonsense (the raw
  // angiogram connected directly reads as one lumen filling the image). The counts and the
  // lumen's bounding box are over this process's piece, then over all; a voxel that a lower
  // process's piece holds too (a shared boundary plane) is that process's to count.
  enum Tally
  {
    Missing,
    Lumen,
    Background,
    Invalid,
    Largest,
    Low,
    High = Low + 3,
    Count = High + 3
  };
  std::vector<double> tally(Count, 0.0);
  std::fill(tally.begin() + Low, tally.begin() + High, HUGE_VAL);
  std::fill(tally.begin() + High, tally.end(), -HUGE_VAL);
  tally[Missing] = labels ? 0.0 : 1.0;
  const vtkIdType nx = held.Size(0), ny = held.Size(1);
  for (vtkIdType i = 0, n = labels ? labels->GetNumberOfTuples() : 0; i < n; ++i)
  {
    const std::array<long, 3> at{ held.Lo[0] + long(i % nx), held.Lo[1] + long(i / nx % ny),
      held.Lo[2] + long(i / (nx * ny)) };
    if (std::any_of(
          pieces.begin(), pieces.begin() + group.Rank(), [&](const Box& b) { return b.Contains(at); }))
    {
      continue;
    }
    const double value = labels->GetComponent(i, 0);
    if (!std::isfinite(value))
    {
      tally[Invalid] += 1.0;
      continue;
    }
    tally[Largest] = std::max(tally[Largest], value);
    if (value > 0.5)
    {
      tally[Lumen] += 1.0;
      for (int c = 0; c < 3; ++c)
      {
        tally[Low + c] = std::min(tally[Low + c], double(at[c]));
        tally[High + c] = std::max(tally[High + c], double(at[c]));
      }
    }
    else
    {
      tally[Background] += 1.0;
    }
  }
  const std::vector<double> tallies = mrnav::GatherAll(group, tally);
  std::copy(tallies.begin(), tallies.begin() + Count, tally.begin()); // process 0's, then the others'
  for (std::size_t r = Count; r < tallies.size(); r += Count)
  {
    for (int t = Missing; t <= Invalid; ++t)
    {
      tally[t] += tallies[r + t];
    }
    tally[Largest] = std::max(tally[Largest], tallies[r + Largest]);
    for (int c = 0; c < 3; ++c)
    {
      tally[Low + c] = std::min(tally[Low + c], tallies[r + Low + c]);
      tally[High + c] = std::max(tally[High + c], tallies[r + High + c]);
    }
  }
  const double lumen = tally[Lumen], background = tally[Background], invalid = tally[Invalid],
               largest = tally[Largest];
  const std::string name = labels && labels->GetName() ? labels->GetName() : "scalars";
  std::ostringstream problem;
  if (tally[Missing] > 0.0)
  {
    problem << "the input has no label array: connect VesselSegmentation's label image.";
  }
  else if (invalid > 0 || largest > 1.5)
  {
    problem << "the input's '" << name << "' is not a label of 0 and 1 (" << vtkIdType(invalid)
            << " NaN or infinite voxels, largest value " << largest
            << "): connect the Vessel Segmentation's output, not the angiogram itself.";
  }
  else if (background == 0)
  {
    problem << "the label has no background voxel (every voxel is lumen), so no radius can be measured: "
               "connect the Vessel Segmentation's output, not the angiogram itself.";
  }
  else if (lumen == 0)
  {
    problem << "the label image has no lumen voxel (no value above 0.5): check the segmentation's seed "
               "point and threshold.";
  }
  else if (lumen < 8)
  {
    problem << "the label holds " << vtkIdType(lumen)
            << " lumen voxels, too few for a centerline (at least 8): check the segmentation's seed point "
               "and threshold.";
  }
  else if (!(this->CostPower >= 0.0) || !std::isfinite(this->CostPower))
  {
    problem << "CostPower is " << this->CostPower << "; it must be a finite power >= 0 (2 by default).";
  }
  else if (!(this->MinimumBranchLength >= 0.0) || !std::isfinite(this->MinimumBranchLength) ||
    !(this->MinimumBranchRadius >= 0.0) || !std::isfinite(this->MinimumBranchRadius))
  {
    problem << "MinimumBranchLength is " << this->MinimumBranchLength << " and MinimumBranchRadius "
            << this->MinimumBranchRadius << "; each must be a finite length >= 0 mm (5 and 0 by default).";
  }
  if (!problem.str().empty())
  {
    if (group.Rank() == 0) // every process refuses alike; one says so
    {
      vtkErrorMacro("CenterlineExtraction: " << problem.str());
    }
    return 1;
  }
  // The lumen's bounding box and two voxels of background around it (within the image: the
  // lumen level reaches a voxel beyond the label, and the wall's rays read it there), gathered on
  // process 0: the label at one byte per voxel, the lumen level when there is one.
  Box crop;
  for (int c = 0; c < 3; ++c)
  {
    crop.Lo[c] = std::max(0L, long(tally[Low + c]) - 2);
    crop.Hi[c] = std::min(long(whole[2 * c + 1] - whole[2 * c] + 1), long(tally[High + c]) + 3);
  }
  std::vector<Box> targets(group.Count());
  targets[0] = crop;
  std::vector<unsigned char> cropped;
  std::vector<float> croppedLevel;
  vtkDataArray* levelArray = input->GetPointData()->GetArray("LumenLevel");
  vtkDataArray* edgeArray = input->GetFieldData()->GetArray("EdgeFraction");
  try
  {
    // Memory short on one process (process 0 takes the whole box) stops all of them alike.
    mrnav::Together(group,
      [&]
      {
        try
        {
          std::vector<unsigned char> mine(held.Count());
          for (vtkIdType i = 0; i < vtkIdType(mine.size()); ++i)
          {
            mine[i] = labels->GetComponent(i, 0) > 0.5;
          }
          cropped.resize(targets[group.Rank()].Count());
          mrnav::Redistribute(group, pieces, pieces, mine.data(), targets, cropped.data());
          std::vector<unsigned char>().swap(mine);
          const std::vector<int> haveLevel =
            mrnav::GatherAll(group, std::vector<int>{ levelArray && edgeArray });
          if (std::find(haveLevel.begin(), haveLevel.end(), 0) == haveLevel.end())
          {
            std::vector<float> levels(held.Count());
            for (vtkIdType i = 0; i < vtkIdType(levels.size()); ++i)
            {
              levels[i] = static_cast<float>(levelArray->GetComponent(i, 0));
            }
            croppedLevel.resize(targets[group.Rank()].Count());
            mrnav::Redistribute(group, pieces, pieces, levels.data(), targets, croppedLevel.data());
          }
        }
        catch (const std::bad_alloc&)
        {
          throw std::runtime_error("a process lacks the memory to gather the lumen's bounding box (" +
            std::to_string(crop.Count()) + " voxels): crop the image to the vessel, or use more memory.");
        }
      });
  }
  catch (const std::exception& e)
  {
    if (group.Rank() == 0)
    {
      vtkErrorMacro("CenterlineExtraction: " << e.what());
    }
    return 1;
  }
  if (group.Rank() != 0)
  {
    return 1;
  }

  try
  {
    int extent[6];
    mrnav::BoxExtent(crop, whole, extent);
    // The distance (mm) from each voxel to the nearest background voxel: Danielsson's map of the
    // background (ITK 5.2's signed Maurer map gave inside distances short by about a voxel here).
    MaskImage::Pointer background = mrnav::ImageOfExtent<unsigned char>(input, extent);
    std::transform(cropped.begin(), cropped.end(), background->GetBufferPointer(),
      [](unsigned char lumen) { return static_cast<unsigned char>(!lumen); });
    std::vector<unsigned char>().swap(cropped);
    auto map = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::New();
    map->SetInput(background);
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
    const mrnav::OutletOptions defaults;
    if (!this->TargetPoints.empty() &&
      (this->MinimumBranchLength != defaults.MinimumBranchLength ||
        this->MinimumBranchRadius != defaults.MinimumBranchRadius))
    {
      vtkWarningMacro(
        "CenterlineExtraction: MinimumBranchLength and MinimumBranchRadius choose the outlets only "
        "without Target Points; with targets given they are ignored.");
    }
    const Index source = this->UseSourcePoint ? Snap(distance, this->SourcePoint, "source point")
                                              : Farthest(March(speed, deepest), distance);
    this->UpdateProgress(0.4);
    FloatImage::Pointer time = March(speed, source);
    this->UpdateProgress(0.8);
    std::vector<Index> targets;
    std::vector<std::size_t> branchVoxels; // per automatic target: its own branch, for its end's trim
    int passedOver = 0;
    for (const auto& p : this->TargetPoints)
    {
      targets.push_back(Snap(distance, p.data(), "target point"));
    }
    if (targets.empty())
    {
      mrnav::OutletOptions outlets;
      outlets.MinimumBranchLength = this->MinimumBranchLength;
      outlets.MinimumBranchRadius = this->MinimumBranchRadius;
      const mrnav::OutletSearch search = mrnav::Outlets(time, distance, outlets);
      targets = search.Ends;
      branchVoxels = search.BranchVoxels;
      passedOver = static_cast<int>(search.Rejected);
      if (targets.empty())
      {
        std::ostringstream none;
        none << "no branch of the vessel tree reached from the source is at least MinimumBranchLength ("
             << outlets.MinimumBranchLength
             << " mm) long with a median radius of at least MinimumBranchRadius ("
             << outlets.MinimumBranchRadius << " mm): lower them, or give target points.";
        throw std::invalid_argument(none.str());
      }
      if (search.Truncated)
      {
        vtkWarningMacro("CenterlineExtraction: the tree has more than "
          << outlets.MaximumOutlets << " outlets; the first " << outlets.MaximumOutlets
          << " are kept. Raise MinimumBranchLength or MinimumBranchRadius, or give target points.");
      }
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
    FloatImage::Pointer level;
    if (!croppedLevel.empty())
    {
      level = mrnav::ImageOfExtent<float>(input, extent);
      std::copy(croppedLevel.begin(), croppedLevel.end(), level->GetBufferPointer());
    }
    mrnav::WallOptions wall;
    if (level)
    {
      wall.Edge = edgeArray->GetTuple1(0);
    }
    for (std::size_t k = 0; k < targets.size(); ++k)
    {
      std::vector<Index> path = Descend(time, targets[k]);
      std::reverse(path.begin(), path.end()); // source to target
      TrimAutomaticEnds(path, distance, !this->UseSourcePoint, this->TargetPoints.empty(),
        branchVoxels.empty() ? 0 : branchVoxels[k]);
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
    if (this->TargetPoints.empty())
    {
      vtkNew<vtkIntArray> rejected;
      rejected->SetName("OutletsPassedOver");
      rejected->InsertNextValue(passedOver);
      output->GetFieldData()->AddArray(rejected);
    }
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
     << indent << "CostPower: " << this->CostPower << "\n"
     << indent << "MinimumBranchLength: " << this->MinimumBranchLength << "\n"
     << indent << "MinimumBranchRadius: " << this->MinimumBranchRadius << "\n";
}
