// ParaViz in situ, VTK-free: the command line of paraviz-lammps and the split of a LAMMPS input
// at the point where the driver attaches its output fix. No VTK, no LAMMPS, no MPI: tested by
// Testing/Cxx/TestInSituOptions.cxx.
#ifndef paraviz_InSituOptions_h
#define paraviz_InSituOptions_h

#include <map>
#include <string>
#include <vector>

namespace paraviz
{
namespace insitu
{

/// What the user asked paraviz-lammps for.
struct Options
{
  std::string Input;                   ///< -in FILE: the LAMMPS input, unchanged
  std::string Script;                  ///< -catalyst FILE.py: the Catalyst (V2) script
  long long Every = 100;               ///< -every N: an output at the steps that are multiples of N
  std::string TypeRadii;               ///< -radius 1:0.5,2:0.4 as "1:0.5 2:0.4"
  std::string TypeElements;            ///< -elements 1:Cu,2:Zr as "1:Cu 2:Zr"
  double RadiusScale = 1.0;            ///< -radius-scale S
  std::vector<std::string> LAMMPSArgs; ///< -var NAME VALUE..., -log, -screen, -echo, ...: as given
  bool Help = false;                   ///< -h / --help
};

/// The --help text.
std::string Usage();

/**
 * Parses argv[1..argc) into `options`. Returns "" on success, else the message the user sees
 * ("-every needs an integer >= 1, got '0'", "-in is required", ...). Options the driver does
 * not know are handed to LAMMPS as they are, with their values (LAMMPS's own command-line
 * switches: -var, -log, -screen, -echo, -suffix, -package, ...); -in is the driver's, since
 * it reads the input itself.
 */
std::string Parse(int argc, const char* const* argv, Options& options);

/**
 * The radius of LAMMPS atom types 1..ntypes from the options: -radius first, then the
 * element's covalent radius from -elements, then DefaultRadius (0.5 LAMMPS length units),
 * each times -radius-scale. Returns "" or why the options cannot be read.
 */
std::string TypeRadiusTable(const Options& options, int ntypes, std::vector<double>& radius);

/// The radius of a type nobody named (LAMMPS length units: half the LJ sigma).
constexpr double DefaultRadius = 0.5;

/// One command of an input file: its text (continuation lines joined), its first word and the
/// line it starts on (1-based).
struct Command
{
  std::string Text;
  std::string Word;
  int Line = 0;
  int Lines = 1; ///< lines it spans (continuations with '&')
};

/// The commands of `text` (LAMMPS input): '#' comments end a line (outside quotes), a line
/// ending in '&' continues on the next one; blank lines are skipped.
std::vector<Command> Commands(const std::string& text);

/**
 * Whether the driver must have attached its fix before `word` runs: commands that run steps or
 * jump within the file (run, minimize, rerun, label, jump, next, if, include, clear, python,
 * temper, prd, tad, neb). Everything before the first of them sets the system up and is run one
 * command at a time; from it on, the rest of the file runs as a file (so that `jump SELF` and
 * loops work).
 */
bool NeedsTheFix(const std::string& word);

/**
 * Whether the driver attaches its fix before command `word`, running the rest of the input as a
 * file from there: at the first command that NeedsTheFix once the simulation box exists. Before
 * the box exists `include`, `if` and `python` run as single commands (an input may choose
 * between read_data and read_restart with an `if`, or include its set-up); any other such
 * command before the box gives true, and the driver then says the box must come first.
 */
bool SplitBefore(const std::string& word, bool boxExists);

/**
 * The rest of `text` from line `line` (1-based) on, with the lines before it blanked, so that
 * LAMMPS's line numbers and `jump SELF label` stay those of the user's file.
 */
std::string RemainderFrom(const std::string& text, int line);

} // namespace insitu
} // namespace paraviz

#endif
