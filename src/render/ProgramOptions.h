// ProgramOptions and RunMPIProgram: the command line and MPI setup shared by the MPI programs
// (paraviz-demo, paraviz-bench).
//
// ProgramOptions is a table of options, each with its name, the name of its value (none for a
// flag), its help text and what parses its value into the program's own option struct. Parse()
// walks the command line once, in order; Usage() is the --help text made from the table.
// RunMPIProgram() starts MPI, parses, prints the usage or the error on rank 0, runs the program's
// body and finishes MPI. A new option is one Add...() call next to the others.
#ifndef paraviz_ProgramOptions_h
#define paraviz_ProgramOptions_h

#include <mpi.h>

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace paraviz
{

class ProgramOptions
{
public:
  /// Parses one option's value. Returns "" when it is accepted, else why it is not (the message
  /// the user sees, e.g. "--frames needs an integer in [1, 16384]").
  using ValueParser = std::function<std::string(const std::string& value)>;

  /// program: name used in messages ("paraviz-bench"); usageLine: first line of --help.
  ProgramOptions(std::string program, std::string usageLine);

  /// A flag without a value; `set` runs each time it appears.
  void AddFlag(const std::string& name, const std::string& help, std::function<void()> set);
  /// "--name VALUE". Help lines after the first start with '\n' in `help`.
  void AddValue(const std::string& name, const std::string& valueName, const std::string& help,
                ValueParser parse);

  // Shorthands for AddValue. The value must parse completely and lie in [minimum, maximum];
  // otherwise the message is "NAME needs an integer in [minimum, maximum]" or
  // "NAME needs a number >= minimum".
  void AddInt(const std::string& name, const std::string& valueName, const std::string& help,
              int& target, int minimum, int maximum);
  void AddDouble(const std::string& name, const std::string& valueName, const std::string& help,
                 double& target, double minimum);
  /// Any non-empty value ("NAME needs a file name" otherwise).
  void AddString(const std::string& name, const std::string& valueName, const std::string& help,
                 std::string& target);
  /// PxxPyxPz, each factor >= 1 ("NAME needs PxxPyxPz, e.g. 2x2x1" otherwise).
  void AddGrid(const std::string& name, const std::string& help, std::array<int, 3>& target);

  enum class Status
  {
    Run,   // every argument parsed
    Help,  // --help or -h given
    Error, // *error says why
  };
  /// Parses argv[1..argc-1] in order; stops at the first error.
  Status Parse(int argc, char** argv, std::string* error) const;

  /// The usage line followed by one entry per option, in the order they were added.
  std::string Usage() const;
  const std::string& GetProgram() const { return this->Program; }

  /// Whether argv[1..argc-1] holds `name` (for options that change other options' defaults).
  static bool Contains(int argc, char** argv, const std::string& name);

  // Strict number parsing: the whole string, finite.
  static bool ParseInt(const std::string& s, int& v);
  static bool ParseDouble(const std::string& s, double& v);
  /// "a,b,c" -> {a, b, c} (an empty string gives no items).
  static std::vector<std::string> SplitList(const std::string& s);

private:
  struct Option
  {
    std::string Name;
    std::string ValueName; // empty: a flag
    std::string Help;
    std::function<void()> Set; // flags
    ValueParser Parse;         // options with a value
  };
  const Option* Find(const std::string& name) const;

  std::string Program;
  std::string UsageLine;
  std::vector<Option> Options;
};

/// What a program's body learns about MPI.
struct MPIProgram
{
  MPI_Comm Comm = MPI_COMM_WORLD;
  int Rank = 0;
  int Size = 1;
  /// Collective: true on every rank iff `ok` is true on every rank.
  bool AllTrue(bool ok) const;
  /// Collective: rank `root`'s value of `code` on every rank.
  int Broadcast(int code, int root = 0) const;
};

/// MPI_Init, then options.Parse(). --help: rank 0 prints the usage to stdout, every rank returns
/// 0. A parse error: rank 0 prints "program: why" and the usage to stderr, every rank returns
/// errorExitCode. Otherwise every rank runs body() and returns rank 0's result (broadcast).
/// MPI_Finalize comes last, after everything body() created is gone.
int RunMPIProgram(int argc, char** argv, const ProgramOptions& options, int errorExitCode,
                  const std::function<int(const MPIProgram&)>& body);

} // namespace paraviz

#endif
