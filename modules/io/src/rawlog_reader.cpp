#include "spinpdr/io/rawlog_reader.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "length_guard.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {
namespace {

// Our own archive over zlib rather than MRPT's CFileGZInputStream: that one returns gzread's -1
// as a huge size_t and hides zlib's error state, so a gzip file cut early cannot be told from
// a clean end. Here a zlib error reads as end of data and is kept for the damage report.
class GzArchive : public mrpt::serialization::CArchive {
 public:
  explicit GzArchive(gzFile f) : f_(f) {}
  std::uint64_t consumed() const { return consumed_; }
  const std::string& zlib_error() const { return zlib_error_; }

 protected:
  size_t write(const void*, size_t) override {
    throw std::logic_error("spinpdr::io::GzArchive is read-only");
  }
  size_t read(void* buf, size_t len) override {
    auto* out = static_cast<unsigned char*>(buf);
    const size_t from_ahead = std::min(len, ahead_.size() - ahead_pos_);
    if (from_ahead > 0) {
      std::memcpy(out, ahead_.data() + ahead_pos_, from_ahead);
      ahead_pos_ += from_ahead;
    }
    const size_t done = from_ahead + read_file(out + from_ahead, len - from_ahead);
    consumed_ += done;
    // All or nothing: MRPT's CArchive throws only when nothing at all was read, and otherwise
    // goes on with the rest of the field uninitialised. A count cut short by the end of the
    // file then became whatever was on the stack (found by fuzz_rawlog: a deque of a billion
    // actions from 3 bytes of a count).
    return done == len ? done : 0;
  }

 public:
  /// The next `n` bytes (fewer at the end of the data) without consuming them.
  std::string_view peek(size_t n) {
    ahead_.erase(0, ahead_pos_);
    ahead_pos_ = 0;
    if (ahead_.size() < n) {
      const size_t have = ahead_.size();
      ahead_.resize(n);
      ahead_.resize(have + read_file(reinterpret_cast<unsigned char*>(&ahead_[have]), n - have));
    }
    return std::string_view(ahead_).substr(0, n);
  }

 private:
  size_t read_file(unsigned char* out, size_t len) {
    if (!zlib_error_.empty()) return 0;
    size_t done = 0;
    while (done < len) {
      // gzread takes an unsigned count: read huge requests in pieces.
      const size_t chunk = std::min<size_t>(len - done, 1u << 30);
      const int n = gzread(f_, out + done, static_cast<unsigned>(chunk));
      if (n > 0) done += static_cast<size_t>(n);
      if (n < 0 || static_cast<size_t>(n) < chunk) {
        int errnum = Z_OK;
        const char* msg = gzerror(f_, &errnum);
        if (errnum != Z_OK) zlib_error_ = msg ? msg : "zlib error";
        break;
      }
    }
    return done;
  }

 private:
  gzFile f_;
  std::uint64_t consumed_ = 0;
  std::string zlib_error_;
  std::string ahead_;  // bytes peek() has read from the file; read() delivers them first
  size_t ahead_pos_ = 0;
};

void check_readable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (!fs::exists(st)) throw core::IoError(path, "no such file");
  if (fs::is_directory(st)) throw core::IoError(path, "is a directory, not a rawlog file");
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw core::IoError(path, std::string("cannot be opened: ") + std::strerror(errno));
  if (fs::file_size(path, ec) == 0) throw core::IoError(path, "empty file (0 bytes), not a rawlog");
}

bool has_gzip_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

}  // namespace

const char* to_string(RawlogLayout layout) {
  switch (layout) {
    case RawlogLayout::kEmpty:
      return "empty";
    case RawlogLayout::kObservations:
      return "observations";
    case RawlogLayout::kActionsAndFrames:
      return "actions+sensory-frames";
    case RawlogLayout::kMixed:
      return "mixed";
    case RawlogLayout::kOther:
      return "other";
  }
  return "?";
}

std::string class_name(const mrpt::serialization::CSerializable& object) {
  static const std::string kObsNamespace = "mrpt::obs::";
  std::string name = object.GetRuntimeClass()->className;
  if (name.rfind(kObsNamespace, 0) == 0) name.erase(0, kObsNamespace.size());
  return name;
}

struct RawlogReader::State {
  std::string path;
  gzFile file = nullptr;
  std::unique_ptr<GzArchive> archive;
  bool compressed = false;
  std::uint64_t objects = 0;
  std::uint64_t last_good_end = 0;  // uncompressed offset after the last good object
  bool finished = false;
  RawlogLayout layout = RawlogLayout::kEmpty;
  std::optional<std::string> damage;
  std::string stop_reason;  // why reading stopped, when it was not a clean end
  const mrpt::rtti::TRuntimeClassId* last_class = nullptr;
  mrpt::serialization::CSerializable::Ptr prefetched;
  mrpt::obs::CSensoryFrame::Ptr frame;
  size_t frame_index = 0;
  mrpt::obs::CActionCollection::Ptr actions;
  size_t action_index = 0;

