#include "InSituOptions.h"

#include "AtomRadius.h"
#include "AtomText.h"

#include <cstdlib>
#include <set>
#include <sstream>

namespace paraviz
{
namespace insitu
{

std::string Usage()
{
  return "usage: mpirun -np P paraviz-lammps -in IN -catalyst SCRIPT.py [options] [LAMMPS "
         "switches]\n"
         "  -in FILE            the LAMMPS input file, run unchanged\n"
         "  -catalyst FILE.py   the Catalyst script (e.g. InSitu/scripts/paraviz_atoms.py)\n"
         "  -every N            hand the atoms to Catalyst at the steps that are multiples "
         "of N, step 0 included (default 100)\n"
         "  -radius T:R,...     sphere radius of LAMMPS type T (LAMMPS length units)\n"
         "  -elements T:El,...  element of type T: its covalent radius, unless -radius names T\n"
         "  -radius-scale S     multiplies every radius (default 1)\n"
         "  other switches (-var NAME VALUE ..., -log, -screen, -echo, -suffix, ...) go to "
         "LAMMPS\n"
         "A type named by neither -radius nor -elements gets radius 0.5.\n";
}

namespace
{
/// "1:0.5,2:0.4" -> "1:0.5 2:0.4" (the reader's property syntax, AtomRadius.h).
std::string Pairs(const std::string& list)
{
  std::string s = list;
  for (char& c : s)
  {
    c = c == ',' ? ' ' : c;
  }
  return s;
}

/// LAMMPS switches that take no value, one, or a variable count (-var NAME V1 V2 ...).
int LAMMPSValues(const std::string& flag)
{
  static const std::set<std::string> none{ "-nocite", "-nc",      "-nonbuf", "-nb",
                                           "-help",   "-skiprun", "-sr" };
  static const std::set<std::string> two{ "-partition",    "-p",      "-reorder",      "-ro",
                                          "-restart2data", "-r2data", "-restart2dump", "-r2dump" };
  if (none.count(flag))
  {
    return 0;
  }
  return two.count(flag) ? 2 : 1;
}
} // namespace

std::string Parse(int argc, const char* const* argv, Options& options)
{
  std::ostringstream why;
  auto value = [&](int& i, const std::string& flag, std::string& out) -> bool
  {
    if (i + 1 >= argc)
    {
      why << flag << " needs a value";
      return false;
    }
    out = argv[++i];
    return true;
  };
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    std::string v;
    if (a == "-h" || a == "--help")
    {
      options.Help = true;
    }
    else if (a == "-in" || a == "-i")
    {
      if (!value(i, a, options.Input))
      {
        return why.str();
      }
    }
    else if (a == "-catalyst")
    {
      if (!value(i, a, options.Script))
      {
        return why.str();
      }
    }
    else if (a == "-every")
    {
      long long n = 0;
      if (!value(i, a, v))
      {
        return why.str();
      }
      if (!paraviz::text::ParseInteger(v, n) || n < 1)
      {
        why << "-every needs an integer >= 1 (steps between outputs), got '" << v << "'";
        return why.str();
      }
      options.Every = n;
    }
    else if (a == "-radius")
    {
      if (!value(i, a, v))
      {
        return why.str();
      }
      options.TypeRadii += (options.TypeRadii.empty() ? "" : " ") + Pairs(v);
    }
    else if (a == "-elements")
    {
      if (!value(i, a, v))
      {
        return why.str();
      }
      options.TypeElements += (options.TypeElements.empty() ? "" : " ") + Pairs(v);
    }
    else if (a == "-radius-scale")
    {
      double s = 0;
      if (!value(i, a, v))
      {
        return why.str();
      }
      if (!paraviz::text::ParseDouble(v, s) || !(s > 0))
      {
        why << "-radius-scale needs a positive number, got '" << v << "'";
        return why.str();
      }
      options.RadiusScale = s;
    }
    else if (a == "-var" || a == "-v")
    {
      // -var NAME VALUE [VALUE ...]: the values run to the next switch.
      if (i + 2 >= argc)
      {
        why << a << " needs a name and at least one value";
        return why.str();
      }
      options.LAMMPSArgs.push_back(a);
      options.LAMMPSArgs.push_back(argv[++i]);
      options.LAMMPSArgs.push_back(argv[++i]);
      while (i + 1 < argc && argv[i + 1][0] != '-')
      {
        options.LAMMPSArgs.push_back(argv[++i]);
      }
    }
    else if (a.size() > 1 && a[0] == '-')
    {
      const int n = LAMMPSValues(a);
      options.LAMMPSArgs.push_back(a);
      for (int k = 0; k < n; ++k)
      {
        if (i + 1 >= argc)
        {
          why << a << " needs a value";
          return why.str();
        }
        options.LAMMPSArgs.push_back(argv[++i]);
      }
    }
    else
    {
      why << "unexpected argument '" << a << "' (see -h)";
      return why.str();
    }
  }
  if (options.Help)
  {
    return "";
  }
  if (options.Input.empty())
  {
    return "-in FILE (the LAMMPS input) is required";
  }
  if (options.Script.empty())
  {
    return "-catalyst SCRIPT.py (the Catalyst script) is required";
  }
  return "";
}

std::string TypeRadiusTable(const Options& options, int ntypes, std::vector<double>& radius)
{
  paraviz::radius::Rules rules;
  std::string error;
  if (!rules.Parse(options.TypeElements, options.TypeRadii, options.RadiusScale, error))
  {
    // The reader's property names, as the user typed them here.
    for (const auto& r :
         { std::make_pair(std::string("TypeElements"), std::string("-elements")),
           std::make_pair(std::string("TypeRadii"), std::string("-radius")),
           std::make_pair(std::string("RadiusScale"), std::string("-radius-scale")) })
    {
      const size_t at = error.find(r.first);
      if (at != std::string::npos)
      {
        error.replace(at, r.first.size(), r.second);
      }
    }
    return error;
  }
  radius.assign(static_cast<size_t>(ntypes) + 1, 0.0);
  for (int t = 1; t <= ntypes; ++t)
  {
    paraviz::radius::Atom atom;
    atom.HasType = true;
    atom.Type = t;
    bool known = true;
    const double r = rules.Radius(atom, &known);
    radius[t] = known ? r : DefaultRadius * options.RadiusScale;
  }
  return "";
}

std::vector<Command> Commands(const std::string& text)
{
  std::vector<Command> commands;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  Command pending;
  bool continuing = false;
  while (std::getline(in, line))
  {
    ++number;
    // Strip a comment: '#' outside single, double or triple quotes.
    bool single = false, dbl = false;
    for (size_t i = 0; i < line.size(); ++i)
    {
      const char c = line[i];
      if (c == '"' && !single)
      {
        dbl = !dbl;
      }
      else if (c == '\'' && !dbl)
      {
        single = !single;
      }
      else if (c == '#' && !single && !dbl)
      {
        line.resize(i);
        break;
      }
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r'))
    {
      line.pop_back();
    }
    const bool more = !line.empty() && line.back() == '&';
    if (more)
    {
      line.pop_back();
    }
    if (!continuing)
    {
      pending = Command();
      pending.Line = number;
    }
    else
    {
      ++pending.Lines;
    }
    pending.Text += (continuing ? " " : "") + line;
    continuing = more;
    if (!more)
    {
      std::istringstream words(pending.Text);
      words >> pending.Word;
      if (!pending.Word.empty())
      {
        commands.push_back(pending);
      }
    }
  }
  if (continuing)
  {
    std::istringstream words(pending.Text);
    words >> pending.Word;
    if (!pending.Word.empty())
    {
      commands.push_back(pending);
    }
  }
  return commands;
}

bool NeedsTheFix(const std::string& word)
{
  static const std::set<std::string> flow{ "run",    "minimize", "rerun",   "label", "jump",
                                           "next",   "if",       "include", "clear", "python",
                                           "temper", "prd",      "tad",     "neb" };
  return flow.count(word) > 0;
}

bool SplitBefore(const std::string& word, bool boxExists)
{
  if (!NeedsTheFix(word))
  {
    return false;
  }
  return boxExists || !(word == "include" || word == "if" || word == "python");
}

std::string RemainderFrom(const std::string& text, int line)
{
  std::string out;
  std::istringstream in(text);
  std::string l;
  int number = 0;
  while (std::getline(in, l))
  {
    ++number;
    out += (number < line ? std::string() : l) + "\n";
  }
  return out;
}

} // namespace insitu
} // namespace paraviz
