#include "BisectionExchange.h"

#include "CompositeMessage.h"

#include <algorithm>
#include <climits>

namespace paraviz
{

namespace
{
/// What the bisection tree exchange knows of one node: the box holding its merged image (-1:
/// no active box below it) and its group's position, the first of its boxes in the order.
struct BisectionGroup
{
  int Holder = -1;
  int Front = INT_MAX;
};

/**
 * Input: the tree, each box's position in the front-to-back order, the active boxes (nullptr:
 * all). Output: one BisectionGroup per node and each node's parent (-1 for the root).
 */
std::vector<BisectionGroup> BisectionGroups(const std::vector<BisectionNode>& nodes,
                                            const std::vector<int>& positionOfBox,
                                            const std::vector<char>* active,
                                            std::vector<int>& parent)
{
  const int n = static_cast<int>(nodes.size());
  std::vector<BisectionGroup> groups(static_cast<size_t>(n));
  parent.assign(static_cast<size_t>(n), -1);
  // Children come after their parents in no guaranteed order: visit in reverse DFS preorder.
  std::vector<int> preorder, stack{ 0 };
  while (!stack.empty())
  {
    const int at = stack.back();
    stack.pop_back();
    preorder.push_back(at);
    if (nodes[at].Axis >= 0)
    {
      parent[nodes[at].Low] = at;
      parent[nodes[at].High] = at;
      stack.push_back(nodes[at].High);
      stack.push_back(nodes[at].Low);
    }
  }
  for (auto it = preorder.rbegin(); it != preorder.rend(); ++it)
  {
    const BisectionNode& node = nodes[*it];
    BisectionGroup& g = groups[*it];
    if (node.Axis < 0)
    {
      g.Front = positionOfBox[node.Box];
      g.Holder = !active || (*active)[node.Box] ? node.Box : -1;
      continue;
    }
    const BisectionGroup& low = groups[node.Low];
    const BisectionGroup& high = groups[node.High];
    g.Front = std::min(low.Front, high.Front);
    g.Holder = low.Holder >= 0 ? low.Holder : high.Holder;
  }
  return groups;
}
} // namespace

bool CompositeByBisection(CompositeMode mode, MPI_Comm comm, const Decomposition& decomposition,
                          const CompositeLayout& layout, const std::vector<int>& frontToBack,
                          const std::vector<char>* active, SubImage& image, FrameStats& stats,
                          std::ostringstream& problems)
{
  const int N = image.NumberOfPixels();
  const bool withDepth = mode == CompositeMode::ZBuffer;
  const bool masks = layout.OcclusionMasks && !withDepth;
  const message::ExchangeRanks ranks = message::RanksOf(comm, layout.BoxOfRank);

  const std::vector<BisectionNode>& nodes = decomposition.GetBisection();
  std::vector<int> positionOfBox(frontToBack.size());
  for (size_t v = 0; v < frontToBack.size(); ++v)
  {
    positionOfBox[frontToBack[v]] = static_cast<int>(v);
  }
  std::vector<int> parent;
  const std::vector<BisectionGroup> groups = BisectionGroups(nodes, positionOfBox, active, parent);

  static thread_local std::vector<uint32_t> buffer, scratch;
  std::vector<PixelInterval> covered;
  bool ok = true;
  // From this box's leaf up: while it holds its side's image, merge the sibling side's in.
  int at = -1;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i)
  {
    at = nodes[i].Axis < 0 && nodes[i].Box == ranks.MyBox ? i : at;
  }
  const bool takesPart = at >= 0 && groups[at].Holder == ranks.MyBox;
  for (; takesPart && parent[at] >= 0; at = parent[at])
  {
    const BisectionNode& split = nodes[parent[at]];
    const int sibling = split.Low == at ? split.High : split.Low;
    const BisectionGroup& mine = groups[at];
    const BisectionGroup& other = groups[sibling];
    if (other.Holder < 0)
    {
      continue; // nothing to merge at this split
    }
    ++stats.Steps;
    const int partner = ranks.RankOfBox[other.Holder];
    const bool meInFront = mine.Front < other.Front;
    if (groups[parent[at]].Holder != ranks.MyBox)
    {
      // Send this side's image to the holder of the split and stop.
      covered.clear();
      if (masks && !meInFront && !message::ReceiveCoverage(comm, partner, buffer, covered, stats))
      {
        ok = false;
        problems << "rank " << partner << " sent a malformed coverage mask; ";
      }
      const double t = MPI_Wtime();
      const message::PixelMessage what{ mine.Front, 0, withDepth,
                                        static_cast<int>(layout.Encoding) };
      message::SendPixels(comm, partner, message::ReduceTag, image, 0, N,
                          covered.empty() ? nullptr : &covered, what, scratch, stats);
      stats.ExchangeSeconds += MPI_Wtime() - t;
      break;
    }
    if (masks && meInFront)
    {
      message::SendCoverage(comm, partner, image, 0, N, true, scratch, stats);
    }
    if (!message::ReceiveAndIntegrate(comm, partner, message::ReduceTag, image, withDepth,
                                      mine.Front, buffer, stats))
    {
      ok = false;
      problems << "rank " << partner << " sent a sub-image that does not match this rank's "
               << image.Width << "x" << image.Height << " image; ";
    }
  }
  return message::HandOffToRoot(comm, groups[0].Holder, ranks.RankOfBox, layout.Root, withDepth,
                                static_cast<int>(layout.Encoding), image, buffer, scratch, stats,
                                problems) &&
    ok;
}

} // namespace paraviz
