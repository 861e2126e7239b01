// ParaViz: the parallel index pass over a plain text file (namespace paraviz::text), free of VTK
// and MPI.
//
// Each rank scans one byte range of the file (ScanRange): it counts the lines that start there,
// records the lines whose first word starts with a mark (a LAMMPS dump's `ITEM:` lines) and a
// checkpoint (line, byte offset) every LineIndex::Stride lines, and notes NUL bytes. The ranges'
// scans, packed and gathered to one rank, make a FileLines: the
// file's lines numbered as one, which a format's indexer (vtkParaVizLAMMPSReader) asks where a
// line is, which marked line comes next and which checkpoints fall in a block, instead of reading
// every line itself. Unit tests: Testing/Data/TestAtomText.cxx (LineScan.*).
#ifndef paraviz_LineScan_h
#define paraviz_LineScan_h

#include "AtomText.h"

#include <string>
#include <vector>

namespace paraviz
{
namespace text
{
/// A line of the file: its number and the byte offset where it starts.
struct LinePosition
{
  long long Line = 0;
  long long Offset = 0;
};

/**
 * What ScanRange found in the lines that start in one byte range. Line numbers are 0-based
 * within the range (FileLines numbers them in the file).
 */
struct RangeScan
{
  /// The lines that start in the range run over bytes [Begin, End) (End: after the last one's
  /// end of line, or the end of the file); Begin == End when no line starts in the range.
  long long Begin = 0;
  long long End = 0;
  long long Lines = 0;
  /// Lines whose first word (after blanks) starts with the mark, in order.
  std::vector<LinePosition> Marked;
  /// Lines 0, Stride, 2 * Stride, ... of the range.
  std::vector<LinePosition> Checkpoints;
  /// The first NUL byte in the range's lines (the scan stops there), -1 when there is none.
  long long NulOffset = -1;

  void Transfer(Packer& p) const;
  void Transfer(Unpacker& u);
};

/**
 * Scans the lines of `file` that start in bytes [begin, end) (a line starts at byte 0 and after
 * every '\n'; the last line may run past `end`, and a last line without '\n' counts), marking
 * those whose first word starts with `mark`, reading 1 MiB at a time. False with `error` when the
 * file cannot be read.
 */
bool ScanRange(const std::string& file, long long begin, long long end, const std::string& mark,
               RangeScan& scan, std::string& error);

/// The byte range of rank `r` of `P` in a file of `size` bytes (an even split).
void RangeOfRank(long long size, int r, int P, long long& begin, long long& end);

/**
 * The ranges' scans joined in file order: the file's lines numbered from 1, its marked lines and
 * its checkpoints, where each range begins. Built by Join from every rank's RangeScan (the ranges
 * of RangeOfRank, rank order).
 */
class FileLines
{
public:
  /// Joins the scans of consecutive ranges that cover the file. False (with `why`) when they do
  /// not meet end to start or a range holds NUL bytes: the scan cannot serve as an index.
  bool Join(const std::vector<RangeScan>& ranges, std::string& why);

  long long GetNumberOfLines() const { return this->Lines; }
  /// Where the last line ends: the file's size.
  long long GetEnd() const { return this->End; }
  const std::vector<LinePosition>& GetMarked() const { return this->Marked; }
  /// The first marked line after line `line`; null when there is none.
  const LinePosition* NextMarkedAfter(long long line) const;
  /// The checkpoints of lines [first, last], in order (marked lines and range starts included).
  std::vector<LinePosition> CheckpointsIn(long long first, long long last) const;
  /// The nearest line at or before `line` whose offset is known (a checkpoint or a marked line;
  /// line `Lines + 1` is the end of the file).
  LinePosition KnownAtOrBefore(long long line) const;
  /// The number of the first line of each range (a range with no line: the next line's number).
  const std::vector<long long>& GetRangeStarts() const { return this->RangeStarts; }

private:
  long long Lines = 0;
  long long End = 0;
  std::vector<LinePosition> Marked;
  std::vector<LinePosition> Known; // checkpoints and marked lines, by line
  std::vector<long long> RangeStarts;
};

} // namespace text
} // namespace paraviz

#endif
