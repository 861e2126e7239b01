#include "vtkParaVizSphereRepresentation.h"

#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizRangeArrays.h"
#include "vtkParaVizRenderView.h"
#include "vtkParaVizSphereMapper.h"

#include <vtkBoundingBox.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeRange.h>
#include <vtkDataSetAttributes.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPVGeometryFilter.h>
#include <vtkPVLODActor.h>
#include <vtkPVRenderView.h>
#include <vtkPVView.h>
#include <vtkPassInputTypeAlgorithm.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkProcessModule.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedIntArray.h>

#include <sstream>

/**
 * Input: a dataset (one block of the representation's input). Output: a polydata's points and
 * point data, shallow, without its cells (the sphere mappers draw every point, never a cell), plus
 * a vtkProcessId point array of this rank's number when the global controller has several
 * processes (ParaView's geometry filter adds it there; here it is a ParaViz range array and the
 * representation turns the filter's own off); any other dataset passes through as it is.
 */
class vtkParaVizSpherePoints : public vtkPassInputTypeAlgorithm
{
public:
  static vtkParaVizSpherePoints* New();
  vtkTypeMacro(vtkParaVizSpherePoints, vtkPassInputTypeAlgorithm);

protected:
  vtkParaVizSpherePoints() = default;
  ~vtkParaVizSpherePoints() override = default;

  int FillInputPortInformation(int, vtkInformation* info) override
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    return 1;
  }

  int RequestData(vtkInformation*, vtkInformationVector** inputVector,
                  vtkInformationVector* outputVector) override
  {
    vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
    vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
    auto* inPoly = vtkPolyData::SafeDownCast(input);
    auto* outPoly = vtkPolyData::SafeDownCast(output);
    if (!inPoly || !outPoly)
    {
      output->ShallowCopy(input);
      return 1;
    }
    outPoly->SetPoints(inPoly->GetPoints());
    outPoly->GetPointData()->ShallowCopy(inPoly->GetPointData());
    outPoly->GetFieldData()->ShallowCopy(inPoly->GetFieldData());
    vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
    if (controller && controller->GetNumberOfProcesses() > 1)
    {
      vtkSmartPointer<vtkUnsignedIntArray> ids = paraviz::NewRangeArrayOf<vtkUnsignedIntArray>();
      ids->SetName("vtkProcessId");
      ids->SetNumberOfTuples(outPoly->GetNumberOfPoints());
      ids->FillValue(static_cast<unsigned int>(controller->GetLocalProcessId()));
      outPoly->GetPointData()->AddArray(ids);
    }
    return 1;
  }

private:
  vtkParaVizSpherePoints(const vtkParaVizSpherePoints&) = delete;
  void operator=(const vtkParaVizSpherePoints&) = delete;
};
vtkStandardNewMacro(vtkParaVizSpherePoints);

vtkStandardNewMacro(vtkParaVizSphereRepresentation);

//------------------------------------------------------------------------------
vtkParaVizSphereRepresentation::vtkParaVizSphereRepresentation()
{
  // Replace the superclass's composite polydata mappers by sphere mappers, then let it connect
  // them again (as ParaView's Examples/Plugins/Representation does).
  this->Mapper->Delete();
  this->LODMapper->Delete();
  this->Mapper = vtkParaVizSphereMapper::New();
  this->LODMapper = vtkParaVizSphereMapper::New();
  this->SetupDefaults();
  // No vtkOriginalPointIds / vtkOriginalCellIds: the geometry filter passes the polydata through
  // and the sphere mappers select by point index (SetArrayIdNames is a no-op here), so the id
  // arrays, two 8-byte values an atom written on every data update, were never read.
  if (auto* geometry = vtkPVGeometryFilter::SafeDownCast(this->GeometryFilter))
  {
    geometry->SetPassThroughCellIds(0);
    geometry->SetPassThroughPointIds(0);
    geometry->SetGenerateProcessIds(false); // vtkParaVizSpherePoints adds them
  }
  this->SpherePoints = vtkParaVizSpherePoints::New();
  this->SuppressLOD = true;
  this->SetSphereRadiusArray("radius");
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    this->SphereMapper(m)->SetReportBadRadii(false); // RequestData reports, over all ranks
  }
}

