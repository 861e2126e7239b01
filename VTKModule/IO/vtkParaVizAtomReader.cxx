// ParaViz: what the particle readers share: index refresh, time-step choice, the piece share,
// the seek to it, the collective error check and the end of a read (see the header).
#include "vtkParaVizAtomReader.h"

#include "AtomRadius.h"
#include "Decomposition.h"
#include "ReadAhead.h"
#include "vtkParaVizAtomFormat.h"
#include "vtkParaVizAtomIndex.h"
#include "vtkParaVizHugePages.h"
#include "vtkParaVizMPIUtilities.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizPartition.h"
#include "vtkParaVizRangeArrays.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

vtkCxxSetObjectMacro(vtkParaVizAtomReader, Controller, vtkMultiProcessController);

namespace
{
/// How this rank reads: the piece request, and whether it is a collective parallel read.
struct PieceRequest
{
  int Piece = 0;
  int NumberOfPieces = 1;
  /// True when the pieces are exactly the controller's ranks: each rank parses 1/P of the atom
  /// lines and one exchange sends atoms to their owners. Otherwise every piece parses all lines
  /// and keeps those of its own box (correct for any piece request, no communication).
  bool Parallel = false;
  vtkMultiProcessController* Controller = nullptr;

  /// The atom lines [first, last) of `index`'s block this rank parses: one contiguous byte range
  /// of the step, starting at a line the index records (LineIndex::ShareStart), so a rank reads
  /// no line before its own.
  void Share(const paraviz::text::LineIndex& index, long long& first, long long& last) const
  {
    const long long n = index.GetNumberOfLines();
    first = this->Parallel ? index.ShareStart(this->Piece, this->NumberOfPieces) : 0;
    last = this->Parallel ? index.ShareStart(this->Piece + 1, this->NumberOfPieces) : n;
  }
};

PieceRequest GetPieceRequest(vtkInformation* outInfo, vtkMultiProcessController* c)
{
  PieceRequest r;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    r.Piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    r.NumberOfPieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  }
  r.NumberOfPieces = std::max(r.NumberOfPieces, 1);
  r.Piece = std::max(0, std::min(r.Piece, r.NumberOfPieces - 1));
  r.Controller = c;
  r.Parallel = r.NumberOfPieces > 1 && c && c->GetNumberOfProcesses() == r.NumberOfPieces &&
    c->GetLocalProcessId() == r.Piece;
  return r;
}

/// The requested step: the last one whose time is <= the requested time (0 without a request).
size_t RequestedStep(vtkInformation* outInfo, const std::vector<double>& times)
{
  size_t f = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    while (f + 1 < times.size() && times[f + 1] <= t)
    {
      ++f;
    }
  }
  return f;
}

/**
 * The end of a failed RequestData (the error already reported): an empty output that carries
 * the error as field data "ParaVizReadError" (the ParaViz view's statistics show it as
 * input_error), and success for the executive. VTK's executive stops at an algorithm that
 * returns 0 and leaves everything downstream as it was, so a view would go on showing the
 * previous step's atoms as if this step had read.
 */
int EmptyAfterFailure(vtkPolyData* output, const std::string& error)
{
  output->Initialize();
  paraviz::metadata::AttachText(output, paraviz::metadata::ReadErrorName, error);
  return 1;
}

/**
 * Serial read (any piece request, no communication): every piece parsed all atoms; writes into
 * `output` those of box `piece` of `d` and, with ghostWidth > 0, the ghost copies it needs;
 * frees `local`'s points and arrays on the way.
 */
bool KeepOwnBox(vtkPolyData* local, const paraviz::Decomposition& d, int piece, double ghostWidth,
                vtkPolyData* output, vtkParaVizPartition::ExchangeResult& stats, std::string& error)
{
  return vtkParaVizPartition::ExtractBox(local, d, piece, ghostWidth, output, error, &stats, true);
}

/// The corner and the edge vectors of a cell given as 12 values (AtomFormat::Step::Cell).
std::array<double, 3> CellCorner(const double* cell)
{
  return { { cell[0], cell[1], cell[2] } };
}
std::array<std::array<double, 3>, 3> CellEdges(const double* cell)
{
  return { { { { cell[3], cell[4], cell[5] } },
             { { cell[6], cell[7], cell[8] } },
             { { cell[9], cell[10], cell[11] } } } };
}

