// ParaViz: private helpers shared by vtkParaVizLAMMPSReader and vtkParaVizXYZReader (not a VTK
// class, not wrapped, not installed; included only from the readers' .cxx files).
//
// - LineReader: buffered line reading with byte offsets and 1-based line numbers, so an index can
//   remember where lines start and an error can name its line.
// - Tokenize / ParseDouble / ParseInteger: whitespace tokens and strict number parsing.
// - AtomicNumber: element symbol -> Z (0 when unknown).
// - PieceRequest / FinishRead: how a rank reads its share and ends with the atoms of its own box.
// - RefreshIndex / RequestedStep: the readers' shared RequestInformation and time-step choice.
#ifndef vtkParaVizReaderUtilities_h
#define vtkParaVizReaderUtilities_h

#include "Decomposition.h"
#include "vtkParaVizMetadata.h"
#include "vtkParaVizPartition.h"

#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace paraviz
{
namespace reader
{

/// Reads a text file line by line, tracking each line's byte offset and 1-based number.
class LineReader
{
public:
  LineReader() = default;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  ~LineReader() { this->Close(); }

  bool Open(const std::string& name)
  {
    this->Close();
    this->File = std::fopen(name.c_str(), "rb");
    this->NextOffset = 0;
    this->LineNumber = 0;
    return this->File != nullptr;
  }
  void Close()
  {
    if (this->File)
    {
      std::fclose(this->File);
      this->File = nullptr;
    }
    std::free(this->Buffer);
    this->Buffer = nullptr;
    this->Capacity = 0;
  }
  /// Positions the reader so that the next line read starts at `offset` and is numbered `line`.
  bool Seek(long long offset, long long line)
  {
    if (!this->File || fseeko(this->File, static_cast<off_t>(offset), SEEK_SET) != 0)
    {
      return false;
    }
    this->NextOffset = offset;
    this->LineNumber = line - 1;
    return true;
  }
  /// Reads the next line (without its end-of-line characters). False at end of file.
  bool Next(const char*& text, size_t& length)
  {
    if (!this->File)
    {
      return false;
    }
    const ssize_t n = getline(&this->Buffer, &this->Capacity, this->File);
    if (n < 0)
    {
      return false;
    }
    this->Offset = this->NextOffset;
    this->NextOffset += n;
    ++this->LineNumber;
    size_t len = static_cast<size_t>(n);
    while (len > 0 && (this->Buffer[len - 1] == '\n' || this->Buffer[len - 1] == '\r'))
    {
      --len;
    }
    this->Buffer[len] = '\0';
    text = this->Buffer;
    length = len;
    return true;
  }
  bool Next(std::string& line)
  {
    const char* text;
    size_t length;
    if (!this->Next(text, length))
    {
      return false;
    }
    line.assign(text, length);
    return true;
  }
  /// Byte offset where the last line read starts, and its number.
  long long GetOffset() const { return this->Offset; }
  long long GetLineNumber() const { return this->LineNumber; }
  /// Byte offset and number of the next line.
  long long GetNextOffset() const { return this->NextOffset; }

private:
  FILE* File = nullptr;
  char* Buffer = nullptr;
  size_t Capacity = 0;
  long long Offset = 0;
  long long NextOffset = 0;
  long long LineNumber = 0;
};

/// A token: pointer into the line and its length.
struct Token
{
  const char* Begin;
  size_t Length;
  std::string Str() const { return std::string(this->Begin, this->Length); }
};

/// Splits on blanks (space, tab). Returns the number of tokens.
inline size_t Tokenize(const char* text, size_t length, std::vector<Token>& tokens)
{
  tokens.clear();
  size_t i = 0;
  while (i < length)
  {
    while (i < length && (text[i] == ' ' || text[i] == '\t'))
    {
      ++i;
    }
    if (i >= length)
    {
      break;
    }
    const size_t b = i;
    while (i < length && text[i] != ' ' && text[i] != '\t')
    {
      ++i;
    }
    tokens.push_back({ text + b, i - b });
  }
  return tokens.size();
}

inline std::vector<std::string> Split(const std::string& line)
{
  std::vector<Token> tokens;
  Tokenize(line.c_str(), line.size(), tokens);
  std::vector<std::string> result;
  for (const auto& t : tokens)
  {
    result.push_back(t.Str());
  }
  return result;
}

/// Whole-token floating-point parse (accepts Fortran-style 'D' exponents).
inline bool ParseDouble(const Token& t, double& value)
{
  char local[64];
  if (t.Length == 0 || t.Length >= sizeof(local))
  {
    return false;
  }
  std::memcpy(local, t.Begin, t.Length);
  local[t.Length] = '\0';
  for (size_t i = 0; i < t.Length; ++i)
  {
    if (local[i] == 'd' || local[i] == 'D')
    {
      local[i] = 'e';
    }
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(local, &end);
  return end == local + t.Length && errno != ERANGE;
}

/// Whole-token integer parse.
inline bool ParseInteger(const Token& t, long long& value)
{
  char local[32];
  if (t.Length == 0 || t.Length >= sizeof(local))
  {
    return false;
  }
  std::memcpy(local, t.Begin, t.Length);
  local[t.Length] = '\0';
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(local, &end, 10);
  return end == local + t.Length && errno != ERANGE;
}

inline bool ParseDouble(const std::string& s, double& value)
{
  return ParseDouble(Token{ s.c_str(), s.size() }, value);
}
inline bool ParseInteger(const std::string& s, long long& value)
{
  return ParseInteger(Token{ s.c_str(), s.size() }, value);
}

/// Atomic number of an element symbol (case-insensitive); 0 when unknown.
inline int AtomicNumber(const std::string& symbol)
{
  static const char* const elements[] = { "H",
    "He",
    "Li",
    "Be",
    "B",
    "C",
    "N",
    "O",
    "F",
    "Ne",
    "Na",
    "Mg",
    "Al",
    "Si",
    "P",
    "S",
    "Cl",
    "Ar",
    "K",
    "Ca",
    "Sc",
    "Ti",
    "V",
    "Cr",
    "Mn",
    "Fe",
    "Co",
    "Ni",
    "Cu",
    "Zn",
    "Ga",
    "Ge",
    "As",
    "Se",
    "Br",
    "Kr",
    "Rb",
    "Sr",
    "Y",
    "Zr",
    "Nb",
    "Mo",
    "Tc",
    "Ru",
    "Rh",
    "Pd",
    "Ag",
    "Cd",
    "In",
    "Sn",
    "Sb",
    "Te",
    "I",
    "Xe",
    "Cs",
    "Ba",
    "La",
    "Ce",
    "Pr",
    "Nd",
    "Pm",
    "Sm",
    "Eu",
    "Gd",
    "Tb",
    "Dy",
    "Ho",
    "Er",
    "Tm",
    "Yb",
    "Lu",
    "Hf",
    "Ta",
    "W",
    "Re",
    "Os",
    "Ir",
    "Pt",
    "Au",
    "Hg",
    "Tl",
    "Pb",
    "Bi",
    "Po",
    "At",
    "Rn",
    "Fr",
    "Ra",
    "Ac",
    "Th",
    "Pa",
    "U" };
  for (int z = 0; z < static_cast<int>(sizeof(elements) / sizeof(elements[0])); ++z)
  {
    const char* e = elements[z];
    if (symbol.size() == std::strlen(e))
    {
      bool same = true;
      for (size_t i = 0; i < symbol.size(); ++i)
      {
        same = same &&
          std::tolower(static_cast<unsigned char>(symbol[i])) ==
            std::tolower(static_cast<unsigned char>(e[i]));
      }
      if (same)
      {
        return z + 1;
      }
    }
  }
  return 0;
}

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

  /// The atom lines [First, Last) of `n` this rank parses.
  void Share(long long n, long long& first, long long& last) const
  {
    if (!this->Parallel)
    {
      first = 0;
      last = n;
      return;
    }
    first = n * this->Piece / this->NumberOfPieces;
    last = n * (this->Piece + 1) / this->NumberOfPieces;
  }
};

inline PieceRequest GetPieceRequest(vtkInformation* outInfo, vtkMultiProcessController* c)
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
  if (r.NumberOfPieces < 1)
  {
    r.NumberOfPieces = 1;
  }
  r.Piece = std::max(0, std::min(r.Piece, r.NumberOfPieces - 1));
  r.Controller = c;
  r.Parallel = r.NumberOfPieces > 1 && c && c->GetNumberOfProcesses() == r.NumberOfPieces &&
    c->GetLocalProcessId() == r.Piece;
  return r;
}

/// Copies the points (and point arrays) of `in` listed in `ids` into `out`.
inline void ExtractPoints(vtkPolyData* in, vtkIdList* ids, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(in->GetPoints() ? in->GetPoints()->GetDataType() : VTK_DOUBLE);
  if (in->GetPoints())
  {
    points->GetData()->SetNumberOfTuples(ids->GetNumberOfIds());
    in->GetPoints()->GetData()->GetTuples(ids, points->GetData());
  }
  out->SetPoints(points);
  vtkPointData* pd = in->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> copy;
    copy.TakeReference(array->NewInstance());
    copy->SetName(array->GetName());
    copy->SetNumberOfComponents(array->GetNumberOfComponents());
    copy->SetNumberOfTuples(ids->GetNumberOfIds());
    array->GetTuples(ids, copy);
    out->GetPointData()->AddArray(copy);
  }
}