  // Here rather than in ~RawlogReader: when the constructor throws (not a rawlog), only the
  // members are destroyed, and the file would stay open (found by fuzz_rawlog's LeakSanitizer).
  ~State() {
    archive.reset();
    if (file) gzclose(file);
  }

  void note_layout(RawlogLayout kind) {
    if (layout == RawlogLayout::kEmpty || layout == kind) {
      layout = kind;
    } else if (kind != RawlogLayout::kOther && layout != RawlogLayout::kOther) {
      layout = RawlogLayout::kMixed;
    }
  }

  void finish(bool at_eof, const std::string& what) {
    finished = true;
    const std::string after = "after object " + std::to_string(objects) + " (the last good one)";
    if (!archive->zlib_error().empty()) {
      stop_reason = "gzip stream: " + archive->zlib_error();
      damage = path + ": truncated or damaged " + after + ": " + stop_reason;
    } else if (archive->consumed() > last_good_end) {
      stop_reason = core::brief_message(what);
      damage = path + ": truncated or damaged " + after + ": the file ends inside object " +
               std::to_string(objects + 1) + " (" + stop_reason + ")";
    } else if (!at_eof) {
      stop_reason = core::brief_message(what);
      damage = path + ": damaged " + after + ": " + stop_reason;
    }
  }

  mrpt::serialization::CSerializable::Ptr read_top_level() {
    while (!finished) {
      try {
        const std::string bad =
            detail::check_length_fields(archive->peek(detail::length_guard_peek_bytes()));
        if (!bad.empty()) {
          finish(false, bad);
          break;
        }
        auto obj = archive->ReadObject();
        ++objects;
        last_good_end = archive->consumed();
        if (obj) return obj;  // a serialised "nullptr" is legal and carries nothing
      } catch (const mrpt::serialization::CExceptionEOF& e) {
        finish(true, e.what());
      } catch (const std::bad_alloc&) {
        finish(false, "an object claims more memory than exists (damaged length field)");
      } catch (const std::exception& e) {
        finish(false, e.what());
      }
    }
    return nullptr;
  }
};

RawlogReader::RawlogReader(const std::string& path) : s_(std::make_unique<State>()) {
  s_->path = path;
  check_readable(path);
  s_->compressed = has_gzip_magic(path);
  s_->file = gzopen(path.c_str(), "rb");
  if (!s_->file)
    throw core::IoError(path, std::string("cannot be opened: ") + std::strerror(errno));
  gzbuffer(s_->file, 256 * 1024);
  s_->archive = std::make_unique<GzArchive>(s_->file);
  s_->prefetched = s_->read_top_level();
  if (!s_->prefetched && s_->damage && s_->objects == 0) {
    throw core::IoError(
        path, "not an MRPT rawlog (its first object cannot be read: " + s_->stop_reason + ")");
  }
  if (!s_->prefetched && s_->objects == 0) throw core::IoError(path, "contains no objects");
}

RawlogReader::~RawlogReader() = default;

mrpt::serialization::CSerializable::Ptr RawlogReader::next() {
  using mrpt::obs::CActionCollection;
  using mrpt::obs::CSensoryFrame;
  for (;;) {
    if (s_->frame) {
      if (s_->frame_index < s_->frame->size())
        return s_->frame->getObservationByIndex(s_->frame_index++);
      s_->frame.reset();
    }
    if (s_->actions) {
      if (s_->action_index < s_->actions->size()) return s_->actions->get(s_->action_index++);
      s_->actions.reset();
    }
    auto obj = s_->prefetched ? std::move(s_->prefetched) : s_->read_top_level();
    s_->prefetched.reset();
    if (!obj) return nullptr;
    const auto* cls = obj->GetRuntimeClass();
    if (cls == CLASS_ID(CSensoryFrame)) {
      s_->note_layout(RawlogLayout::kActionsAndFrames);
      s_->frame = std::static_pointer_cast<CSensoryFrame>(obj);
      s_->frame_index = 0;
    } else if (cls == CLASS_ID(CActionCollection)) {
      s_->note_layout(RawlogLayout::kActionsAndFrames);
      s_->actions = std::static_pointer_cast<CActionCollection>(obj);
      s_->action_index = 0;
    } else {
      if (cls != s_->last_class) {  // derivedFrom() walks the class chain: once per class run
        s_->last_class = cls;
        const bool is_obs = cls->derivedFrom(CLASS_ID(mrpt::obs::CObservation));
        s_->note_layout(is_obs ? RawlogLayout::kObservations : RawlogLayout::kOther);
      }
      return obj;
    }
  }
}

const std::string& RawlogReader::path() const {
  return s_->path;
}
bool RawlogReader::compressed() const {
  return s_->compressed;
}
std::uint64_t RawlogReader::objects_read() const {
  return s_->objects;
}
RawlogLayout RawlogReader::layout() const {
  return s_->layout;
}
const std::optional<std::string>& RawlogReader::damage() const {
  return s_->damage;
}

}  // namespace spinpdr::io