//------------------------------------------------------------------------------
vtkParaVizSphereRepresentation::~vtkParaVizSphereRepresentation()
{
  this->SpherePoints->Delete();
}

//------------------------------------------------------------------------------
vtkAlgorithmOutput* vtkParaVizSphereRepresentation::GetInternalOutputPort(int port, int conn)
{
  vtkAlgorithmOutput* input = this->Superclass::GetInternalOutputPort(port, conn);
  if (!input)
  {
    return nullptr;
  }
  this->SpherePoints->SetInputConnection(input);
  return this->SpherePoints->GetOutputPort();
}

//------------------------------------------------------------------------------
vtkParaVizSphereMapper* vtkParaVizSphereRepresentation::SphereMapper(vtkMapper* mapper)
{
  return vtkParaVizSphereMapper::SafeDownCast(mapper);
}

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::SetSphereRadiusArray(const char* name)
{
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    this->SphereMapper(m)->SetRadiusArrayName(name && name[0] ? name : nullptr);
  }
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::SetSphereRadius(double radius)
{
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    this->SphereMapper(m)->SetRadius(radius);
  }
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::SetSphereOcclusionCulling(int mode)
{
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    this->SphereMapper(m)->SetOcclusionCulling(mode);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkParaVizSphereRepresentation::RequestData(vtkInformation* request,
                                                vtkInformationVector** inputVector,
                                                vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkDataObject* input = inputVector[0]->GetNumberOfInformationObjects()
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  vtkParaVizSphereMapper* mapper = this->SphereMapper(this->Mapper);
  vtkIdType counts[2] = { 0, 0 }; // bad, total
  counts[0] = input ? mapper->CountBadRadii(input, counts[1]) : 0;
  vtkMultiProcessController* controller =
    vtkProcessModule::GetProcessModule()->GetGlobalController();
  const long long bad = paraviz::mpiutil::GlobalSum(counts[0], controller);
  const long long total = paraviz::mpiutil::GlobalSum(counts[1], controller);
  if (bad > 0 && (!controller || controller->GetLocalProcessId() == 0))
  {
    std::ostringstream what;
    if (mapper->GetRadiusArrayName())
    {
      what << bad << " of " << total << " radii in point array '" << mapper->GetRadiusArrayName()
           << "'";
    }
    else
    {
      what << "the constant radius " << mapper->GetRadius() << " (" << total << " spheres)";
    }
    vtkErrorMacro("ParaViz Spheres: " << what.str()
                                      << " are zero, negative, NaN or infinite; nothing is drawn "
                                         "on any rank. Fix the radii or choose another radius "
                                         "array or constant.");
  }
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    this->SphereMapper(m)->SetRefuseAll(bad > 0);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereRepresentation::AddToView(vtkView* view)
{
  this->InParaVizView = vtkParaVizRenderView::SafeDownCast(view) != nullptr;
  return this->Superclass::AddToView(view);
}

//------------------------------------------------------------------------------
bool vtkParaVizSphereRepresentation::RemoveFromView(vtkView* view)
{
  this->InParaVizView = false;
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
int vtkParaVizSphereRepresentation::ProcessViewRequest(vtkInformationRequestKey* request_type,
                                                       vtkInformation* inInfo,
                                                       vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    // The superclass reported the bounds of the cells; the mappers draw every point.
    this->ComputeSphereCentreBounds();
    vtkNew<vtkMatrix4x4> matrix;
    this->Actor->GetMatrix(matrix);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->VisibleDataBounds, matrix);
  }
  if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->UpdateClip(vtkPVView::GetDeliveredPiece(inInfo, this));
  }
  return 1;
}

