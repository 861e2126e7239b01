// ParaViz: the index of a LAMMPS text dump (see LAMMPSDump.h).
#include "LAMMPSDump.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace paraviz
{
namespace lammps
{
namespace
{
using text::Quote;
using text::Token;

bool IsNumberOfAtomsItem(const std::vector<std::string>& words)
{
  return words.size() == 3 && words[0] == "NUMBER" && words[1] == "OF" && words[2] == "ATOMS";
}

bool IsBoxBoundsItem(const std::vector<std::string>& words)
{
  return words.size() >= 2 && words[0] == "BOX" && words[1] == "BOUNDS";
}

bool IsAtomsItem(const std::vector<std::string>& words)
{
  return !words.empty() && words[0] == "ATOMS";
}

/// `ITEM: TIMESTEP`, the line that starts a block.
bool IsTimestepLine(const std::string& line)
{
  const std::vector<std::string> words = text::Split(line);
  return words.size() == 2 && words[0] == "ITEM:" && words[1] == "TIMESTEP";
}

bool IsIdColumn(const std::string& c)
{
  return c == "id" || c == "mol";
}

bool IsIntColumn(const std::string& c)
{
  // LAMMPS writes these as integers; i_name are custom integer per-atom properties.
  return c == "type" || c == "proc" || c == "procp1" || c == "ix" || c == "iy" || c == "iz" ||
    c.compare(0, 2, "i_") == 0;
}

/// Recovers the cell and the tilt from the three `lo_bound hi_bound [tilt]` lines (LAMMPS Howto
/// triclinic: xlo = xlo_bound - min(0, xy, xz, xy + xz), ...).
void SetBox(const double raw[3][3], Frame& frame)
{
  if (frame.Triclinic)
  {
    const double xy = raw[0][2], xz = raw[1][2], yz = raw[2][2];
    frame.Tilt[0] = xy;
    frame.Tilt[1] = xz;
    frame.Tilt[2] = yz;
    frame.Box[0] = raw[0][0] - std::min({ 0.0, xy, xz, xy + xz });
    frame.Box[1] = raw[0][1] - std::max({ 0.0, xy, xz, xy + xz });
    frame.Box[2] = raw[1][0] - std::min(0.0, yz);
    frame.Box[3] = raw[1][1] - std::max(0.0, yz);
    frame.Box[4] = raw[2][0];
    frame.Box[5] = raw[2][1];
    // The parallelepiped (LAMMPS Howto triclinic): corner (xlo, ylo, zlo), A = (lx, 0, 0),
    // B = (xy, ly, 0), C = (xz, yz, lz).
    const double cell[12] = { frame.Box[0],
                              frame.Box[2],
                              frame.Box[4],
                              frame.Box[1] - frame.Box[0],
                              0,
                              0,
                              xy,
                              frame.Box[3] - frame.Box[2],
                              0,
                              xz,
                              yz,
                              frame.Box[5] - frame.Box[4] };
    std::copy(cell, cell + 12, frame.Cell);
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!frame.Triclinic)
    {
      frame.Box[2 * a] = raw[a][0];
      frame.Box[2 * a + 1] = raw[a][1];
    }
    frame.Bounds[2 * a] = raw[a][0];
    frame.Bounds[2 * a + 1] = raw[a][1];
  }
}

/**
 * One pass over a dump file that records its blocks (Run). Works on the current line (`Line`,
 * its `Tokens`). A malformed block is recorded with its Frame::Error and the scan goes on at the
 * next `ITEM: TIMESTEP`; a block that the end of the file cuts off is dropped with a `Warning`.
 * Run returns false with `Error` = "file:line: ..." when no block can be kept.
 *
 * With UseScan (the ranks' parallel scan of the file's lines), the pass reads the block headers
 * only: a block's atom lines are where its count says, their checkpoints come from the scan and
 * the reader jumps to the line after them. Anything that does not fit (an `ITEM:` line among the
 * atom lines, fewer lines than the count, any error or warning) ends the pass with NeedsSerial
 * set, for the serial pass to find and name.
 */
class DumpIndexer : public text::FileScan
{
public:
  DumpIndexer(const std::string& file, std::vector<Frame>& frames, std::string& error,
              std::string& warning)
    : FileScan(file, error)
    , Frames(frames)
    , Warning(warning)
  {
  }

  /// Reads the headers only, the rest from `lines` (which must describe the same file).
  void UseScan(const text::FileLines* lines) { this->Scan = lines; }
  /// After Run: the scan could not serve, index serially.
  bool NeedsSerial() const { return this->Serial; }

  bool Run()
  {
    if (!this->Open())
    {
      return false;
    }
    while (this->Pending || this->Reader.Next(this->Line))
    {
      this->Pending = false;
      text::Tokenize(this->Line.c_str(), this->Line.size(), this->Tokens);
      // Blank lines between items are tolerated.
      if (!this->Tokens.empty() && !this->Item() && !this->Recover())
      {
        return false;
      }
    }
    this->Warning += this->NulWarning();
    if (this->InFrame)
    {
      this->FailAtEnd(this->Reader.GetLineNumber() + 1,
                      "unexpected end of file in the block of timestep " +
                        std::to_string(this->Current.Timestep) + " (line " +
                        std::to_string(this->Current.StartLine) + "): expected ITEM: ATOMS");
      return this->Recover();
    }
    if (this->Frames.empty())
    {
      this->Error =
        this->File + ": no 'ITEM: TIMESTEP' block found (empty file or not a LAMMPS text dump)";
      return false;
    }
    return true;
  }

private:
  /**
   * After a failed item (Error set): a block cut off by the end of the file is dropped when
   * complete blocks precede it (Warning). A malformed block is kept with its error (text found
   * after a complete block marks that block, whose atom count is wrong) and the scan resumes at
   * the next `ITEM: TIMESTEP`. False when nothing before the failure can be kept.
   */
  bool Recover()
  {
    if (this->Scan)
    {
      this->Serial = true;
      return false;
    }
    if (this->Truncated)
    {
      return this->DropIncompleteEnd(this->Frames.size(), this->Warning);
    }
    if (this->InFrame)
    {
      this->Current.Error = this->Error;
      this->Frames.push_back(this->Current);
      this->InFrame = false;
    }
    else if (!this->Frames.empty())
    {
      return this->AfterBlock();
    }
    else
    {
      return false;
    }
    this->Error.clear();
    this->SkipToTimestep();
    return true;
  }

  /**
   * A line that is not an item after a complete block (Line, Tokens): with as many values as the
   * block's atom lines it is one of them, so the block's atom count is wrong and the block keeps
   * the error (naming its first atom line with another number of values, when there is one).
   * Anything else (junk, NUL-free binary bytes, a partial line) belongs to no block: skipped to
   * the next `ITEM: TIMESTEP` with a warning, and the block stays readable.
   */
  bool AfterBlock()
  {
    Frame& last = this->Frames.back();
    const long long at = this->Reader.GetLineNumber();
    if (this->Tokens.size() == last.Columns.size())
    {
      last.Error = this->Error;
      std::string found;
      if (const long long bad = this->FirstLineWithout(last.Columns.size(), last.Atoms,
                                                       last.Atoms.GetNumberOfLines(), found))
      {
        std::vector<Token> tokens;
        const size_t n = text::Tokenize(found.c_str(), found.size(), tokens);
        this->Fail(bad, ColumnCountError(last, n, found.c_str(), found.size()));
        last.Error = this->Error;
      }
      else
      {
        last.Error = this->File + ":" + std::to_string(at) + ": the block of timestep " +
          std::to_string(last.Timestep) + " (line " + std::to_string(last.StartLine) +
          ") has more atom lines than its ITEM: NUMBER OF ATOMS (" +
          std::to_string(last.NumberOfAtoms) + "), found " + this->Found();
      }
      this->Error.clear();
      this->SkipToTimestep();
      return true;
    }
    const std::string found = this->Found();
    this->Error.clear();
    this->SkipToTimestep();
    this->Warning += this->File + ":" + std::to_string(at) + ": skipped text that belongs to no " +
      "block after the block of timestep " + std::to_string(last.Timestep) + ", " +
      (this->Pending ? "up to the next ITEM: TIMESTEP (line " +
           std::to_string(this->Reader.GetLineNumber()) + ")"
                     : std::string("up to the end of the file")) +
      ": " + found + ". ";
    return true;
  }

  /// Reads on until Line is an `ITEM: TIMESTEP` line (Pending) or the file ends.
  void SkipToTimestep()
  {
    this->Pending = IsTimestepLine(this->Line);
    while (!this->Pending && this->Reader.Next(this->Line))
    {
      this->Pending = IsTimestepLine(this->Line);
    }
  }

  /// The `ITEM:` line in Line: dispatches on its words.
  bool Item()
  {
    if (this->Tokens[0].Str() != "ITEM:")
    {
      return this->Fail(this->Reader.GetLineNumber(),
                        "expected an 'ITEM:' line, found " + this->Found());
    }
    std::vector<std::string> words;
    for (size_t i = 1; i < this->Tokens.size(); ++i)
    {
      words.push_back(this->Tokens[i].Str());
    }
    this->ItemLine = this->Reader.GetLineNumber();
    if (words.size() == 1 && words[0] == "TIMESTEP")
    {
      return this->Timestep();
    }
    const bool blockItem =
      IsNumberOfAtomsItem(words) || IsBoxBoundsItem(words) || IsAtomsItem(words);
    if (!this->InFrame && blockItem)
    {
      return this->Fail(this->ItemLine,
                        "expected 'ITEM: TIMESTEP' to start a block, found " + this->Found());
    }
    if (IsNumberOfAtomsItem(words))
    {
      return this->NumberOfAtoms();
    }
    if (IsBoxBoundsItem(words))
    {
      return this->BoxBounds(words);
    }
    if (IsAtomsItem(words))
    {
      return this->Atoms(words);
    }
    this->SkipItem();
    return true;
  }

  bool Timestep()
  {
    if (this->InFrame)
    {
      return this->Fail(this->ItemLine,
                        "new ITEM: TIMESTEP, but the block of timestep " +
                          std::to_string(this->Current.Timestep) + " (line " +
                          std::to_string(this->Current.StartLine) + ") has no ITEM: ATOMS section");
    }
    this->Current = Frame();
    this->InFrame = true;
    this->Current.StartLine = this->ItemLine;
    return this->ParseOneInteger("the timestep number (one integer)", this->Current.Timestep);
  }

  bool NumberOfAtoms()
  {
    if (!this->ParseOneInteger("the number of atoms (one integer)", this->Current.NumberOfAtoms))
    {
      return false;
    }
    if (this->Current.NumberOfAtoms < 0)
    {
      return this->Fail(this->Reader.GetLineNumber(),
                        "expected a non-negative number of atoms, found " +
                          std::to_string(this->Current.NumberOfAtoms));
    }
    return true;
  }

  bool BoxBounds(const std::vector<std::string>& words)
  {
    Frame& frame = this->Current;
    size_t w = 2;
    if (words.size() >= 5 && words[2] == "xy" && words[3] == "xz" && words[4] == "yz")
    {
      frame.Triclinic = true;
      w = 5;
    }
    frame.Boundary.clear();
    for (; w < words.size(); ++w)
    {
      frame.Boundary += (frame.Boundary.empty() ? "" : " ") + words[w];
    }
    double raw[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
    const size_t expected = frame.Triclinic ? 3 : 2;
    const char* layout = frame.Triclinic ? "lo hi tilt" : "lo hi";
    for (int a = 0; a < 3; ++a)
    {
      if (!this->NextLine(frame.Triclinic ? "a box bounds line 'lo hi tilt'"
                                          : "a box bounds line 'lo hi'"))
      {
        return false;
      }
      text::Tokenize(this->Line.c_str(), this->Line.size(), this->Tokens);
      bool ok = this->Tokens.size() == expected;
      for (size_t t = 0; ok && t < expected; ++t)
      {
        ok = text::ParseDouble(this->Tokens[t], raw[a][t]);
      }
      if (!ok)
      {
        return this->Fail(this->Reader.GetLineNumber(),
                          "expected " + std::to_string(expected) + " numbers (" + layout +
                            ") for the " + "xyz"[a] + " box bounds, found " + this->Found());
      }
    }
    SetBox(raw, frame);
    for (int a = 0; a < 3; ++a)
    {
      if (!(frame.Box[2 * a] < frame.Box[2 * a + 1]))
      {
        return this->Fail(this->Reader.GetLineNumber() - 2 + a,
                          std::string("the ") + "xyz"[a] +
                            " box bounds are empty or reversed (lo >= hi)");
      }
    }
    frame.HaveBox = true;
    return true;
  }

  bool Atoms(const std::vector<std::string>& words)
  {
    Frame& frame = this->Current;
    if (frame.NumberOfAtoms < 0 || !frame.HaveBox)
    {
      return this->Fail(this->ItemLine,
                        std::string("ITEM: ATOMS before ") +
                          (frame.NumberOfAtoms < 0 ? "ITEM: NUMBER OF ATOMS" : "ITEM: BOX BOUNDS") +
                          " in the block of timestep " + std::to_string(frame.Timestep));
    }
    frame.Columns.assign(words.begin() + 1, words.end());
    for (size_t a = 0; a < frame.Columns.size(); ++a)
    {
      for (size_t b = a + 1; b < frame.Columns.size(); ++b)
      {
        if (frame.Columns[a] == frame.Columns[b])
        {
          return this->Fail(this->ItemLine, "column '" + frame.Columns[a] + "' appears twice");
        }
      }
    }
    std::vector<Role> roles;
    PositionMode mode;
    std::string names;
    if (!PlanColumns(frame.Columns, roles, mode, names))
    {
      return this->Fail(this->ItemLine,
                        "expected position columns (x y z, xu yu zu, xs ys zs or xsu ysu zsu) in " +
                          this->Found());
    }
    frame.Atoms.Start(this->ItemLine + 1, frame.NumberOfAtoms);
    if (this->Scan)
    {
      return this->AtomsFromScan(frame);
    }
    const std::string context = "ITEM: ATOMS at line " + std::to_string(this->ItemLine);
    const char* text;
    size_t length;
    for (long long k = 0; k < frame.NumberOfAtoms; ++k)
    {
      if (!this->NextAtomLine(frame.Atoms, k, context, text, length))
      {
        return false;
      }
      if (length >= 5 && std::strncmp(text, "ITEM:", 5) == 0)
      {
        this->Line.assign(text, length); // where Recover resumes
        const long long at = this->Reader.GetLineNumber();
        std::string found;
        if (const long long bad =
              this->FirstLineWithout(frame.Columns.size(), frame.Atoms, k, found))
        {
          std::vector<Token> tokens;
          const size_t n = text::Tokenize(found.c_str(), found.size(), tokens);
          return this->Fail(bad, ColumnCountError(frame, n, found.c_str(), found.size()));
        }
        return this->Fail(at,
                          "expected atom line " + std::to_string(k + 1) + " of " +
                            std::to_string(frame.NumberOfAtoms) + ", found " + this->Found());
      }
    }
    this->Frames.push_back(frame);
    this->InFrame = false;
    return true;
  }

  /**
   * The atom lines of `frame` (lines ItemLine + 1 ... ItemLine + count) from the scan: their
   * checkpoints, their end, and the reader moved to the line after them. With an `ITEM:` line
   * among them or fewer lines in the file, NeedsSerial.
   */
  bool AtomsFromScan(Frame& frame)
  {
    const long long first = this->ItemLine + 1;
    const long long last = this->ItemLine + frame.NumberOfAtoms;
    const text::LinePosition* next = this->Scan->NextMarkedAfter(this->ItemLine);
    if (last > this->Scan->GetNumberOfLines() || (next && next->Line <= last))
    {
      this->Serial = true;
      return false;
    }
    frame.Atoms.AddCheckpoint(0, this->Reader.GetNextOffset());
    for (const text::LinePosition& p : this->Scan->CheckpointsIn(first, last))
    {
      frame.Atoms.AddCheckpoint(p.Line - first, p.Offset);
    }
    // Normally the line after the block is the next block's ITEM: TIMESTEP, whose offset the
    // scan knows; otherwise read on from the checkpoint before it.
    const text::LinePosition from = this->Scan->KnownAtOrBefore(last + 1);
    if (!this->Reader.Seek(from.Offset, from.Line))
    {
      this->Serial = true;
      return false;
    }
    for (long long l = from.Line; l <= last; ++l)
    {
      if (!this->Reader.Next(this->Line))
      {
        this->Serial = true;
        return false;
      }
    }
    frame.Atoms.SetEndOffset(this->Reader.GetNextOffset());
    this->Frames.push_back(frame);
    this->InFrame = false;
    return true;
  }

  /// Another item (TIME, UNITS, ...): skips its lines up to the next ITEM:.
  void SkipItem()
  {
    while (this->Reader.Next(this->Line))
    {
      if (this->Line.compare(0, 5, "ITEM:") == 0)
      {
        this->Pending = true;
        return;
      }
    }
  }

  bool NextLine(const char* expected)
  {
    if (!this->Reader.Next(this->Line))
    {
      return this->FailAtEnd(this->Reader.GetLineNumber() + 1,
                             std::string("unexpected end of file, expected ") + expected);
    }
    return true;
  }

  bool ParseOneInteger(const char* what, long long& value)
  {
    if (!this->NextLine(what))
    {
      return false;
    }
    text::Tokenize(this->Line.c_str(), this->Line.size(), this->Tokens);
    if (this->Tokens.size() != 1 || !text::ParseInteger(this->Tokens[0], value))
    {
      return this->Fail(this->Reader.GetLineNumber(),
                        std::string("expected ") + what + ", found " + this->Found());
    }
    return true;
  }

  std::vector<Frame>& Frames;
  std::string& Warning;
  const text::FileLines* Scan = nullptr;
  bool Serial = false;
  bool Pending = false; // Line holds a line not yet processed
  bool InFrame = false;
  long long ItemLine = 0;
  Frame Current;
};

/// Packs (Packer, const Frame) or unpacks (Unpacker, Frame) a block of the index.
template <typename Archive, typename FrameType>
void TransferFrame(Archive& a, FrameType& f)
{
  a.Io(f.Timestep, f.StartLine, f.NumberOfAtoms, f.HaveBox, f.Triclinic, f.Boundary, f.Box, f.Tilt,
       f.Bounds, f.Cell, f.Columns);
  f.Atoms.Transfer(a);
  a.Io(f.Error);
}

} // namespace

//------------------------------------------------------------------------------
bool IsItemLine(const std::string& line)
{
  const size_t b = line.find_first_not_of(" \t");
  return b != std::string::npos && line.compare(b, 5, "ITEM:") == 0;
}

//------------------------------------------------------------------------------
bool PlanColumns(const std::vector<std::string>& columns, std::vector<Role>& roles,
                 PositionMode& mode, std::string& positionNames)
{
  static const char* const triples[4][3] = {
    { "x", "y", "z" }, { "xu", "yu", "zu" }, { "xs", "ys", "zs" }, { "xsu", "ysu", "zsu" }
  };
  roles.assign(columns.size(), Role::DoubleArray);
  for (size_t c = 0; c < columns.size(); ++c)
  {
    if (IsIdColumn(columns[c]))
    {
      roles[c] = Role::IdArray;
    }
    else if (IsIntColumn(columns[c]))
    {
      roles[c] = Role::IntArray;
    }
    else if (columns[c] == "element")
    {
      roles[c] = Role::ElementArray;
    }
  }
  for (int t = 0; t < 4; ++t)
  {
    int found[3] = { -1, -1, -1 };
    for (size_t c = 0; c < columns.size(); ++c)
    {
      for (int a = 0; a < 3; ++a)
      {
        if (columns[c] == triples[t][a])
        {
          found[a] = static_cast<int>(c);
        }
      }
    }
    if (found[0] >= 0 && found[1] >= 0 && found[2] >= 0)
    {
      roles[found[0]] = Role::PosX;
      roles[found[1]] = Role::PosY;
      roles[found[2]] = Role::PosZ;
      mode = t < 2 ? PositionMode::Plain : PositionMode::Scaled;
      positionNames = std::string(triples[t][0]) + " " + triples[t][1] + " " + triples[t][2];
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
std::string ColumnCountError(const Frame& frame, size_t found, const char* text, size_t length)
{
  std::ostringstream s;
  s << "expected " << frame.Columns.size() << " values (";
  for (size_t c = 0; c < frame.Columns.size(); ++c)
  {
    s << (c ? " " : "") << frame.Columns[c];
  }
  s << "), found " << found << " in " << Quote(text, length);
  return s.str();
}

//------------------------------------------------------------------------------
std::vector<double> TimesOf(const std::vector<Frame>& frames, std::string& warning)
{
  std::vector<double> times;
  bool increasing = true;
  for (size_t f = 0; f < frames.size(); ++f)
  {
    times.push_back(static_cast<double>(frames[f].Timestep));
    increasing = increasing && (f == 0 || times[f] > times[f - 1]);
  }
  if (!increasing)
  {
    warning += "timesteps are not strictly increasing; using the block index as time. ";
    for (size_t f = 0; f < frames.size(); ++f)
    {
      times[f] = static_cast<double>(f);
    }
  }
  return times;
}

//------------------------------------------------------------------------------
void Unscale(const Frame& frame, double pos[3])
{
  const double* box = frame.Box;
  const double s[3] = { pos[0], pos[1], pos[2] };
  pos[0] = box[0] + s[0] * (box[1] - box[0]) + s[1] * frame.Tilt[0] + s[2] * frame.Tilt[1];
  pos[1] = box[2] + s[1] * (box[3] - box[2]) + s[2] * frame.Tilt[2];
  pos[2] = box[4] + s[2] * (box[5] - box[4]);
}

//------------------------------------------------------------------------------
void TransferFrames(text::Packer& p, const std::vector<Frame>& frames)
{
  text::TransferAll(p, frames, [](auto& a, auto& f) { TransferFrame(a, f); });
}

//------------------------------------------------------------------------------
void TransferFrames(text::Unpacker& u, std::vector<Frame>& frames)
{
  text::TransferAll(u, frames, [](auto& a, auto& f) { TransferFrame(a, f); });
}

//------------------------------------------------------------------------------
bool IndexDump(const std::string& file, std::vector<Frame>& frames, IndexMessages& messages)
{
  frames.clear();
  DumpIndexer indexer(file, frames, messages.Error, messages.Warning);
  const bool indexed = indexer.Run();
  messages.BytesRead += indexer.GetBytesRead();
  messages.Gzip = indexer.GetGzipIndex();
  if (!indexed)
  {
    frames.clear();
  }
  return indexed;
}

//------------------------------------------------------------------------------
bool IndexDumpFromScan(const std::string& file, const text::FileLines& lines,
                       std::vector<Frame>& frames, IndexMessages& messages)
{
  frames.clear();
  std::string error;
  std::string warning;
  DumpIndexer indexer(file, frames, error, warning);
  indexer.UseScan(&lines);
  const bool indexed = indexer.Run();
  messages.BytesRead += indexer.GetBytesRead();
  if (!indexed || indexer.NeedsSerial() || !error.empty() || !warning.empty() ||
      lines.GetEnd() != indexer.GetFileSize())
  {
    frames.clear();
    return false;
  }
  if (frames.size() == 1)
  {
    // One block: rank p's share is the part of it that rank p scanned, so that it reads bytes
    // that its scan has just brought into its node's page cache (the file is read from storage
    // once).
    text::LineIndex& atoms = frames[0].Atoms;
    const long long first = atoms.GetFirstLine();
    const long long n = atoms.GetNumberOfLines();
    std::vector<long long> starts;
    for (const long long line : lines.GetRangeStarts())
    {
      starts.push_back(std::max(0LL, std::min(n, line - first)));
    }
    starts[0] = 0;
    starts.push_back(n);
    atoms.SetShareStarts(starts);
  }
  return true;
}

} // namespace lammps
} // namespace paraviz