/**
 * For a tilted cell (AtomFormat::Step::Cell): `cut` = the fractional box to cut, [0, 1]^3
 * grown to the fractional bounds of the atoms (atoms outside the cell: unwrapped output), over
 * all ranks (collective when `c` is set). False for a degenerate cell.
 */
bool TiltedCut(vtkPointSet* local, const double* cell, vtkMultiProcessController* c,
               std::array<double, 6>& cut)
{
  paraviz::Decomposition unit;
  if (!unit.SetUniform({ { 1, 1, 1 } }, { { 0, 1, 0, 1, 0, 1 } }) ||
      !unit.SetCell(CellCorner(cell), CellEdges(cell)))
  {
    return false;
  }
  // The lower ends negated, so that one max-reduction gives both ends.
  double ends[6] = { 0, 1, 0, 1, 0, 1 };
  for (vtkIdType i = 0; local && i < local->GetNumberOfPoints(); ++i)
  {
    double p[3];
    local->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      continue;
    }
    const std::array<double, 3> f = unit.ToGrid(p);
    for (int a = 0; a < 3; ++a)
    {
      ends[2 * a] = std::max(ends[2 * a], -f[a]);
      ends[2 * a + 1] = std::max(ends[2 * a + 1], f[a]);
    }
  }
  const MPI_Comm comm = paraviz::mpiutil::ControllerComm(c);
  if (c && comm != MPI_COMM_NULL)
  {
    MPI_Allreduce(MPI_IN_PLACE, ends, 6, MPI_DOUBLE, MPI_MAX, comm);
  }
  for (int a = 0; a < 3; ++a)
  {
    cut[2 * a] = -ends[2 * a];
    cut[2 * a + 1] = ends[2 * a + 1];
  }
  return true;
}

/**
 * Ends a read: `local` holds the atoms this rank parsed. Writes into `output` the atoms of this
 * piece's box of FactorGrid(NumberOfPieces), cut by `balance` (the reader's Balance), over the
 * union of `domain` (the cell; nullptr: none)
 * and the global bounds of the atoms (unwrapped output lies outside its cell), with vertex cells
 * and the ParaViz metadata. Collective in parallel mode. `local`'s points and point arrays are
 * freed one by one as they travel (its field data stays): the peak memory of a read is the
 * parsed share plus one array of the output, not both whole (docs/data.md, "Measured read").
 */
bool FinishRead(vtkPolyData* local, const double* domain, const double* cell,
                const PieceRequest& request, int balance, vtkPolyData* output, std::string& error,
                std::string& warning)
{
  double bounds[6] = { 0, 1, 0, 1, 0, 1 };
  vtkMultiProcessController* c = request.Parallel ? request.Controller : nullptr;
  double atoms[6];
  const bool haveAtoms = paraviz::mpiutil::GlobalBounds(local, c, atoms);
  if (domain || haveAtoms)
  {
    std::copy(domain ? domain : atoms, (domain ? domain : atoms) + 6, bounds);
  }
  for (int a = 0; haveAtoms && a < 3; ++a)
  {
    bounds[2 * a] = std::min(bounds[2 * a], atoms[2 * a]);
    bounds[2 * a + 1] = std::max(bounds[2 * a + 1], atoms[2 * a + 1]);
  }
  vtkParaVizPartition::PadBounds(bounds);
  paraviz::Decomposition d;
  std::array<double, 6> cut{ { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] } };
  const std::array<int, 3> grid = paraviz::FactorGrid(request.NumberOfPieces);
  // A tilted cell is cut uniformly in its fractional coordinates (the balanced cuts stay
  // axis-aligned).
  const bool tilted = cell && balance == 0;
  if (tilted && !TiltedCut(local, cell, c, cut))
  {
    error = "the tilted cell is degenerate (its edge vectors are nearly coplanar)";
    return false;
  }
  if (balance == 0 && !d.SetUniform(grid, cut))
  {
    error = "cannot build the decomposition: " + d.GetError();
    return false;
  }
  if (tilted && !d.SetCell(CellCorner(cell), CellEdges(cell)))
  {
    error = "cannot build the decomposition of the tilted cell: " + d.GetError();
    return false;
  }
  // Balanced: cut where the parsed atoms are (collective in parallel; in serial mode every
  // piece parsed all of them, so its own sample is the whole one and all pieces agree).
  if (balance != 0 &&
      !vtkParaVizPartition::BalancedDecomposition(local, balance, grid, request.NumberOfPieces, cut,
                                                  c, d, error))
  {
    return false;
  }
  // Ghost width: the largest "radius" (collective; in serial mode every piece parsed all atoms,
  // so `local`'s maximum is global), else 0. Ghost copies travel in the same exchange.
  const double ghost = std::max(0.0, paraviz::mpiutil::GlobalArrayMax(local, "radius", c));
  vtkParaVizPartition::ExchangeResult stats;
  const bool moved = request.Parallel
    ? vtkParaVizPartition::Redistribute(local, d, c, output, error, &stats, ghost, true)
    : KeepOwnBox(local, d, request.Piece, ghost, output, stats, error);
  if (!moved)
  {
    return false;
  }
  if (stats.GlobalDropped > 0)
  {
    warning +=
      "dropped " + std::to_string(stats.GlobalDropped) + " atom(s) with non-finite coordinates. ";
  }
  warning += stats.Warning;
  paraviz::metadata::Attach(output, d, request.Piece, ghost);
  paraviz::metadata::AttachGhostStatistics(output, stats.Ghosts, stats.Seconds);
  return true;
}
} // namespace

