spinpdr_add_module(eval
  SOURCES
    src/metrics.cpp
  PUBLIC_DEPS
    spinpdr::io
    spinpdr::stats
    mrpt::poses
    Eigen3::Eigen)
