#include "vtkPVParaVizStatisticsInformation.h"

#include "vtkParaVizRenderView.h"

#include "FrameStats.h"

#include <vtkClientServerStream.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPVParaVizStatisticsInformation);

//------------------------------------------------------------------------------
vtkPVParaVizStatisticsInformation::vtkPVParaVizStatisticsInformation()
  : Record(new paraviz::FrameRecord())
{
  this->RootOnly = 1;
}

//------------------------------------------------------------------------------
vtkPVParaVizStatisticsInformation::~vtkPVParaVizStatisticsInformation() = default;

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::CopyFromObject(vtkObject* object)
{
  auto* view = vtkParaVizRenderView::SafeDownCast(object);
  if (!view)
  {
    vtkErrorMacro("Expected a vtkParaVizRenderView, got "
                  << (object ? object->GetClassName() : "(none)"));
    this->Record->Clear();
    return;
  }
  *this->Record = view->GetLocalFrameRecord();
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::AddInformation(vtkPVInformation* other)
{
  auto* info = vtkPVParaVizStatisticsInformation::SafeDownCast(other);
  if (info && this->Record->Empty())
  {
    *this->Record = *info->Record;
  }
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::CopyToStream(vtkClientServerStream* stream)
{
  // Reply: the number of entries, then each entry's key (the Statistic's value) and value.
  stream->Reset();
  const auto& entries = this->Record->Entries();
  *stream << vtkClientServerStream::Reply << static_cast<int>(entries.size());
  for (const paraviz::FrameRecord::Entry& entry : entries)
  {
    *stream << static_cast<int>(entry.Key) << entry.Value.c_str();
  }
  *stream << vtkClientServerStream::End;
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  this->Record->Clear();
  const int keys = static_cast<int>(paraviz::StatisticKeys().size());
  int count = -1;
  bool ok = stream->GetArgument(0, 0, &count) && count >= 0 &&
    stream->GetNumberOfArguments(0) == 1 + 2 * count;
  for (int i = 0; ok && i < count; ++i)
  {
    int key = -1;
    const char* value = nullptr;
    ok = stream->GetArgument(0, 1 + 2 * i, &key) && key >= 0 && key < keys &&
      stream->GetArgument(0, 2 + 2 * i, &value) && value;
    if (ok)
    {
      this->Record->Set(static_cast<paraviz::Statistic>(key), value);
    }
  }
  if (!ok)
  {
    vtkErrorMacro("Error parsing the ParaViz frame record from the stream.");
    this->Record->Clear();
  }
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Record: " << this->Record->str() << endl;
}
