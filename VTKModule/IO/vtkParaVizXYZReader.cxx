// ParaViz: XYZ / extended XYZ reader (see the header for the format and the parallel semantics).
#include "vtkParaVizXYZReader.h"

#include "vtkParaVizReaderUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"


#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkParaVizXYZReader);
vtkCxxSetObjectMacro(vtkParaVizXYZReader, Controller, vtkMultiProcessController);

namespace
{
using paraviz::reader::LineReader;
using paraviz::reader::Token;

constexpr long long IndexStride = 1024;

/// One property of the Properties= key (or of the implied plain-XYZ layout).
struct Property
{
  std::string Name;
  char Type;      // 'S', 'R', 'I', 'L'
  int Columns;    // tokens it spans
  int FirstToken; // index of its first token on an atom line
  enum Use
  {
    Positions,
    Species,
    Numeric,
    Skipped
  } Role = Numeric;
};

struct Frame
{
  long long CountLine = 0;
  long long NumberOfAtoms = 0;
  std::string Comment;
  bool Extended = false;
  std::vector<Property> Properties;
  int TokensPerLine = 0;
  bool HaveLattice = false;
  double Lattice[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 0 };
  bool HaveTime = false;
  double Time = 0;
  long long AtomsLine = 0;
  std::vector<long long> LineIndex;
};

std::string Quote(const char* text, size_t length)
{
  std::string s(text, std::min<size_t>(length, 80));
  if (length > 80)
  {
    s += "...";
  }
  return "'" + s + "'";
}

/// Parses key=value pairs (values optionally in double quotes; bare keys allowed).
bool ParseComment(const std::string& c, std::map<std::string, std::string>& kv, std::string& why)
{
  size_t i = 0;
  const size_t n = c.size();
  while (i < n)
  {
    while (i < n && (c[i] == ' ' || c[i] == '\t'))
    {
      ++i;
    }
    if (i >= n)
    {
      break;
    }
    size_t k = i;
    while (i < n && c[i] != '=' && c[i] != ' ' && c[i] != '\t')
    {
      ++i;
    }
    std::string key = c.substr(k, i - k);
    std::string value;
    if (i < n && c[i] == '=')
    {
      ++i;
      if (i < n && (c[i] == '"' || c[i] == '\''))
      {
        const char q = c[i++];
        const size_t e = c.find(q, i);
        if (e == std::string::npos)
        {
          why = "unterminated quote in the value of '" + key + "'";
          return false;
        }
        value = c.substr(i, e - i);
        i = e + 1;
      }
      else
      {
        const size_t b = i;
        while (i < n && c[i] != ' ' && c[i] != '\t')
        {
          ++i;
        }
        value = c.substr(b, i - b);
      }
    }
    // Keys are case-insensitive in extended XYZ; normalise the ones we use.
    std::string lower = key;
    for (auto& ch : lower)
    {
      ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    kv[lower] = value;
  }
  return true;
}

/// Fills `frame.Properties` from a Properties= value.
bool ParseProperties(const std::string& spec, Frame& frame, std::string& why)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(spec);
  while (std::getline(in, part, ':'))
  {
    parts.push_back(part);
  }
  if (parts.empty() || parts.size() % 3 != 0)
  {
    why = "Properties='" + spec + "' is not a list of name:type:count triples";
    return false;
  }
  int token = 0;
  bool haveSpecies = false;
  for (size_t p = 0; p < parts.size(); p += 3)
  {
    Property prop;
    prop.Name = parts[p];
    long long count = 0;
    if (parts[p + 1].size() != 1 ||
      std::string("SRIL").find(parts[p + 1][0]) == std::string::npos ||
      !paraviz::reader::ParseInteger(parts[p + 2], count) || count < 1 || count > 9)
    {
      why = "Properties entry '" + parts[p] + ":" + parts[p + 1] + ":" + parts[p + 2] +
        "': expected name:S|R|I|L:count (count 1-9)";
      return false;
    }
    prop.Type = parts[p + 1][0];
    prop.Columns = static_cast<int>(count);
    prop.FirstToken = token;
    token += prop.Columns;
    if (prop.Name == "pos")
    {
      if (prop.Type != 'R' || prop.Columns != 3)
      {
        why = "Properties: 'pos' must be R:3, found " + parts[p + 1] + ":" + parts[p + 2];
        return false;
      }
      prop.Role = Property::Positions;
    }
    else if (prop.Type == 'S')
    {
      if (!haveSpecies && prop.Columns == 1)
      {
        prop.Role = Property::Species;
        haveSpecies = true;
      }
      else
      {
        prop.Role = Property::Skipped;
      }
    }
    frame.Properties.push_back(prop);
  }
  // The species is the column named species if there is one.
  for (auto& prop : frame.Properties)
  {
    if (prop.Name == "species" && prop.Type == 'S' && prop.Columns == 1 &&
      prop.Role != Property::Species)
    {
      for (auto& other : frame.Properties)
      {
        if (other.Role == Property::Species)
        {
          other.Role = Property::Skipped;
        }
      }
      prop.Role = Property::Species;
    }
  }
  bool havePos = false;
  for (const auto& prop : frame.Properties)
  {
    havePos = havePos || prop.Role == Property::Positions;
  }
  if (!havePos)
  {
    why = "Properties='" + spec + "' has no pos:R:3";
    return false;
  }
  frame.TokensPerLine = token;
  return true;
}

bool ParseLogical(const Token& t, int& v)
{
  const std::string s = t.Str();
  if (s == "T" || s == "t" || s == "True" || s == "true" || s == "TRUE" || s == "1")
  {
    v = 1;
    return true;
  }
  if (s == "F" || s == "f" || s == "False" || s == "false" || s == "FALSE" || s == "0")
  {
    v = 0;
    return true;
  }
  return false;
}
} // namespace

