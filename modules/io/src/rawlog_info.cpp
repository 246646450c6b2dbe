#include "spinpdr/io/rawlog_info.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CAction.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "imu_fields.h"

namespace spinpdr::io {
namespace {

struct FieldGroup {
  const char* name;
  int first;
  int size;
};

// Indices follow mrpt::obs::TIMUDataIndex.
const std::array<FieldGroup, 12> kImuGroups = {{
    {"acc", mrpt::obs::IMU_X_ACC, 3},
    {"gyr", mrpt::obs::IMU_WZ, 3},
    {"mag", mrpt::obs::IMU_MAG_X, 3},
    {"vel", mrpt::obs::IMU_X_VEL, 3},
    {"euler", mrpt::obs::IMU_YAW, 3},
    {"pos", mrpt::obs::IMU_X, 3},
    {"pressure", mrpt::obs::IMU_PRESSURE, 1},
    {"altitude", mrpt::obs::IMU_ALTITUDE, 1},
    {"temperature", mrpt::obs::IMU_TEMPERATURE, 1},
    {"quat", mrpt::obs::IMU_ORI_QUAT_X, 4},
    {"gyr_global", mrpt::obs::IMU_YAW_VEL_GLOBAL, 3},
    {"acc_global", mrpt::obs::IMU_X_ACC_GLOBAL, 3},
}};

struct StreamBuilder {
  StreamSummary s;
  std::optional<double> t_prev_s;
  std::array<std::uint64_t, kImuGroups.size()> field_counts{};
  const mrpt::rtti::TRuntimeClassId* cls = nullptr;

  void add(const mrpt::Clock::time_point& stamp, const InfoOptions& opt) {
    const std::uint64_t index = s.count++;
    if (stamp == INVALID_TIMESTAMP) {
      ++s.untimed;
      return;
    }
    const double t = mrpt::Clock::toDouble(stamp);
    if (!s.t_first_s) s.t_first_s = t;
    s.t_last_s = t;
    if (t_prev_s) {
      const double dt = t - *t_prev_s;
      s.max_step_s = std::max(s.max_step_s, dt);
      if (dt > opt.gap_threshold_s && s.gaps++ < opt.max_listed)
        s.listed_gaps.push_back({index, *t_prev_s, dt});
      if (dt <= 0.0 && s.non_increasing++ < opt.max_listed)
        s.listed_non_increasing.push_back({index, *t_prev_s, dt});
    }
    t_prev_s = t;
  }

  void add_imu_fields(const mrpt::obs::CObservationIMU& imu) {
    bool finite = true;
    for (std::size_t g = 0; g < kImuGroups.size(); ++g) {
      bool all = true;
      for (int k = 0; k < kImuGroups[g].size; ++k) {
        const auto idx = static_cast<std::size_t>(kImuGroups[g].first + k);
        const bool present = detail::field_present(imu, idx);
        all = all && present;
        finite = finite && (!present || std::isfinite(imu.rawMeasurements[idx]));
      }
      field_counts[g] += all ? 1 : 0;
    }
    s.non_finite += finite ? 0 : 1;
  }

