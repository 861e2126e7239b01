// paraviz-bench's options: the compositors it compares, what the command line sets, and the option
// table (paraviz::ProgramOptions) that parses it. The modes (BenchModes.h) only read Options.
#ifndef paraviz_bench_BenchOptions_h
#define paraviz_bench_BenchOptions_h

#include "Compositor.h"
#include "ProgramOptions.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace paraviz
{
namespace bench
{

enum class Kind
{
  ParaViz,
  ZBuffer,
  IceTDepth,
  IceTOrdered
};

const char* KindName(Kind k);
/// "ParaViz", "ZBuffer", "IceT-depth" or "IceT-ordered" -> k; false for anything else.
bool ParseKind(const std::string& s, Kind& k);
inline bool IsIceT(Kind k)
{
  return k == Kind::IceTDepth || k == Kind::IceTOrdered;
}

struct Options
{
  double AtomsPerRank = 64000;
  double TotalAtoms = 0;
  paraviz::SpanEncoding Encoding = paraviz::SpanEncoding::Runs;
  int Frames = 5;       ///< --frames: timed frames, the camera orbiting
  int Warmup = 1;       ///< --warmup: untimed frames first
  int Repeat = 1;       ///< --repeat: composites a frame, the compositors taking turns
  int RenderRepeat = 1; ///< --render-repeat: renders a frame (the fastest is kept)
  int Width = 1024;     ///< --width
  int Height = 768;     ///< --height
  std::string Csv;
  std::string FrameCsv;
  std::string ImagePrefix;
  std::vector<Kind> Compositors{ Kind::ParaViz, Kind::ZBuffer, Kind::IceTDepth, Kind::IceTOrdered };
  bool Straddle = false;
  /// --approximate: the paper's mode (own atoms, no clip); default exact (ghosts + box clip).
  bool Approximate = false;
  /// --render-cost: time exact against approximate renders side by side (RunRenderCost).
  bool RenderCost = false;
  bool Quick = false;
  bool Check = false;
  bool Reference = true;
  bool RenderInTurn = false;
  bool CsvHeader = true;
  bool ReverseOrder = false;
  std::array<int, 3> Grid{ { 0, 0, 0 } };
  std::uint64_t Seed = 1;
  double Hfov = 50;
  std::string CalibrateFile;
  std::string ModelFile;
  std::string CostsFile;
  std::vector<int> ModelRanks;
  /// --exchange / --masks: every ParaViz entry of Compositors becomes one row per exchange and
  /// mask setting (ExchangeConfigs), in that order.
  std::vector<paraviz::CompositeExchange> Exchanges{ paraviz::CompositeExchange::Tree };
  std::vector<bool> Masks{ false };
};

/// A ParaViz configuration: which exchange, and whether occlusion masks travel.
struct ExchangeConfig
{
  paraviz::CompositeExchange Exchange = paraviz::CompositeExchange::Tree;
  bool Masks = false;
};

/// The rows one compositor gives: ParaViz one per --exchange x --masks, the others one.
std::vector<ExchangeConfig> ExchangeConfigs(const Options& o, Kind k);

/// A row's name: "ParaViz" for the tree without masks (the paper's compositor), otherwise
/// "ParaViz-<tree|swap|auto>[-masks]"; the other compositors by KindName.
std::string ConfigName(Kind k, const ExchangeConfig& c);

/// --quick's defaults (4096 atoms per rank, 256 x 192, 3 frames). Applied before parsing, so
/// options given with --quick override them wherever they stand.
void ApplyQuickDefaults(Options& o);

/// Adds every paraviz-bench option to `table`; parsing writes into `o` (which must outlive it).
void AddBenchOptions(paraviz::ProgramOptions& table, Options& o);

} // namespace bench
} // namespace paraviz

#endif