struct vtkParaVizXYZReader::vtkInternals
{
  std::string IndexedFile;
  long long IndexedSize = -1;
  long long IndexedMTime = -1;
  bool IndexValid = false;
  std::vector<Frame> Frames;
  std::vector<double> Times;
  std::vector<std::string> Species;
  std::unordered_map<std::string, int> SpeciesType;

  bool Index(const std::string& file, std::string& error, std::string& warning);
};

//------------------------------------------------------------------------------
bool vtkParaVizXYZReader::vtkInternals::Index(const std::string& file,
  std::string& error,
  std::string& warning)
{
  this->Frames.clear();
  this->Times.clear();
  this->Species.clear();
  this->SpeciesType.clear();
  this->IndexValid = false;
  LineReader reader;
  if (!reader.Open(file))
  {
    error = "cannot open '" + file + "'";
    return false;
  }
  auto where = [&](long long line) { return file + ":" + std::to_string(line) + ": "; };
  std::string line;
  std::vector<Token> tokens;
  bool skipped = false;
  while (reader.Next(line))
  {
    paraviz::reader::Tokenize(line.c_str(), line.size(), tokens);
    if (tokens.empty())
    {
      continue; // blank lines between frames / at the end
    }
    Frame frame;
    frame.CountLine = reader.GetLineNumber();
    long long n = -1;
    if (tokens.size() != 1 || !paraviz::reader::ParseInteger(tokens[0], n) || n < 0)
    {
      error = where(frame.CountLine) + "expected the number of atoms (one non-negative integer) " +
        "starting frame " + std::to_string(this->Frames.size()) + ", found " +
        Quote(line.c_str(), line.size());
      return false;
    }
    frame.NumberOfAtoms = n;
    if (!reader.Next(frame.Comment))
    {
      error = where(frame.CountLine + 1) + "unexpected end of file, expected the comment line";
      return false;
    }
    std::map<std::string, std::string> kv;
    std::string why;
    if (frame.Comment.find('=') != std::string::npos && !ParseComment(frame.Comment, kv, why))
    {
      error = where(reader.GetLineNumber()) + why;
      return false;
    }
    if (kv.count("properties"))
    {
      frame.Extended = true;
      if (!ParseProperties(kv["properties"], frame, why))
      {
        error = where(reader.GetLineNumber()) + why;
        return false;
      }
    }
    if (kv.count("lattice"))
    {
      const std::vector<std::string> values = paraviz::reader::Split(kv["lattice"]);
      bool ok = values.size() == 9;
      for (size_t i = 0; ok && i < 9; ++i)
      {
        ok = paraviz::reader::ParseDouble(values[i], frame.Lattice[i]);
      }
      if (!ok)
      {
        error = where(reader.GetLineNumber()) + "expected Lattice=\"9 numbers\", found Lattice=\"" +
          kv["lattice"] + "\"";
        return false;
      }
      frame.HaveLattice = true;
    }
    if (kv.count("time"))
    {
      frame.HaveTime = paraviz::reader::ParseDouble(kv["time"], frame.Time);
    }
    frame.AtomsLine = reader.GetLineNumber() + 1;
    frame.LineIndex.reserve(static_cast<size_t>(n / IndexStride + 1));
    const char* text;
    size_t length;
    int speciesToken = 0;
    for (const auto& prop : frame.Properties)
    {
      if (prop.Role == Property::Species)
      {
        speciesToken = prop.FirstToken;
      }
      if (prop.Role == Property::Skipped && !skipped)
      {
        warning += "string property '" + prop.Name + "' is skipped. ";
        skipped = true;
      }
    }
    bool haveSpecies = !frame.Extended;
    for (const auto& prop : frame.Properties)
    {
      haveSpecies = haveSpecies || prop.Role == Property::Species;
    }
    for (long long k = 0; k < n; ++k)
    {
      if (!reader.Next(text, length))
      {
        error = where(reader.GetLineNumber() + 1) + "unexpected end of file after " +
          std::to_string(k) + " of " + std::to_string(n) + " atom lines (count at line " +
          std::to_string(frame.CountLine) + ")";
        return false;
      }
      if (k % IndexStride == 0)
      {
        frame.LineIndex.push_back(reader.GetOffset());
      }
      paraviz::reader::Tokenize(text, length, tokens);
      if (!frame.Extended && k == 0)
      {
        // Plain XYZ: species x y z, then any extra columns.
        if (tokens.size() < 4)
        {
          error = where(reader.GetLineNumber()) + "expected 'species x y z', found " +
            Quote(text, length);
          return false;
        }
        frame.Properties.push_back({ "species", 'S', 1, 0, Property::Species });
        frame.Properties.push_back({ "pos", 'R', 3, 1, Property::Positions });
        for (size_t c = 4; c < tokens.size(); ++c)
        {
          frame.Properties.push_back(
            { "column" + std::to_string(c + 1), 'R', 1, static_cast<int>(c), Property::Numeric });
        }
        frame.TokensPerLine = static_cast<int>(tokens.size());
      }
      if (static_cast<int>(tokens.size()) != frame.TokensPerLine)
      {
        error = where(reader.GetLineNumber()) + "expected " + std::to_string(frame.TokensPerLine) +
          " columns" +
          (frame.Extended ? " (from Properties=)" : " (as on the frame's first atom line)") +
          ", found " + std::to_string(tokens.size()) + " in " + Quote(text, length);
        return false;
      }
      if (haveSpecies)
      {
        const std::string symbol = tokens[speciesToken].Str();
        if (!this->SpeciesType.count(symbol))
        {
          this->Species.push_back(symbol);
          this->SpeciesType[symbol] = static_cast<int>(this->Species.size());
        }
      }
    }
    this->Frames.push_back(std::move(frame));
  }
  if (this->Frames.empty())
  {
    error = file + ": no frame found (empty file)";
    return false;
  }
  bool useTime = true;
  for (size_t f = 0; f < this->Frames.size(); ++f)
  {
    useTime = useTime && this->Frames[f].HaveTime &&
      (f == 0 || this->Frames[f].Time > this->Frames[f - 1].Time);
  }
  for (size_t f = 0; f < this->Frames.size(); ++f)
  {
    this->Times.push_back(useTime ? this->Frames[f].Time : static_cast<double>(f));
  }
  for (const auto& f : this->Frames)
  {
    const double* L = f.Lattice;
    if (f.HaveLattice &&
      (L[1] != 0 || L[2] != 0 || L[3] != 0 || L[5] != 0 || L[6] != 0 || L[7] != 0))
    {
      warning += "non-orthogonal Lattice: kept in field data 'Lattice'; the decomposition uses "
                 "the cell's axis-aligned bounding box. ";
      break;
    }
  }
  this->IndexValid = true;
  return true;
}

