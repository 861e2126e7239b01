// ParaViz core: hidden-box skipping. A rank whose every drawable pixel the nearer ranks' opaque
// pixels already cover this frame draws nothing and reads nothing back; the image is the same.
//
// The visibility order makes this exact without depth: in ParaViz compositing (Table 3, and
// "over" for translucent frames) a pixel of alpha 255 of a rank nearer in the order decides the
// final pixel whatever the ranks behind it hold there. A rank can draw only inside its drawn
// rectangle (the compositor reads back nothing else), so when the nearer ranks' pixels of alpha
// 255 cover that rectangle this frame, nothing it would draw can reach the final image.
//
// Knowing that needs the nearer ranks' pixels of this very frame, so a rank that waits for them
// renders after them. The test is therefore run in two ways (HiddenBoxTest):
// - before drawing, by a rank that the same test hid last frame (the guess): it waits (asleep)
//   for its sources' coverage; hidden, it skips its rendering; not hidden, it draws late
//   (hidden_late in the statistics) and guesses "not hidden" next frame;
// - after drawing, by every other candidate: the answer is only next frame's guess.
// Either way the answer is computed from this frame's coverage: a wrong guess costs time, never
// a pixel.
#ifndef paraviz_HiddenBoxes_h
#define paraviz_HiddenBoxes_h

#include "CoverageMask.h"
#include "PixelRectangle.h"

#include <mpi.h>

#include <cstdint>
#include <vector>

namespace paraviz
{

/// At most this many nearer ranks (those of largest overlap) serve one candidate's test: the
/// messages of a frame stay within MaxHiddenSources per rank however many ranks overlap.
constexpr int MaxHiddenSources = 16;

/// Whether every pixel of `r` lies in at least one of `others` (exact; true when r is empty).
bool RectangleInUnion(const PixelRectangle& r, const std::vector<PixelRectangle>& others);

/**
 * One frame's plan of the hidden test, the same on every rank.
 *
 * Input: rectOfRank[r] the pixels rank r can draw this frame (empty: nothing in view);
 * frontToBack the ranks nearest first (layout::FrontToBack of the frame's viewpoint).
 * Output: SourcesOf[r], for a candidate rank r, the ranks before r in frontToBack whose
 * rectangles meet r's (up to MaxHiddenSources, largest overlap first), chosen so that their
 * rectangles' union holds r's (the necessary condition for their pixels to cover it); empty for
 * a rank that is no candidate (an empty rectangle, or one the rectangles before it do not hold).
 */
struct HiddenPlan
{
  std::vector<PixelRectangle> RectOfRank;
  std::vector<std::vector<int>> SourcesOf;