/**
 * Ends a read: `local` holds the atoms this rank parsed. Writes into `output` the atoms of this
 * piece's box of FactorGrid(NumberOfPieces) over `domain` (nullptr: the global bounds of the
 * atoms), with vertex cells and the ParaViz metadata. Collective in parallel mode.
 */
inline bool FinishRead(vtkPolyData* local,
  const double* domain,
  const PieceRequest& request,
  vtkPolyData* output,
  std::string& error,
  std::string& warning)
{
  double bounds[6] = { 0, 1, 0, 1, 0, 1 };
  vtkMultiProcessController* c = request.Parallel ? request.Controller : nullptr;
  if (domain)
  {
    std::copy(domain, domain + 6, bounds);
  }
  else if (!vtkParaVizPartition::GlobalBounds(local, c, bounds))
  {
    const double unit[6] = { 0, 1, 0, 1, 0, 1 };
    std::copy(unit, unit + 6, bounds);
  }
  vtkParaVizPartition::PadBounds(bounds);
  paraviz::Decomposition d;
  if (!d.SetUniform(paraviz::FactorGrid(request.NumberOfPieces),
        { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] }))
  {
    error = "cannot build the decomposition: " + d.GetError();
    return false;
  }
  vtkParaVizPartition::ExchangeResult stats;
  if (request.Parallel)
  {
    if (!vtkParaVizPartition::Redistribute(local, d, c, output, error, &stats))
    {
      return false;
    }
  }
  else
  {
    // Keep the atoms of this piece's box (all of them for a single piece).
    vtkNew<vtkIdList> keep;
    for (vtkIdType i = 0; i < local->GetNumberOfPoints(); ++i)
    {
      double p[3];
      local->GetPoint(i, p);
      const int owner = d.OwnerOf(p);
      if (owner < 0)
      {
        ++stats.GlobalDropped;
      }
      else if (owner == request.Piece)
      {
        keep->InsertNextId(i);
      }
    }
    vtkNew<vtkPolyData> selected;
    ExtractPoints(local, keep, selected);
    // P = 1 without a controller: only builds the vertex cells (nothing to move).
    paraviz::Decomposition single;
    single.SetUniform(
      { 1, 1, 1 }, { bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5] });
    if (!vtkParaVizPartition::Redistribute(selected, single, nullptr, output, error, nullptr))
    {
      return false;
    }
  }
  if (stats.GlobalDropped > 0)
  {
    warning +=
      "dropped " + std::to_string(stats.GlobalDropped) + " atom(s) with non-finite coordinates. ";
  }
  warning += stats.Warning;
  // Serial mode: every piece parsed all atoms, so the maximum over `local` is global.
  const double ghost = std::max(
    0.0, vtkParaVizPartition::GlobalArrayMax(request.Parallel ? output : local, "radius", c));
  paraviz::metadata::Attach(output, d, request.Piece, ghost);
  return true;
}