namespace
{
/// The first non-empty polydata of `data` (itself or a leaf).
vtkPolyData* FirstPolyData(vtkDataObject* data)
{
  if (auto* pd = vtkPolyData::SafeDownCast(data))
  {
    return pd;
  }
  auto* cd = vtkCompositeDataSet::SafeDownCast(data);
  if (!cd)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkCompositeDataIterator> it;
  it.TakeReference(cd->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* pd = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (pd && pd->GetNumberOfPoints() > 0)
    {
      return pd;
    }
  }
  return nullptr;
}
} // namespace

//------------------------------------------------------------------------------
namespace
{
/**
 * vtkCompositeDataDisplayAttributes::ComputeVisibleBoundsInternal with the bounds of a polydata's
 * points instead of its cells: the same block visibility rules (a block's own visibility, else
 * its parent's), other datasets by their bounds.
 */
void AddVisibleSphereBounds(vtkCompositeDataDisplayAttributes* attributes, vtkDataObject* data,
                            bool parentVisible, vtkBoundingBox& box)
{
  if (!data)
  {
    return;
  }
  const bool visible = attributes && attributes->HasBlockVisibility(data)
    ? attributes->GetBlockVisibility(data)
    : parentVisible;
  if (auto* tree = vtkDataObjectTree::SafeDownCast(data))
  {
    for (vtkDataObject* child : vtk::Range(tree, vtk::DataObjectTreeOptions::SkipEmptyNodes))
    {
      AddVisibleSphereBounds(attributes, child, visible, box);
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    if (visible && ds->GetNumberOfPoints() > 0)
    {
      double bounds[6];
      ds->GetBounds(bounds); // a point set's: its points' (cached by vtkPoints)
      box.AddBounds(bounds);
    }
  }
}
} // namespace

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::ComputeSphereCentreBounds()
{
  vtkDataObject* data = this->MultiBlockMaker->GetOutputDataObject(0);
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  this->PopulateBlockAttributes(attributes, data);
  vtkBoundingBox box;
  AddVisibleSphereBounds(attributes, data, true, box);
  vtkMath::UninitializeBounds(this->VisibleDataBounds);
  if (box.IsValid())
  {
    box.GetBounds(this->VisibleDataBounds);
  }
}

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::UpdateClip(vtkDataObject* data)
{
  vtkPolyData* pd = this->InParaVizView ? FirstPolyData(data) : nullptr;
  paraviz::Decomposition decomposition;
  int box = -1;
  this->Clipping = pd &&
    pd->GetPointData()->GetAbstractArray(vtkDataSetAttributes::GhostArrayName()) &&
    paraviz::metadata::Read(pd, decomposition, box);
  for (vtkMapper* m : { this->Mapper, this->LODMapper })
  {
    if (this->Clipping)
    {
      const std::array<double, 6> region = decomposition.OwnedRegion(box);
      this->SphereMapper(m)->SetClipRegion(region.data());
      if (decomposition.HasCell())
      {
        // The region is in the cell's fractional coordinates: columns of the inverse cell.
        double toGrid[9];
        for (int k = 0; k < 3; ++k)
        {
          std::array<double, 3> axis{ { 0, 0, 0 } };
          axis[k] = 1.0;
          const std::array<double, 3> column = decomposition.DirectionToGrid(axis);
          for (int r = 0; r < 3; ++r)
          {
            toGrid[3 * r + k] = column[r];
          }
        }
        this->SphereMapper(m)->SetClipGrid(toGrid, decomposition.GetCellOrigin().data());
      }
      else
      {
        this->SphereMapper(m)->RemoveClipGrid();
      }
    }
    else
    {
      this->SphereMapper(m)->RemoveClipRegion();
      this->SphereMapper(m)->RemoveClipGrid();
    }
  }
}

//------------------------------------------------------------------------------
void vtkParaVizSphereRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InParaVizView: " << this->InParaVizView << endl;
  os << indent << "Clipping: " << this->Clipping << endl;
}