  bool IsCandidate(int rank) const { return !this->SourcesOf[rank].empty(); }
  /// The candidates `rank` sends its coverage to (increasing rank).
  std::vector<int> TargetsOf(int rank) const;
  int NumberOfCandidates() const;
};

/// The whole plan, every pair of ranks compared (O(P^2)): the reference of the tests and of
/// paraviz-plan-bench; a frame runs PlanHiddenTestOf.
HiddenPlan PlanHiddenTest(const std::vector<PixelRectangle>& rectOfRank,
                          const std::vector<int>& frontToBack);

/// What one rank needs of the plan: its sources (PlanHiddenTest's SourcesOf[Rank]; empty: no
/// candidate) and the candidates it sends to (TargetsOf(Rank), increasing rank).
struct HiddenRankPlan
{
  int Rank = -1;
  std::vector<PixelRectangle> RectOfRank;
  std::vector<int> Sources;
  std::vector<int> Targets;
};

/**
 * PlanHiddenTest's answer for `rank` alone, the same (tested against it), in about O(P + k^2)
 * instead of O(P^2) for P ranks whose rectangles meet k others each: the ranks whose
 * rectangles meet a rectangle are found through a grid of cells over the image, and only the
 * ranks behind `rank` whose rectangles meet its own are planned, to find those it sends to.
 * paraviz-plan-bench measures both up to 13,824 ranks.
 */
HiddenRankPlan PlanHiddenTestOf(int rank, const std::vector<PixelRectangle>& rectOfRank,
                                const std::vector<int>& frontToBack);

/**
 * The coverage message of a source: for each row of `r` (bottom to top) the number of run words,
 * then EncodeCoverage's runs of the pixels of alpha >= minAlpha in that row of `r`, all as
 * varints (PackVarints). `color` points at pixel 0 of a sub-image `width` pixels wide. An empty
 * message means no pixel is covered. Appends to `out`.
 */
void EncodeRectangleCoverage(const uint32_t* color, int width, const PixelRectangle& r,
                             uint32_t minAlpha, std::vector<uint8_t>& out);

/**
 * The covered rows of a target's rectangle, gathered from its sources' messages.
 */
class RectangleCoverage
{
public:
  /// Starts over for `target` (nothing covered).
  void Reset(const PixelRectangle& target);
  /// Adds a source's EncodeRectangleCoverage message for the rectangle `r` (r inside target).
  /// Returns false when the message is malformed (then nothing is known of it).
  bool Add(const uint8_t* bytes, size_t count, const PixelRectangle& r);
  /// Whether the added messages cover every pixel of the target.
  bool CoversTarget();

private:
  PixelRectangle Target;
  std::vector<std::vector<PixelInterval>> Rows; ///< per row of Target: covered x intervals
  std::vector<uint32_t> Words;
  std::vector<PixelInterval> Covered;
};

/**
 * The hidden test of one frame on this rank, over a communicator private to the compositor
 * (its tag: HiddenTag). Call order per frame, on every rank of comm:
 *   Begin (collective) -> [Test before drawing, by a guessed rank] -> SendCoverage (after the
 *   capture) -> Test (if a candidate and not yet tested) -> End.
 * Deadlock-free: a rank waits only for ranks before it in the visibility order, which send
 * without waiting. Every wait sleeps (IdleWait.h), leaving the cores to the ranks drawing.
 */
class HiddenBoxTest
{
public:
  static constexpr int HiddenTag = 0x505B;

  /**
   * Gathers every rank's drawn rectangle (MPI_Iallgather, 16 bytes a rank) and plans this
   * rank's part of the frame (PlanHiddenTestOf). `frontToBack` as PlanHiddenTest's, the same on
   * every rank. Returns whether this rank takes part: it is a candidate or sends to one; a rank
   * that does not sends and waits for nothing more this frame (its InFrame() is false).
   */
  bool Begin(MPI_Comm comm, const PixelRectangle& mine, const std::vector<int>& frontToBack);
  /// A frame is between Begin and End.
  bool InFrame() const { return this->Comm != MPI_COMM_NULL; }
  bool IsCandidate() const;
  /// This rank's rectangle in the plan.
  const PixelRectangle& Rectangle() const;
  /// Whether this rank's candidacy was already tested this frame.
  bool Tested() const { return this->HasAnswer; }

  /**
   * For a candidate: receives its sources' coverage (sleeping while some is missing) and
   * returns whether it covers this rank's whole rectangle; the answer is kept (later calls of
   * the frame return it). False for a rank that is no candidate.
   */
  bool Test();

  /// Sends this rank's coverage (pixels of alpha 255 of the sub-image `color`, `width` wide,
  /// the frame's capture) of each target's rectangle to that target, without waiting. Once a
  /// frame: later calls (and SendNothing) do nothing.
  void SendCoverage(const uint32_t* color, int width);
  /// Sends every target an empty message (this rank drew nothing: it was hidden or skipped).
  void SendNothing();

  /**
   * Ends the frame: sends the targets empty messages if nothing was sent yet, takes a
   * candidate's messages if it was not tested yet (so nothing is left for the next frame), then
   * completes the sends. Safe to call without a frame.
   */
  void End();

  double WaitSeconds() const { return this->Waited; }
  std::uint64_t BytesSent() const { return this->Sent; }
  std::uint64_t MessagesSent() const { return this->Messages; }
  const HiddenRankPlan& Plan() const { return this->Frame; }

private:
  /// Sends Outgoing[i] to Frame.Targets[i], without waiting.
  void Send();

  MPI_Comm Comm = MPI_COMM_NULL;
  int Rank = 0;
  HiddenRankPlan Frame;
  std::vector<std::vector<uint8_t>> Outgoing;
  std::vector<MPI_Request> SendRequests;
  bool SentFrame = false; ///< this frame's messages are on their way
  bool HasAnswer = false;
  bool Answer = false;
  double Waited = 0;
  std::uint64_t Sent = 0;
  std::uint64_t Messages = 0;
  RectangleCoverage Coverage;
};

} // namespace paraviz

#endif
