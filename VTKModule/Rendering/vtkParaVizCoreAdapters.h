// ParaViz VTK adapters: what the core needs, made from VTK objects.
//
// Internal helpers (not VTK classes, not wrapped) for the view and the render manager:
// - Describe(): the visible data this rank holds -> the core's layout::LocalPiece (union of the
//   point bounds, decomposition metadata of vtkParaVizMetadata.h and whether it is consistent),
//   which layout::Resolve() (src/Layout.h) turns into the partition of every rank.
// - ViewpointOf(): a vtkCamera -> the core's Viewpoint (eye point or view direction).
// The controller -> MPI communicator step is paraviz::mpiutil::ControllerComm
// (vtkParaVizMPIUtilities.h).
#ifndef vtkParaVizCoreAdapters_h
#define vtkParaVizCoreAdapters_h

#include "Layout.h"
#include "VisibilityRank.h"

#include <vector>

class vtkCamera;
class vtkDataObject;

namespace paraviz
{
namespace layout
{
/// Describes the local visible data: union of point bounds, metadata consistency.
LocalPiece Describe(const std::vector<vtkDataObject*>& data);
} // namespace layout

/// The viewpoint of a camera (default Viewpoint for nullptr).
Viewpoint ViewpointOf(vtkCamera* camera);
} // namespace paraviz

#endif
