#include "spinpdr/io/rawlog_writer.h"

#include <mrpt/core/Clock.h>
#include <mrpt/serialization/CArchive.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "spinpdr/core/atomic_file.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::io {

// zlib directly rather than MRPT's output streams: their close() swallows gzclose's result, and
// a full disk must not end in a "committed" file that lacks its tail. Mode "T" writes plain.
struct RawlogWriter::Stream : public mrpt::serialization::CArchive {
  gzFile file = nullptr;
  std::string error;

  ~Stream() override {
    if (file) gzclose(file);
  }
  bool close() {
    const int rc = gzclose(file);
    file = nullptr;
    if (rc != Z_OK && error.empty())
      error = "closing failed (zlib error " + std::to_string(rc) + ")";
    return error.empty();
  }

 protected:
  size_t write(const void* buf, size_t len) override {
    const auto* in = static_cast<const unsigned char*>(buf);
    size_t done = 0;
    while (done < len) {
      const size_t chunk = std::min<size_t>(len - done, 1u << 30);
      const int n = gzwrite(file, in + done, static_cast<unsigned>(chunk));
      if (n <= 0) {
        int errnum = Z_OK;
        const char* msg = gzerror(file, &errnum);
        error = errnum == Z_ERRNO ? std::strerror(errno) : (msg ? msg : "zlib error");
        break;
      }
      done += static_cast<size_t>(n);
    }
    return done;
  }
  size_t read(void*, size_t) override { throw std::logic_error("RawlogWriter cannot read"); }
};

namespace {

std::string temporary_name(const std::string& path) {
  return core::temp_path_for(path);
}

}  // namespace

void fill_observation(const core::ImuSample& sample, mrpt::obs::CObservationIMU& obs) {
  using namespace mrpt::obs;
  obs.dataIsPresent.fill(false);
  obs.rawMeasurements.fill(0.0);
  obs.timestamp = mrpt::Clock::fromDouble(sample.t_s);
  if (sample.has_acc) {
    obs.set(IMU_X_ACC, sample.acc_mps2.x());
    obs.set(IMU_Y_ACC, sample.acc_mps2.y());
    obs.set(IMU_Z_ACC, sample.acc_mps2.z());
  }
  if (sample.has_gyr) {
    obs.set(IMU_WX, sample.gyr_radps.x());
    obs.set(IMU_WY, sample.gyr_radps.y());
    obs.set(IMU_WZ, sample.gyr_radps.z());
  }
  if (sample.has_mag) {
    obs.set(IMU_MAG_X, sample.mag_uT.x() / core::kMicroteslaPerGauss);
    obs.set(IMU_MAG_Y, sample.mag_uT.y() / core::kMicroteslaPerGauss);
    obs.set(IMU_MAG_Z, sample.mag_uT.z() / core::kMicroteslaPerGauss);
  }
}

RawlogWriter::RawlogWriter(const std::string& path, RawlogWriterOptions options)
    : path_(path), tmp_path_(temporary_name(path)), stream_(std::make_unique<Stream>()) {
  const std::string mode =
      options.compress ? "wb" + std::to_string(std::clamp(options.gzip_level, 1, 9)) : "wbT";
  stream_->file = gzopen(tmp_path_.c_str(), mode.c_str());
  if (!stream_->file)
    throw core::IoError(path_, std::string("cannot be written: ") + std::strerror(errno));
  gzbuffer(stream_->file, 256 * 1024);
  imu_.sensorLabel = options.imu_sensor_label;
}

RawlogWriter::~RawlogWriter() {
  if (stream_) {
    stream_.reset();
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);
  }
}

void RawlogWriter::write(const mrpt::serialization::CSerializable& object) {
  if (!stream_) throw core::IoError(path_, "write after commit");
  try {
    *stream_ << object;
  } catch (const std::exception& e) {
    const std::string why = stream_->error.empty() ? core::brief_message(e.what()) : stream_->error;
    throw core::IoError(path_,
                        "write failed after " + std::to_string(objects_) + " objects: " + why);
  }
  ++objects_;
}

void RawlogWriter::write(const core::ImuSample& sample) {
  fill_observation(sample, imu_);
  write(static_cast<const mrpt::serialization::CSerializable&>(imu_));
}

void RawlogWriter::commit() {
  if (!stream_) throw core::IoError(path_, "commit called twice");
  const bool closed = stream_->close();
  const std::string why = stream_->error;
  stream_.reset();
  std::error_code ec;
  if (!closed) {
    std::filesystem::remove(tmp_path_, ec);
    throw core::IoError(path_, "write failed: " + why);
  }
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) {
    std::error_code ignored;  // keeps ec, the reason the rename failed
    std::filesystem::remove(tmp_path_, ignored);
    throw core::IoError(path_, "cannot be moved into place: " + ec.message());
  }
}

}  // namespace spinpdr::io
