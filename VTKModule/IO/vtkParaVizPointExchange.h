// ParaViz: the point exchange that the partition filter, the readers and the in situ adaptor
// share (private to ParaViz::IO, not wrapped; vtkParaVizPartition's static methods are its public
// face).
//
// Every point goes to the rank of the box that owns it (Decomposition::OwnerOf) with ghost copies
// for the boxes within the ghost reach (GhostRule.h), its numeric point arrays with it; one
// MPI_Alltoallv per array, each freed once it has travelled. ExtractBox is the same plan for one
// box without communication.
#ifndef vtkParaVizPointExchange_h
#define vtkParaVizPointExchange_h

#include "vtkParaVizPartition.h"

#include "vtkMultiProcessController.h"
#include "vtkUnsignedCharArray.h"

#include <string>
#include <vector>

namespace paraviz
{
namespace points
{
using ExchangeResult = vtkParaVizPartition::ExchangeResult;

inline int NumberOfRanks(vtkMultiProcessController* c)
{
  return c ? c->GetNumberOfProcesses() : 1;
}

inline int LocalRank(vtkMultiProcessController* c)
{
  return c ? c->GetLocalProcessId() : 0;
}

/// Whether the three coordinates are finite (the exchange drops the others).
bool IsFinite(const double p[3]);
/// The ghost array (vtkDataSetAttributes::GhostArrayName()) of `input`; null when it has none.
vtkUnsignedCharArray* InputGhosts(vtkPointSet* input);
/// Whether point i is an input ghost copy (DUPLICATEPOINT): the exchange drops it and makes its
/// own ghosts.
bool IsInputGhost(vtkUnsignedCharArray* ghosts, vtkIdType i);

/**
 * Collective over `controller`. vtkParaVizPartition::Redistribute (boxOfRank null: every point
 * moves to the rank of its box, box b on rank b) and vtkParaVizPartition::AddGhosts (boxOfRank[r]
 * the box of rank r: every point stays, only ghost copies travel) in one body; see there.
 */
bool ExchangePoints(vtkPointSet* input, const Decomposition& d,
                    vtkMultiProcessController* controller, vtkPolyData* output, std::string& error,
                    ExchangeResult* result, double ghostWidth, bool releaseInput,
                    const std::vector<int>* boxOfRank);

/// vtkParaVizPartition::ExtractBox: the points of box `box` and its ghosts, no communication.
bool ExtractBox(vtkPointSet* input, const Decomposition& d, int box, double ghostWidth,
                vtkPolyData* output, std::string& error, ExchangeResult* result, bool releaseInput);
} // namespace points
} // namespace paraviz

#endif
