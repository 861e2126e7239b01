#include "ProgramOptions.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <utility>

namespace paraviz
{

namespace
{
// Column where the help text starts in Usage().
constexpr std::size_t HelpColumn = 23;
} // namespace

ProgramOptions::ProgramOptions(std::string program, std::string usageLine)
  : Program(std::move(program))
  , UsageLine(std::move(usageLine))
{
}

void ProgramOptions::AddFlag(const std::string& name, const std::string& help,
                             std::function<void()> set)
{
  this->Options.push_back(Option{ name, std::string(), help, std::move(set), nullptr });
}

void ProgramOptions::AddValue(const std::string& name, const std::string& valueName,
                              const std::string& help, ValueParser parse)
{
  this->Options.push_back(Option{ name, valueName, help, nullptr, std::move(parse) });
}

void ProgramOptions::AddInt(const std::string& name, const std::string& valueName,
                            const std::string& help, int& target, int minimum, int maximum)
{
  this->AddValue(name, valueName, help,
                 [name, &target, minimum, maximum](const std::string& v)
                 {
                   int x = 0;
                   if (!ParseInt(v, x) || x < minimum || x > maximum)
                   {
                     return name + " needs an integer in [" + std::to_string(minimum) + ", " +
                       std::to_string(maximum) + "]";
                   }
                   target = x;
                   return std::string();
                 });
}

void ProgramOptions::AddDouble(const std::string& name, const std::string& valueName,
                               const std::string& help, double& target, double minimum)
{
  this->AddValue(name, valueName, help,
                 [name, &target, minimum](const std::string& v)
                 {
                   double x = 0;
                   if (!ParseDouble(v, x) || !(x >= minimum))
                   {
                     std::ostringstream why;
                     why << name << " needs a number >= " << minimum;
                     return why.str();
                   }
                   target = x;
                   return std::string();
                 });
}

void ProgramOptions::AddString(const std::string& name, const std::string& valueName,
                               const std::string& help, std::string& target)
{
  this->AddValue(name, valueName, help,
                 [name, &target](const std::string& v)
                 {
                   if (v.empty())
                   {
                     return name + " needs a file name";
                   }
                   target = v;
                   return std::string();
                 });
}

void ProgramOptions::AddGrid(const std::string& name, const std::string& help,
                             std::array<int, 3>& target)
{
  this->AddValue(name, "PxxPyxPz", help,
                 [name, &target](const std::string& v)
                 {
                   int px = 0, py = 0, pz = 0;
                   char tail = 0;
                   if (std::sscanf(v.c_str(), "%dx%dx%d%c", &px, &py, &pz, &tail) != 3 || px < 1 ||
                       py < 1 || pz < 1)
                   {
                     return name + " needs PxxPyxPz, e.g. 2x2x1";
                   }
                   target = { { px, py, pz } };
                   return std::string();
                 });
}

const ProgramOptions::Option* ProgramOptions::Find(const std::string& name) const
{
  for (const Option& o : this->Options)
  {
    if (o.Name == name)
    {
      return &o;
    }
  }
  return nullptr;
}

ProgramOptions::Status ProgramOptions::Parse(int argc, char** argv, std::string* error) const
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
    {
      return Status::Help;
    }
    const Option* o = this->Find(a);
    std::string why;
    if (!o)
    {
      why = "unknown option '" + a + "'";
    }
    else if (o->ValueName.empty())
    {
      o->Set();
    }
    else if (i + 1 >= argc)
    {
      why = a + " needs a value";
    }
    else
    {
      why = o->Parse(argv[++i]);
    }
    if (!why.empty())
    {
      if (error)
      {
        *error = why;
      }
      return Status::Error;
    }
  }
  return Status::Run;
}

std::string ProgramOptions::Usage() const
{
  std::string text = this->UsageLine + "\n";
  for (const Option& o : this->Options)
  {
    std::string head = "  " + o.Name + (o.ValueName.empty() ? "" : " " + o.ValueName);
    head.resize(std::max(head.size() + 1, HelpColumn), ' ');
    text += head;
    for (char c : o.Help)
    {
      text += c;
      if (c == '\n')
      {
        text += std::string(HelpColumn, ' ');
      }
    }
    text += "\n";
  }
  text += std::string("  --help") + std::string(HelpColumn - 8, ' ') + "this text\n";
  return text;
}

bool ProgramOptions::Contains(int argc, char** argv, const std::string& name)
{
  for (int i = 1; i < argc; ++i)
  {
    if (name == argv[i])
    {
      return true;
    }
  }
  return false;
}

bool ProgramOptions::ParseInt(const std::string& s, int& v)
{
  char* end = nullptr;
  const long x = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || !end || *end != '\0' || x < std::numeric_limits<int>::min() ||
      x > std::numeric_limits<int>::max())
  {
    return false;
  }
  v = static_cast<int>(x);
  return true;
}

bool ProgramOptions::ParseDouble(const std::string& s, double& v)
{
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && std::isfinite(v);
}

std::vector<std::string> ProgramOptions::SplitList(const std::string& s)
{
  std::vector<std::string> items;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    items.push_back(item);
  }
  return items;
}

bool MPIProgram::AllTrue(bool ok) const
{
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, this->Comm);
  return all != 0;
}

int MPIProgram::Broadcast(int code, int root) const
{
  MPI_Bcast(&code, 1, MPI_INT, root, this->Comm);
  return code;
}

int RunMPIProgram(int argc, char** argv, const ProgramOptions& options, int errorExitCode,
                  const std::function<int(const MPIProgram&)>& body)
{
  MPI_Init(&argc, &argv);
  MPIProgram mpi;
  MPI_Comm_rank(mpi.Comm, &mpi.Rank);
  MPI_Comm_size(mpi.Comm, &mpi.Size);
  std::string error;
  int code = 0;
  switch (options.Parse(argc, argv, &error))
  {
    case ProgramOptions::Status::Help:
      if (mpi.Rank == 0)
      {
        std::cout << options.Usage();
      }
      break;
    case ProgramOptions::Status::Error:
      if (mpi.Rank == 0)
      {
        std::cerr << options.GetProgram() << ": " << error << "\n" << options.Usage();
      }
      code = errorExitCode;
      break;
    case ProgramOptions::Status::Run:
      code = mpi.Broadcast(body(mpi));
      break;
  }
  MPI_Finalize();
  return code;
}

} // namespace paraviz