//------------------------------------------------------------------------------
vtkParaVizXYZReader::vtkParaVizXYZReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkParaVizXYZReader::~vtkParaVizXYZReader()
{
  this->SetFileName(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkParaVizXYZReader::GetNumberOfTimeSteps()
{
  return this->Internals->IndexValid ? static_cast<int>(this->Internals->Frames.size()) : 0;
}

//------------------------------------------------------------------------------
int vtkParaVizXYZReader::CanReadFile(const char* filename)
{
  if (!filename)
  {
    return 0;
  }
  LineReader reader;
  if (!reader.Open(filename))
  {
    return 0;
  }
  std::string line;
  std::vector<Token> tokens;
  while (reader.Next(line))
  {
    if (paraviz::reader::Tokenize(line.c_str(), line.size(), tokens) == 0)
    {
      continue;
    }
    long long n;
    return tokens.size() == 1 && paraviz::reader::ParseInteger(tokens[0], n) && n >= 0 ? 1 : 0;
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkParaVizXYZReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  return paraviz::reader::RefreshIndex(this, this->FileName, this->Controller, *this->Internals,
    outputVector->GetInformationObject(0));
}

//------------------------------------------------------------------------------
int vtkParaVizXYZReader::RequestData(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  vtkInternals& in = *this->Internals;
  if (!in.IndexValid || in.Frames.empty())
  {
    vtkErrorMacro("No valid index for '" << (this->FileName ? this->FileName : "(null)")
                                         << "' (RequestInformation failed).");
    return 0;
  }
  const size_t f = paraviz::reader::RequestedStep(outInfo, in.Times);
  const Frame& frame = in.Frames[f];
  const std::string file = this->FileName;
  const paraviz::reader::PieceRequest request =
    paraviz::reader::GetPieceRequest(outInfo, this->Controller);
  long long first = 0;
  long long last = 0;
  request.Share(frame.NumberOfAtoms, first, last);
  const long long count = last - first;

  // Arrays, one per numeric property, plus type / atomic_number from the species.
  vtkNew<vtkPolyData> local;
  vtkNew<vtkPoints> points;
  points->SetDataType(VTK_DOUBLE);
  points->SetNumberOfPoints(count);
  local->SetPoints(points);
  std::vector<vtkDataArray*> arrays(frame.Properties.size(), nullptr);
  vtkIntArray* typeArray = nullptr;
  vtkIntArray* zArray = nullptr;
  bool haveSpecies = false;
  auto hasProperty = [&](const char* name)
  {
    for (const auto& p : frame.Properties)
    {
      if (p.Name == name && p.Role != Property::Skipped && p.Role != Property::Species)
      {
        return true;
      }
    }
    return false;
  };
  for (size_t p = 0; p < frame.Properties.size(); ++p)
  {
    const Property& prop = frame.Properties[p];
    if (prop.Role == Property::Species)
    {
      haveSpecies = true;
      continue;
    }
    if (prop.Role != Property::Numeric)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> array;
    if (prop.Type == 'R')
    {
      array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else if (prop.Name == "id" && prop.Type == 'I')
    {
      array = vtkSmartPointer<vtkIdTypeArray>::New();
    }
    else
    {
      array = vtkSmartPointer<vtkIntArray>::New();
    }
    array->SetName(prop.Name.c_str());
    array->SetNumberOfComponents(prop.Columns);
    array->SetNumberOfTuples(count);
    local->GetPointData()->AddArray(array);
    arrays[p] = array;
  }
  if (haveSpecies)
  {
    if (!hasProperty("type"))
    {
      vtkNew<vtkIntArray> a;
      a->SetName("type");
      a->SetNumberOfTuples(count);
      local->GetPointData()->AddArray(a);
      typeArray = a;
    }
    if (!hasProperty("atomic_number"))
    {
      vtkNew<vtkIntArray> a;
      a->SetName("atomic_number");
      a->SetNumberOfTuples(count);
      local->GetPointData()->AddArray(a);
      zArray = a;
    }
  }

  std::string error;
  bool ok = true;
  LineReader reader;
  if (count > 0)
  {
    const long long k0 = first / IndexStride;
    if (!reader.Open(file) ||
      !reader.Seek(frame.LineIndex[static_cast<size_t>(k0)], frame.AtomsLine + k0 * IndexStride))
    {
      error = "cannot open '" + file + "' for reading";
      ok = false;
    }
    const char* text = nullptr;
    size_t length = 0;
    for (long long skip = k0 * IndexStride; ok && skip < first; ++skip)
    {
      ok = reader.Next(text, length);
    }
    if (!ok && error.empty())
    {
      error = file + ": the file changed since it was indexed; reload it";
    }
    std::vector<Token> tokens;
    std::vector<int> zOfType(in.Species.size() + 1, 0);
    for (size_t s = 0; s < in.Species.size(); ++s)
    {
      zOfType[s + 1] = paraviz::reader::AtomicNumber(in.Species[s]);
    }
    for (long long i = 0; ok && i < count; ++i)
    {
      if (!reader.Next(text, length) ||
        static_cast<int>(paraviz::reader::Tokenize(text, length, tokens)) != frame.TokensPerLine)
      {
        error = file + ":" + std::to_string(reader.GetLineNumber()) +
          ": the file changed since it was indexed; reload it";
        ok = false;
        break;
      }
      for (size_t p = 0; ok && p < frame.Properties.size(); ++p)
      {
        const Property& prop = frame.Properties[p];
        if (prop.Role == Property::Skipped)
        {
          continue;
        }
        if (prop.Role == Property::Species)
        {
          auto it = in.SpeciesType.find(tokens[prop.FirstToken].Str());
          if (it == in.SpeciesType.end())
          {
            error = file + ":" + std::to_string(reader.GetLineNumber()) +
              ": the file changed since it was indexed; reload it";
            ok = false;
            break;
          }
          if (typeArray)
          {
            typeArray->SetValue(i, it->second);
          }
          if (zArray)
          {
            zArray->SetValue(i, zOfType[it->second]);
          }
          continue;
        }
        for (int c = 0; c < prop.Columns; ++c)
        {
          const Token& t = tokens[prop.FirstToken + c];
          double dv = 0;
          long long iv = 0;
          int lv = 0;
          bool good = false;
          const char* expected = "a number";
          if (prop.Type == 'R')
          {
            good = paraviz::reader::ParseDouble(t, dv);
          }
          else if (prop.Type == 'I')
          {
            good = paraviz::reader::ParseInteger(t, iv);
            dv = static_cast<double>(iv);
            expected = "an integer";
          }
          else
          {
            good = ParseLogical(t, lv);
            dv = lv;
            expected = "a logical (T or F)";
          }
          if (!good)
          {
            error = file + ":" + std::to_string(reader.GetLineNumber()) + ": column " +
              std::to_string(prop.FirstToken + c + 1) + " ('" + prop.Name +
              (prop.Columns > 1 ? "[" + std::to_string(c) + "]" : std::string()) + "'): expected " +
              expected + ", found " + Quote(t.Begin, t.Length);
            ok = false;
            break;
          }
          if (prop.Role == Property::Positions)
          {
            points->GetData()->SetComponent(i, c, dv);
          }
          else if (prop.Type == 'I' && prop.Name == "id")
          {
            static_cast<vtkIdTypeArray*>(arrays[p])->SetTypedComponent(
              i, c, static_cast<vtkIdType>(iv));
          }
          else if (prop.Type == 'I')
          {
            static_cast<vtkIntArray*>(arrays[p])->SetTypedComponent(i, c, static_cast<int>(iv));
          }
          else
          {
            arrays[p]->SetComponent(i, c, dv);
          }
        }
      }
    }
  }

  const bool allOk = request.Parallel ? vtkParaVizPartition::AllTrue(ok, request.Controller) : ok;
  if (!allOk)
  {
    if (!ok)
    {
      vtkErrorMacro(<< error);
    }
    else
    {
      vtkErrorMacro(<< file << ": another rank failed to parse its share of frame " << f
                    << " (see its error); output is empty.");
    }
    output->Initialize();
    return 0;
  }

  double domain[6];
  const double* domainPtr = nullptr;
  if (frame.HaveLattice)
  {
    // Bounding box of the parallelepiped spanned by the three lattice vectors from the origin.
    for (int a = 0; a < 3; ++a)
    {
      domain[2 * a] = 0;
      domain[2 * a + 1] = 0;
    }
    for (int corner = 1; corner < 8; ++corner)
    {
      double p[3] = { 0, 0, 0 };
      for (int v = 0; v < 3; ++v)
      {
        if (corner & (1 << v))
        {
          for (int a = 0; a < 3; ++a)
          {
            p[a] += frame.Lattice[3 * v + a];
          }
        }
      }
      for (int a = 0; a < 3; ++a)
      {
        domain[2 * a] = std::min(domain[2 * a], p[a]);
        domain[2 * a + 1] = std::max(domain[2 * a + 1], p[a]);
      }
    }
    domainPtr = domain;
  }
  std::string warning;
  if (!paraviz::reader::FinishRead(local, domainPtr, request, output, error, warning))
  {
    vtkErrorMacro(<< file << ": " << error);
    output->Initialize();
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< file << ": " << warning);
  }
  vtkFieldData* fd = output->GetFieldData();
  if (haveSpecies)
  {
    vtkNew<vtkStringArray> species;
    species->SetName("ParaVizSpecies");
    for (const auto& s : in.Species)
    {
      species->InsertNextValue(s);
    }
    fd->AddArray(species);
  }
  if (frame.HaveLattice)
  {
    vtkNew<vtkDoubleArray> lattice;
    lattice->SetName("Lattice");
    lattice->SetNumberOfComponents(9);
    lattice->InsertNextTuple(frame.Lattice);
    fd->AddArray(lattice);
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[f]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkParaVizXYZReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfTimeSteps: " << this->GetNumberOfTimeSteps() << "\n";
}
