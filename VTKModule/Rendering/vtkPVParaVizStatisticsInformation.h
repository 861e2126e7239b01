/**
 * @class   vtkPVParaVizStatisticsInformation
 * @brief   Brings a vtkParaVizRenderView's last-frame statistics from the render server root to
 *          the client.
 *
 * Used by vtkParaVizRenderView::GetLastFrameStatistics() on the client in client-server mode
 * (gathered from the root only).
 */
#ifndef vtkPVParaVizStatisticsInformation_h
#define vtkPVParaVizStatisticsInformation_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkPVInformation.h"

#include <string> // for std::string

class PARAVIZRENDERING_EXPORT vtkPVParaVizStatisticsInformation : public vtkPVInformation
{
public:
  static vtkPVParaVizStatisticsInformation* New();
  vtkTypeMacro(vtkPVParaVizStatisticsInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Reads the statistics of a vtkParaVizRenderView.
  void CopyFromObject(vtkObject* object) override;
  /// Root only: nothing to merge.
  void AddInformation(vtkPVInformation* other) override;
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;

  /// The statistics ("key=value" pairs), empty if none.
  const char* GetStatistics() { return this->Statistics.c_str(); }

protected:
  vtkPVParaVizStatisticsInformation();
  ~vtkPVParaVizStatisticsInformation() override;

  std::string Statistics;

private:
  vtkPVParaVizStatisticsInformation(const vtkPVParaVizStatisticsInformation&) = delete;
  void operator=(const vtkPVParaVizStatisticsInformation&) = delete;
};

#endif
