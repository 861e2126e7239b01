// ParaViz: LAMMPS text dump reader (see the header for the format and the parallel semantics).
#include "vtkParaVizLAMMPSReader.h"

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


#include <array>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkParaVizLAMMPSReader);
vtkCxxSetObjectMacro(vtkParaVizLAMMPSReader, Controller, vtkMultiProcessController);

namespace
{
using paraviz::reader::LineReader;
using paraviz::reader::Token;

/// Atom lines between two recorded offsets in the index.
constexpr long long IndexStride = 1024;

/// One `ITEM: TIMESTEP` block.
struct Frame
{
  long long Timestep = 0;
  long long StartLine = 0;
  long long NumberOfAtoms = -1;
  bool HaveBox = false;
  bool Triclinic = false;
  std::string Boundary;
  double Box[6] = { 0, 0, 0, 0, 0, 0 };    // the cell: xlo xhi ylo yhi zlo zhi
  double Tilt[3] = { 0, 0, 0 };            // xy xz yz
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 }; // axis-aligned bounding box of the cell
  std::vector<std::string> Columns;
  long long AtomsLine = 0;          // line number of the first atom line
  std::vector<long long> LineIndex; // byte offset of atom line k * IndexStride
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

/// Items that belong to a TIMESTEP block (others, e.g. UNITS or TIME, may come anywhere).
bool IsBlockItem(const std::vector<std::string>& words)
{
  return (words.size() == 3 && words[0] == "NUMBER" && words[1] == "OF" && words[2] == "ATOMS") ||
    (words.size() >= 2 && words[0] == "BOX" && words[1] == "BOUNDS") ||
    (!words.empty() && words[0] == "ATOMS");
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

std::string Ordinal(size_t i)
{
  const size_t n = i + 1;
  const char* suffix = "th";
  if (n % 100 < 11 || n % 100 > 13)
  {
    suffix = n % 10 == 1 ? "st" : n % 10 == 2 ? "nd" : n % 10 == 3 ? "rd" : "th";
  }
  return std::to_string(n) + suffix;
}

std::string Quote(const char* text, size_t length)
{
  std::string s(text, std::min<size_t>(length, 80));
  if (length > 80)
  {
    s += "...";
  }
  return "'" + s + "'";
}

/// Chooses the position columns; returns false if there is no complete triple.
bool PlanColumns(const std::vector<std::string>& columns,
  std::vector<Role>& roles,
  PositionMode& mode,
  std::string& positionNames)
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
} // namespace

struct vtkParaVizLAMMPSReader::vtkInternals
{
  std::string IndexedFile;
  long long IndexedSize = -1;
  long long IndexedMTime = -1;
  bool IndexValid = false;
  std::vector<Frame> Frames;
  std::vector<double> Times;

