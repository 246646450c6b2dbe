# Types and maths shared by every other module (the IMU sample, timed poses and tracks, angles,
# the file error type): the estimators and the simulator use them without including io.
spinpdr_add_module(core
  SOURCES
    src/angles.cpp
    src/atomic_file.cpp
    src/errors.cpp
  PUBLIC_DEPS
    Eigen3::Eigen
    mrpt::poses)
