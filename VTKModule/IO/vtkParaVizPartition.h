/**
 * @class   vtkParaVizPartition
 * @brief   Moves every point to the MPI rank that owns its box of a grid or a bisection.
 *
 * vtkParaVizPartition spatially decomposes point data (atoms) for the ParaViz Render View. The
 * domain (`DomainBounds`, by default the global bounds of the input) is cut, by `Balance`:
 * - Uniform (default): into `GridDimensions` equal boxes (0 0 0: paraviz::FactorGrid of the
 *   number of ranks);
 * - Slabs: into a `GridDimensions` grid whose cuts along each axis give every slab the same
 *   number of atoms (paraviz::balance::BalancedSlabs, like LAMMPS `balance shift`);
 * - Bisection: into a k-d tree with the same number of atoms in every leaf, one leaf per rank
 *   at any rank count (paraviz::balance::BalancedBisection; GridDimensions is not used);
 * - Keep: no atom moves: the boxes are the ranks' own, recognised from their point bounds
 *   (paraviz::layout::FromBounds: a grid or a bisection such as RedistributeDataSet's k-d tree),
 *   and only ghost atoms travel (AddGhosts); data with no such layout is redistributed by
 *   Bisection instead, with a warning.
 * The balanced cuts come from a sample of at most paraviz::balance::MaxSample atoms (every
 * k-th atom of every rank, gathered on all ranks): exact counts below that size, within about
 * 1% above it. Box b is owned by MPI rank b, so the product of the grid dimensions must equal
 * the number of ranks of the controller; otherwise the filter reports an error and produces no
 * output.
 *
 * Semantics:
 * - One all-to-all exchange per execution, for the owned atoms and the ghost atoms together. The
 *   filter executes when its input or its properties change (time step, radii), never because
 *   the camera moved, so rendering frames never move data and ghosts are never recomputed per
 *   frame.
 * - Ghost atoms: with a ghost width w > 0 and more than one box, every rank also receives a copy
 *   of every atom of another box whose position lies within w (closed, plus a relative slack of
 *   1e-6 for the shader's float hit points) of its own region (Decomposition::OwnedRegion: the
 *   half-open rule of Decomposition::SlabOf; only interior faces, no periodic images). Each atom
 *   is tested against every box's grown region, so a w wider than a box (a warning names both
 *   widths) takes ghosts from non-adjacent boxes too and the image stays exact. The copies are
 *   marked in VTK's ghost array (vtkDataSetAttributes::GhostArrayName(), value
 *   vtkDataSetAttributes::DUPLICATEPOINT; 0 for owned points), so that filters and statistics
 *   downstream count every atom once. The ghost array is present exactly when w > 0.
 * - Input ghosts (DUPLICATEPOINT in the input's ghost array, e.g. a ParaViz reader's output) are
 *   dropped before redistributing and recomputed: never doubled. Other ghost bits are not kept.
 * - If every rank already holds only points of its own box (checked with one allreduce), no
 *   owned point travels: with w = 0 (or one rank) nothing is exchanged and the input points and
 *   arrays are passed through (shallow copies); with w > 0 one exchange carries the ghosts only.
 * - With DomainBounds automatic, input that already carries ParaViz metadata for the same grid
 *   (the output of a ParaViz reader or of another partition) keeps that decomposition (its cuts
 *   and ghost width), so it stays in place; otherwise the domain is the input's global bounds.
 * - Points outside the domain go to the nearest box (coordinates are clamped per axis).
 *   A point exactly on an interior cut belongs to the box above the cut.
 * - Points with a non-finite coordinate (NaN/Inf) are dropped; a warning gives the count.
 * - Every point-data array is kept (numeric arrays; string arrays are dropped with a warning).
 * - The output is vtkPolyData with one vertex cell per point (32-bit cell storage while the
 *   point ids fit), and carries the decomposition metadata of vtkParaVizMetadata.h (grid, this
 *   rank's box, the cuts, the ghost width).
 *
 * GhostWidth: how far a sphere may reach beyond its box. A negative value (default) means
 * automatic: the global maximum of a point array named "radius" if there is one (the radii as
 * they are now, even if an input decomposition that is kept recorded another width), else the
 * ghost width of an input decomposition that is kept, else 0.
 *
 * Statistics: the ghost count of this rank and the time of the exchange go into the output's
 * field data (paraviz::metadata::AttachGhostStatistics), from where the ParaViz Render View
 * reports them per frame (ghost_atoms, ghost_exchange_s).
 *
 * The static helpers Redistribute, ExtractBox and PadBounds (not wrapped) are shared with the
 * ParaViz readers (vtkParaVizAtomReader), which use the same code to finish a parallel read with
 * the atoms of their own box. The collective helpers they use (AllTrue, GlobalBounds,
 * GlobalArrayMax, ...) are in paraviz::mpiutil (ParaViz::Common, vtkParaVizMPIUtilities.h).
 */
