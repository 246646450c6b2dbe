spinpdr_add_module(eval
  SOURCES
    src/metrics.cpp
  PUBLIC_DEPS
    spinpdr::io
    mrpt::poses
    Eigen3::Eigen)
