// ParaViz: the index of a LAMMPS text dump, free of VTK and MPI (namespace paraviz::lammps).
//
// The blocks of a dump (`ITEM: TIMESTEP` ... `ITEM: ATOMS`): their timestep, cell, columns and
// where their atom lines are, from a serial pass over every line (IndexDump) or from the ranks'
// scans of their byte ranges (IndexDumpFromScan, LineScan.h), with the errors and warnings of a
// damaged file ("file:line: what"). vtkParaVizLAMMPSReader (VTKModule/IO) parses the atom lines
// into VTK arrays with PlanColumns' roles; unit tests: Testing/Data/TestLAMMPSDump.cxx.
#ifndef paraviz_LAMMPSDump_h
#define paraviz_LAMMPSDump_h

#include "AtomText.h"
#include "LineScan.h"

#include <memory>
#include <string>
#include <vector>

namespace paraviz
{
namespace lammps
{
/// One `ITEM: TIMESTEP` block.
struct Frame
{
  long long Timestep = 0;
  long long StartLine = 0;
  long long NumberOfAtoms = -1;
  bool HaveBox = false;
  bool Triclinic = false;
  std::string Boundary;
  double Box[6] = { 0, 0, 0, 0, 0, 0 };                     // the cell: xlo xhi ylo yhi zlo zhi
  double Tilt[3] = { 0, 0, 0 };                             // xy xz yz
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };                  // axis-aligned bounding box of the cell
  double Cell[12] = { 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 }; // corner, A, B, C (triclinic)
  std::vector<std::string> Columns;
  text::LineIndex Atoms; // the atom lines
  std::string Error;     // not empty: a malformed block ("file:line: what")
};

/// What a column becomes.
enum class Role
{
  PosX,
  PosY,
  PosZ,
  IdArray,
  IntArray,
  ElementArray,
  DoubleArray
};

/// How positions are given.
enum class PositionMode
{
  Plain, // x y z or xu yu zu
  Scaled // xs ys zs or xsu ysu zsu
};

/// Whether `line`'s first word starts with `ITEM:` (what a dump's first line looks like).
bool IsItemLine(const std::string& line);

/// Chooses the position columns (the first complete triple of x y z, xu yu zu, xs ys zs, xsu ysu
/// zsu) and the role of every other column; false if there is no complete triple.
bool PlanColumns(const std::vector<std::string>& columns, std::vector<Role>& roles,
                 PositionMode& mode, std::string& positionNames);

/// "expected 5 values (id type x y z), found 4 in '...'"
std::string ColumnCountError(const Frame& frame, size_t found, const char* text, size_t length);

/// The timestep numbers as times; the block indices (with a warning) when they do not increase.
std::vector<double> TimesOf(const std::vector<Frame>& frames, std::string& warning);

/// Scaled coordinates (fractions of the cell, tilt included) to Cartesian, in place.
void Unscale(const Frame& frame, double pos[3]);

/// The index for another rank: packs `frames` or replaces them by packed ones.
void TransferFrames(text::Packer& p, const std::vector<Frame>& frames);
void TransferFrames(text::Unpacker& u, std::vector<Frame>& frames);

using text::IndexMessages;

/**
 * The serial pass: reads every line of `file` and records its blocks in `frames`. A malformed
 * block is kept with its Frame::Error and the pass goes on at the next `ITEM: TIMESTEP`; a block
 * that the end of the file cuts off is dropped with a warning; text that belongs to no block is
 * skipped with a warning. False with `messages.Error` when no block can be kept.
 */
bool IndexDump(const std::string& file, std::vector<Frame>& frames, IndexMessages& messages);

/**
 * The same index from `lines` (the ranks' scans of the file, with `ITEM:` as the mark), reading
 * only the block headers; a one-block file's shares are the scanned ranges
 * (LineIndex::SetShareStarts). False, `frames` empty, when the scan cannot serve: an `ITEM:`
 * line among a block's atom lines, fewer lines than a count, any error or warning (IndexDump
 * then finds and names it). `messages.BytesRead` counts the headers read in either case.
 */
bool IndexDumpFromScan(const std::string& file, const text::FileLines& lines,
                       std::vector<Frame>& frames, IndexMessages& messages);

} // namespace lammps
} // namespace paraviz

#endif