#ifndef vtkParaVizPartition_h
#define vtkParaVizPartition_h

#include "ParaVizIOModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#ifndef __VTK_WRAP__
#include <array>  // for BalancedDecomposition's grid and bounds
#include <string> // for the helpers' error strings
#include <vector> // for AddGhosts' box of every rank
#endif

class vtkMultiProcessController;
class vtkPointSet;
#ifndef __VTK_WRAP__
namespace paraviz
{
class Decomposition;
}
#endif

class PARAVIZIO_EXPORT vtkParaVizPartition : public vtkPolyDataAlgorithm
{
public:
  static vtkParaVizPartition* New();
  vtkTypeMacro(vtkParaVizPartition, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Grid of boxes Px Py Pz. 0 0 0 (default): paraviz::FactorGrid(number of ranks). Otherwise all
   * three must be >= 1 and their product must equal the number of ranks.
   */
  vtkSetVector3Macro(GridDimensions, int);
  vtkGetVector3Macro(GridDimensions, int);
  ///@}

  ///@{
  /**
   * How the domain is cut: 0 Uniform (default), 1 Slabs, 2 Bisection, 3 Keep
   * (paraviz::balance::Balance). Other values are an error.
   */
  vtkSetMacro(Balance, int);
  vtkGetMacro(Balance, int);
  ///@}

  ///@{
  /**
   * Domain xmin xmax ymin ymax zmin zmax that is cut. If any min >= max (default
   * 0 -1 0 -1 0 -1), the global bounds of the input are used (an axis of zero extent is widened
   * by 0.5 on each side).
   */
  vtkSetVector6Macro(DomainBounds, double);
  vtkGetVector6Macro(DomainBounds, double);
  ///@}

  ///@{
  /**
   * Ghost width stored in the metadata (largest sphere radius). Negative (default): automatic,
   * the global maximum of the point array "radius" if present, else 0.
   */
  vtkSetMacro(GhostWidth, double);
  vtkGetMacro(GhostWidth, double);
  ///@}

  ///@{
  /**
   * The controller (default: the global controller). Its number of processes is the rank count.
   */
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /**
   * Statistics of the last execution on this rank: points this rank sent to other ranks,
   * received from other ranks, dropped as non-finite, and whether the exchange was skipped
   * because the data was already partitioned (1) or not (0).
   */
  vtkGetMacro(NumberOfPointsSent, vtkIdType);
  vtkGetMacro(NumberOfPointsReceived, vtkIdType);
  vtkGetMacro(NumberOfPointsDropped, vtkIdType);
  vtkGetMacro(ExchangeSkipped, int);
  ///@}

  ///@{
  /**
   * Also of the last execution on this rank: ghost copies in the output, input ghosts dropped
   * (recomputed), and the wall time of the exchange (owned and ghost atoms, seconds).
   */
  vtkGetMacro(NumberOfGhostPoints, vtkIdType);
  vtkGetMacro(NumberOfInputGhostsDropped, vtkIdType);
  vtkGetMacro(ExchangeSeconds, double);
  ///@}

#ifndef __VTK_WRAP__
  /// What Redistribute did on this rank.
  struct ExchangeResult
  {
    vtkIdType Sent = 0;
    vtkIdType Received = 0;
    vtkIdType Dropped = 0;       ///< non-finite points dropped on this rank
    vtkIdType GlobalDropped = 0; ///< summed over all ranks
    bool Skipped = false;        ///< already partitioned: no owned point moved
    vtkIdType Ghosts = 0;        ///< ghost copies in this rank's output
    vtkIdType GlobalGhosts = 0;  ///< summed over all ranks
    vtkIdType InputGhosts = 0;   ///< input ghost points dropped on this rank (recomputed)
    double Seconds = 0;          ///< wall time of the whole call on this rank
    std::string Warning;         ///< e.g. arrays that could not travel, ghost width > a box
  };

  /**
   * Collective over `controller` (all ranks must call it). Moves the points of `input` (its
   * points and point-data arrays; cells are ignored) to the rank owning their box of `d`
   * (box b -> rank b; d must have exactly as many boxes as ranks) and writes this rank's points
   * with one vertex cell each into `output`. With ghostWidth > 0 the same exchange also brings
   * the ghost copies of the class description (and the output gets the ghost array). Input ghost
   * points are dropped. ghostWidth must be the same on every rank. Returns false with `error`
   * set on every rank when it cannot (mismatched rank count, arrays that differ between ranks).
   *
   * releaseInput: the caller hands `input` over (a reader's parsed share): its points and each of
   * its exchanged point arrays are removed from it as soon as they have travelled (its field data
   * stays), so that at the peak input and output overlap by one array, not by all of them. The
   * exchange never holds a full-size send buffer (an array travels in rounds of a few MiB).
   */
  static bool Redistribute(vtkPointSet* input, const paraviz::Decomposition& d,
                           vtkMultiProcessController* controller, vtkPolyData* output,
                           std::string& error, ExchangeResult* result = nullptr,
                           double ghostWidth = 0.0, bool releaseInput = false);

  /**
   * Collective over `controller`. For points that stay where a simulation put them (in situ):
   * rank r renders box boxOfRank[r] of `d` (a one-to-one map of the ranks onto the boxes) and
   * keeps every finite point of its `input` as an owned point, even one that sits outside its
   * box (an MD code lets atoms drift past their sub-domain between re-neighbourings); with
   * ghostWidth > 0 each point also sends a ghost copy to every other box whose region
   * (Decomposition::OwnedRegion grown by ghostWidth, as in Redistribute) contains it, the box
   * that contains it included. With box-clipped spheres every sphere is then drawn exactly once
   * in total, each part by the box it lies in, and no owned point moves. Output and errors as
   * Redistribute (the output always has the ghost array when ghostWidth > 0).
   */
  static bool AddGhosts(vtkPointSet* input, const paraviz::Decomposition& d,
                        const std::vector<int>& boxOfRank, vtkMultiProcessController* controller,
                        vtkPolyData* output, std::string& error, ExchangeResult* result = nullptr,
                        double ghostWidth = 0.0);

  /**
   * Not collective (for a piece that holds every atom, e.g. a serial read): writes into `output`
   * the points of `input` that box `box` of `d` owns plus, with ghostWidth > 0, the ghost copies
   * box `box` would receive from Redistribute, with the ghost array and one vertex cell each.
   * Input ghosts are dropped. False with `error` for an invalid d or box. releaseInput: as for
   * Redistribute.
   */
  static bool ExtractBox(vtkPointSet* input, const paraviz::Decomposition& d, int box,
                         double ghostWidth, vtkPolyData* output, std::string& error,
                         ExchangeResult* result = nullptr, bool releaseInput = false);

  /**
   * Collective over `controller` (null: this rank alone, e.g. a serial read where every piece
   * holds all atoms). The decomposition of Balance `balance` (1 Slabs: a `dims` grid; 2
   * Bisection: `boxes` leaves) over `bounds`, cut from a sample of every k-th finite, non-ghost
   * point of `input` on every rank (k such that at most paraviz::balance::MaxSample points are
   * gathered, on every rank). False with `error`.
   */
  static bool BalancedDecomposition(vtkPointSet* input, int balance, const std::array<int, 3>& dims,
                                    int boxes, const std::array<double, 6>& bounds,
                                    vtkMultiProcessController* controller,
                                    paraviz::Decomposition& d, std::string& error);

  /// Widens empty axes (min >= max) of finite bounds by 0.5 on each side, in place.
  static void PadBounds(double bounds[6]);
#endif

protected:
  vtkParaVizPartition();
  ~vtkParaVizPartition() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int GridDimensions[3] = { 0, 0, 0 };
  int Balance = 0;
  double DomainBounds[6] = { 0, -1, 0, -1, 0, -1 };
  double GhostWidth = -1.0;
  vtkMultiProcessController* Controller = nullptr;

  // What the last RequestData did on this rank (the getters above).
  vtkIdType NumberOfPointsSent = 0;         ///< owned points sent to other ranks
  vtkIdType NumberOfPointsReceived = 0;     ///< owned points received from other ranks
  vtkIdType NumberOfPointsDropped = 0;      ///< points with a NaN or infinite coordinate
  int ExchangeSkipped = 0;                  ///< 1: every point was already on its owner
  vtkIdType NumberOfGhostPoints = 0;        ///< ghost copies in the output
  vtkIdType NumberOfInputGhostsDropped = 0; ///< input ghosts dropped (recomputed)
  double ExchangeSeconds = 0;               ///< wall time of the exchange

private:
  vtkParaVizPartition(const vtkParaVizPartition&) = delete;
  void operator=(const vtkParaVizPartition&) = delete;
};

#endif
