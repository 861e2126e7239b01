// ParaViz: the index of an XYZ or extended XYZ file (see XYZIndex.h).
#include "XYZIndex.h"

#include <algorithm>
#include <map>
#include <sstream>

namespace paraviz
{
namespace xyz
{
namespace
{
using text::Quote;
using text::Token;

/// The species is the S:1 column named species if there is one, else the first S:1 column;
/// other S columns are skipped.
void ChooseSpecies(std::vector<Property>& properties)
{
  bool haveSpecies = false;
  for (auto& prop : properties)
  {
    if (prop.Type == 'S' && prop.Role != Property::Positions)
    {
      prop.Role = !haveSpecies && prop.Columns == 1 ? Property::Species : Property::Skipped;
      haveSpecies = haveSpecies || prop.Role == Property::Species;
    }
  }
  for (auto& prop : properties)
  {
    if (prop.Name == "species" && prop.Type == 'S' && prop.Columns == 1 &&
        prop.Role != Property::Species)
    {
      for (auto& other : properties)
      {
        other.Role = other.Role == Property::Species ? Property::Skipped : other.Role;
      }
      prop.Role = Property::Species;
    }
  }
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
  bool havePos = false;
  for (size_t p = 0; p < parts.size(); p += 3)
  {
    Property prop;
    prop.Name = parts[p];
    const std::string entry = parts[p + 1] + ":" + parts[p + 2];
    long long count = 0;
    if (parts[p + 1].size() != 1 ||
        std::string("SRIL").find(parts[p + 1][0]) == std::string::npos ||
        !text::ParseInteger(parts[p + 2], count) || count < 1 || count > 9)
    {
      why = "Properties entry '" + parts[p] + ":" + entry +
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
        why = "Properties: 'pos' must be R:3, found " + entry;
        return false;
      }
      prop.Role = Property::Positions;
      havePos = true;
    }
    frame.Properties.push_back(prop);
  }
  ChooseSpecies(frame.Properties);
  if (!havePos)
  {
    why = "Properties='" + spec + "' has no pos:R:3";
    return false;
  }
  frame.TokensPerLine = token;
  return true;
}

/// Bounding box of the parallelepiped spanned by the three lattice vectors from the origin.
void LatticeDomain(const double lattice[9], double domain[6])
{
  std::fill(domain, domain + 6, 0.0);
  for (int corner = 1; corner < 8; ++corner)
  {
    double p[3] = { 0, 0, 0 };
    for (int v = 0; v < 3; ++v)
    {
      for (int a = 0; corner & (1 << v) && a < 3; ++a)
      {
        p[a] += lattice[3 * v + a];
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      domain[2 * a] = std::min(domain[2 * a], p[a]);
      domain[2 * a + 1] = std::max(domain[2 * a + 1], p[a]);
    }
  }
}

/// The Lattice=, Properties= and Time= keys of a comment line into `frame`.
bool ParseComment(Frame& frame, std::string& why)
{
  std::map<std::string, std::string> kv;
  if (frame.Comment.find('=') != std::string::npos && !text::ParseKeyValues(frame.Comment, kv, why))
  {
    return false;
  }
  if (kv.count("properties"))
  {
    frame.Extended = true;
    if (!ParseProperties(kv["properties"], frame, why))
    {
      return false;
    }
  }
  if (kv.count("lattice"))
  {
    const std::vector<std::string> values = text::Split(kv["lattice"]);
    bool ok = values.size() == 9;
    for (size_t i = 0; ok && i < 9; ++i)
    {
      ok = text::ParseDouble(values[i], frame.Lattice[i]);
    }
    if (!ok)
    {
      why = "expected Lattice=\"9 numbers\", found Lattice=\"" + kv["lattice"] + "\"";
      return false;
    }
    frame.HaveLattice = true;
    LatticeDomain(frame.Lattice, frame.Domain);
    std::copy(frame.Lattice, frame.Lattice + 9, frame.Cell + 3);
  }
  if (kv.count("time"))
  {
    frame.HaveTime = text::ParseDouble(kv["time"], frame.Time);
  }
  return true;
}

/// Plain XYZ: the layout `species x y z [column5 ...]` of a frame's first atom line.
void ImplyPlainProperties(size_t tokens, Frame& frame)
{
  frame.Properties.push_back({ "species", 'S', 1, 0, Property::Species });
  frame.Properties.push_back({ "pos", 'R', 3, 1, Property::Positions });
  for (size_t c = 4; c < tokens; ++c)
  {
    frame.Properties.push_back(
      { "column" + std::to_string(c + 1), 'R', 1, static_cast<int>(c), Property::Numeric });
  }
  frame.TokensPerLine = static_cast<int>(tokens);
}

/**
 * One pass over an XYZ file that records its frames and the species (Run). A malformed frame is
 * recorded with its Frame::Error and the scan goes on after its atom lines (or stops, when its
 * count line is what is wrong); a frame that the end of the file cuts off is dropped with a
 * `Warning`. Run returns false with `Error` = "file:line: ..." when no frame can be kept.
 */
class XYZIndexer : public text::FileScan
{
public:
  XYZIndexer(const std::string& file, std::vector<Frame>& frames, SpeciesTable& species,
             std::string& error, std::string& warning)
    : FileScan(file, error)
    , Frames(frames)
    , Species(species)
    , Warning(warning)
  {
  }

  bool Run()
  {
    if (!this->Open())
    {
      return false;
    }
    while (this->Reader.Next(this->Line))
    {
      if (text::Tokenize(this->Line.c_str(), this->Line.size(), this->Tokens) == 0)
      {
        continue; // blank lines between frames / at the end
      }
      Frame frame;
      if (!this->Header(frame) || !this->AtomLines(frame))
      {
        if (!this->Recover(frame))
        {
          return false;
        }
        if (frame.NumberOfAtoms < 0)
        {
          break; // without a count the next frame cannot be found
        }
        continue;
      }
      this->Frames.push_back(std::move(frame));
    }
    this->Warning += this->NulWarning();
    if (this->Frames.empty())
    {
      this->Error = this->File + ": no frame found (empty file)";
      return false;
    }
    return true;
  }

private:
  /**
   * After `frame` failed (Error set): a frame cut off by the end of the file is dropped when
   * complete frames precede it (Warning); otherwise, after at least one frame, or when its atom
   * lines can be skipped, `frame` is kept with its error and the reader is moved past its atom
   * lines. False when nothing can be kept.
   */
  bool Recover(Frame& frame)
  {
    if (!this->Truncated && frame.NumberOfAtoms >= 0)
    {
      const long long last = frame.CountLine + 1 + frame.NumberOfAtoms;
      while (this->Reader.GetLineNumber() < last && this->Reader.Next(this->Line))
      {
      }
      if (this->Reader.GetLineNumber() < last)
      {
        this->Truncated = true; // malformed and cut off: as cut off, named by its first error
      }
    }
    if (this->Truncated)
    {
      return this->DropIncompleteEnd(this->Frames.size(), this->Warning);
    }
    if (frame.NumberOfAtoms < 0 && this->Frames.empty())
    {
      return false;
    }
    if (frame.NumberOfAtoms < 0)
    {
      this->AfterLastFrame();
      return true;
    }
    frame.Error = this->Error;
    this->Error.clear();
    this->Frames.push_back(frame);
    return true;
  }

  /**
   * A line that is not a count line after a complete frame (Line, Tokens) ends the scan: with as
   * many columns as that frame's atom lines it is one of them, so the frame's count is wrong and
   * the frame keeps the error; anything else (junk, binary bytes) is left unread with a warning,
   * the frames before it readable.
   */
  void AfterLastFrame()
  {
    Frame& last = this->Frames.back();
    const long long at = this->Reader.GetLineNumber();
    if (static_cast<int>(this->Tokens.size()) == last.TokensPerLine)
    {
      last.Error = this->File + ":" + std::to_string(at) + ": the frame of line " +
        std::to_string(last.CountLine) + " has more atom lines than its count (" +
        std::to_string(last.NumberOfAtoms) + "), found " + this->Found();
    }
    else
    {
      const long long size = this->GetFileSize();
      this->Warning += this->File + ":" + std::to_string(at) +
        ": skipped the end of the file, which is no XYZ frame (" +
        (size < 0 ? std::string("the text")
                  : std::to_string(std::max(0LL, size - this->Reader.GetOffset())) + " bytes") +
        " from " + this->Found() + "). ";
    }
    this->Error.clear();
  }

  /// The count line (in Line) and the comment line of a frame.
  bool Header(Frame& frame)
  {
    frame.CountLine = this->Reader.GetLineNumber();
    long long n = -1;
    if (this->Tokens.size() != 1 || !text::ParseInteger(this->Tokens[0], n) || n < 0)
    {
      return this->Fail(frame.CountLine,
                        "expected the number of atoms (one non-negative integer) starting frame " +
                          std::to_string(this->Frames.size()) + ", found " +
                          Quote(this->Line.c_str(), this->Line.size()));
    }
    frame.NumberOfAtoms = n;
    if (!this->Reader.Next(frame.Comment))
    {
      return this->FailAtEnd(frame.CountLine + 1,
                             "unexpected end of file, expected the comment line");
    }
    std::string why;
    if (!ParseComment(frame, why))
    {
      return this->Fail(this->Reader.GetLineNumber(), why);
    }
    for (const auto& prop : frame.Properties)
    {
      if (prop.Role == Property::Skipped && !this->WarnedSkipped)
      {
        this->Warning += "string property '" + prop.Name + "' is skipped. ";
        this->WarnedSkipped = true;
      }
    }
    return true;
  }

  /// The atom lines of a frame: their offsets, column counts and species.
  bool AtomLines(Frame& frame)
  {
    frame.Atoms.Start(this->Reader.GetLineNumber() + 1, frame.NumberOfAtoms);
    int speciesToken = -1;
    const std::string context = "count at line " + std::to_string(frame.CountLine);
    const char* text;
    size_t length;
    for (long long k = 0; k < frame.NumberOfAtoms; ++k)
    {
      if (!this->NextAtomLine(frame.Atoms, k, context, text, length))
      {
        return false;
      }
      text::Tokenize(text, length, this->Tokens);
      if (!frame.Extended && k == 0)
      {
        if (this->Tokens.size() < 4)
        {
          return this->Fail(this->Reader.GetLineNumber(),
                            "expected 'species x y z', found " + Quote(text, length));
        }
        ImplyPlainProperties(this->Tokens.size(), frame);
      }
      if (k == 0)
      {
        for (const auto& prop : frame.Properties)
        {
          speciesToken = prop.Role == Property::Species ? prop.FirstToken : speciesToken;
        }
      }
      if (static_cast<int>(this->Tokens.size()) != frame.TokensPerLine)
      {
        return this->Fail(
          this->Reader.GetLineNumber(),
          "expected " + std::to_string(frame.TokensPerLine) + " columns" +
            (frame.Extended ? " (from Properties=)" : " (as on the frame's first atom line)") +
            ", found " + std::to_string(this->Tokens.size()) + " in " + Quote(text, length));
      }
      if (speciesToken >= 0)
      {
        this->Species.Add(this->Tokens[speciesToken].Str());
      }
    }
    return true;
  }

  std::vector<Frame>& Frames;
  SpeciesTable& Species;
  std::string& Warning;
  bool WarnedSkipped = false;
};

/// Packs (Packer, const Frame) or unpacks (Unpacker, Frame) a frame of the index.
template <typename Archive, typename FrameType>
void TransferFrame(Archive& a, FrameType& f)
{
  a.Io(f.CountLine, f.NumberOfAtoms, f.Comment, f.Extended);
  text::TransferAll(a, f.Properties,
                    [](auto& b, auto& prop)
                    { b.Io(prop.Name, prop.Type, prop.Columns, prop.FirstToken, prop.Role); });
  a.Io(f.TokensPerLine, f.HaveLattice, f.Lattice, f.Cell, f.Domain, f.HaveTime, f.Time);
  f.Atoms.Transfer(a);
  a.Io(f.Error);
}

} // namespace

//------------------------------------------------------------------------------
std::vector<double> TimesOf(const std::vector<Frame>& frames)
{
  bool useTime = true;
  for (size_t f = 0; f < frames.size(); ++f)
  {
    useTime = useTime && frames[f].HaveTime && (f == 0 || frames[f].Time > frames[f - 1].Time);
  }
  std::vector<double> times;
  for (size_t f = 0; f < frames.size(); ++f)
  {
    times.push_back(useTime ? frames[f].Time : static_cast<double>(f));
  }
  return times;
}

//------------------------------------------------------------------------------
bool ParseValue(const Token& t, char type, double& dv, long long& iv, const char*& expected)
{
  if (type == 'R')
  {
    expected = "a number";
    return text::ParseDouble(t, dv);
  }
  if (type == 'I')
  {
    expected = "an integer";
    const bool good = text::ParseInteger(t, iv);
    dv = static_cast<double>(iv);
    return good;
  }
  expected = "a logical (T or F)";
  int lv = 0;
  const bool good = text::ParseLogical(t, lv);
  dv = lv;
  return good;
}

//------------------------------------------------------------------------------
void TransferIndex(text::Packer& p, const std::vector<Frame>& frames, const SpeciesTable& species)
{
  p.Put(species.Symbols);
  text::TransferAll(p, frames, [](auto& a, auto& f) { TransferFrame(a, f); });
}

//------------------------------------------------------------------------------
void TransferIndex(text::Unpacker& u, std::vector<Frame>& frames, SpeciesTable& species)
{
  std::vector<std::string> symbols;
  u.Get(symbols);
  species = SpeciesTable();
  for (const auto& symbol : symbols)
  {
    species.Add(symbol);
  }
  text::TransferAll(u, frames, [](auto& a, auto& f) { TransferFrame(a, f); });
}

//------------------------------------------------------------------------------
bool IndexXYZ(const std::string& file, std::vector<Frame>& frames, SpeciesTable& species,
              IndexMessages& messages)
{
  frames.clear();
  species = SpeciesTable();
  XYZIndexer indexer(file, frames, species, messages.Error, messages.Warning);
  const bool indexed = indexer.Run();
  messages.BytesRead += indexer.GetBytesRead();
  messages.Gzip = indexer.GetGzipIndex();
  return indexed;
}

} // namespace xyz
} // namespace paraviz
