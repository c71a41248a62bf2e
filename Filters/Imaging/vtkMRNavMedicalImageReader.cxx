// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavMedicalImageReader.h"

#include "ImageHeaders.h"
#include "mrnavITKBridge.h"

#include "itkGDCMImageIO.h"
#include "itkGDCMImageIOFactory.h"
#include "itkGDCMSeriesFileNames.h"
#include "itkImageFileReader.h"
#include "itkImageIOFactory.h"
#include "itkImageSeriesReader.h"
#include "itkMetaImageIOFactory.h"
#include "itkNiftiImageIOFactory.h"
#include "itkNrrdImageIOFactory.h"
#include "itksys/SystemTools.hxx"

#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavMedicalImageReader);

namespace
{
using mrnav::FloatImage;

// Linking ITK's IO libraries does not register them; MRNav registers the formats it reads.
void RegisterImageIO()
{
  static const bool registered = []
  {
    itk::MetaImageIOFactory::RegisterOneFactory();
    itk::NiftiImageIOFactory::RegisterOneFactory();
    itk::NrrdImageIOFactory::RegisterOneFactory();
    itk::GDCMImageIOFactory::RegisterOneFactory();
    return true;
  }();
  (void)registered;
}

// The files of the image: a folder's (first) DICOM series, a DICOM file's series, or the file.
std::vector<std::string> ImageFiles(const std::string& name)
{
  if (!itksys::SystemTools::FileExists(name))
  {
    throw std::invalid_argument("the file " + name + " does not exist; check the path.");
  }
  const bool folder = itksys::SystemTools::FileIsDirectory(name);
  auto dicom = itk::GDCMImageIO::New();
  if (!folder && !dicom->CanReadFile(name.c_str()))
  {
    return { name };
  }
  auto series = itk::GDCMSeriesFileNames::New();
  series->SetUseSeriesDetails(true);
  series->SetDirectory(folder ? name : itksys::SystemTools::GetFilenamePath(name));
  const std::vector<std::string>& uids = series->GetSeriesUIDs();
  for (const std::string& uid : uids)
  {
    std::vector<std::string> files = series->GetFileNames(uid);
    if (folder || std::find(files.begin(), files.end(), name) != files.end())
    {
      return files;
    }
  }
  if (folder)
  {
    throw std::invalid_argument(
      "the folder " + name + " holds no DICOM series; name a DICOM folder or an image file.");
  }
  return { name };
}

// A reader of the files whose output information (not pixels) is read and checked; the
// headers' warnings go to `warnings` (if given).
itk::ImageSource<FloatImage>::Pointer OpenImage(
  const std::string& name, std::vector<std::string>* warnings = nullptr)
{
  RegisterImageIO();
  const std::vector<std::string> files = ImageFiles(name);
  itk::ImageSource<FloatImage>::Pointer reader;
  int componentBytes = sizeof(float);
  double compressedBytes = 0.0;
  if (files.size() > 1)
  {
    auto series = itk::ImageSeriesReader<FloatImage>::New();
    series->SetImageIO(itk::GDCMImageIO::New());
    series->SetFileNames(files);
    reader = series;
  }
  else
  {
    // Before ITK looks at them.
    const mrnav::headers::NiftiLayout nifti = mrnav::headers::CheckNiftiFile(name);
    if (warnings)
    {
      warnings->insert(warnings->end(), nifti.Warnings.begin(), nifti.Warnings.end());
    }
    mrnav::headers::CheckTextHeaderFile(name);
    itk::ImageIOBase::Pointer io =
      itk::ImageIOFactory::CreateImageIO(name.c_str(), itk::IOFileModeEnum::ReadMode);
    if (!io)
    {
      throw std::invalid_argument(
        name + " is not a NIfTI, NRRD, MetaImage or DICOM image (or cannot be read).");
    }
    io->SetFileName(name);
    io->ReadImageInformation();
    if (io->GetNumberOfDimensions() > 3)
    {
      throw std::invalid_argument(name + " has " + std::to_string(io->GetNumberOfDimensions()) +
        " dimensions; MRNav reads 3-D images (take one volume of a 4-D series first).");
    }
    double voxels = 1.0;
    for (unsigned int d = 0; d < io->GetNumberOfDimensions(); ++d)
    {
      voxels *= double(io->GetDimensions(d));
    }
    componentBytes = static_cast<int>(io->GetComponentSize() * io->GetNumberOfComponents());
    if (voxels <= vtkMRNavMedicalImageReader::MaximumVoxels &&
      (mrnav::headers::EndsWith(name, ".mha") || mrnav::headers::EndsWith(name, ".mhd")))
    {
      mrnav::headers::CheckMemoryBudget(voxels, componentBytes, 0.0, name); // before inflating
      compressedBytes = double(mrnav::headers::CheckMetaImageFile(name, io->GetImageSizeInBytes()));
    }
    auto single = itk::ImageFileReader<FloatImage>::New();
    single->SetFileName(name);
    single->SetImageIO(io);
    reader = single;
  }
  reader->UpdateOutputInformation();
  FloatImage* image = reader->GetOutput();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const double voxels = double(size[0]) * double(size[1]) * double(size[2]);
  if (voxels > vtkMRNavMedicalImageReader::MaximumVoxels || voxels < 1)
  {
    std::ostringstream s;
    s << name << " declares " << size[0] << " x " << size[1] << " x " << size[2]
      << " voxels: not a plausible image (at most 2e9 voxels); is the header damaged?";
    throw std::invalid_argument(s.str());
  }
  double spacing[3], origin[3], direction[9];
  for (int r = 0; r < 3; ++r)
  {
    spacing[r] = image->GetSpacing()[r];
    origin[r] = image->GetOrigin()[r];
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = image->GetDirection()(r, c);
    }
  }
  mrnav::headers::CheckFrame(spacing, origin, direction, name);
  mrnav::headers::CheckMemoryBudget(voxels, componentBytes, compressedBytes, name);
  return reader;
}

