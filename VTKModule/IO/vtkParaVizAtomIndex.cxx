// ParaViz: one reader's index of its file, shared by the ranks (see vtkParaVizAtomIndex.h).
#include "vtkParaVizAtomIndex.h"

#include "LineScan.h"
#include "vtkParaVizMPIUtilities.h"

#include "vtkMultiProcessController.h"

#include <sys/stat.h>

namespace paraviz
{
namespace
{
/// What rank 0 tells the others in RequestInformation: the first byte of the message.
enum IndexNews : char
{
  SameIndex = 'S', // the file did not change: keep the index
  NewIndex = 'N',  // followed by the packed index
  IndexError = 'E' // followed by the error message
};

} // namespace

//------------------------------------------------------------------------------
bool SharedAtomIndex::Refresh(const std::string& file, vtkMultiProcessController* c, bool& changed,
                              long long& bytes, std::string& warning, std::string& error)
{
  changed = false;
  bytes = 0;
  warning.clear();
  error.clear();
  const bool shared =
    c && c->GetNumberOfProcesses() > 1 && mpiutil::ControllerComm(c) != MPI_COMM_NULL;
  const bool root = !shared || c->GetLocalProcessId() == 0;
  std::string news;
  if (root)
  {
    news = this->Check(file);
  }
  // A plain text file of a format that can index from marked lines is scanned by all ranks,
  // each its byte range; rank 0 then reads only the block headers.
  const bool scan = !this->Format->ScanMark().empty() && !text::IsGzipFile(file);
  if (scan && shared)
  {
    mpiutil::BroadcastString(news, 0, c);
  }
  const bool indexing = !news.empty() && news[0] == NewIndex;
  if (indexing)
  {
    text::FileLines lines;
    long long size = root ? this->IndexedSize : 0;
    if (scan && shared)
    {
      MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, mpiutil::ControllerComm(c));
    }
    const bool scanned = scan && this->Scan(file, size, shared ? c : nullptr, lines, bytes);
    if (root)
    {
      news = this->Index(file, scanned ? &lines : nullptr, bytes, warning);
    }
  }
  if (!(scan && shared) || indexing)
  {
    mpiutil::BroadcastString(news, 0, shared ? c : nullptr);
  }
  const bool ok = root ? news[0] != IndexError : this->Receive(news, file, error);
  if (!ok)
  {
    error = root ? news.substr(1) : error;
    this->Steps.clear();
    return false;
  }
  changed = news[0] == NewIndex;
  return true;
}

//------------------------------------------------------------------------------
std::string SharedAtomIndex::Check(const std::string& file)
{
  struct stat st;
  if (stat(file.c_str(), &st) != 0)
  {
    this->IndexValid = false;
    return std::string(1, IndexError) + ("Cannot open '" + file + "': no such file.");
  }
  const long long size = static_cast<long long>(st.st_size);
  const long long mtime = static_cast<long long>(st.st_mtime);
  if (this->IndexValid && this->IndexedFile == file && this->IndexedSize == size &&
      this->IndexedMTime == mtime)
  {
    return std::string(1, SameIndex);
  }
  this->IndexValid = false;
  this->IndexedFile = file;
  this->IndexedSize = size;
  this->IndexedMTime = mtime;
  return std::string(1, NewIndex);
}

//------------------------------------------------------------------------------
std::string SharedAtomIndex::Index(const std::string& file, const text::FileLines* lines,
                                   long long& bytes, std::string& warning)
{
  this->Steps.clear();
  AtomFormat::Messages messages;
  this->IndexedFromScan = lines &&
    this->Format->IndexFromScan(file, *lines, this->Steps, messages) && !this->Steps.empty();
  bool ok = this->IndexedFromScan;
  if (!ok)
  {
    const long long scanBytes = messages.BytesRead;
    messages = AtomFormat::Messages();
    this->Steps.clear();
    ok = this->Format->IndexFile(file, this->Steps, messages) && !this->Steps.empty();
    messages.BytesRead += scanBytes;
  }
  bytes += messages.BytesRead;
  warning = messages.Warning;
  if (!ok)
  {
    return std::string(1, IndexError) +
      (messages.Error.empty() ? file + ": no time step found" : messages.Error);
  }
  this->IndexValid = true;
  this->Gzip = messages.Gzip;
  text::Packer packer;
  packer.Put(NewIndex);
  this->Format->Pack(packer);
  packer.Put(static_cast<char>(this->Gzip ? 1 : 0));
  if (this->Gzip)
  {
    this->Gzip->Transfer(packer);
  }
  packer.Put(static_cast<char>(this->IndexedFromScan ? 1 : 0));
  return packer.Data;
}

//------------------------------------------------------------------------------
bool SharedAtomIndex::Scan(const std::string& file, long long size, vtkMultiProcessController* c,
                           text::FileLines& lines, long long& bytes)
{
  const int P = c ? c->GetNumberOfProcesses() : 1;
  const int r = c ? c->GetLocalProcessId() : 0;
  long long begin = 0;
  long long end = 0;
  text::RangeOfRank(size, r, P, begin, end);
  text::RangeScan mine;
  std::string error;
  const bool scanned = text::ScanRange(file, begin, end, this->Format->ScanMark(), mine, error);
  bytes += mine.End - mine.Begin;
  text::Packer packer;
  packer.Put(static_cast<char>(scanned ? 1 : 0));
  mine.Transfer(packer);
  const std::vector<std::string> all = mpiutil::AllGatherStrings(packer.Data, c);
  if (r != 0)
  {
    return false;
  }
  std::vector<text::RangeScan> ranges(all.size());
  for (size_t q = 0; q < all.size(); ++q)
  {
    text::Unpacker unpacker(all[q]);
    char ok = 0;
    unpacker.Get(ok);
    ranges[q].Transfer(unpacker);
    if (!ok || !unpacker.Ok())
    {
      return false;
    }
  }
  std::string why;
  return lines.Join(ranges, why) && lines.GetEnd() == size;
}

//------------------------------------------------------------------------------
bool SharedAtomIndex::Receive(const std::string& news, const std::string& file, std::string& error)
{
  if (!news.empty() && news[0] == NewIndex)
  {
    text::Unpacker unpacker(news);
    char kind;
    unpacker.Get(kind);
    this->Steps.clear();
    this->IndexValid = this->Format->Unpack(unpacker, this->Steps) && !this->Steps.empty();
    char gzip = 0;
    unpacker.Get(gzip);
    this->Gzip.reset();
    if (gzip)
    {
      this->Gzip = std::make_shared<text::GzipIndex>();
      this->Gzip->Transfer(unpacker);
    }
    char scanned = 0;
    unpacker.Get(scanned);
    this->IndexedFromScan = scanned != 0;
    this->IndexValid = this->IndexValid && unpacker.Ok();
    this->IndexedFile = file;
  }
  else if (news.empty() || news[0] != SameIndex)
  {
    this->IndexValid = false;
    error = news.empty() ? std::string("no index") : news.substr(1);
    return false;
  }
  error = this->IndexValid ? "" : file + ": the index received from rank 0 is incomplete";
  return this->IndexValid;
}

} // namespace paraviz
