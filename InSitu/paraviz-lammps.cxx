// paraviz-lammps: runs an unchanged LAMMPS input through Debian's LAMMPS library and hands the
// atoms to ParaView Catalyst every N steps, on the simulation's own decomposition (see
// LAMMPSAdaptor.h and docs/insitu.md).
//
//   mpirun -np P paraviz-lammps -in IN -catalyst SCRIPT.py [-every N] [-radius T:R,...]
//          [-elements T:El,...] [-var NAME VALUE ...] [other LAMMPS switches]
//
// Exit status: 0 done; 2 bad command line or unreadable files (a message on every rank);
// 3 the Catalyst script failed to load or to run (every rank says so; a failure during the run
// ends every rank there with MPI_Finalize and exit, as LAMMPS's own errors do, since this LAMMPS
// cannot be interrupted inside a run);
// 4 the input cannot be attached to. A LAMMPS error ends the run the way LAMMPS does (this
// LAMMPS is built without exceptions): its ERROR message, then exit or MPI_Abort, non-zero.
#include "InSituOptions.h"
#include "LAMMPSAdaptor.h"

#include "library.h" // LAMMPS C library

#include <vtkCPProcessor.h>
#include <vtkCPPythonScriptV2Pipeline.h>
#include <vtkInitializationHelper.h>
#include <vtkNew.h>
#include <vtkProcessModule.h>
#include <vtkProcessModuleConfiguration.h>
#include <vtkSMPluginManager.h>
#include <vtkSMProxyManager.h>

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
int Rank(MPI_Comm comm)
{
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

/// Every rank prints `message` (prefixed with its rank) to stderr.
void SayOnEveryRank(MPI_Comm comm, const std::string& message)
{
  // One write per rank, so that the ranks' lines do not interleave.
  std::ostringstream s;
  s << "paraviz-lammps: rank " << Rank(comm) << ": error: " << message << "\n";
  std::cerr << s.str() << std::flush;
}

/// Collective: whether `ok` holds on every rank.
bool AllTrue(bool ok, MPI_Comm comm)
{
  int v = ok ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_INT, MPI_MIN, comm);
  return v == 1;
}

/// Collective: rank 0 reads `path` whole; every rank gets the text. False if it cannot.
bool ReadOnRoot(const std::string& path, MPI_Comm comm, std::string& text)
{
  long long size = -1;
  if (Rank(comm) == 0)
  {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    if (in && (s << in.rdbuf()))
    {
      text = s.str();
      size = static_cast<long long>(text.size());
    }
    else if (in)
    {
      text.clear(); // an empty file
      size = 0;
    }
  }
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, comm);
  if (size < 0)
  {
    return false;
  }
  text.resize(static_cast<size_t>(size));
  MPI_Bcast(&text[0], static_cast<int>(size), MPI_CHAR, 0, comm);
  return true;
}

bool Readable(const std::string& path)
{
  return access(path.c_str(), R_OK) == 0;
}

/// This rank's number and whether the driver itself is ending the process (for AtExit).
int ExitRank = 0;
bool DriverExit = false;
std::string RestFile; ///< the rest of the input, on rank 0 (removed at exit, LAMMPS's too)

/// LAMMPS (built without exceptions) ends the process on an error with MPI_Finalize + exit:
/// say so on every rank that gets here, since LAMMPS prints its ERROR line on rank 0 only.
void AtExit()
{
  if (!RestFile.empty())
  {
    std::remove(RestFile.c_str());
  }
  if (!DriverExit)
  {
    std::ostringstream s;
    s << "paraviz-lammps: rank " << ExitRank << ": error: LAMMPS ended the run before the "
      << "input was done (its ERROR message is on rank 0's screen, or in the log file with "
      << "-screen none; or the input's quit command)\n";
    std::cerr << s.str() << std::flush;
  }
}

