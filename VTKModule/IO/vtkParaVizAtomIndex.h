// ParaViz: one reader's index of its file, shared by the ranks (private to ParaViz::IO, not
// wrapped): which file it describes, its steps, the format that made it, and the collective
// protocol that refreshes it (Refresh; docs/data.md, "Index").
//
// Rank 0 alone decides whether the file changed (name, size, modification time). A new index of a
// plain text file whose format marks its block headers (AtomFormat::ScanMark) is made from every
// rank's scan of its byte range (LineScan.h) and rank 0's reading of the headers; otherwise, or
// when the scan does not fit, rank 0 reads every line. Rank 0 then broadcasts the packed index:
// every rank ends with the same steps.
#ifndef vtkParaVizAtomIndex_h
#define vtkParaVizAtomIndex_h

#include "GzipStream.h"
#include "vtkParaVizAtomFormat.h"

#include <memory>
#include <string>
#include <vector>

class vtkMultiProcessController;

namespace paraviz
{
class SharedAtomIndex
{
public:
  std::unique_ptr<AtomFormat> Format;
  bool IndexValid = false;
  std::vector<AtomFormat::Step> Steps;
  std::vector<double> Times;
  /// A gzip file's access points (from rank 0's index pass), for every seek; null: plain text.
  std::shared_ptr<text::GzipIndex> Gzip;
  /// Whether the last index came from the ranks' scan of their byte ranges (else from the serial
  /// pass of rank 0).
  bool IndexedFromScan = false;

  /**
   * Collective over `c` when it has several MPI ranks (else this rank alone): makes the index of
   * `file` current. `changed`: a new index was made (`bytes` = bytes this rank read for it,
   * `warning` = what rank 0 reports, empty elsewhere). False with `error` when there is no index
   * (no such file, nothing readable, a broken message); Steps are then empty.
   */
  bool Refresh(const std::string& file, vtkMultiProcessController* c, bool& changed,
               long long& bytes, std::string& warning, std::string& error);

private:
  std::string IndexedFile;
  long long IndexedSize = -1;
  long long IndexedMTime = -1;

  /**
   * On the rank that indexes (rank 0, or every rank without an MPI controller): whether `file`
   * needs a new index (its name, size or modification time changed). Returns SameIndex, or
   * IndexError followed by the message, or NewIndex (an index is to be made: Index).
   */
  std::string Check(const std::string& file);
  /**
   * On the rank that indexes, after Check said NewIndex: indexes `file`, from the ranks' scan
   * `lines` when there is one and it serves (AtomFormat::IndexFromScan), else with the serial
   * pass. Returns the news for the other ranks (NewIndex and the packed index, or IndexError and
   * the message); `bytes` += bytes read, `warning` = what rank 0 reports.
   */
  std::string Index(const std::string& file, const text::FileLines* lines, long long& bytes,
                    std::string& warning);
  /**
   * When Check said NewIndex for a plain text file, every rank of `c` (collective; null: this
   * rank alone scans the whole file): scans its byte range of `file` (`size` bytes) for the
   * format's marked lines and checkpoints and adds the bytes scanned to `bytes`; on rank 0,
   * `lines` = all ranks' scans joined. False on rank 0 when the scan cannot serve as an index
   * (then rank 0 indexes serially).
   */
  bool Scan(const std::string& file, long long size, vtkMultiProcessController* c,
            text::FileLines& lines, long long& bytes);
  /// On the other ranks: takes rank 0's news. False with `error` when there is no index.
  bool Receive(const std::string& news, const std::string& file, std::string& error);
};
} // namespace paraviz

#endif
