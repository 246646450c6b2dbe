// The floor for reading an MRPT rawlog, shared by bench_reader and bare_read_loop: the loop
// every MRPT program has (CFileGZInputStream + `archive >> obj` until EOF, nothing done with
// the objects).
#pragma once
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <string>

namespace spinpdr::bench {

/// Reads every object of the rawlog at `path`; returns how many there were.
inline std::size_t bare_mrpt_loop(const std::string& path) {
  mrpt::io::CFileGZInputStream f(path);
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
  return n;
}

}  // namespace spinpdr::bench