/// Ends ParaView (which finalizes MPI when it started it) and MPI.
int Finish(vtkCPProcessor* processor, int status)
{
  DriverExit = true; // AtExit still removes RestFile
  if (processor)
  {
    processor->RemoveAllPipelines();
    processor->Finalize();
    processor->Delete();
  }
  vtkInitializationHelper::Finalize();
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized)
  {
    MPI_Finalize();
  }
  return status;
}

/// The ParaViz plugin: $PARAVIZ_PLUGIN, else the build tree's.
std::string PluginPath()
{
  if (const char* p = std::getenv("PARAVIZ_PLUGIN"))
  {
    return p;
  }
  return PARAVIZ_PLUGIN_FILE;
}

/// Starts ParaView in symmetric batch mode (every rank runs the script) without the X display
/// test (Catalyst's own start-up cannot pass --disable-xdisplay-test).
void InitializeParaView(const char* argv0)
{
  std::string dir = PluginPath();
  dir = dir.substr(0, dir.find_last_of('/'));
  const char* old = std::getenv("PYTHONPATH");
  const std::string path = dir + (old && *old ? std::string(":") + old : std::string());
  setenv("PYTHONPATH", path.c_str(), 1);
  vtkProcessModuleConfiguration::GetInstance()->SetSymmetricMPIMode(true);
  vtkInitializationHelper::SetLoadSettingsFilesDuringInitialization(false);
  std::vector<std::string> args{ argv0, "--disable-xdisplay-test" };
  std::vector<char*> argv;
  for (auto& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  vtkInitializationHelper::Initialize(static_cast<int>(args.size()), argv.data(),
                                      vtkProcessModule::PROCESS_BATCH);
}

/**
 * Collective: reads the LAMMPS input on rank 0 into `input` and checks, on every rank, that the
 * Catalyst script and the plugin can be read and that DISPLAY is set. False (every rank has
 * said why) when one of them fails.
 */
bool ReadyToRun(const paraviz::insitu::Options& options, MPI_Comm world, std::string& input)
{
  if (!ReadOnRoot(options.Input, world, input))
  {
    SayOnEveryRank(world, "cannot read the LAMMPS input file '" + options.Input + "'");
    return false;
  }
  if (!AllTrue(Readable(options.Script), world))
  {
    SayOnEveryRank(world, "cannot read the Catalyst script '" + options.Script + "'");
    return false;
  }
  if (!AllTrue(Readable(PluginPath()), world))
  {
    SayOnEveryRank(world,
                   "the ParaViz plugin is not at '" + PluginPath() +
                     "' (set PARAVIZ_PLUGIN to ParaViz.so)");
    return false;
  }
  const char* display = std::getenv("DISPLAY");
  if (!AllTrue(display && *display, world))
  {
    SayOnEveryRank(
      world,
      "DISPLAY is not set: this ParaView renders through GLX and needs an X server on every "
      "node (headless: `Xvfb :1 -noreset -screen 0 1280x1024x24 &` and `mpirun -x DISPLAY=:1`)");
    return false;
  }
  return true;
}

/**
 * Collective: runs the input from line `restLine` on as a file. Rank 0 writes it (LAMMPS reads
 * input on rank 0 only) to $TMPDIR (default /tmp), removed at exit (RestFile); its name goes to
 * every rank. Returns the exit status: 0, or 2 when the file could not be written.
 */
int RunRestOfInput(void* lmp, const std::string& input, int restLine, MPI_Comm world)
{
  char name[4096] = { 0 };
  const char* tmp = std::getenv("TMPDIR");
  std::snprintf(name, sizeof(name), "%s/paraviz-lammps-XXXXXX.in", tmp && *tmp ? tmp : "/tmp");
  int ok = 1;
  if (Rank(world) == 0)
  {
    const int fd = mkstemps(name, 3);
    RestFile = fd >= 0 ? name : "";
    const std::string rest = paraviz::insitu::RemainderFrom(input, restLine);
    ok = fd >= 0 && write(fd, rest.data(), rest.size()) == static_cast<ssize_t>(rest.size());
    if (fd >= 0)
    {
      close(fd);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  MPI_Bcast(name, sizeof(name), MPI_CHAR, 0, world);
  if (!ok)
  {
    SayOnEveryRank(
      world, "cannot write the rest of the input to a temporary file in $TMPDIR (default /tmp)");
    return 2;
  }
  lammps_file(lmp, name);
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  MPI_Init(&argc, &argv);
  MPI_Comm world = MPI_COMM_WORLD;
  const int rank = Rank(world);
  paraviz::insitu::Options options;
  const std::string parseError = paraviz::insitu::Parse(argc, argv, options);
  if (options.Help || !parseError.empty())
  {
    if (!parseError.empty())
    {
      SayOnEveryRank(world, parseError);
    }
    if (rank == 0)
    {
      std::cerr << paraviz::insitu::Usage();
    }
    MPI_Finalize();
    return parseError.empty() ? 0 : 2;
  }
  std::string input;
  if (!ReadyToRun(options, world, input))
  {
    MPI_Finalize();
    return 2;
  }

  // ParaView, the plugin on every rank, then the user's script.
  InitializeParaView(argv[0]);
  vtkCPProcessor* processor = vtkCPProcessor::New();
  processor->Initialize();
  const bool loaded =
    vtkSMProxyManager::GetProxyManager()->GetPluginManager()->LoadLocalPlugin(PluginPath().c_str());
  if (!AllTrue(loaded, world))
  {
    SayOnEveryRank(world, "the ParaViz plugin '" + PluginPath() + "' failed to load");
    return Finish(processor, 3);
  }
  vtkNew<vtkCPPythonScriptV2Pipeline> pipeline;
  const bool imported = pipeline->Initialize(options.Script.c_str());
  if (!AllTrue(imported, world))
  {
    SayOnEveryRank(world,
                   "the Catalyst script '" + options.Script +
                     "' failed to load (its Python error is printed above by rank 0)");
    return Finish(processor, 3);
  }
  processor->AddPipeline(pipeline);
  // Catalyst imports a V2 script at its first CoProcess: a script that does not even parse fails
  // at the first output (step 0 of the first run), before the simulation has advanced.

  // LAMMPS on a duplicate of the world communicator: the set-up commands one at a time, up to
  // the first command that runs steps or loops; there the output fix goes in, and the rest of
  // the input runs as a file.
  MPI_Comm lammpsComm;
  MPI_Comm_dup(world, &lammpsComm);
  std::vector<std::string> largs{ "paraviz-lammps" };
  largs.insert(largs.end(), options.LAMMPSArgs.begin(), options.LAMMPSArgs.end());
  std::vector<char*> largv;
  for (auto& a : largs)
  {
    largv.push_back(&a[0]);
  }
  largv.push_back(nullptr);
  ExitRank = rank;
  std::atexit(AtExit);
  void* lmp = lammps_open(static_cast<int>(largs.size()), largv.data(), lammpsComm, nullptr);
  paraviz::insitu::LAMMPSAdaptor adaptor(lmp, world, options, processor);
  adaptor.BeforeExit = []
  {
    if (!RestFile.empty())
    {
      std::remove(RestFile.c_str());
    }
  };
  int restLine = 0;
  for (const auto& command : paraviz::insitu::Commands(input))
  {
    if (paraviz::insitu::SplitBefore(command.Word, lammps_extract_setting(lmp, "box_exist") != 0))
    {
      restLine = command.Line;
      break;
    }
    lammps_command(lmp, command.Text.c_str());
  }
  int status = 0;
  const std::string attachError = adaptor.Attach();
  if (!attachError.empty())
  {
    SayOnEveryRank(world, attachError);
    status = 4;
  }
  else if (restLine > 0)
  {
    status = RunRestOfInput(lmp, input, restLine, world);
  }
  const char* csv = std::getenv("PARAVIZ_INSITU_TIMINGS");
  adaptor.Summary(csv ? csv : "");
  lammps_close(lmp);
  MPI_Comm_free(&lammpsComm);
  return Finish(processor, status);
}
