// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavBloodFlowWaveform.h"

#include "BloodFlow.h"
#include "mrnavFieldData.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <stdexcept>

vtkStandardNewMacro(vtkMRNavBloodFlowWaveform);

namespace
{
const char* const PresetNames[] = { "Steady", "Normal", "Tachycardia", "Table" };

} // namespace

vtkMRNavBloodFlowWaveform::vtkMRNavBloodFlowWaveform()
{
  this->SetNumberOfInputPorts(0);
}

double vtkMRNavBloodFlowWaveform::GetEffectiveHeartRate() const
{
  return mrnav::EffectiveHeartRate(static_cast<mrnav::FlowPreset>(this->Preset), this->HeartRate);
}

int vtkMRNavBloodFlowWaveform::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  mrnav::FlowWaveform waveform;
  double period = 0.0;
  try
  {
    if (this->Preset == TABLE)
    {
      if (this->FileName.empty())
      {
        throw std::invalid_argument("the Table preset needs FileName, a two-column (time, flow) file.");
      }
      waveform = mrnav::ReadFlowWaveformFile(this->FileName, static_cast<mrnav::FlowUnit>(this->FlowUnit));
      period = waveform.Time.back() - waveform.Time.front();
    }
    else
    {
      const auto preset = static_cast<mrnav::FlowPreset>(this->Preset);
      const double rate = this->GetEffectiveHeartRate();
      waveform =
        mrnav::MakeFlowWaveform(preset, rate, this->MeanFlowRate, this->Duration, this->SampleInterval);
      period = mrnav::PresetPeriod(preset, rate, this->Duration);
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("BloodFlowWaveform (" << PresetNames[this->Preset] << "): " << e.what());
    return 1;
  }
  const vtkIdType n = static_cast<vtkIdType>(waveform.Time.size());
  for (auto column :
    { std::make_pair("Time", &waveform.Time), std::make_pair("FlowRate", &waveform.FlowRate) })
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(column.first);
    array->SetNumberOfTuples(n);
    std::copy(column.second->begin(), column.second->end(), array->GetPointer(0));
    output->AddColumn(array);
  }
  vtkFieldData* fd = output->GetFieldData();
  mrnav::AddFieldValue(fd, "Period", period);
  mrnav::AddFieldValue(fd, "HeartRate", this->GetEffectiveHeartRate());
  mrnav::AddFieldText(fd, "Preset", PresetNames[this->Preset]);
  return 1;
}

void vtkMRNavBloodFlowWaveform::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Preset: " << PresetNames[this->Preset] << "\n"
     << indent << "HeartRate: " << this->HeartRate << "\n"
     << indent << "MeanFlowRate: " << this->MeanFlowRate << "\n"
     << indent << "Duration: " << this->Duration << "\n"
     << indent << "SampleInterval: " << this->SampleInterval << "\n"
     << indent << "FileName: " << this->FileName << "\n"
     << indent << "FlowUnit: " << this->FlowUnit << "\n";
}
