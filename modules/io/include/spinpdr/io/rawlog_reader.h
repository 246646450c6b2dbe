#pragma once
#include <mrpt/serialization/CSerializable.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace spinpdr::io {

/// Which of MRPT's two rawlog layouts a file uses, as far as it has been read.
enum class RawlogLayout {
  kEmpty,             ///< nothing read yet
  kObservations,      ///< a plain sequence of CObservation objects
  kActionsAndFrames,  ///< CActionCollection / CSensoryFrame pairs
  kMixed,             ///< both kinds of top-level objects
  kOther              ///< top-level objects of neither kind (not a rawlog proper)
};
const char* to_string(RawlogLayout layout);

/// An object's MRPT class name as users know it: "CObservationIMU" for
/// "mrpt::obs::CObservationIMU" (other namespaces are kept).
std::string class_name(const mrpt::serialization::CSerializable& object);

/// Streams the entries of an MRPT rawlog in file order, one at a time and without loading the
/// file: observations (also those inside a CSensoryFrame) and actions (inside a
/// CActionCollection). Reads both layouts, gzip-compressed or plain.
///
/// The constructor throws IoError for a missing, unreadable or empty file and for one whose
/// first object is not MRPT serialization (random bytes, text). Damage later in the file is
/// not an exception: next() returns nullptr after the last good object and damage() says where
/// the file broke, so that a truncated recording still yields everything before the cut.
class RawlogReader {
 public:
  explicit RawlogReader(const std::string& path);
  ~RawlogReader();
  RawlogReader(const RawlogReader&) = delete;
  RawlogReader& operator=(const RawlogReader&) = delete;

  /// The next observation or action (or, in a foreign file, top-level object); nullptr at the
  /// end of the readable data.
  mrpt::serialization::CSerializable::Ptr next();

  const std::string& path() const;
  bool compressed() const;
  /// Top-level objects deserialised so far.
  std::uint64_t objects_read() const;
  RawlogLayout layout() const;
  /// Once next() has returned nullptr: a one-line message naming the file and the last good
  /// object when the file is truncated or damaged; nullopt when it ended cleanly.
  const std::optional<std::string>& damage() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace spinpdr::io