  /// Scans the whole file for its blocks. On error fills `error` ("file:line: ...").
  bool Index(const std::string& file, std::string& error, std::string& warning);
};

//------------------------------------------------------------------------------
bool vtkParaVizLAMMPSReader::vtkInternals::Index(const std::string& file,
  std::string& error,
  std::string& warning)
{
  this->Frames.clear();
  this->Times.clear();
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
  bool pending = false; // `line` holds a line not yet processed
  Frame frame;
  bool inFrame = false;
  auto nextLine = [&](const char* expected) -> bool
  {
    if (!reader.Next(line))
    {
      error = where(reader.GetLineNumber() + 1) + "unexpected end of file, expected " + expected;
      return false;
    }
    return true;
  };
  auto parseOneInteger = [&](const char* what, long long& value) -> bool
  {
    if (!nextLine(what))
    {
      return false;
    }
    paraviz::reader::Tokenize(line.c_str(), line.size(), tokens);
    if (tokens.size() != 1 || !paraviz::reader::ParseInteger(tokens[0], value))
    {
      error = where(reader.GetLineNumber()) + "expected " + what + ", found " +
        Quote(line.c_str(), line.size());
      return false;
    }
    return true;
  };

  while (pending || reader.Next(line))
  {
    pending = false;
    paraviz::reader::Tokenize(line.c_str(), line.size(), tokens);
    if (tokens.empty())
    {
      continue; // blank lines between items are tolerated
    }
    if (tokens[0].Str() != "ITEM:")
    {
      error = where(reader.GetLineNumber()) + "expected an 'ITEM:' line, found " +
        Quote(line.c_str(), line.size());
      return false;
    }
    std::vector<std::string> words;
    for (size_t i = 1; i < tokens.size(); ++i)
    {
      words.push_back(tokens[i].Str());
    }
    const long long itemLine = reader.GetLineNumber();
    if (words.size() == 1 && words[0] == "TIMESTEP")
    {
      if (inFrame)
      {
        error = where(itemLine) + "new ITEM: TIMESTEP, but the block of timestep " +
          std::to_string(frame.Timestep) + " (line " + std::to_string(frame.StartLine) +
          ") has no ITEM: ATOMS section";
        return false;
      }
      frame = Frame();
      inFrame = true;
      frame.StartLine = itemLine;
      if (!parseOneInteger("the timestep number (one integer)", frame.Timestep))
      {
        return false;
      }
    }
    else if (!inFrame && IsBlockItem(words))
    {
      error = where(itemLine) + "expected 'ITEM: TIMESTEP' to start a block, found " +
        Quote(line.c_str(), line.size());
      return false;
    }
    else if (words.size() == 3 && words[0] == "NUMBER" && words[1] == "OF" && words[2] == "ATOMS")
    {
      if (!parseOneInteger("the number of atoms (one integer)", frame.NumberOfAtoms))
      {
        return false;
      }
      if (frame.NumberOfAtoms < 0)
      {
        error = where(reader.GetLineNumber()) + "expected a non-negative number of atoms, found " +
          std::to_string(frame.NumberOfAtoms);
        return false;
      }
    }
    else if (words.size() >= 2 && words[0] == "BOX" && words[1] == "BOUNDS")
    {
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
      for (int a = 0; a < 3; ++a)
      {
        const char* what =
          frame.Triclinic ? "a box bounds line 'lo hi tilt'" : "a box bounds line 'lo hi'";
        if (!nextLine(what))
        {
          return false;
        }
        paraviz::reader::Tokenize(line.c_str(), line.size(), tokens);
        bool ok = tokens.size() == expected;
        for (size_t t = 0; ok && t < expected; ++t)
        {
          ok = paraviz::reader::ParseDouble(tokens[t], raw[a][t]);
        }
        if (!ok)
        {
          error = where(reader.GetLineNumber()) + "expected " + std::to_string(expected) +
            " numbers (" + (frame.Triclinic ? "lo hi tilt" : "lo hi") + ") for the " + "xyz"[a] +
            " box bounds, found " + Quote(line.c_str(), line.size());
          return false;
        }
      }
      if (frame.Triclinic)
      {
        // The header holds the bounding box and the tilts; recover the cell (LAMMPS Howto
        // triclinic): xlo = xlo_bound - min(0, xy, xz, xy + xz), ...
        const double xy = raw[0][2], xz = raw[1][2], yz = raw[2][2];
        frame.Tilt[0] = xy;
        frame.Tilt[1] = xz;
        frame.Tilt[2] = yz;
        const double minX = std::min({ 0.0, xy, xz, xy + xz });
        const double maxX = std::max({ 0.0, xy, xz, xy + xz });
        frame.Box[0] = raw[0][0] - minX;
        frame.Box[1] = raw[0][1] - maxX;
        frame.Box[2] = raw[1][0] - std::min(0.0, yz);
        frame.Box[3] = raw[1][1] - std::max(0.0, yz);
        frame.Box[4] = raw[2][0];
        frame.Box[5] = raw[2][1];
      }
      else
      {
        for (int a = 0; a < 3; ++a)
        {
          frame.Box[2 * a] = raw[a][0];
          frame.Box[2 * a + 1] = raw[a][1];
        }
      }
      for (int a = 0; a < 3; ++a)
      {
        frame.Bounds[2 * a] = raw[a][0];
        frame.Bounds[2 * a + 1] = raw[a][1];
        if (!(frame.Box[2 * a] < frame.Box[2 * a + 1]))
        {
          error = where(reader.GetLineNumber() - 2 + a) + "the " + "xyz"[a] +
            " box bounds are empty or reversed (lo >= hi)";
          return false;
        }
      }
      frame.HaveBox = true;
    }
    else if (!words.empty() && words[0] == "ATOMS")
    {
      if (frame.NumberOfAtoms < 0 || !frame.HaveBox)
      {
        error = where(itemLine) + "ITEM: ATOMS before " +
          (frame.NumberOfAtoms < 0 ? "ITEM: NUMBER OF ATOMS" : "ITEM: BOX BOUNDS") +
          " in the block of timestep " + std::to_string(frame.Timestep);
        return false;
      }
      frame.Columns.assign(words.begin() + 1, words.end());
      for (size_t a = 0; a < frame.Columns.size(); ++a)
      {
        for (size_t b = a + 1; b < frame.Columns.size(); ++b)
        {
          if (frame.Columns[a] == frame.Columns[b])
          {
            error = where(itemLine) + "column '" + frame.Columns[a] + "' appears twice";
            return false;
          }
        }
      }
      std::vector<Role> roles;
      PositionMode mode;
      std::string names;
      if (!PlanColumns(frame.Columns, roles, mode, names))
      {
        error = where(itemLine) +
          "expected position columns (x y z, xu yu zu, xs ys zs or xsu ysu zsu) in " +
          Quote(line.c_str(), line.size());
        return false;
      }
      frame.AtomsLine = itemLine + 1;
      frame.LineIndex.reserve(static_cast<size_t>(frame.NumberOfAtoms / IndexStride + 1));
      const char* text;
      size_t length;
      for (long long k = 0; k < frame.NumberOfAtoms; ++k)
      {
        if (!reader.Next(text, length))
        {
          error = where(reader.GetLineNumber() + 1) + "unexpected end of file after " +
            std::to_string(k) + " of " + std::to_string(frame.NumberOfAtoms) +
            " atom lines (ITEM: ATOMS at line " + std::to_string(itemLine) + ")";
          return false;
        }
        if (length >= 5 && std::strncmp(text, "ITEM:", 5) == 0)
        {
          error = where(reader.GetLineNumber()) + "expected atom line " + std::to_string(k + 1) +
            " of " + std::to_string(frame.NumberOfAtoms) + ", found " + Quote(text, length);
          return false;
        }
        if (k % IndexStride == 0)
        {
          frame.LineIndex.push_back(reader.GetOffset());
        }
      }
      this->Frames.push_back(frame);
      inFrame = false;
    }
    else
    {
      // Another item (TIME, UNITS, ...): skip its lines up to the next ITEM:.
      while (reader.Next(line))
      {
        if (line.compare(0, 5, "ITEM:") == 0)
        {
          pending = true;
          break;
        }
      }
    }
  }
  if (inFrame)
  {
    error = where(reader.GetLineNumber() + 1) + "unexpected end of file in the block of timestep " +
      std::to_string(frame.Timestep) + " (line " + std::to_string(frame.StartLine) +
      "): expected ITEM: ATOMS";
    return false;
  }
  if (this->Frames.empty())
  {
    error = file + ": no 'ITEM: TIMESTEP' block found (empty file or not a LAMMPS text dump)";
    return false;
  }
  bool increasing = true;
  for (size_t f = 0; f < this->Frames.size(); ++f)
  {
    this->Times.push_back(static_cast<double>(this->Frames[f].Timestep));
    if (f > 0 && !(this->Times[f] > this->Times[f - 1]))
    {
      increasing = false;
    }
  }
  if (!increasing)
  {
    warning += "timesteps are not strictly increasing; using the block index as time. ";
    for (size_t f = 0; f < this->Frames.size(); ++f)
    {
      this->Times[f] = static_cast<double>(f);
    }
  }
  for (const auto& f : this->Frames)
  {
    if (f.Triclinic)
    {
      std::ostringstream s;
      s << "triclinic box (xy xz yz = " << f.Tilt[0] << " " << f.Tilt[1] << " " << f.Tilt[2]
        << " at timestep " << f.Timestep
        << "): the tilt is kept in field data LAMMPSTilt; the decomposition uses the cell's "
           "axis-aligned bounding box. ";
      warning += s.str();
      break;
    }
  }
  this->IndexValid = true;
  return true;
}

//------------------------------------------------------------------------------
vtkParaVizLAMMPSReader::vtkParaVizLAMMPSReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

//------------------------------------------------------------------------------
vtkParaVizLAMMPSReader::~vtkParaVizLAMMPSReader()
{
  this->SetFileName(nullptr);
  this->SetController(nullptr);
}

//------------------------------------------------------------------------------
int vtkParaVizLAMMPSReader::GetNumberOfTimeSteps()
{
  return this->Internals->IndexValid ? static_cast<int>(this->Internals->Frames.size()) : 0;
}

//------------------------------------------------------------------------------
int vtkParaVizLAMMPSReader::CanReadFile(const char* filename)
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
  while (reader.Next(line))
  {
    const size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos)
    {
      continue;
    }
    return line.compare(b, 5, "ITEM:") == 0 ? 1 : 0;
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkParaVizLAMMPSReader::RequestInformation(vtkInformation*,
  vtkInformationVector**,
  vtkInformationVector* outputVector)
{
  return paraviz::reader::RefreshIndex(this, this->FileName, this->Controller, *this->Internals,
    outputVector->GetInformationObject(0));
}

//------------------------------------------------------------------------------
int vtkParaVizLAMMPSReader::RequestData(vtkInformation*,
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

  std::vector<Role> roles;
  PositionMode mode = PositionMode::Plain;
  std::string positionNames;
  PlanColumns(frame.Columns, roles, mode, positionNames);
  const size_t ncols = frame.Columns.size();
  const long long count = last - first;

  vtkNew<vtkPolyData> local;
  vtkNew<vtkPoints> points;
  points->SetDataType(VTK_DOUBLE);
  points->SetNumberOfPoints(count);
  std::vector<vtkDataArray*> columnArrays(ncols, nullptr);
  for (size_t c = 0; c < ncols; ++c)
  {
    vtkSmartPointer<vtkDataArray> array;
    switch (roles[c])
    {
      case Role::PosX:
      case Role::PosY:
      case Role::PosZ:
        continue;
      case Role::IdArray:
        array = vtkSmartPointer<vtkIdTypeArray>::New();
        break;
      case Role::IntArray:
      case Role::ElementArray:
        array = vtkSmartPointer<vtkIntArray>::New();
        break;
      case Role::DoubleArray:
        array = vtkSmartPointer<vtkDoubleArray>::New();
        break;
    }
    array->SetName(frame.Columns[c].c_str());
    array->SetNumberOfComponents(1);
    array->SetNumberOfTuples(count);
    local->GetPointData()->AddArray(array);
    columnArrays[c] = array;
  }
  local->SetPoints(points);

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
    tokens.reserve(ncols);
    const double* box = frame.Box;
    const double lx = box[1] - box[0], ly = box[3] - box[2], lz = box[5] - box[4];
    for (long long i = 0; ok && i < count; ++i)
    {
      if (!reader.Next(text, length))
      {
        error = file + ": the file changed since it was indexed; reload it";
        ok = false;
        break;
      }
      if (paraviz::reader::Tokenize(text, length, tokens) != ncols)
      {
        std::ostringstream s;
        s << file << ":" << reader.GetLineNumber() << ": expected " << ncols << " values (";
        for (size_t c = 0; c < ncols; ++c)
        {
          s << (c ? " " : "") << frame.Columns[c];
        }
        s << "), found " << tokens.size() << " in " << Quote(text, length);
        error = s.str();
        ok = false;
        break;
      }
      double pos[3] = { 0, 0, 0 };
      for (size_t c = 0; ok && c < ncols; ++c)
      {
        const Role role = roles[c];
        if (role == Role::IdArray || role == Role::IntArray)
        {
          long long v;
          if (!paraviz::reader::ParseInteger(tokens[c], v))
          {
            error = file + ":" + std::to_string(reader.GetLineNumber()) + ": column '" +
              frame.Columns[c] + "' (" + Ordinal(c) + "): expected an integer, found " +
              Quote(tokens[c].Begin, tokens[c].Length);
            ok = false;
            break;
          }
          if (role == Role::IdArray)
          {
            static_cast<vtkIdTypeArray*>(columnArrays[c])->SetValue(i, static_cast<vtkIdType>(v));
          }
          else
          {
            static_cast<vtkIntArray*>(columnArrays[c])->SetValue(i, static_cast<int>(v));
          }
        }
        else if (role == Role::ElementArray)
        {
          const int z = paraviz::reader::AtomicNumber(tokens[c].Str());
          if (z == 0)
          {
            error = file + ":" + std::to_string(reader.GetLineNumber()) + ": column 'element' (" +
              Ordinal(c) + "): expected an element symbol, found " +
              Quote(tokens[c].Begin, tokens[c].Length);
            ok = false;
            break;
          }
          static_cast<vtkIntArray*>(columnArrays[c])->SetValue(i, z);
        }
        else
        {
          double v;
          if (!paraviz::reader::ParseDouble(tokens[c], v))
          {
            error = file + ":" + std::to_string(reader.GetLineNumber()) + ": column '" +
              frame.Columns[c] + "' (" + Ordinal(c) + "): expected a number, found " +
              Quote(tokens[c].Begin, tokens[c].Length);
            ok = false;
            break;
          }
          if (role == Role::PosX)
          {
            pos[0] = v;
          }
          else if (role == Role::PosY)
          {
            pos[1] = v;
          }
          else if (role == Role::PosZ)
          {
            pos[2] = v;
          }
          else
          {
            static_cast<vtkDoubleArray*>(columnArrays[c])->SetValue(i, v);
          }
        }
      }
      if (!ok)
      {
        break;
      }
      if (mode == PositionMode::Scaled)
      {
        const double s[3] = { pos[0], pos[1], pos[2] };
        pos[0] = box[0] + s[0] * lx + s[1] * frame.Tilt[0] + s[2] * frame.Tilt[1];
        pos[1] = box[2] + s[1] * ly + s[2] * frame.Tilt[2];
        pos[2] = box[4] + s[2] * lz;
      }
      points->SetPoint(i, pos);
    }
  }