namespace
{
/// One rank's parsed share of a step, with its radii (ParseShare), wherever it was parsed.
struct ParsedShare
{
  vtkSmartPointer<vtkPolyData> Atoms;
  bool Ok = false;
  std::string Error;
  long long BytesRead = 0;
  /// AddRadiusArray's types that fell to the default radius.
  std::string MissingTypes;
  double Seconds = 0;
};

/// What a parsed share is for: the step, the reader's MTime (file name and every setting), the
/// piece, the pieces and the index's generation (a new index of a changed file).
using ShareKey = std::tuple<size_t, vtkMTimeType, int, int, unsigned long long>;
} // namespace

struct vtkParaVizAtomReader::vtkInternals : public paraviz::SharedAtomIndex
{
  /// The last successful read (a shallow copy of the output: the same arrays) and what it was
  /// read for: the reader's MTime (file name and every setting), the step and the pieces.
  vtkSmartPointer<vtkPolyData> Last;
  vtkMTimeType LastMTime = 0;
  size_t LastStep = 0;
  int LastPiece = -1;
  int LastPieces = 0;
  /// The step read before the last one read (-1: none): the direction of play for ReadAhead.
  long long PreviousStep = -1;
  /// ReadAhead's Automatic decision for this rank (-1: not made yet; made at the first read).
  int AutomaticReadAhead = -1;
  /// The reader's MTime when the read-ahead's job started.
  vtkMTimeType ReadAheadMTime = 0;
  /// Counts the indexes: a share parsed ahead from an older index is not taken.
  unsigned long long IndexGeneration = 0;
  /// The read-ahead of the next step (after the members above and the index of the base, so
  /// that it stops first: its job reads the format's index).
  paraviz::io::BackgroundJob<ShareKey, ParsedShare> ReadAhead;
};