  StreamSummary finish() {
    for (std::size_t g = 0; g < kImuGroups.size(); ++g)
      if (field_counts[g] > 0) s.imu_fields.emplace_back(kImuGroups[g].name, field_counts[g]);
    return std::move(s);
  }
};

StreamBuilder& stream_for(std::vector<StreamBuilder>& streams,
                          const mrpt::serialization::CSerializable& obj, const std::string& label) {
  // Few streams per file, and consecutive entries usually share one: search from the back.
  const auto* cls = obj.GetRuntimeClass();
  for (auto it = streams.rbegin(); it != streams.rend(); ++it)
    if (it->cls == cls && it->s.label == label) return *it;
  streams.emplace_back();
  streams.back().cls = cls;
  streams.back().s.class_name = class_name(obj);
  streams.back().s.label = label;
  streams.back().s.is_imu = cls == CLASS_ID(mrpt::obs::CObservationIMU);
  return streams.back();
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

}  // namespace

double StreamSummary::span_s() const {
  return t_first_s && t_last_s ? *t_last_s - *t_first_s : 0.0;
}

std::optional<double> StreamSummary::mean_rate_hz() const {
  const auto timed = count - untimed;
  if (timed < 2 || span_s() <= 0.0) return std::nullopt;
  return static_cast<double>(timed - 1) / span_s();
}

std::uint64_t RawlogSummary::imu_observations() const {
  std::uint64_t n = 0;
  for (const auto& s : streams) n += s.is_imu ? s.count : 0;
  return n;
}

RawlogSummary summarize_rawlog(const std::string& path, const InfoOptions& options) {
  RawlogReader reader(path);
  std::vector<StreamBuilder> streams;
  while (auto obj = reader.next()) {
    if (const auto* o = dynamic_cast<const mrpt::obs::CObservation*>(obj.get())) {
      auto& b = stream_for(streams, *obj, o->sensorLabel);
      b.add(o->timestamp, options);
      if (b.s.is_imu) b.add_imu_fields(static_cast<const mrpt::obs::CObservationIMU&>(*o));
    } else if (const auto* a = dynamic_cast<const mrpt::obs::CAction*>(obj.get())) {
      stream_for(streams, *obj, "").add(a->timestamp, options);
    } else {
      stream_for(streams, *obj, "").add(INVALID_TIMESTAMP, options);
    }
  }
  RawlogSummary out;
  out.path = path;
  out.compressed = reader.compressed();
  out.layout = reader.layout();
  out.objects = reader.objects_read();
  out.damage = reader.damage();
  for (auto& b : streams) out.streams.push_back(b.finish());
  return out;
}

std::string format_summary(const RawlogSummary& r, const InfoOptions& options) {
  std::ostringstream o;
  o << r.path << ": " << (r.compressed ? "gzip" : "plain") << ", layout " << to_string(r.layout)
    << ", " << r.objects << " objects\n";
  o << "  " << std::left << std::setw(28) << "class" << std::setw(12) << "label" << std::right
    << std::setw(9) << "count" << std::setw(11) << "span_s" << std::setw(10) << "rate_hz"
    << std::setw(7) << "gaps" << std::setw(11) << "max_dt_s" << std::setw(15) << "non_increasing"
    << "\n";
  for (const auto& s : r.streams) {
    const auto rate = s.mean_rate_hz();
    o << "  " << std::left << std::setw(28) << s.class_name << std::setw(12)
      << (s.label.empty() ? "-" : s.label) << std::right << std::setw(9) << s.count << std::setw(11)
      << fixed(s.span_s(), 3) << std::setw(10) << (rate ? fixed(*rate, 2) : "-") << std::setw(7)
      << s.gaps << std::setw(11) << fixed(s.max_step_s, 3) << std::setw(15) << s.non_increasing
      << "\n";
  }
  for (const auto& s : r.streams) {
    if (!s.imu_fields.empty()) {
      o << "  IMU fields of '" << s.label << "':";
      for (const auto& [name, n] : s.imu_fields) o << " " << name << " " << n;
      o << "\n";
    }
    if (s.non_finite > 0)
      o << "  " << s.non_finite << " observations of " << s.class_name << " '" << s.label
        << "' hold NaN or Inf values\n";
    for (const auto& g : s.listed_gaps)
      o << "  gap of " << fixed(g.dt_s, 3) << " s (> " << options.gap_threshold_s << " s) in "
        << s.class_name << " '" << s.label << "' at t = " << fixed(g.t_s, 3) << " s, entry "
        << g.index << "\n";
    for (const auto& g : s.listed_non_increasing)
      o << "  non-increasing timestamp in " << s.class_name << " '" << s.label << "' at entry "
        << g.index << " (dt = " << fixed(g.dt_s, 6) << " s)\n";
  }
  if (r.imu_observations() == 0) o << "  no IMU observations\n";
  if (r.damage) o << "  warning: " << *r.damage << "\n";
  return o.str();
}

namespace {

// A damaged file's labels and MRPT's messages about it can hold any bytes; JSON strings must be
// UTF-8 (nlohmann's dump() throws on anything else), so invalid bytes become U+FFFD.
nlohmann::json text(const std::string& s) {
  const auto quoted =
      nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return nlohmann::json::parse(quoted);
}

}  // namespace

nlohmann::json summary_to_json(const RawlogSummary& r) {
  nlohmann::json streams = nlohmann::json::array();
  auto gaps_json = [](const std::vector<TimeGap>& gaps) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& g : gaps) a.push_back({{"index", g.index}, {"t_s", g.t_s}, {"dt_s", g.dt_s}});
    return a;
  };
  for (const auto& s : r.streams) {
    nlohmann::json fields = nlohmann::json::object();
    for (const auto& [name, n] : s.imu_fields) fields[name] = n;
    const auto rate = s.mean_rate_hz();
    streams.push_back({{"class", text(s.class_name)},
                       {"label", text(s.label)},
                       {"count", s.count},
                       {"untimed", s.untimed},
                       {"t_first_s", s.t_first_s ? nlohmann::json(*s.t_first_s) : nullptr},
                       {"t_last_s", s.t_last_s ? nlohmann::json(*s.t_last_s) : nullptr},
                       {"span_s", s.span_s()},
                       {"mean_rate_hz", rate ? nlohmann::json(*rate) : nullptr},
                       {"gaps", s.gaps},
                       {"max_dt_s", s.max_step_s},
                       {"listed_gaps", gaps_json(s.listed_gaps)},
                       {"non_increasing", s.non_increasing},
                       {"listed_non_increasing", gaps_json(s.listed_non_increasing)},
                       {"imu_fields", fields},
                       {"non_finite", s.non_finite}});
  }
  return {{"file", text(r.path)},
          {"compressed", r.compressed},
          {"layout", to_string(r.layout)},
          {"objects", r.objects},
          {"imu_observations", r.imu_observations()},
          {"streams", streams},
          {"damage", r.damage ? text(*r.damage) : nullptr}};
}

}  // namespace spinpdr::io