  // Every rank learns whether all ranks parsed their share before anyone exchanges.
  const bool allOk = request.Parallel ? vtkParaVizPartition::AllTrue(ok, request.Controller) : ok;
  if (!allOk)
  {
    if (!ok)
    {
      vtkErrorMacro(<< error);
    }
    else
    {
      vtkErrorMacro(<< file << ": another rank failed to parse its share of timestep "
                    << frame.Timestep << " (see its error); output is empty.");
    }
    output->Initialize();
    return 0;
  }

  std::string warning;
  if (!paraviz::reader::FinishRead(local, frame.Bounds, request, output, error, warning))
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
  vtkNew<vtkDoubleArray> timestep;
  timestep->SetName("LAMMPSTimestep");
  timestep->InsertNextValue(static_cast<double>(frame.Timestep));
  fd->AddArray(timestep);
  vtkNew<vtkDoubleArray> boxArray;
  boxArray->SetName("LAMMPSBox");
  for (int i = 0; i < 6; ++i)
  {
    boxArray->InsertNextValue(frame.Box[i]);
  }
  fd->AddArray(boxArray);
  vtkNew<vtkDoubleArray> tilt;
  tilt->SetName("LAMMPSTilt");
  for (int i = 0; i < 3; ++i)
  {
    tilt->InsertNextValue(frame.Tilt[i]);
  }
  fd->AddArray(tilt);
  vtkNew<vtkStringArray> boundary;
  boundary->SetName("LAMMPSBoundary");
  boundary->InsertNextValue(frame.Boundary);
  fd->AddArray(boundary);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), in.Times[f]);
  return 1;
}

//------------------------------------------------------------------------------
void vtkParaVizLAMMPSReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Controller: " << this->Controller << "\n";
  os << indent << "NumberOfTimeSteps: " << this->GetNumberOfTimeSteps() << "\n";
}
