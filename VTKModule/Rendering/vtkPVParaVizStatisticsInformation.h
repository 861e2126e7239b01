/**
 * @class   vtkPVParaVizStatisticsInformation
 * @brief   Brings a vtkParaVizRenderView's last-frame record from the render-server root to
 *          the client.
 *
 * Used by vtkSMParaVizRenderViewProxy after every render on a client connected to a server
 * (gathered from the root only). The record travels as its entries (key, value), so the client
 * writes its text forms from the same record the server holds, without parsing text back.
 */
#ifndef vtkPVParaVizStatisticsInformation_h
#define vtkPVParaVizStatisticsInformation_h

#include "ParaVizRenderingModule.h" // for export macro
#include "vtkPVInformation.h"

#include <memory> // for std::unique_ptr

#ifndef __VTK_WRAP__
namespace paraviz
{
class FrameRecord;
}
#endif

class PARAVIZRENDERING_EXPORT vtkPVParaVizStatisticsInformation : public vtkPVInformation
{
public:
  static vtkPVParaVizStatisticsInformation* New();
  vtkTypeMacro(vtkPVParaVizStatisticsInformation, vtkPVInformation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Reads the record of a vtkParaVizRenderView (its GetLocalFrameRecord()).
  void CopyFromObject(vtkObject* object) override;
  /// Root only: nothing to merge.
  void AddInformation(vtkPVInformation* other) override;
  void CopyToStream(vtkClientServerStream* stream) override;
  void CopyFromStream(const vtkClientServerStream* stream) override;

#ifndef __VTK_WRAP__
  /// The record, empty if none.
  const paraviz::FrameRecord& GetRecord() const
  {
    return *this->Record;
  }
#endif

protected:
  vtkPVParaVizStatisticsInformation();
  ~vtkPVParaVizStatisticsInformation() override;

private:
  std::unique_ptr<paraviz::FrameRecord> Record;

  vtkPVParaVizStatisticsInformation(const vtkPVParaVizStatisticsInformation&) = delete;
  void operator=(const vtkPVParaVizStatisticsInformation&) = delete;
};

#endif
