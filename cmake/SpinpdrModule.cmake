# Warning flags for spinpdr's own targets only (never for third-party code).
function(spinpdr_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  if(SPINPDR_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# spinpdr_add_module(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds modules/<name> as library spinpdr_<name> (alias spinpdr::<name>) with its public
# headers under include/spinpdr/<name>/.
function(spinpdr_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(spinpdr_${name} STATIC ${ARG_SOURCES})
  add_library(spinpdr::${name} ALIAS spinpdr_${name})
  target_include_directories(spinpdr_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(spinpdr_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  spinpdr_warnings(spinpdr_${name})
endfunction()
