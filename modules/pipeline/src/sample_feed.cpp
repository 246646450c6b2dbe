#include "sample_feed.h"

#include "spinpdr/io/imu_reader.h"
#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {

SampleFeed::SampleFeed(const std::string& rawlog, const std::string& sensor_label,
                       const Eigen::Matrix3d& body_from_sensor)
    : samples_([this, rawlog, sensor_label,
                body_from_sensor](const Prefetch<pdr::BodySample>::Emit& emit) {
        io::ImuReader reader(rawlog, {sensor_label});
        SampleChecks checks(rawlog);
        core::ImuSample s;
        while (reader.next(s))
          if (checks.accept(s) && !emit(pdr::to_body(s, body_from_sensor))) return;
        warnings_ = checks.warnings();
        if (reader.damage()) warnings_.push_back(*reader.damage());
      }) {}

}  // namespace spinpdr::pipeline