namespace
{
/**
 * Adds the float point array "radius" to `atoms` (one rank's parsed share) by `rules`, from the
 * point arrays "type", "atomic_number" or "element" and "radius" when the file has them (a file
 * "radius" column is replaced by the float result). Returns the types that fell to the default
 * radius while the user gave a type map, as blank-separated numbers.
 */
std::string AddRadiusArray(vtkPolyData* atoms, const paraviz::radius::Rules& rules)
{
  vtkPointData* pd = atoms->GetPointData();
  vtkDataArray* type = pd->GetArray("type");
  vtkDataArray* z =
    pd->GetArray("atomic_number") ? pd->GetArray("atomic_number") : pd->GetArray("element");
  vtkDataArray* file = pd->GetArray("radius");
  const vtkIdType n = atoms->GetNumberOfPoints();
  vtkSmartPointer<vtkFloatArray> radius = paraviz::NewRangeArrayOf<vtkFloatArray>();
  radius->SetName("radius");
  radius->SetNumberOfTuples(n);
  paraviz::AdviseHugePages(radius);
  std::set<long long> missing;
  // Without a file radius the radius depends on (type, atomic number) only: computed once each.
  std::unordered_map<long long, float> memo;
  for (vtkIdType i = 0; i < n; ++i)
  {
    paraviz::radius::Atom atom;
    atom.HasType = type != nullptr;
    atom.Type = type ? std::llround(type->GetComponent(i, 0)) : 0;
    atom.AtomicNumber = z ? static_cast<int>(std::lround(z->GetComponent(i, 0))) : 0;
    atom.HasFileRadius = file != nullptr;
    atom.FileRadius = file ? file->GetComponent(i, 0) : 0.0;
    const long long key = atom.Type * 128 + std::max(0, std::min(atom.AtomicNumber, 127));
    const auto hit = file ? memo.end() : memo.find(key);
    if (hit != memo.end())
    {
      radius->SetValue(i, hit->second);
      continue;
    }
    bool known = true;
    const float r = static_cast<float>(rules.Radius(atom, &known));
    if (!known && atom.HasType && rules.HasTypeMap())
    {
      missing.insert(atom.Type);
    }
    if (!file)
    {
      memo.emplace(key, r);
    }
    radius->SetValue(i, r);
  }
  pd->RemoveArray("radius");
  pd->AddArray(radius);
  std::ostringstream s;
  for (long long t : missing)
  {
    s << t << " ";
  }
  return s.str();
}

/**
 * The radius warning of one read, for rank 0 (empty when there is nothing to say): the types of
 * `missing` (every rank's AddRadiusArray result) and a type map without a "type" column.
 */
std::string RadiusWarning(const std::vector<std::string>& missing,
                          const paraviz::radius::Rules& rules, bool haveTypes)
{
  std::set<long long> types;
  for (const std::string& rank : missing)
  {
    std::istringstream in(rank);
    long long t;
    while (in >> t)
    {
      types.insert(t);
    }
  }
  std::string warning = paraviz::radius::MissingTypesWarning(types, rules.GetScale());
  if (rules.HasTypeMap() && !haveTypes)
  {
    warning = "the file has no 'type' column: the entries by type of TypeElements / TypeRadii "
              "do not apply";
  }
  return warning;
}

/**
 * Parses the atom lines [first, last) of step `step` of `file` (`layout` in `format`'s index)
 * into a new polydata and gives every atom its radius by `rules`: what RequestData needs before
 * its collective part. No communication and no pipeline, so that it can run on the read-ahead's
 * thread (`cancel` set: it stops early, the result is dropped).
 */
ParsedShare ParseShare(const paraviz::AtomFormat& format, const std::string& file, size_t step,
                       const paraviz::AtomFormat::Step& layout, long long first, long long last,
                       const std::shared_ptr<paraviz::text::GzipIndex>& gzip,
                       const paraviz::radius::Rules& rules, const std::atomic<bool>* cancel)
{
  const auto t0 = std::chrono::steady_clock::now();
  ParsedShare share;
  // `Atoms` alone holds its points and arrays, so that the exchange frees each one as soon as it
  // has travelled.
  share.Atoms = vtkSmartPointer<vtkPolyData>::New();
  {
    vtkSmartPointer<vtkPoints> points = paraviz::NewRangePoints(VTK_DOUBLE, last - first);
    paraviz::AdviseHugePages(points);
    share.Atoms->SetPoints(points);
  }
  paraviz::text::LineReader lines;
  lines.UseGzipIndex(gzip);
  lines.SetCancel(cancel);
  share.Ok = true;
  if (last > first && !lines.Open(file))
  {
    share.Error = "cannot open '" + file + "' for reading";
    share.Ok = false;
  }
  else if (last > first && !layout.AtomLines->SeekTo(lines, first))
  {
    share.Error = file + ": the file changed since it was indexed; reload it";
    share.Ok = false;
  }
  share.Ok =
    share.Ok && format.ReadAtoms({ file, step, lines, last - first }, share.Atoms, share.Error);
  share.BytesRead = lines.GetBytesRead();
  if (share.Ok)
  {
    // The radius before the exchange, so that it travels with the atoms.
    share.MissingTypes = AddRadiusArray(share.Atoms, rules);
  }
  share.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return share;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkParaVizAtomReader::ParseRadiusRules(paraviz::radius::Rules& rules, std::string& error)
{
  if (!rules.Parse(this->TypeElements ? this->TypeElements : "",
                   this->TypeRadii ? this->TypeRadii : "", this->RadiusScale, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkParaVizAtomReader::WarnAboutRadii(vtkPolyData* local, const std::string& missing,
                                          const paraviz::radius::Rules& rules,
                                          vtkMultiProcessController* parallel, int piece)
{
  // Every rank's missing types, so that one rank warns about all of them (collective).
  const std::vector<std::string> all = parallel
    ? paraviz::mpiutil::AllGatherStrings(missing, parallel)
    : std::vector<std::string>{ missing };
  const std::string warning =
    RadiusWarning(all, rules, local->GetPointData()->GetArray("type") != nullptr);
  if (piece == 0 && !warning.empty() && warning != this->LastRadiusWarning)
  {
    vtkWarningMacro(<< (this->FileName ? this->FileName : "") << ": " << warning);
  }
  this->LastRadiusWarning = warning;
}

//------------------------------------------------------------------------------
vtkParaVizAtomReader::vtkParaVizAtomReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkParaVizAtomReader::~vtkParaVizAtomReader()
{
  this->Internals->ReadAhead.Stop();
  this->SetFileName(nullptr);
  this->SetTypeElements(nullptr);
  this->SetTypeRadii(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
void vtkParaVizAtomReader::SetFormat(std::unique_ptr<paraviz::AtomFormat> format)
{
  this->Internals->ReadAhead.Stop(); // its job reads the format's index
  this->Internals->Format = std::move(format);
  this->Internals->IndexValid = false;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkParaVizAtomReader::FirstLineLooksRight(const char* filename,
                                              bool (*looksRight)(const std::string& line))
{
  std::string line;
  return filename && paraviz::text::FirstNonBlankLine(filename, line) && looksRight(line) ? 1 : 0;
}

//------------------------------------------------------------------------------
bool vtkParaVizAtomReader::GetIndexedFromScan() const
{
  return this->Internals->IndexedFromScan;
}

//------------------------------------------------------------------------------
int vtkParaVizAtomReader::GetNumberOfTimeSteps()
{
  return this->Internals->IndexValid ? static_cast<int>(this->Internals->Times.size()) : 0;
}

//------------------------------------------------------------------------------
int vtkParaVizAtomReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                             vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInternals& in = *this->Internals;
  if (!in.Format)
  {
    vtkErrorMacro("No file format: use a subclass (vtkParaVizLAMMPSReader, vtkParaVizXYZReader).");
    return 0;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("FileName is not set.");
    return 0;
  }
  const std::string file = this->FileName;
  vtkMultiProcessController* c = this->Controller;
  bool changed = false;
  long long bytes = 0;
  std::string warning;
  std::string error;
  // A read-ahead's job reads the index and the file: it ends before the index is looked at, at
  // once when a setting changed since it started (its share would not be taken).
  if (in.ReadAheadMTime == this->GetMTime())
  {
    in.ReadAhead.Finish();
  }
  else
  {
    in.ReadAhead.Stop();
  }
  const bool refreshed = in.Refresh(file, c, changed, bytes, warning, error);
  if (changed || !refreshed)
  {
    in.ReadAhead.Stop();
    ++in.IndexGeneration;
  }
  if (!refreshed)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (changed)
  {
    in.Last = nullptr; // the file changed on disk: its steps are read anew
    this->BytesReadForIndex += bytes;
    in.Times.clear();
    for (const auto& step : in.Steps)
    {
      in.Times.push_back(step.Time);
    }
    const bool first = !c || c->GetLocalProcessId() == 0;
    if (!warning.empty() && first)
    {
      // Warnings that name a line start with the file name already.
      const bool named = warning.compare(0, file.size() + 1, file + ":") == 0;
      vtkWarningMacro(<< (named ? "" : file + ": ") << warning);
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), in.Times.data(),
               static_cast<int>(in.Times.size()));
  double range[2] = { in.Times.front(), in.Times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkParaVizAtomReader::RequestData(vtkInformation*, vtkInformationVector**,
                                      vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  vtkInternals& in = *this->Internals;
  if (!in.IndexValid || in.Times.empty())
  {
    const std::string error = std::string("No valid index for '") +
      (this->FileName ? this->FileName : "(null)") + "' (RequestInformation failed).";
    vtkErrorMacro(<< error);
    return EmptyAfterFailure(output, error);
  }
  const size_t step = RequestedStep(outInfo, in.Times);
  const paraviz::AtomFormat::Step& layout = in.Steps[step];
  const std::string file = this->FileName;
  if (!layout.Error.empty())
  {
    // The same index on every rank: every rank reports it, nobody waits for a collective.
    vtkErrorMacro(<< layout.Error);
    return EmptyAfterFailure(output, layout.Error);
  }
  paraviz::radius::Rules radiusRules;
  std::string radiusError;
  if (!this->ParseRadiusRules(radiusRules, radiusError))
  {
    return EmptyAfterFailure(output, radiusError);
  }
  const PieceRequest request = GetPieceRequest(outInfo, this->Controller);
  // The executive runs a reader again when only the request's form changed (an update without
  // a time step, then the view's update at that step's time: a script's UpdatePipeline() before
  // Show). Nothing the output depends on changed, so the last read is handed out again, when
  // every rank has it (the read is collective).
  const bool same = in.Last && in.LastMTime == this->GetMTime() && in.LastStep == step &&
    in.LastPiece == request.Piece && in.LastPieces == request.NumberOfPieces;
  if (request.Parallel ? paraviz::mpiutil::AllTrue(same, request.Controller) : same)
  {
    output->ShallowCopy(in.Last);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[step]);
    return 1;
  }
  in.Last = nullptr; // its arrays go before the new ones are read
  ++this->StepsRead;
  if (this->ReadAhead == 2 && in.AutomaticReadAhead < 0)
  {
    // Here every rank of a parallel read is on its way to the read's collectives.
    const int ranks = request.Parallel ? paraviz::mpiutil::RanksOnThisNode(request.Controller) : 1;
    in.AutomaticReadAhead =
      paraviz::io::ReadAheadHasACpu(paraviz::io::CpusOfThisProcess(), ranks) ? 1 : 0;
  }
  const long long previous = in.PreviousStep;
  in.PreviousStep = static_cast<long long>(step);
  long long first = 0;
  long long last = 0;
  request.Share(*layout.AtomLines, first, last);

  // This rank's share: parsed ahead while the last step rendered (ReadAhead), else parsed now.
  ParsedShare share;
  const ShareKey key{ step, this->GetMTime(), request.Piece, request.NumberOfPieces,
                      in.IndexGeneration };
  const bool ahead = in.ReadAhead.Take(key, share, &this->LastReadAheadWaitSeconds);
  if (!ahead)
  {
    share = ParseShare(*in.Format, file, step, layout, first, last, in.Gzip, radiusRules, nullptr);
  }
  else
  {
    // Parsed before the last step's output was looked at: its modification times are older than
    // what downstream computed from that output since (the output's bounds, from the points and
    // the vertex cells, which can be the same objects again). Now, as if parsed now.
    share.Atoms->GetPoints()->Modified();
    vtkPointData* pd = share.Atoms->GetPointData();
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      pd->GetAbstractArray(a)->Modified();
    }
    share.Atoms->Modified();
  }
  this->StepsReadAhead += ahead ? 1 : 0;
  // The step after this one (before it, playing backwards) parses while this one renders, also
  // when this one fails: started as RequestData returns (after the exchange: the peak memory of
  // the read stays its own), whichever way it returns.
  const long long next = paraviz::io::NextStepToReadAhead(previous, static_cast<long long>(step),
                                                          static_cast<long long>(in.Steps.size()));
  struct StartOnReturn
  {
    std::function<void()> Start;
    ~StartOnReturn() { this->Start(); }
  } readAhead{ [&, next]()
               {
                 const bool on =
                   this->ReadAhead == 1 || (this->ReadAhead == 2 && in.AutomaticReadAhead == 1);
                 this->ReadingAhead = on && next >= 0 && in.Steps[next].Error.empty();
                 if (this->ReadingAhead)
                 {
                   long long nextFirst = 0;
                   long long nextLast = 0;
                   request.Share(*in.Steps[next].AtomLines, nextFirst, nextLast);
                   this->StartReadAhead(static_cast<size_t>(next), nextFirst, nextLast,
                                        request.Piece, request.NumberOfPieces, radiusRules);
                 }
               } };
  this->LastParseSeconds = share.Seconds;
  vtkPolyData* local = share.Atoms;
  std::string error = share.Error;
  const bool ok = share.Ok;
  this->BytesReadForStep = share.BytesRead;
  this->StepBytes = layout.AtomLines->GetNumberOfBytes();

  // Every rank learns whether all ranks parsed their share before anyone exchanges.
  const bool allOk = request.Parallel ? paraviz::mpiutil::AllTrue(ok, request.Controller) : ok;
  if (!allOk)
  {
    if (!ok)
    {
      vtkErrorMacro(<< error);
    }
    else
    {
      vtkErrorMacro(<< file << ": another rank failed to parse its share of " << layout.Label
                    << " (see its error); output is empty.");
    }
    // The output names the first failing rank's error on every rank (the view shows rank 0's).
    if (request.Parallel)
    {
      for (const std::string& e :
           paraviz::mpiutil::AllGatherStrings(ok ? std::string() : error, request.Controller))
      {
        if (!e.empty())
        {
          error = e;
          break;
        }
      }
    }
    return EmptyAfterFailure(output, error);
  }

  this->WarnAboutRadii(local, share.MissingTypes, radiusRules,
                       request.Parallel ? request.Controller : nullptr, request.Piece);

  std::string warning;
  if (!FinishRead(local, layout.Domain, layout.Cell, request, this->Balance, output, error,
                  warning))
  {
    vtkErrorMacro(<< file << ": " << error);
    return EmptyAfterFailure(output, file + ": " + error);
  }
  // Counts are summed over the ranks: piece 0 says it, once per file, step and text (a
  // re-execution for the same step says nothing new).
  const std::string said = file + ": " + layout.Label + ": " + warning;
  if (!warning.empty() && request.Piece == 0 && said != this->LastReadWarning)
  {
    vtkWarningMacro(<< file << " (" << layout.Label << "): " << warning);
  }
  this->LastReadWarning = warning.empty() ? std::string() : said;
  // The format's field data, after the decomposition metadata.
  vtkFieldData* fd = local->GetFieldData();
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
  {
    output->GetFieldData()->AddArray(fd->GetAbstractArray(a));
  }
  if (output->GetPointData()->GetArray("type"))
  {
    output->GetPointData()->SetActiveScalars("type");
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[step]);
  in.Last = vtkSmartPointer<vtkPolyData>::New();
  in.Last->ShallowCopy(output);
  in.LastMTime = this->GetMTime();
  in.LastStep = step;
  in.LastPiece = request.Piece;
  in.LastPieces = request.NumberOfPieces;
  return 1;
}

//------------------------------------------------------------------------------
void vtkParaVizAtomReader::StartReadAhead(size_t step, long long first, long long last, int piece,
                                          int pieces, const paraviz::radius::Rules& rules)
{
  vtkInternals& in = *this->Internals;
  const ShareKey key{ step, this->GetMTime(), piece, pieces, in.IndexGeneration };
  in.ReadAheadMTime = this->GetMTime();
  // Everything the job reads is copied, or owned by the index, which stays as it is while the
  // job runs (RequestInformation and SetFormat end the job first).
  const paraviz::AtomFormat::Step layout = in.Steps[step];
  const paraviz::AtomFormat* format = in.Format.get();
  const std::string file = this->FileName;
  const std::shared_ptr<paraviz::text::GzipIndex> gzip = in.Gzip;
  in.ReadAhead.Start(
    key,
    [=](const std::atomic<bool>& cancel)
    { return ParseShare(*format, file, step, layout, first, last, gzip, rules, &cancel); });
}

//------------------------------------------------------------------------------
void vtkParaVizAtomReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "TypeElements: " << (this->TypeElements ? this->TypeElements : "(none)") << "\n";
  os << indent << "TypeRadii: " << (this->TypeRadii ? this->TypeRadii : "(none)") << "\n";
  os << indent << "RadiusScale: " << this->RadiusScale << "\n";
  os << indent << "Balance: " << this->Balance << "\n";
  os << indent << "ReadAhead: " << this->ReadAhead << " (reading ahead: " << this->ReadingAhead
     << ")\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfTimeSteps: " << this->GetNumberOfTimeSteps() << "\n";
  os << indent << "BytesReadForIndex: " << this->BytesReadForIndex << "\n";
  os << indent << "BytesReadForStep: " << this->BytesReadForStep << "\n";
  os << indent << "StepBytes: " << this->StepBytes << "\n";
  os << indent << "StepsRead: " << this->StepsRead << "\n";
  os << indent << "StepsReadAhead: " << this->StepsReadAhead << "\n";
  os << indent << "LastParseSeconds: " << this->LastParseSeconds << "\n";
  os << indent << "LastReadAheadWaitSeconds: " << this->LastReadAheadWaitSeconds << "\n";
}
