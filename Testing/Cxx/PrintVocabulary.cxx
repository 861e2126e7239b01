// Prints the core's vocabulary for Testing/Python/test_vocabulary.py, which compares it with
// the Python package (Plugin/paraviz/__init__.py) and the view's XML (Plugin/ParaVizViews.xml):
//   statistic <key> <type>     every paraviz::StatisticKeys() entry, in order
//   compositor <name>          every paraviz::CompositeMode, in value order
//   sample <statistics line>   a line with every key, written by paraviz::FrameRecord
//   grid <P> <Px> <Py> <Pz>    paraviz::FactorGrid(P) for P = 1 .. 100
#include "Compositor.h"
#include "Decomposition.h"
#include "FrameStats.h"

#include <array>
#include <cstdio>
#include <vector>

int main()
{
  paraviz::FrameRecord sample;
  for (const paraviz::StatisticKey& key : paraviz::StatisticKeys())
  {
    std::printf("statistic %s %s\n", key.Name, paraviz::StatisticTypeName(key.Type));
    switch (key.Type)
    {
      case paraviz::StatisticType::Integer:
        sample.Add(key.Id, 7);
        break;
      case paraviz::StatisticType::Seconds:
        sample.Add(key.Id, 0.25);
        break;
      case paraviz::StatisticType::Name:
        sample.Add(key.Id, "ParaViz");
        break;
      case paraviz::StatisticType::RankList:
        sample.Add(key.Id, std::vector<int>{ 2, 0, 1 });
        break;
      case paraviz::StatisticType::Text:
        sample.Add(key.Id, "free text, with spaces");
        break;
    }
  }
  for (int i = 0; i < paraviz::NumberOfCompositeModes; ++i)
  {
    std::printf("compositor %s\n",
                paraviz::CompositeModeName(static_cast<paraviz::CompositeMode>(i)));
  }
  std::printf("sample %s\n", sample.str().c_str());
  for (int p = 1; p <= 100; ++p)
  {
    const std::array<int, 3> grid = paraviz::FactorGrid(p);
    std::printf("grid %d %d %d %d\n", p, grid[0], grid[1], grid[2]);
  }
  return 0;
}
