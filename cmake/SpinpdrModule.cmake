# Warning flags for spinpdr's own targets only (never for third-party code).
function(spinpdr_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SPINPDR_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

include(GNUInstallDirs)

# spinpdr_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds modules/<name> as library spinpdr_<name> (alias spinpdr::<name>) with its public
# headers under include/spinpdr/<name>/, and installs both into the spinpdrTargets export set
# (cmake/SpinpdrInstall.cmake), where it is spinpdr::<name> too: a consumer of the installed
# package writes the same target names as the modules do here.
function(spinpdr_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(spinpdr_${name} STATIC ${ARG_SOURCES})
  add_library(spinpdr::${name} ALIAS spinpdr_${name})
  set_target_properties(spinpdr_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(spinpdr_${name} PUBLIC
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(spinpdr_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # The headers need C++17 (MRPT's do too): a consumer's target gets it from the package.
  target_compile_features(spinpdr_${name} PUBLIC cxx_std_17)
  spinpdr_warnings(spinpdr_${name})
  install(TARGETS spinpdr_${name} EXPORT spinpdrTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/spinpdr/${name}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spinpdr)
endfunction()
