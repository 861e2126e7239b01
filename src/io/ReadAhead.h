// ParaViz: reading the next time step while the current one renders (issue 22, item 3).
//
// A reader that has just handed out step s starts parsing step s + 1 (s - 1 after a step back)
// on a thread of its own, so that the parse overlaps the render of step s; the next request for
// that step takes the parsed result instead of parsing it again. Only the parse runs on the
// thread: no MPI (the exchange that follows it is collective and stays on the reader's thread),
// no pipeline, no reporting. A request for anything else, a changed file or changed settings
// cancel the job and drop what it parsed: the read-ahead changes when the work is done, never
// what is read.
#ifndef paraviz_io_ReadAhead_h
#define paraviz_io_ReadAhead_h

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <thread>
#include <utility>

namespace paraviz
{
namespace io
{
/**
 * The step to read ahead after reading `step` of `count` steps when the read before it was of
 * `previous` (-1: none): step - 1 when `previous` is step + 1 (one step back: playing
 * backwards), else step + 1 (playing forward, also after a jump); -1 past either end, for fewer
 * than 2 steps and for arguments out of range.
 */
long long NextStepToReadAhead(long long previous, long long step, long long count);

/// The CPUs this process may run on (its affinity mask: a rank that mpirun bound to one core has
/// 1); the machine's hardware threads when the mask cannot be read; at least 1.
int CpusOfThisProcess();

/**
 * Whether a read-ahead thread has a CPU of its own (the Automatic setting of the readers'
 * ReadAhead): this rank may run on at least 2 CPUs and on more CPUs than there are ranks on its
 * node. A rank bound to one core (Open MPI's default for 1 or 2 ranks, a cluster's usual one
 * rank per core), or ranks oversubscribing their CPUs, would only share their CPU with it.
 */
bool ReadAheadHasACpu(int cpusOfThisRank, int ranksOnNode);

/**
 * One job on a thread of its own at a time, identified by a key (what it computes for).
 *
 * Start(key, job) stops any job before it and runs job(cancel) on a new thread; the job should
 * look at `cancel` now and then and return early when it is set (what it returns then is
 * dropped). Take(key, result) waits for the job and moves its result out when the job was
 * started for `key` and returned without an exception; otherwise it stops the job, drops it and
 * returns false. Finish() waits for the job without dropping it (a later Take may still take
 * it); Stop() sets `cancel`, waits and drops. The destructor stops. The object itself belongs to
 * one thread (the one that calls these); only the job runs on the other.
 *
 * Key needs operator==; Result must be default-constructible and movable.
 */
template <typename Key, typename Result>
class BackgroundJob
{
public:
  using Job = std::function<Result(const std::atomic<bool>& cancel)>;

  BackgroundJob() = default;
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;
  ~BackgroundJob() { this->Stop(); }

  void Start(const Key& key, Job job)
  {
    this->Stop();
    this->Cancel = false;
    this->Failed = false;
    this->Pending = true;
    this->JobKey = key;
    this->Thread = std::thread(
      [this, job = std::move(job)]()
      {
        try
        {
          this->Output = job(this->Cancel);
        }
        catch (...)
        {
          this->Failed = true; // e.g. std::bad_alloc: Take refuses it, the reader reads again
        }
      });
  }

  /// Whether a job was started for `key` and not taken or dropped since.
  bool Has(const Key& key) const { return this->Pending && this->JobKey == key; }

  /// See the class comment; `waited` (when given) gets the seconds spent waiting for the job.
  bool Take(const Key& key, Result& result, double* waited = nullptr)
  {
    if (waited)
    {
      *waited = 0;
    }
    if (!this->Has(key))
    {
      this->Stop();
      return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    this->Finish();
    if (waited)
    {
      *waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    this->Pending = false;
    if (this->Failed)
    {
      this->Output = Result();
      return false;
    }
    result = std::move(this->Output);
    this->Output = Result();
    return true;
  }

  void Finish()
  {
    if (this->Thread.joinable())
    {
      this->Thread.join();
    }
  }

  void Stop()
  {
    this->Cancel = true;
    this->Finish();
    this->Pending = false;
    this->Output = Result();
  }

private:
  std::thread Thread;
  std::atomic<bool> Cancel{ false };
  bool Failed = false; // written by the job's thread, read after the join
  bool Pending = false;
  Key JobKey{};
  Result Output{};
};
} // namespace io
} // namespace paraviz

#endif
