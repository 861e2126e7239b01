// ParaViz: the sphere radius of every atom (see AtomRadius.h).
#include "AtomRadius.h"

#include "AtomText.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace paraviz
{
namespace radius
{
namespace
{
using Pair = std::pair<std::string, std::string>;

/// "Property: cannot read 'token': why (expected pairs such as 'example')"; returns false.
bool Refuse(const char* property, const std::string& token, const std::string& why,
            const char* example, std::string& error)
{
  error = std::string(property) + ": cannot read '" + token + "': " + why +
    " (expected pairs such as '" + example + "')";
  return false;
}

/**
 * The "key:value" pairs of `text`: pairs separated by blanks, commas or semicolons, blanks
 * around ':' allowed. False with `error` (Refuse) on a token that is not one key:value pair.
 */
bool SplitPairs(const char* property, const std::string& text, const char* example,
                std::vector<Pair>& pairs, std::string& error)
{
  std::string joined;
  for (char ch : text)
  {
    const bool blank = ch == ' ' || ch == '\t' || ch == ',' || ch == ';' || ch == '\n';
    if (blank && !joined.empty() && joined.back() == ':')
    {
      continue; // blanks after ':'
    }
    if (ch == ':')
    {
      while (!joined.empty() && joined.back() == ' ')
      {
        joined.pop_back(); // blanks before ':'
      }
    }
    joined += blank ? ' ' : ch;
  }
  for (const std::string& token : text::Split(joined))
  {
    const size_t colon = token.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == token.size() ||
        token.find(':', colon + 1) != std::string::npos)
    {
      return Refuse(property, token, "not one key:value pair", example, error);
    }
    pairs.emplace_back(token.substr(0, colon), token.substr(colon + 1));
  }
  return true;
}

/// Inserts key -> value; false with `error` when the key is there already.
template <typename K, typename V>
bool InsertOnce(std::map<K, V>& map, const K& key, const V& value, const char* property,
                const std::string& token, const char* example, std::string& error)
{
  if (!map.emplace(key, value).second)
  {
    return Refuse(property, token, "this key appears twice", example, error);
  }
  return true;
}

const char* const ElementsExample = "1:Al 2:O";
const char* const RadiiExample = "1:1.2 2:0.7 or O:0.7";

/// TypeElements: integer type -> element symbol.
bool ParseTypeElements(const std::string& text, std::map<long long, int>& out, std::string& error)
{
  std::vector<Pair> pairs;
  if (!SplitPairs("TypeElements", text, ElementsExample, pairs, error))
  {
    return false;
  }
  for (const Pair& p : pairs)
  {
    const std::string token = p.first + ":" + p.second;
    long long type = 0;
    if (!text::ParseInteger(p.first, type))
    {
      return Refuse("TypeElements", token, "'" + p.first + "' is not an atom type (an integer)",
                    ElementsExample, error);
    }
    const int z = text::AtomicNumber(p.second);
    if (z == 0)
    {
      return Refuse("TypeElements", token, "'" + p.second + "' is not an element symbol",
                    ElementsExample, error);
    }
    if (!InsertOnce(out, type, z, "TypeElements", token, ElementsExample, error))
    {
      return false;
    }
  }
  return true;
}

/// TypeRadii: integer type or element symbol -> positive radius.
bool ParseTypeRadii(const std::string& text, std::map<long long, double>& byType,
                    std::map<int, double>& byElement, std::string& error)
{
  std::vector<Pair> pairs;
  if (!SplitPairs("TypeRadii", text, RadiiExample, pairs, error))
  {
    return false;
  }
  for (const Pair& p : pairs)
  {
    const std::string token = p.first + ":" + p.second;
    double r = 0;
    if (!text::ParseDouble(p.second, r) || !std::isfinite(r) || r <= 0)
    {
      return Refuse("TypeRadii", token, "'" + p.second + "' is not a positive radius", RadiiExample,
                    error);
    }
    long long type = 0;
    const int z = text::AtomicNumber(p.first);
    if (text::ParseInteger(p.first, type))
    {
      if (!InsertOnce(byType, type, r, "TypeRadii", token, RadiiExample, error))
      {
        return false;
      }
    }
    else if (z == 0)
    {
      return Refuse("TypeRadii", token,
                    "'" + p.first + "' is neither an atom type (an integer) nor an element symbol",
                    RadiiExample, error);
    }
    else if (!InsertOnce(byElement, z, r, "TypeRadii", token, RadiiExample, error))
    {
      return false;
    }
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
bool Rules::Parse(const std::string& typeElements, const std::string& typeRadii, double scale,
                  std::string& error)
{
  if (!std::isfinite(scale) || scale <= 0)
  {
    std::ostringstream s;
    s << "RadiusScale: " << scale << " is not a positive number";
    error = s.str();
    return false;
  }
  std::map<long long, int> typeElement;
  std::map<long long, double> typeRadius;
  std::map<int, double> elementRadius;
  if (!ParseTypeElements(typeElements, typeElement, error) ||
      !ParseTypeRadii(typeRadii, typeRadius, elementRadius, error))
  {
    return false;
  }
  this->TypeElement.swap(typeElement);
  this->TypeRadius.swap(typeRadius);
  this->ElementRadius.swap(elementRadius);
  this->Scale = scale;
  return true;
}

//------------------------------------------------------------------------------
double Rules::Radius(const Atom& atom, bool* known) const
{
  double r = 0;
  bool found = true;
  const auto byType = atom.HasType ? this->TypeRadius.find(atom.Type) : this->TypeRadius.end();
  if (byType != this->TypeRadius.end())
  {
    r = byType->second;
  }
  else if (atom.HasFileRadius)
  {
    r = atom.FileRadius;
  }
  else
  {
    int z = atom.AtomicNumber;
    const auto element =
      atom.HasType && z <= 0 ? this->TypeElement.find(atom.Type) : this->TypeElement.end();
    z = element != this->TypeElement.end() ? element->second : z;
    const auto byElement = this->ElementRadius.find(z);
    r = byElement != this->ElementRadius.end() ? byElement->second : text::CovalentRadius(z);
    found = r > 0;
    r = found ? r : DefaultRadius;
  }
  if (known)
  {
    *known = found;
  }
  return r * this->Scale;
}

//------------------------------------------------------------------------------
std::string MissingTypesWarning(const std::set<long long>& types, double scale)
{
  if (types.empty())
  {
    return std::string();
  }
  std::ostringstream s;
  s << (types.size() == 1 ? "type" : "types");
  for (long long t : types)
  {
    s << " " << t;
  }
  s << (types.size() == 1 ? " has" : " have")
    << " no element in TypeElements and no radius in TypeRadii: radius " << DefaultRadius * scale
    << " (the default radius " << DefaultRadius << " x RadiusScale)";
  return s.str();
}

} // namespace radius
} // namespace paraviz
