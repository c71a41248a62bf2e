// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavFlowWaveformReader.h"

#include "FlowWaveform.h"

#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <stdexcept>

vtkStandardNewMacro(vtkMRNavFlowWaveformReader);

vtkMRNavFlowWaveformReader::vtkMRNavFlowWaveformReader()
{
  this->SetNumberOfInputPorts(0);
}

int vtkMRNavFlowWaveformReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  mrnav::FlowWaveform waveform;
  try
  {
    waveform = mrnav::ReadFlowWaveformFile(this->FileName, static_cast<mrnav::FlowUnit>(this->FlowUnit));
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }
  const vtkIdType n = static_cast<vtkIdType>(waveform.Time.size());
  for (auto column :
    { std::make_pair("Time", &waveform.Time), std::make_pair("FlowRate", &waveform.FlowRate) })
  {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(column.first);
    array->SetNumberOfTuples(n);
    std::copy(column.second->begin(), column.second->end(), array->GetPointer(0));
    output->AddColumn(array);
  }
  return 1;
}

void vtkMRNavFlowWaveformReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "FlowUnit: " << this->FlowUnit << "\n";
}
