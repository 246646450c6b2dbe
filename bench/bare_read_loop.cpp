// bare_read_loop RAWLOG: the floor for reading an MRPT rawlog, the loop every MRPT program
// has (CFileGZInputStream + `archive >> obj` until EOF, nothing done with the objects). Prints
// "<objects> <seconds>" for run_benchmarks.sh to compare `spinpdr run` against.
#include <mrpt/obs/CObservationIMU.h>

#include <chrono>
#include <iostream>

#include "bare_mrpt_loop.h"

int main(int argc, char** argv) try {
  if (argc != 2) {
    std::cerr << "usage: bare_read_loop RAWLOG\n";
    return 2;
  }
  // Names the class so that the linker keeps mrpt-obs, whose loading registers it.
  if (CLASS_ID(mrpt::obs::CObservationIMU) == nullptr) return 1;
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t n = spinpdr::bench::bare_mrpt_loop(argv[1]);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << n << ' ' << s << '\n';
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bare_read_loop: " << e.what() << "\n";
  return 1;
}
