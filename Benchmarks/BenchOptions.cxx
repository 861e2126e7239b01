#include "BenchOptions.h"

#include "EnumNames.h"

#include <algorithm>

namespace paraviz
{
namespace bench
{

namespace
{
const EnumName<Kind> KindNames[] = { { Kind::ParaViz, "ParaViz" },
                                     { Kind::ZBuffer, "ZBuffer" },
                                     { Kind::IceTDepth, "IceT-depth" },
                                     { Kind::IceTOrdered, "IceT-ordered" } };
} // namespace

const char* KindName(Kind k)
{
  return NameIn(KindNames, k, "?");
}

bool ParseKind(const std::string& s, Kind& k)
{
  return ParseIn(KindNames, s, k);
}

std::vector<ExchangeConfig> ExchangeConfigs(const Options& o, Kind k)
{
  if (k != Kind::ParaViz)
  {
    return { ExchangeConfig{} };
  }
  std::vector<ExchangeConfig> configs;
  for (CompositeExchange e : o.Exchanges)
  {
    if (e == CompositeExchange::Direct)
    {
      configs.push_back(ExchangeConfig{ e, true }); // its coverage scan is its masks: one row
      continue;
    }
    for (bool m : o.Masks)
    {
      configs.push_back(ExchangeConfig{ e, m });
    }
  }
  return configs;
}

std::string ConfigName(Kind k, const ExchangeConfig& c)
{
  if (k != Kind::ParaViz || (c.Exchange == CompositeExchange::Tree && !c.Masks))
  {
    return KindName(k);
  }
  const bool masksInName = c.Masks && c.Exchange != CompositeExchange::Direct;
  return std::string("ParaViz-") + CompositeExchangeName(c.Exchange) +
    (masksInName ? "-masks" : "");
}

void ApplyQuickDefaults(Options& o)
{
  o.Quick = true;
  o.AtomsPerRank = 4096;
  o.Width = 256;
  o.Height = 192;
  o.Frames = 3;
}

namespace
{

// --compositors LIST: the named compositors, each once, in the order given.
std::string ParseCompositors(const std::string& v, std::vector<Kind>& out)
{
  out.clear();
  for (const std::string& item : ProgramOptions::SplitList(v))
  {
    Kind k;
    if (!ParseKind(item, k))
    {
      return "unknown compositor '" + item + "' (use ParaViz, ZBuffer, IceT-depth, IceT-ordered)";
    }
    if (std::find(out.begin(), out.end(), k) == out.end())
    {
      out.push_back(k);
    }
  }
  return out.empty() ? "--compositors needs at least one compositor" : "";
}

// --model-ranks LIST: positive rank counts, appended.
std::string ParseModelRanks(const std::string& v, std::vector<int>& out)
{
  for (const std::string& item : ProgramOptions::SplitList(v))
  {
    int x = 0;
    if (!ProgramOptions::ParseInt(item, x) || x < 1)
    {
      return "--model-ranks needs positive integers, e.g. 8,16,32";
    }
    out.push_back(x);
  }
  return "";
}

// --exchange LIST: tree, swap, direct, auto, each once, in the order given.
std::string ParseExchanges(const std::string& v, std::vector<CompositeExchange>& out)
{
  out.clear();
  for (const std::string& item : ProgramOptions::SplitList(v))
  {
    CompositeExchange e = CompositeExchange::Tree;
    if (item == "swap")
    {
      e = CompositeExchange::Swap;
    }
    else if (item == "auto")
    {
      e = CompositeExchange::Auto;
    }
    else if (item == "direct")
    {
      e = CompositeExchange::Direct;
    }
    else if (item != "tree")
    {
      return "unknown exchange '" + item + "' (use tree, swap, direct, auto)";
    }
    if (std::find(out.begin(), out.end(), e) == out.end())
    {
      out.push_back(e);
    }
  }
  return out.empty() ? "--exchange needs at least one of tree, swap, direct, auto" : "";
}

// --masks LIST: off, on, each once, in the order given.
std::string ParseMasks(const std::string& v, std::vector<bool>& out)
{
  out.clear();
  for (const std::string& item : ProgramOptions::SplitList(v))
  {
    if (item != "on" && item != "off")
    {
      return "unknown --masks value '" + item + "' (use off, on)";
    }
    if (std::find(out.begin(), out.end(), item == "on") == out.end())
    {
      out.push_back(item == "on");
    }
  }
  return out.empty() ? "--masks needs off, on or off,on" : "";
}

// How ParaViz's partial images meet: exchange and occlusion masks, each a list.
void AddExchangeOptions(ProgramOptions& t, Options& o)
{
  t.AddValue("--exchange", "LIST",
             "ParaViz's exchange, comma-separated, of tree (Table 2; the default),\n"
             "swap (visibility-ordered binary swap), direct (coverage scan in\n"
             "visibility order, then only the visible pixels to the root; masks\n"
             "always), auto (ChooseExchange per frame); one ParaViz row per\n"
             "exchange and --masks value",
             [&o](const std::string& v) { return ParseExchanges(v, o.Exchanges); });
  t.AddValue("--masks", "LIST",
             "ParaViz's occlusion masks: off (the default), on, or off,on (both)",
             [&o](const std::string& v) { return ParseMasks(v, o.Masks); });
}

// The options of one experiment: system, frames, images, compositors.
void AddExperimentOptions(ProgramOptions& t, Options& o)
{
  t.AddDouble("--atoms-per-rank", "N", "atoms in every box (weak scaling; default 64000)",
              o.AtomsPerRank, 1);
  t.AddDouble("--total-atoms", "N",
              "fixed system of N atoms split over the P boxes (strong scaling)", o.TotalAtoms, 1);
  t.AddInt("--frames", "K", "timed frames, the camera orbiting (default 5)", o.Frames, 1, 16384);
  t.AddInt("--warmup", "W", "untimed frames before them (default 1)", o.Warmup, 0, 16384);
  t.AddInt("--repeat", "R",
           "composite each frame's sub-images R times, the compositors taking\n"
           "turns (default 1); medians over all frames and repeats",
           o.Repeat, 1, 1000);
  t.AddInt("--width", "W", "image width (default 1024)", o.Width, 1, 16384);
  t.AddInt("--height", "H", "image height (default 768)", o.Height, 1, 16384);
  t.AddValue("--hfov", "DEG", "horizontal view angle in degrees (default 50)",
             [&o](const std::string& v)
             {
               double x = 0;
               if (!ProgramOptions::ParseDouble(v, x) || !(x >= 1))
               {
                 return std::string("--hfov needs a number >= 1");
               }
               o.Hfov = x;
               return std::string(x < 170 ? "" : "--hfov must be below 170 degrees");
             });
  t.AddValue("--compositors", "LIST",
             "comma-separated, of ParaViz,ZBuffer,IceT-depth,IceT-ordered (all)",
             [&o](const std::string& v) { return ParseCompositors(v, o.Compositors); });
  t.AddValue("--encoding", "E",
             "span (the paper: every pixel between the first and last non-empty\n"
             "one) or runs (only non-empty pixels; the default) for ParaViz/ZBuffer",
             [&o](const std::string& v)
             {
               if (v != "span" && v != "runs")
               {
                 return std::string("--encoding needs span or runs");
               }
               o.Encoding = v == "span" ? paraviz::SpanEncoding::Span : paraviz::SpanEncoding::Runs;
               return std::string();
             });
  t.AddGrid("--grid", "decomposition (default: paraviz::FactorGrid(P))", o.Grid);
  t.AddFlag("--straddle",
            "radii 0.45/0.40 spacings and box faces on lattice planes, so spheres\n"
            "cross box faces (default: every sphere inside its box)",
            [&o] { o.Straddle = true; });
  t.AddFlag("--approximate",
            "the paper's mode: every rank renders its own atoms only, no clip\n"
            "(default: exact, own atoms + ghosts within the largest radius,\n"
            "clipped to the rank's owned region; every compositor is exact)",
            [&o] { o.Approximate = true; });
  t.AddFlag("--render-cost",
            "exact against approximate frame time (render + ParaViz composite)\n"
            "side by side: per camera --repeat pairs of frames, one of each mode\n"
            "back to back (order alternating); prints medians and the per-pair\n"
            "ratio's median and quartiles (--csv per camera, --frame-csv per pair)",
            [&o] { o.RenderCost = true; });
}

// Where results go, and how the frames are rendered.
void AddOutputOptions(ProgramOptions& t, Options& o)
{
  t.AddString("--csv", "FILE", "one row per compositor (medians over the frames)", o.Csv);
  t.AddFlag("--no-csv-header", "append rows to FILE without writing the header",
            [&o] { o.CsvHeader = false; });
  t.AddString("--frame-csv", "FILE", "one row per compositor and frame", o.FrameCsv);
  t.AddString("--images", "PREFIX",
              "write PREFIX-<compositor>.png and PREFIX-reference.png (last frame)", o.ImagePrefix);
  t.AddFlag("--no-reference", "skip the serial reference render (error columns NA)",
            [&o] { o.Reference = false; });
  t.AddFlag("--render-in-turn",
            "ranks render one after another, the others sleeping (render times\n"
            "free of oversubscription); compositing is unaffected",
            [&o] { o.RenderInTurn = true; });
  t.AddInt("--render-repeat", "N",
           "render each frame N times (same image) and keep the fastest time", o.RenderRepeat, 1,
           1000);
  t.AddValue("--seed", "S", "scene seed (default 1)",
             [&o](const std::string& v)
             {
               double x = 0;
               if (!ProgramOptions::ParseDouble(v, x) || x < 0)
               {
                 return std::string("--seed needs a non-negative integer");
               }
               o.Seed = static_cast<std::uint64_t>(x);
               return std::string();
             });
  t.AddFlag("--reverse-order", "self-test of --check: give IceT-ordered the back-to-front order",
            [&o] { o.ReverseOrder = true; });
}

// The cost model's modes and the test-suite switches.
void AddModelAndCheckOptions(ProgramOptions& t, Options& o)
{
  t.AddString("--calibrate", "FILE",
              "measure unit costs (message latency, per byte, per merged pixel,\n"
              "per scanned pixel) on ranks 0-1 and write them to FILE, then exit",
              o.CalibrateFile);
  t.AddString("--model", "FILE",
              "(1 rank) project ParaViz and ZBuffer counts and integration times\n"
              "for --model-ranks with the costs of --costs; CSV to FILE (a model)",
              o.ModelFile);
  t.AddValue("--model-ranks", "LIST", "e.g. 8,16,32,64,128,256,512,1024",
             [&o](const std::string& v) { return ParseModelRanks(v, o.ModelRanks); });
  t.AddString("--costs", "FILE", "unit costs written by --calibrate", o.CostsFile);
  // Its defaults were applied before parsing (ApplyQuickDefaults).
  t.AddFlag("--quick", "4096 atoms per rank, 256 x 192, 3 frames (for the test suite)", [] {});
  t.AddFlag("--check",
            "exit 1 unless every compositor gives the reference image where it\n"
            "must, in every frame (exact mode: all four, 0 differing pixels;\n"
            "--approximate: all four for in-box spheres, ZBuffer and IceT-depth\n"
            "when spheres straddle box faces, where ParaViz and IceT-ordered\n"
            "must show the box-face error)",
            [&o] { o.Check = true; });
}

} // namespace

void AddBenchOptions(ProgramOptions& table, Options& o)
{
  AddExperimentOptions(table, o);
  AddOutputOptions(table, o);
  AddModelAndCheckOptions(table, o);
  AddExchangeOptions(table, o);
}

} // namespace bench
} // namespace paraviz
