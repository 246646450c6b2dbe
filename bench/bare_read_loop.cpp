// bare_read_loop RAWLOG: the floor for reading an MRPT rawlog, the loop every MRPT program
// has (CFileGZInputStream + `archive >> obj` until EOF, nothing done with the objects). Prints
// "<objects> <seconds>" for run_benchmarks.sh to compare `spinpdr run` against.
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/serialization/CArchive.h>

#include <chrono>
#include <iostream>

int main(int argc, char** argv) try {
  if (argc != 2) {
    std::cerr << "usage: bare_read_loop RAWLOG\n";
    return 2;
  }
  // Names the class so that the linker keeps mrpt-obs, whose loading registers it.
  if (CLASS_ID(mrpt::obs::CObservationIMU) == nullptr) return 1;
  const auto t0 = std::chrono::steady_clock::now();
  mrpt::io::CFileGZInputStream f(argv[1]);
  auto ar = mrpt::serialization::archiveFrom(f);
  std::size_t n = 0;
  try {
    for (;;) {
      mrpt::serialization::CSerializable::Ptr obj;
      ar >> obj;
      ++n;
    }
  } catch (const mrpt::serialization::CExceptionEOF&) {
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << n << ' ' << s << '\n';
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bare_read_loop: " << e.what() << "\n";
  return 1;
}