/**
 * RequestInformation of both readers: (re)indexes the file when its name, size or modification
 * time changed, then publishes its time steps and that it can read pieces. `in` is a reader's
 * internals: IndexValid, IndexedFile, IndexedSize, IndexedMTime, Times and
 * Index(file, error, warning). Errors and rank 0's warning go to `reader`. Returns 1 or 0.
 */
template <class Internals>
int RefreshIndex(vtkObject* reader, const char* fileName, vtkMultiProcessController* controller,
  Internals& in, vtkInformation* outInfo)
{
  if (!fileName || !*fileName)
  {
    vtkErrorWithObjectMacro(reader, "FileName is not set.");
    return 0;
  }
  struct stat st;
  if (stat(fileName, &st) != 0)
  {
    vtkErrorWithObjectMacro(reader, "Cannot open '" << fileName << "': no such file.");
    in.IndexValid = false;
    return 0;
  }
  if (!in.IndexValid || in.IndexedFile != fileName ||
    in.IndexedSize != static_cast<long long>(st.st_size) ||
    in.IndexedMTime != static_cast<long long>(st.st_mtime))
  {
    std::string error;
    std::string warning;
    in.IndexedFile = fileName;
    in.IndexedSize = static_cast<long long>(st.st_size);
    in.IndexedMTime = static_cast<long long>(st.st_mtime);
    if (!in.Index(fileName, error, warning))
    {
      vtkErrorWithObjectMacro(reader, << error);
      return 0;
    }
    const int rank = controller ? controller->GetLocalProcessId() : 0;
    if (!warning.empty() && rank == 0)
    {
      vtkWarningWithObjectMacro(reader, << fileName << ": " << warning);
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), in.Times.data(),
    static_cast<int>(in.Times.size()));
  double range[2] = { in.Times.front(), in.Times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

/// The requested step: the last one whose time is <= the requested time (0 without a request).
inline size_t RequestedStep(vtkInformation* outInfo, const std::vector<double>& times)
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

} // namespace reader
} // namespace paraviz

#endif
