// ParaViz: random access into gzip-compressed text (namespace paraviz::text), free of VTK and MPI.
//
// A gzip file (what `dump custom/gz` and `gzip` write; several members concatenated too) is read
// as a stdio stream of its uncompressed bytes, so that LineReader, the indexes' byte offsets and
// the ranks' byte-range reads work on it as on plain text. Deflate data cannot be entered at an
// arbitrary byte, so the sequential read that indexes the file also records access points about
// every GzipIndex::Span bytes of output (the technique of zlib's examples/zran.c: the compressed
// position at a deflate block boundary, the bits of its byte still to use and the 32 KiB of output
// before it); a rank that seeks to offset U restarts inflating at the last access point at or
// before U and inflates (and drops) at most Span bytes to reach it.
//
// Unit tests: Testing/Data/TestAtomText.cxx (AtomTextGzip.*).
#ifndef paraviz_GzipStream_h
#define paraviz_GzipStream_h

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace paraviz
{
namespace text
{
class Packer;
class Unpacker;

/// Where inflating can restart inside a gzip file (see the file comment).
struct GzipAccessPoint
{
  long long Out = 0;  ///< uncompressed offset of the restart
  long long In = 0;   ///< compressed offset of the first whole byte after the block boundary
  int Bits = 0;       ///< bits of the byte before In that belong to the next block (0-7)
  std::string Window; ///< the (up to) 32 KiB of uncompressed data before Out
};

/// The access points of one gzip file, in increasing Out.
class GzipIndex
{
public:
  /// Uncompressed bytes between access points: a seek inflates at most this much to arrive.
  static constexpr long long Span = 4LL << 20;

  std::vector<GzipAccessPoint> Points;
  /// The uncompressed offset where the compressed data turned out to be damaged (inflate
  /// failed; the stream ends there), -1 while none was found.
  long long DamagedAt = -1;

  /// For another rank: packs it (Packer) or replaces it by a packed one (Unpacker).
  void Transfer(Packer& p) const;
  void Transfer(Unpacker& u);
};

/// Whether `file` starts with the gzip magic bytes (1f 8b).
bool IsGzipFile(const std::string& file);

/**
 * Opens the gzip file `file` as a read-only stdio stream of its uncompressed bytes
 * (fopencookie): reads inflate; fseeko(SEEK_SET) goes to the last access point of `index` at or
 * before the target (or to the start) and inflates forward to it. While it reads past the last
 * access point of `index` the stream adds new ones (at most one every Span bytes), so the first
 * sequential read of a file fills an empty index. Null when the file cannot be opened. The stream
 * keeps a reference to `index`; fclose frees the rest.
 */
FILE* OpenGzip(const std::string& file, const std::shared_ptr<GzipIndex>& index);
} // namespace text
} // namespace paraviz

#endif
