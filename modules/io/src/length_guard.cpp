#include "length_guard.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include "spinpdr/config/shown_text.h"

namespace spinpdr::io::detail {
namespace {

constexpr std::uint32_t kMaxLabelBytes = 4096;
constexpr std::uint32_t kMaxImuFields = 64;  // MRPT 2.5 has 31 (COUNT_IMU_DATA_FIELDS)
constexpr std::uint32_t kMaxFrameEntries = 65536;
constexpr std::uint8_t kEndFlag = 0x88;  // MRPT's end-of-object byte

std::string serialise(const mrpt::serialization::CSerializable& obj) {
  mrpt::io::CMemoryStream mem;
  auto ar = mrpt::serialization::archiveFrom(mem);
  ar.WriteObject(&obj);
  return std::string(static_cast<const char*>(mem.getRawBufferData()), mem.getTotalBytesCount());
}

// Where the length fields sit, learnt from MRPT's own serialisation of empty objects, so that
// the offsets follow whatever MRPT writes rather than a copy of its format.
struct Layout {
  std::string imu_header;         // class name and version byte of CObservationIMU
  std::string pose_header;        // the nested CPose3D's class name and version byte
  std::size_t label_at = 0;       // offset of the v4 sensor label's length
  std::size_t old_fields_at = 0;  // offset of the v1-v3 dataIsPresent length (after the pose)
  std::string frame_header, actions_header;  // with their entry counts right after
  bool valid = false;
};

// [length byte | 0x80][class name][version byte]
std::size_t header_size(const std::string& bytes) {
  return bytes.empty() ? 0 : 1 + (static_cast<std::uint8_t>(bytes[0]) & 0x7F) + 1;
}

bool ends_with_empty_count(const std::string& bytes) {
  return bytes.size() >= 5 && static_cast<std::uint8_t>(bytes.back()) == kEndFlag &&
         bytes.compare(bytes.size() - 5, 4, std::string(4, '\0')) == 0;
}

Layout learn_layout() {
  Layout l;
  mrpt::obs::CObservationIMU imu;
  imu.sensorLabel.clear();
  const std::string bytes = serialise(imu);
  const std::string frame = serialise(mrpt::obs::CSensoryFrame());
  const std::string actions = serialise(mrpt::obs::CActionCollection());
  if (!ends_with_empty_count(bytes) || !ends_with_empty_count(frame) ||
      !ends_with_empty_count(actions))
    return l;
  const std::size_t h = header_size(bytes);
  l.imu_header = bytes.substr(0, h);
  l.pose_header = bytes.substr(h, header_size(bytes.substr(h)));
  l.label_at = bytes.size() - 5;
  const std::size_t fields = mrpt::obs::COUNT_IMU_DATA_FIELDS;
  if (l.label_at < h + l.pose_header.size() + fields * 9 + 8) return l;
  l.old_fields_at = l.label_at - fields * 9 - 8;  // bools, timestamp, doubles before the label
  l.frame_header = frame.substr(0, frame.size() - 5);
  l.actions_header = actions.substr(0, actions.size() - 5);
  l.valid = true;
  return l;
}

const Layout& layout() {
  static const Layout l = learn_layout();
  return l;
}

// MRPT's registry lookup (a string made, a lock, a map search) for a class name in a rawlog's
// bytes. Nearly every object names the same two classes (CObservationIMU and its CPose3D),
// and looking them up afresh each time was a twentieth of a run: the last few names found are
// remembered. Only names found: an unknown name might still be registered later.
const mrpt::rtti::TRuntimeClassId* find_class(std::string_view name) {
  struct Known {
    std::string name;
    const mrpt::rtti::TRuntimeClassId* cls = nullptr;
  };
  thread_local std::array<Known, 4> known;
  thread_local std::size_t next = 0;
  for (const auto& k : known)
    if (k.cls && k.name == name) return k.cls;
  const auto* cls = mrpt::rtti::findRegisteredClass(std::string(name));
  if (cls) {
    known[next] = {std::string(name), cls};
    next = (next + 1) % known.size();
  }
  return cls;
}

std::optional<std::uint32_t> u32_at(std::string_view bytes, std::size_t at) {
  if (bytes.size() < at + 4) return std::nullopt;
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<std::uint8_t>(bytes[at + i]);
  return v;  // MRPT archives are little-endian
}

// A new-format object header at `at`: [0x80 | name length][name][version byte]. MRPT resolves
// the name ignoring its namespace, so "mrpt:;obs::CObservationIMU" is still CObservationIMU:
// the class is what MRPT will make of it, and the offsets follow the name's actual length.
struct Header {
  const mrpt::rtti::TRuntimeClassId* cls = nullptr;
  std::uint8_t version = 0;
  std::size_t size = 0;  // of the header
};
std::optional<Header> header_at(std::string_view bytes, std::size_t at) {
  if (bytes.size() <= at) return std::nullopt;
  const auto first = static_cast<std::uint8_t>(bytes[at]);
  const std::size_t n = first & 0x7F;
  if ((first & 0x80) == 0 || bytes.size() < at + 2 + n) return std::nullopt;
  Header h;
  h.cls = find_class(bytes.substr(at + 1, n));
  h.version = static_cast<std::uint8_t>(bytes[at + 1 + n]);
  h.size = 2 + n;
  return h;
}

std::string check_imu(std::string_view ahead, const Layout& l) {
  const auto top = header_at(ahead, 0);
  if (!top || top->cls != CLASS_ID(mrpt::obs::CObservationIMU)) return {};
  // Every version starts with the sensor pose, a nested CPose3D. Any other nested class (a
  // damaged name) sends MRPT on through bytes of the wrong meaning, lengths included.
  const auto pose = header_at(ahead, top->size);
  if (!pose) return {};
  if (pose->cls != CLASS_ID(mrpt::poses::CPose3D))
    return "CObservationIMU does not start with its sensor pose (a damaged object)";
  if (pose->version != static_cast<std::uint8_t>(l.pose_header.back())) return {};
  // Offsets learnt with the canonical names, moved by the difference in name lengths.
  const std::size_t shift = top->size + pose->size;
  const std::size_t ref = l.imu_header.size() + l.pose_header.size();
  const auto moved = [&](std::size_t offset) { return offset - ref + shift; };
  if (top->version == static_cast<std::uint8_t>(l.imu_header.back())) {
    const auto n = u32_at(ahead, moved(l.label_at));
    if (n && *n > kMaxLabelBytes)
      return "CObservationIMU declares a sensor label of " + std::to_string(*n) +
             " bytes (a damaged length field)";
  } else if (top->version >= 1 && top->version <= 3) {
    const auto bools = u32_at(ahead, moved(l.old_fields_at));
    if (bools && *bools > kMaxImuFields)
      return "CObservationIMU declares " + std::to_string(*bools) +
             " data-present flags (a damaged length field)";
    if (!bools) return {};
    const auto doubles = u32_at(ahead, moved(l.old_fields_at) + 4 + *bools + 8);
    if (doubles && *doubles > kMaxImuFields)
      return "CObservationIMU declares " + std::to_string(*doubles) +
             " measurements (a damaged length field)";
  }
  return {};
}

// A CSensoryFrame or CActionCollection (of the version learnt from `canonical`) by the class
// MRPT resolves its name to: found by fuzz_rawlog, "Mrpt::obs::CActionCollection" slipped past
// an exact header match, and MRPT grew a deque of a billion actions.
std::string check_container(std::string_view ahead, const std::string& canonical,
                            const mrpt::rtti::TRuntimeClassId* cls, const char* what) {
  const auto top = header_at(ahead, 0);
  if (!top || top->cls != cls || top->version != static_cast<std::uint8_t>(canonical.back()))
    return {};
  const auto n = u32_at(ahead, top->size);
  if (n && *n > kMaxFrameEntries)
    return std::string(what) + " declares " + std::to_string(*n) +
           " entries (a damaged length field)";
  return {};
}

// A class name MRPT does not know (a damaged name) makes it read on through bytes of the
// wrong meaning, lengths included: found by fuzz_rawlog as a 2 GB string allocation. So does a
// class that a rawlog never holds at its top level, whose lengths the guard does not know:
// found by fuzz_rawlog as a 4 GB string, "mrpt::img'::CImage" (MRPT resolves it to CImage).
std::string check_class_name(std::string_view ahead) {
  if (ahead.empty()) return {};
  const auto first = static_cast<std::uint8_t>(ahead[0]);
  if ((first & 0x80) == 0) return {};  // MRPT's pre-2008 header: left to MRPT
  const std::size_t n = first & 0x7F;
  if (ahead.size() < 1 + n) return {};
  const std::string_view name = ahead.substr(1, n);
  if (name == "nullptr") return {};
  const auto* cls = find_class(name);
  if (!cls)
    return "an object of unknown class '" + config::shown_text(name) + "' (a damaged object)";
  // What CRawlog holds: observations, sensory frames and action collections.
  if (cls->derivedFrom(CLASS_ID(mrpt::obs::CObservation)) ||
      cls == CLASS_ID(mrpt::obs::CSensoryFrame) || cls == CLASS_ID(mrpt::obs::CActionCollection))
    return {};
  return "an object of class '" + config::shown_text(name) +
         "', which a rawlog does not hold (a damaged or foreign file)";
}

}  // namespace

std::size_t length_guard_peek_bytes() {
  const Layout& l = layout();
  // Names up to 127 bytes each (the top-level one and the pose's) move the fields back.
  return 2 * 128 + std::max(l.label_at + 4, l.old_fields_at + 4 + kMaxImuFields + 8 + 4);
}

std::string check_length_fields(std::string_view ahead) {
  if (auto r = check_class_name(ahead); !r.empty()) return r;
  const Layout& l = layout();
  if (!l.valid) return {};
  if (auto r = check_imu(ahead, l); !r.empty()) return r;
  if (auto r = check_container(ahead, l.frame_header, CLASS_ID(mrpt::obs::CSensoryFrame),
                               "CSensoryFrame");
      !r.empty())
    return r;
  return check_container(ahead, l.actions_header, CLASS_ID(mrpt::obs::CActionCollection),
                         "CActionCollection");
}

}  // namespace spinpdr::io::detail