// The frame of the output: ITK's LPS, or RAS (x and y negated).
void Frame(FloatImage* image, bool ras, double origin[3], double spacing[3], double direction[9])
{
  const double flip[3] = { ras ? -1.0 : 1.0, ras ? -1.0 : 1.0, 1.0 };
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = flip[r] * image->GetOrigin()[r];
    spacing[r] = image->GetSpacing()[r];
    for (int c = 0; c < 3; ++c)
    {
      direction[3 * r + c] = flip[r] * image->GetDirection()(r, c);
    }
  }
}
} // namespace

vtkMRNavMedicalImageReader::vtkMRNavMedicalImageReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMRNavMedicalImageReader::CanReadFile(const char* name)
{
  try
  {
    OpenImage(name ? name : "");
    return 1;
  }
  catch (...)
  {
    return 0;
  }
}

int vtkMRNavMedicalImageReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  this->InformationError.clear();
  try
  {
    std::vector<std::string> warnings;
    auto reader = OpenImage(this->FileName, &warnings);
    for (const std::string& warning : warnings)
    {
      vtkWarningMacro("MedicalImageReader: " << warning);
    }
    FloatImage* image = reader->GetOutput();
    const auto size = image->GetLargestPossibleRegion().GetSize();
    const int extent[6] = { 0, int(size[0]) - 1, 0, int(size[1]) - 1, 0, int(size[2]) - 1 };
    double origin[3], spacing[3], direction[9];
    Frame(image, this->OutputRAS, origin, spacing, direction);
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
    info->Set(vtkDataObject::ORIGIN(), origin, 3);
    info->Set(vtkDataObject::SPACING(), spacing, 3);
    info->Set(vtkDataObject::DIRECTION(), direction, 9);
    vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
    return 1;
  }
  catch (const itk::ExceptionObject& e)
  {
    this->InformationError = this->FileName + " cannot be read: " + e.GetDescription();
  }
  catch (const std::exception& e)
  {
    this->InformationError = e.what();
  }
  // One clear error, and an empty image downstream (RequestData stays silent).
  vtkErrorMacro("MedicalImageReader: " << this->InformationError);
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
  return 1;
}

int vtkMRNavMedicalImageReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  if (!this->InformationError.empty())
  {
    return 1;
  }
  try
  {
    // The extent asked for (a process's piece under MPI, else the whole image): ITK reads just
    // that region where the format can stream, else all of it, and the piece is copied out.
    int extent[6];
    info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
    auto reader = OpenImage(this->FileName);
    reader->UpdateOutputInformation();
    FloatImage* image = reader->GetOutput();
    const int itkIndexZero[6] = { 0, 0, 0, 0, 0, 0 }; // ITK indexes the whole image
    image->SetRequestedRegion(mrnav::ExtentRegion(extent, itkIndexZero));
    mrnav::ForwardProgress(reader, this, 0.0, 1.0);
    reader->Update();
    double origin[3], spacing[3], direction[9];
    Frame(image, this->OutputRAS, origin, spacing, direction);
    output->SetExtent(extent);
    output->SetOrigin(origin);
    output->SetSpacing(spacing);
    output->SetDirectionMatrix(direction);
    vtkNew<vtkFloatArray> scalars;
    scalars->SetName("ImageScalars");
    mrnav::CopyExtent(image, itkIndexZero, extent, scalars.GetPointer());
    output->GetPointData()->SetScalars(scalars);
    if (const std::size_t lost = mrnav::headers::CountNonFiniteNiftiFileVoxels(this->FileName))
    {
      vtkWarningMacro(
        "MedicalImageReader: " << this->FileName << " holds " << lost
                               << " NaN or infinite voxels, which the NIfTI reader sets to 0: the "
                                  "image may show background where the file has no number.");
    }
  }
  catch (const itk::ExceptionObject& e)
  {
    output->Initialize();
    vtkErrorMacro("MedicalImageReader: " << this->FileName << " cannot be read: " << e.GetDescription());
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("MedicalImageReader: " << e.what());
  }
  return 1;
}

void vtkMRNavMedicalImageReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n"
     << indent << "OutputRAS: " << this->OutputRAS << "\n";
}
