#include "vtkPVParaVizStatisticsInformation.h"

#include "vtkParaVizRenderView.h"

#include <vtkClientServerStream.h>
#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkPVParaVizStatisticsInformation);

//------------------------------------------------------------------------------
vtkPVParaVizStatisticsInformation::vtkPVParaVizStatisticsInformation()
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
    this->Statistics.clear();
    return;
  }
  this->Statistics = view->GetLocalFrameStatistics();
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::AddInformation(vtkPVInformation* other)
{
  auto* info = vtkPVParaVizStatisticsInformation::SafeDownCast(other);
  if (info && this->Statistics.empty())
  {
    this->Statistics = info->Statistics;
  }
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::CopyToStream(vtkClientServerStream* stream)
{
  stream->Reset();
  *stream << vtkClientServerStream::Reply << this->Statistics.c_str() << vtkClientServerStream::End;
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::CopyFromStream(const vtkClientServerStream* stream)
{
  const char* text = nullptr;
  if (stream->GetArgument(0, 0, &text) && text)
  {
    this->Statistics = text;
  }
  else
  {
    vtkErrorMacro("Error parsing the ParaViz statistics from the stream.");
    this->Statistics.clear();
  }
}

//------------------------------------------------------------------------------
void vtkPVParaVizStatisticsInformation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Statistics: " << this->Statistics << endl;
}
